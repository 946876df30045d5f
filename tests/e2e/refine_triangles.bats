#!/usr/bin/env bats
# refine on triangle meshes (paper Figures 7 and 8) and refine --engine
# tetgen: the examples copied onto their stretched models by reassign, then
# refined until no triangle is over the bound; invariants checked by
# pam_check_invariants, reports, lineage, determinism, bad input.
# Needs the example models: `make -C examples plate2d dodecahedron`.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  DATA="$BATS_TEST_DIRNAME/../data/refine"
  PY=/usr/bin/python3
  cd "$BATS_TEST_TMPDIR"
}

# copy NAME: examples/NAME's old mesh reassigned onto the new model, as NAME-copied.mesh.
copy() {
  local ex="$TOP/examples/$1/out"
  for f in mesh-old.mesh model-old.msh model-new.msh; do
    [ -f "$ex/$f" ] || { echo "missing $ex/$f: run make -C examples $1" >&2; return 1; }
  done
  "$PAM_BIN/reassign" -q -i "$ex/mesh-old.mesh" --from "$ex/model-old.msh" --to "$ex/model-new.msh" -o "$1-copied.mesh"
}

@test "plate2d (Figure 7): bad triangles after the stretch are all repaired, invariants kept" {
  copy plate2d
  model="$TOP/examples/plate2d/out/model-new.msh"
  run -0 --separate-stderr "$PAM_BIN/refine" -i plate2d-copied.mesh --model "$model" -o out.mesh \
    --radius-edge 1.0 --json r.json --lineage l.json
  [[ "$stderr" == *"planar triangles:"*"0 over after"* ]]
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["schema"] == "pam.report/1" and r["tool"] == "refine" and r["engine"] == "pam", r
assert r["mesh"] == "planar" and r["exit_code"] == 0 and r["target_met"] is True
assert r["bad"]["radius_edge_input"] > 40, r["bad"]
assert r["bad"]["radius_edge_after"] == 0
assert r["insertions"]["total"] > 0 and r["insertions"]["boundary_edge"] > 0
assert r["quality"]["after"]["inverted"] == 0 and r["quality"]["after"]["degenerate"] == 0
assert r["quality"]["after"]["radius_edge"]["max"] <= 1.0
# The hole is curved: its new nodes go onto the model, so the area moves (reported), a little.
assert 0 < r["max_relative_area_change"] < 1e-3, r["areas"]
l = json.load(open("l.json"))
assert l["schema"] == "pam.lineage/1" and len(l["inserted"]) == r["nodes"]["inserted"]
for n in l["inserted"]:
    # A planar mesh's new node lies in an input triangle (cell order: after the edges).
    assert n["element"] >= 0 and len(n["from"]) in (2, 3) and abs(sum(n["weights"]) - 1) < 1e-9, n
PY
  # Nodes on their entities as closely as reassign's copy is (the geometry
  # mesh is chordal; the copy's nodes sit on the true ellipse, 2e-3 off it).
  run -0 "$PAM_BIN/pam_check_invariants" out.mesh --model "$model" --reference plate2d-copied.mesh \
    --geometry-tol 2e-4
}

@test "dodecahedron (Figure 8): every face refined in its own plane, areas kept to 1e-12" {
  copy dodecahedron
  model="$TOP/examples/dodecahedron/out/model-new.msh"
  run -0 --separate-stderr "$PAM_BIN/refine" -i dodecahedron-copied.mesh --model "$model" -o out.mesh \
    --radius-edge 1.0 --json r.json
  [[ "$stderr" == *"surface triangles:"* ]]
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["mesh"] == "surface" and r["target_met"] is True
assert r["bad"]["radius_edge_input"] > 0 and r["bad"]["radius_edge_after"] == 0
assert len(r["areas"]) == 12 and r["max_relative_area_change"] <= 1e-12, r["areas"]
assert r["quality"]["after"]["degenerate"] == 0
PY
  run -0 "$PAM_BIN/pam_check_invariants" out.mesh --model "$model" --reference dodecahedron-copied.mesh \
    --volumes-preserved 1e-12
}

@test "dodecahedron with a size: split face edges keep the surface conforming, every face in its plane" {
  # gmsh orients each face on its own; a face-edge split between faces of
  # opposite orientation used to leave a hanging node (96 non-manifold vertices).
  ex="$TOP/examples/dodecahedron/out"
  run -0 "$PAM_BIN/refine" -i "$ex/mesh-old.mesh" --model "$ex/model-old.msh" --size 0.1 -o out.mesh --json r.json
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["target_met"] and r["bad"]["oversized_before"] > 0 and r["bad"]["oversized_after"] == 0, r["bad"]
assert r["bad"]["radius_edge_after"] == 0 and r["insertions"]["boundary_edge"] > 0, r
assert r["max_relative_area_change"] <= 1e-12, r["areas"]
PY
  run -0 "$PAM_BIN/pam_check_invariants" out.mesh --model "$ex/model-old.msh" --reference "$ex/mesh-old.mesh" \
    --volumes-preserved 1e-12
}

@test "each engine's report, with and without a size map, matches its schema" {
  local schemas="$TOP/schemas" check="$TOP/tests/tools/check_json_schema.py" ex="$TOP/examples"
  "$PY" - "$ex/plate2d/out/mesh-old.mesh" <<'PY'
import sys, meshio
n = len(meshio.read(sys.argv[1]).points)
with open("plate.sol", "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n%d\n1 1\n" % n)
    f.writelines("%r\n" % (0.3 + 0.001 * i) for i in range(n))
    f.write("End\n")
PY
  run "$PAM_BIN/refine" -i "$ex/plate2d/out/mesh-old.mesh" --size-field plate.sol --size-gradation 1.3 -o p.mesh --json planar.json
  run "$PAM_BIN/refine" -i "$ex/dodecahedron/out/mesh-old.mesh" --size 0.3 -o d.mesh --json surface.json
  run "$PAM_BIN/refine" -i "$DATA/cylinder-mesh.msh" --radius-edge 1.2 -o b.mesh --json tets.json
  run "$PAM_BIN/refine" -i "$DATA/cylinder-mesh.msh" --engine tetgen --size 0.5 -o g.mesh --json tetgen.json
  run -0 "$PY" "$check" "$schemas/refine-triangles-report.schema.json" planar.json
  run -0 "$PY" "$check" "$schemas/refine-triangles-report.schema.json" surface.json
  run -0 "$PY" "$check" "$schemas/refine-report.schema.json" tets.json
  run -0 "$PY" "$check" "$schemas/refine-tetgen-report.schema.json" tetgen.json
  "$PY" -c 'import json; assert json.load(open("planar.json"))["options"]["size_map"]["gradation"] == 1.3'
}

@test "two runs give byte-identical meshes and reports" {
  copy plate2d
  model="$TOP/examples/plate2d/out/model-new.msh"
  "$PAM_BIN/refine" -q -i plate2d-copied.mesh --model "$model" -o a.mesh --radius-edge 0.9 --json a.json --lineage a.l.json
  "$PAM_BIN/refine" -q -i plate2d-copied.mesh --model "$model" -o b.mesh --radius-edge 0.9 --json b.json --lineage b.l.json
  cmp a.mesh b.mesh
  cmp a.l.json b.l.json
  sed 's/a\.mesh/X/' a.json > a2.json
  sed 's/b\.mesh/X/' b.json > b2.json
  cmp a2.json b2.json
}

@test "a triangle mesh already within the bound comes out unchanged" {
  copy plate2d
  run -0 "$PAM_BIN/refine" -q -i plate2d-copied.mesh -o out.mesh --radius-edge 2.0 --json r.json
  cmp plate2d-copied.mesh out.mesh
  "$PY" -c 'import json; r = json.load(open("r.json")); assert r["triangles"]["kept_fraction"] == 1.0 and r["flips"]["swap"] == 0, r'
}

@test "an insertion budget too small exits 1 and still writes a valid mesh" {
  copy plate2d
  run -1 --separate-stderr "$PAM_BIN/refine" -i plate2d-copied.mesh -o out.mesh --radius-edge 0.9 --max-insertions 3
  [ -s out.mesh ]
  [[ "$stderr" == *"target not met"*"triangles over radius-edge 0.9"* ]]
  run -0 "$PAM_BIN/pam_check_invariants" out.mesh --reference plate2d-copied.mesh
}

@test "an inverted planar triangle exits 3 naming the triangle and writes nothing" {
  printf 'MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n0 1 0\n1 0 0\nTriangles\n1\n1 2 3 1\nEnd\n' > cw.mesh
  run -3 --separate-stderr "$PAM_BIN/refine" -i cw.mesh -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error: cannot refine 'cw.mesh': triangle 1 is inverted"* ]]
}

@test "a mesh of edges only exits 3" {
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 0 0 0\nEdges\n1\n1 2 1\nEnd\n' > e.mesh
  run -3 --separate-stderr "$PAM_BIN/refine" -i e.mesh -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == *"no tetrahedra or triangles"* ]]
}

@test "--engine tetgen refines a tet mesh with TetGen -r -q and reports it" {
  "$PY" - "$DATA/cylinder-mesh.msh" <<'PY'
import sys, meshio
m = meshio.read(sys.argv[1])
m.points[:, 2] *= 2.0
keep = [k for k, c in enumerate(m.cells) if c.type in ("tetra", "triangle")]
cells = [(m.cells[k].type, m.cells[k].data) for k in keep]
refs = [m.cell_data["gmsh:geometrical"][k] for k in keep]
meshio.write("stretched.mesh", meshio.Mesh(m.points, cells, cell_data={"medit:ref": refs}))
PY
  run --separate-stderr "$PAM_BIN/refine" --engine tetgen -i stretched.mesh -o out.mesh --radius-edge 1.6 --json r.json
  [ "$status" -eq 0 ] || [ "$status" -eq 1 ]
  [ -s out.mesh ]
  [[ "$stderr" == *"tetgen -rq1.6/5AQ"* ]]
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["engine"] == "tetgen" and r["options"]["switches"] == "rq1.6/5AQ", r["options"]
assert r["nodes"]["inserted"] > 0 and r["quality"]["after"]["inverted"] == 0
assert r["max_relative_volume_change"] < 1e-12, r["volumes"]
PY
  run -0 "$PAM_BIN/pam_check_invariants" out.mesh --reference stretched.mesh --volumes-preserved 1e-12
}

@test "--engine tetgen on a triangle mesh exits 3" {
  printf 'MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n1\n1 2 3 1\nEnd\n' > t.mesh
  run -3 --separate-stderr "$PAM_BIN/refine" --engine tetgen -i t.mesh -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == *"no tetrahedra (tetgen refines tet meshes only)"* ]]
}
