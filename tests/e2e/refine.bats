#!/usr/bin/env bats
# refine: exit codes, outputs, determinism and the report (ARCHITECTURE §3, §4).
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  DATA="$BATS_TEST_DIRNAME/../data/refine"
  cd "$BATS_TEST_TMPDIR"
  # The cylinder mesh stretched 2x along its axis, to match the model.
  /usr/bin/python3 - "$DATA/cylinder-mesh.msh" <<'PY'
import sys, meshio
m = meshio.read(sys.argv[1])
m.points[:, 2] *= 2.0
keep = [k for k, c in enumerate(m.cells) if c.type in ("tetra", "triangle")]
cells = [(m.cells[k].type, m.cells[k].data) for k in keep]
refs = [m.cell_data["gmsh:geometrical"][k] for k in keep]
meshio.write("stretched.mesh", meshio.Mesh(m.points, cells, cell_data={"medit:ref": refs}))
PY
}

@test "refine reaches the bound on the stretched cylinder and writes a valid report" {
  run -0 "$BIN/refine" -i stretched.mesh --model "$DATA/cylinder-model.msh" -o out.mesh \
    --radius-edge 1.4 --no-sliver --json report.json --lineage lineage.json
  [ -s out.mesh ]
  /usr/bin/python3 - <<'PY'
import json
r = json.load(open("report.json"))
assert r["schema"] == "pam.report/1" and r["tool"] == "refine", r
assert r["exit_code"] == 0 and r["target_met"] is True
assert r["bad"]["radius_edge_after"] == 0
assert r["insertions"]["total"] > 0
assert r["quality"]["after"]["inverted"] == 0
l = json.load(open("lineage.json"))
assert l["schema"] == "pam.lineage/1" and l["stages"] == ["refine"]
assert len(l["inserted"]) == r["nodes"]["inserted"] == l["counts"]["nodes"]["inserted"]
assert l["output"]["nodes"] == l["input"]["nodes"] + len(l["inserted"])
PY
}

@test "two runs give byte-identical outputs" {
  run -0 "$BIN/refine" -i stretched.mesh --model "$DATA/cylinder-model.msh" -o a.mesh --radius-edge 1.4 --json a.json
  run -0 "$BIN/refine" -i stretched.mesh --model "$DATA/cylinder-model.msh" -o b.mesh --radius-edge 1.4 --json b.json
  cmp a.mesh b.mesh
  sed 's/a\.mesh/X/' a.json > a2.json
  sed 's/b\.mesh/X/' b.json > b2.json
  cmp a2.json b2.json
}

@test "--no-insert adds no node" {
  run "$BIN/refine" -i stretched.mesh -o out.mesh --radius-edge 1.4 --no-insert --json r.json
  [ -s out.mesh ]
  /usr/bin/python3 -c 'import json; r = json.load(open("r.json")); assert r["nodes"]["inserted"] == 0 and r["insertions"]["total"] == 0'
}

@test "an unreachable insertion budget exits 1 and still writes the mesh" {
  run -1 "$BIN/refine" -i stretched.mesh -o out.mesh --radius-edge 1.0 --max-insertions 3
  [ -s out.mesh ]
  [[ "$output" == *"target not met"* ]]
}

@test "a missing input exits 3 with one error line and writes nothing" {
  run -3 --separate-stderr "$BIN/refine" -i nope.mesh -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"nope.mesh"* ]]
}

@test "a mesh without tetrahedra or triangles exits 3" {
  # Triangle-only meshes go to the triangle engine (refine_triangles.bats);
  # quadrilaterals are not simplices and cannot be refined.
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\nQuadrilaterals\n1\n1 2 3 4 1\nEnd\n' > quad.mesh
  run -3 --separate-stderr "$BIN/refine" -i quad.mesh -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"no tetrahedra or triangles"* ]]
}

@test "no output is a usage error" {
  run -2 "$BIN/refine" -i stretched.mesh
}

@test "with sliver removal on, the cylinder reaches the bound without flat tets (the last-resort fallback is bounded)" {
  # Regression: the validity-only fallback used to accept nearly flat tets
  # whose own refinement never ended (radius-edge 2e8 after minutes).
  run -0 "$BIN/refine" -q -i stretched.mesh --model "$DATA/cylinder-model.msh" -o out.mesh \
    --radius-edge 1.4 --json report.json
  /usr/bin/python3 - <<'PY'
import json
r = json.load(open("report.json"))
assert r["bad"]["radius_edge_after"] == 0, r["bad"]
after = r["quality"]["after"]
assert after["radius_edge"]["max"] <= 1.4, after["radius_edge"]
assert after["min_dihedral"]["min"] >= 5.0, after["min_dihedral"]
PY
}
