#!/usr/bin/env bats
# remesh-region (paper §5.2.1, docs/remesh.md): the tets a node pushed
# across its neighbours folded are cut out and filled again by TetGen; the
# output keeps the invariants of ARCHITECTURE §5 across the stitch, the
# report follows its schema, the lineage accounts for every node, reruns are
# identical, and bad input is refused on one line with nothing written.
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  SCHEMA="$TOP/schemas/remesh-region-report.schema.json"
  cd "$BATS_TEST_TMPDIR"
  # A box of 6^3 Kuhn cubes (4 x 4 x 4) with one interior node pushed 1.1
  # cells along x (its star folds: inverted tets), and one node next to the
  # z = 0 face pushed 1.05 cells down, through the face (the region meets
  # the model's boundary there).
  "$PY" "$TOP/tests/data/coarsen/make_box.py" box.mesh 6 1
  "$PY" - <<'PY'
lines = open("box.mesh").read().split("\n")
i = lines.index("Vertices")
h = 4.0 / 6
def node(a, b, c): return (c * 7 + b) * 7 + a
moves = {node(3, 3, 4): (1.1 * h, 0.2 * h, 0), node(1, 4, 1): (0.1 * h, 0, -1.05 * h)}
for n, d in moves.items():
    x, y, z, r = lines[i + 2 + n].split()
    lines[i + 2 + n] = "%r %r %r %s" % (float(x) + d[0], float(y) + d[1], float(z) + d[2], r)
open("folded.mesh", "w").write("\n".join(lines))
PY
}

@test "a folded box: the failing region remeshed, the rest kept, the invariants across the stitch" {
  run "$BIN/quality" -i folded.mesh --require "inverted==0"
  [ "$status" -eq 1 ]
  run -0 "$BIN/remesh-region" -i folded.mesh -o out.mesh --json report.json --lineage lineage.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" report.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/lineage.schema.json" lineage.json
  "$PY" - <<'PY'
import json
r = json.load(open("report.json"))
assert r["tool"] == "remesh-region" and r["status"] == "target met" and r["remeshed"], r["status"]
assert r["failing"]["inverted_before"] > 0 and r["failing"]["after"] == 0 and r["failing"]["inverted_after"] == 0, r["failing"]
t = r["tets"]
assert t["kept"] + t["removed"] == t["before"] and t["after"] == t["kept"] + t["created"], t
assert 0.5 < t["kept_fraction"] < 1 and abs(t["kept_fraction"] + t["remeshed_fraction"] - 1) < 1e-12, t
assert len(r["region"]["parts"]) == 2, r["region"]  # the interior fold and the one at the boundary
assert r["region"]["tetgen_switches"].startswith("pYq2.5/10"), r["region"]
assert r["quality_after"]["worst_radius_edge"] <= 2.5 and r["quality_after"]["min_dihedral"] >= 10, r["quality_after"]
l = json.load(open("lineage.json"))
assert l["stages"] == ["remesh-region"]
assert l["counts"]["nodes"]["deleted"] == r["nodes"]["deleted"] and l["counts"]["nodes"]["inserted"] == r["nodes"]["inserted"]
assert l["output"]["nodes"] == r["nodes"]["after"] and l["input"]["nodes"] == r["nodes"]["before"]
PY
  # The gate holds on the result.
  run -0 "$BIN/quality" -i out.mesh --require "inverted==0" --require "tet:radius_edge<=2.5" --require "tet:min_dihedral>=10"
  # Valid and conforming across the stitch, boundary triangles and refs kept
  # (through the lineage: nodes are renumbered), volumes to rounding (the
  # box's faces are planar), the kept share as the report says.
  run -0 "$BIN/pam_check_invariants" out.mesh --reference folded.mesh --lineage lineage.json \
    --volumes-preserved 1e-12 --kept-fraction-min 0.5
}

@test "--whole-from-model: the whole box filled inside its model's own surface, every element new, the invariants hold" {
  # The model: the same box, its faces cut 3 x 3 (the folded mesh's are 6 x 6).
  "$PY" "$TOP/tests/data/coarsen/make_box.py" model.mesh 3 1
  run -0 "$BIN/remesh-region" -i folded.mesh --model model.mesh --whole-from-model -o out.mesh --json report.json \
    --lineage lineage.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" report.json
  "$PY" - <<'PY'
import json
r = json.load(open("report.json"))
assert r["remeshed"] and r["status"] == "target met", r["status"]
assert r["region"]["from_model_surface"] and r["region"]["whole"] and r["tets"]["kept"] == 0, r["region"]
assert r["surface"]["triangles_created"] == 6 * 18 and r["region"]["model_surface_collapses"] == 0, r["surface"]
assert r["options"]["whole_from_model"] is True
PY
  run -0 "$BIN/pam_check_invariants" out.mesh --reference folded.mesh --lineage lineage.json --volumes-preserved 1e-12 \
    --model model.mesh
  # With the folded mesh's own sizes (the same node ids), a model finer
  # than the mesh is coarsened to them first: the box cut 12 x 12.
  "$PY" "$TOP/tests/data/coarsen/make_box.py" fine.mesh 12 1
  # (Exit 1 when a new tet is still past the bounds: the pipeline's refine
  # after it takes those on.)
  run "$BIN/remesh-region" -i folded.mesh --model fine.mesh --whole-from-model --size-from folded.mesh \
    -o sized.mesh --json sized.json --lineage sized-lineage.json
  [ "$status" -le 1 ]
  [ "$("$PY" -c 'import json; r = json.load(open("sized.json")); print(r["remeshed"] and r["region"]["model_surface_collapses"] > 0 and r["surface"]["triangles_created"] < 6 * 288 // 4)')" = True ]
  run -0 "$BIN/pam_check_invariants" sized.mesh --reference folded.mesh --lineage sized-lineage.json \
    --volumes-preserved 1e-12 --model fine.mesh
}

@test "--whole-from-model and --size-from: usage errors exit 2, a size lineage of other meshes is bad input on one line" {
  "$PY" "$TOP/tests/data/coarsen/make_box.py" model.mesh 3 1
  run -2 --separate-stderr "$BIN/remesh-region" -i folded.mesh --whole-from-model -o out.mesh
  [[ "$stderr" == *"--whole-from-model needs --model"* ]]
  run -2 --separate-stderr "$BIN/remesh-region" -i folded.mesh --model model.mesh --whole-from-model --no-model-fallback -o out.mesh
  run -2 --separate-stderr "$BIN/remesh-region" -i folded.mesh --model model.mesh --size-lineage l.json -o out.mesh
  [[ "$stderr" == *"--size-lineage needs --size-from"* ]]
  # The model's geometry mesh has other nodes than the folded box.
  run -3 --separate-stderr "$BIN/remesh-region" -i folded.mesh --model model.mesh --whole-from-model --size-from model.mesh \
    -o out.mesh --json report.json
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "remesh-region: error: cannot take the size from 'model.mesh': it has 64 nodes and 'folded.mesh' 343;"* ]] || { echo "$stderr"; false; }
  [ ! -e out.mesh ] && [ ! -e report.json ]
}

@test "two runs give byte-identical outputs" {
  run -0 "$BIN/remesh-region" -i folded.mesh -o a.mesh --json a.json --lineage a-l.json
  run -0 "$BIN/remesh-region" -i folded.mesh -o b.mesh --json b.json --lineage b-l.json
  cmp a.mesh b.mesh
  cmp a-l.json b-l.json
  sed 's/a\.mesh/X/' a.json > a2.json
  sed 's/b\.mesh/X/' b.json > b2.json
  cmp a2.json b2.json
}

@test "a mesh that passes comes back as it was, exit 0" {
  run -0 "$BIN/remesh-region" -i box.mesh -o same.mesh --json r.json
  [ "$("$PY" -c 'import json; r=json.load(open("r.json")); print(r["remeshed"], r["region"]["attempts"])')" = "False 0" ]
  run -0 "$BIN/pam_check_invariants" same.mesh --reference box.mesh --same-connectivity
}

@test "a mesh without tets is bad input: exit 3, one line, nothing written" {
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles\n1\n1 2 3 1\nEnd\n' > tri.mesh
  run -3 --separate-stderr "$BIN/remesh-region" -i tri.mesh -o out.mesh --json r.json --lineage l.json
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == "remesh-region: error: cannot remesh 'tri.mesh'"*"no tetrahedra"* ]]
  [ ! -e out.mesh ] && [ ! -e r.json ] && [ ! -e l.json ]
}

@test "a malformed mesh is bad input naming its line; an unwritable report writes nothing" {
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 x 0\n' > bad.mesh
  run -3 --separate-stderr "$BIN/remesh-region" -i bad.mesh -o out.mesh
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == "remesh-region: error: cannot read mesh 'bad.mesh':4:"* ]]
  [ ! -e out.mesh ]
  run -3 --separate-stderr "$BIN/remesh-region" -i folded.mesh -o out.mesh --json no/such/dir/r.json
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [ ! -e out.mesh ]
}

@test "usage errors exit 2" {
  run -2 "$BIN/remesh-region" -i folded.mesh
  run -2 "$BIN/remesh-region" -i folded.mesh -o out.mesh --layers -1
  [ ! -e out.mesh ]
}
