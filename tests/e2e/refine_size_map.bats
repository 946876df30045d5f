#!/usr/bin/env bats
# refine's per-node size map (--size-field FILE.sol, MMG's isotropic size
# map; --size-array NAME from VTK point data): refined where small, the
# input's point data carried to the new nodes, and bad maps refused.
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  DATA="$BATS_TEST_DIRNAME/../data/refine"
  cd "$BATS_TEST_TMPDIR"
  # The cylinder mesh as MEDIT, a size map from 0.15 at its low end to 0.6
  # at its high end (.sol), and the same as VTK with the sizes and a linear
  # field as point data.
  /usr/bin/python3 - "$DATA/cylinder-mesh.msh" <<'PY'
import sys, meshio, numpy as np
m = meshio.read(sys.argv[1])
keep = [k for k, c in enumerate(m.cells) if c.type in ("tetra", "triangle")]
cells = [(m.cells[k].type, m.cells[k].data) for k in keep]
refs = [m.cell_data["gmsh:geometrical"][k] for k in keep]
meshio.write("cyl.mesh", meshio.Mesh(m.points, cells, cell_data={"medit:ref": refs}))
z = m.points[:, 2]
h = 0.15 + 0.45 * (z - z.min()) / (z.max() - z.min())
with open("sizes.sol", "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%d\n1 1\n" % len(h))
    f.writelines(repr(float(v)) + "\n" for v in h)
    f.write("End\n")
f = m.points[:, 0] + 2 * m.points[:, 1] + 3 * m.points[:, 2]
meshio.write("cyl.vtk", meshio.Mesh(m.points, cells, point_data={"size": h, "f": f},
                                    cell_data={"medit:ref": refs}), binary=True)
print(z.min(), z.max(), file=open("zrange", "w"))
PY
}

# Max over the mesh's tets of edge length / mean of its nodes' sizes, the
# sizes taken from the map's formula at the nodes' positions.
check_sizes() {
  /usr/bin/python3 - "$1" <<'PY'
import sys, meshio, numpy as np
zmin, zmax = map(float, open("zrange").read().split())
m = meshio.read(sys.argv[1])
p, t = m.points, m.cells_dict["tetra"]
h = 0.15 + 0.45 * (p[:, 2] - zmin) / (zmax - zmin)
worst = 0
for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
    L = np.linalg.norm(p[t[:, i]] - p[t[:, j]], axis=1)
    worst = max(worst, (L / (0.5 * (h[t[:, i]] + h[t[:, j]]))).max())
print("%.4f" % worst)
PY
}

@test "a .sol size map refines where it is small and reaches its target" {
  before=$(check_sizes cyl.mesh)
  run -0 "$BIN/refine" -i cyl.mesh --size-field sizes.sol -o out.mesh --json r.json
  after=$(check_sizes out.mesh)
  /usr/bin/python3 - "$before" "$after" <<'PY'
import sys, json
before, after = float(sys.argv[1]), float(sys.argv[2])
assert before > 1.5, before
# Interior nodes get the map exactly; nodes on the curved wall lie on its
# chords, between the input's nodes, within a little of it.
assert after <= 1.5 * 1.02, after
r = json.load(open("r.json"))
assert r["target_met"] and r["bad"]["oversized_after"] == 0 and r["bad"]["oversized_before"] > 0, r["bad"]
s = r["options"]["size_map"]
assert s["source"] == "sizes.sol" and abs(s["min"] - 0.15) < 1e-12 and abs(s["max"] - 0.6) < 1e-12, s
assert r["quality"]["after"]["inverted"] == 0
PY
  # Valid, conforming, refs kept. (The volume moves by the sag of the
  # curved wall's re-triangulated face pieces, 0.13% here: docs/departures.md.)
  run -0 "$BIN/pam_check_invariants" out.mesh --reference cyl.mesh
}

@test "--size-array reads the map from VTK point data and carries every array to the new nodes" {
  run -0 "$BIN/refine" -i cyl.vtk --size-array size --no-sliver -o out.vtk --lineage l.json
  /usr/bin/python3 - <<'PY'
import json, meshio, numpy as np
m = meshio.read("out.vtk")
l = json.load(open("l.json"))
p = m.points
f = m.point_data["f"]
interior = [n["node"] for n in l["inserted"] if n["kind"] == "interior"]
assert len(interior) > 0
err = np.abs(f[interior] - (p[interior, 0] + 2 * p[interior, 1] + 3 * p[interior, 2]))
assert err.max() < 1e-9, err.max()
assert (m.point_data["size"] > 0).all()
PY
}

@test "the same map from a .sol and from point data gives the same mesh" {
  run -0 "$BIN/refine" -i cyl.mesh --size-field sizes.sol -o a.mesh
  run -0 "$BIN/refine" -i cyl.vtk --size-array size -o b.mesh
  # The same nodes and tets (the inputs' node refs differ: meshio writes
  # MEDIT vertex refs that VTK has no place for).
  /usr/bin/python3 - <<'PY'
import meshio, numpy as np
a, b = meshio.read("a.mesh"), meshio.read("b.mesh")
assert np.array_equal(a.points, b.points)
assert np.array_equal(a.cells_dict["tetra"], b.cells_dict["tetra"])
PY
}

@test "a bad size map exits 3 with one error line naming the file and line, and writes nothing" {
  head -n 7 sizes.sol > short.sol
  run -3 --separate-stderr "$BIN/refine" -i cyl.mesh --size-field short.sol -o out.mesh
  [ ! -e out.mesh ]
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "refine: error:"*"short.sol':4:"*"does not fit"* ]]
  sed '7s/.*/-0.5/' sizes.sol > negative.sol
  run -3 --separate-stderr "$BIN/refine" -i cyl.mesh --size-field negative.sol -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"negative.sol':7:"*"must be positive"* ]]
  sed '4s/.*/3/' sizes.sol > count.sol
  run -3 --separate-stderr "$BIN/refine" -i cyl.mesh --size-field count.sol -o out.mesh
  [[ "$stderr" == *"count.sol':4:"*"SolAtVertices has 3 values; the mesh has"* ]]
  sed '5s/.*/1 3/' sizes.sol > tensor.sol
  run -3 --separate-stderr "$BIN/refine" -i cyl.mesh --size-field tensor.sol -o out.mesh
  [[ "$stderr" == *"anisotropic"* ]]
  run -3 --separate-stderr "$BIN/refine" -i cyl.vtk --size-array nosuch -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"cyl.vtk"*"no point data array 'nosuch'"* ]]
}

@test "--size with a size map is a usage error" {
  run -2 "$BIN/refine" -i cyl.mesh --size 0.5 --size-field sizes.sol -o out.mesh
  run -2 "$BIN/refine" -i cyl.vtk --size-field sizes.sol --size-array size -o out.mesh
  [ ! -e out.mesh ]
}

@test "--engine tetgen says that its new nodes' point data is 0" {
  run --separate-stderr "$BIN/refine" -i cyl.vtk --engine tetgen -o tg.vtk
  [ "$status" -le 1 ]
  [[ "$stderr" == *"the point data arrays are 0 at TetGen's new nodes"* ]]
  run --separate-stderr "$BIN/refine" -i cyl.mesh --engine tetgen -o tg.mesh
  [[ "$stderr" != *"point data"* ]]
}

@test "--engine tetgen gets the size map as TetGen's point metrics (-m)" {
  # Exit 1 when TetGen leaves tets over the radius-edge bound (it may here).
  run "$BIN/refine" -i cyl.mesh --size-field sizes.sol --engine tetgen -o tg.mesh --json tg.json
  [ "$status" -le 1 ]
  before=$(check_sizes cyl.mesh)
  after=$(check_sizes tg.mesh)
  /usr/bin/python3 - "$before" "$after" <<'PY'
import sys, json
r = json.load(open("tg.json"))
assert r["engine"] == "tetgen" and r["options"]["switches"].endswith("m"), r["options"]
assert r["nodes"]["inserted"] > 0
# TetGen sizes by its own rule; the edges come nearer their sizes than before.
assert float(sys.argv[2]) < float(sys.argv[1]), sys.argv
PY
}

@test "--size-field-out writes the map at every output node, and refining again to it changes nothing" {
  run -0 "$BIN/refine" -i cyl.mesh --size-field sizes.sol -o out.mesh --size-field-out out.sol
  /usr/bin/python3 - <<'PY'
import meshio
m = meshio.read("out.mesh")
def sol(path):
    lines = [l.split("#")[0].strip() for l in open(path)]
    lines = [l for l in lines if l]
    k = lines.index("SolAtVertices")
    n = int(lines[k + 1])
    assert lines[k + 2].split() == ["1", "1"]
    return [float(v) for v in lines[k + 3:k + 3 + n]]
before, after = sol("sizes.sol"), sol("out.sol")
assert len(after) == len(m.points) > len(before), (len(after), len(m.points), len(before))
assert after[:len(before)] == before
# Interpolated: within the input's range (to the rounding of the weights' sum).
assert min(after) >= min(before) * (1 - 1e-12) and max(after) <= max(before) * (1 + 1e-12), (min(after), max(after))
PY
  run -0 "$BIN/refine" -i out.mesh --size-field out.sol -o again.mesh --json again.json
  /usr/bin/python3 -c 'import json; r = json.load(open("again.json")); assert r["nodes"]["inserted"] == 0 and r["bad"]["oversized_before"] == 0, r["bad"]'
  cmp <(sed -n '/^Vertices/,$p' out.mesh) <(sed -n '/^Vertices/,$p' again.mesh)
}

@test "--size-field-out without a size map is a usage error" {
  run -2 "$BIN/refine" -i cyl.mesh --size 0.5 -o out.mesh --size-field-out out.sol
  [ ! -e out.mesh ]
}

@test "--size-gradation lowers a map that grows too fast, which then is met" {
  # 0.15 to 1.5 over the cylinder's unit height: sizes grow 1.35 per unit
  # length, faster than elements of good shape can follow.
  /usr/bin/python3 - <<'PY'
import meshio
zmin, zmax = map(float, open("zrange").read().split())
p = meshio.read("cyl.mesh").points
h = 0.15 + 1.35 * (p[:, 2] - zmin) / (zmax - zmin)
with open("steep.sol", "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%d\n1 1\n" % len(h))
    f.writelines(repr(float(v)) + "\n" for v in h)
    f.write("End\n")
PY
  run -1 "$BIN/refine" -i cyl.mesh --size-field steep.sol -o as-given.mesh --json as-given.json
  run -0 "$BIN/refine" -i cyl.mesh --size-field steep.sol --size-gradation 1.3 -o graded.mesh --json graded.json \
    --size-field-out graded.sol
  /usr/bin/python3 - <<'PY'
import json
a, g = json.load(open("as-given.json")), json.load(open("graded.json"))
assert a["bad"]["oversized_after"] > 0 and a["options"]["size_map"]["sizes_graded"] == 0, a["bad"]
s = g["options"]["size_map"]
assert s["gradation"] == 1.3 and s["sizes_graded"] > 0 and g["target_met"], (s, g["bad"])
PY
  run -0 "$BIN/pam_check_invariants" graded.mesh --reference cyl.mesh
  run -2 "$BIN/refine" -i cyl.mesh --size-field steep.sol --size-gradation 1 -o x.mesh
  run -2 "$BIN/refine" -i cyl.mesh --size 0.5 --size-gradation 1.3 -o x.mesh
  [ ! -e x.mesh ]
}
