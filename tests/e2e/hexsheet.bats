#!/usr/bin/env bats
# hexsheet: whisker sheets listed, removed, split (paper §5.2.2) on blocks
# generated here (tests/e2e/hexsheet_block.py): the listing and its VTK
# arrays read by meshio, Figure 14 (one sheet removed and one split by id)
# with the invariants of ARCHITECTURE §5 and the lineage, refusals and bad
# input (exit 1 or 3, one line, nothing written for 3), --auto on a
# stretched and a pressed block (the sheet edits alone, and the re-sweep of
# the block as a whole; a sweep narrowed across its sweep gets a sheet
# removed instead), a mesh that is no sweep (--resweep refused, --auto
# on the sheets), the size ratio against --old-mesh, and identical reruns.
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  SCHEMA="$TOP/schemas/hexsheet-report.schema.json"
  cd "$BATS_TEST_TMPDIR"
}

json_value() { "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }
block() { mkdir -p "$1" && "$PY" "$TOP/tests/e2e/hexsheet_block.py" "$@"; }

@test "--list: the nine sheets of a 3x3x3 block, a table on stderr, the report valid, sheet ids on the hexes in VTK" {
  block b 3 3 3
  run -0 --separate-stderr "$BIN/hexsheet" -i b/mesh.mesh -o list.vtk --list --json list.json
  [[ "$stderr" == *"b/mesh.mesh: 9 sheets (id, hexes, AR, faces touched)"* ]]
  [ "$(printf '%s\n' "$stderr" | grep -c $'^hexsheet:   [0-9]\t9\t1\t')" = 9 ]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" list.json
  [ "$(json_value list.json '(r["mode"], r["exit_code"], len(r["sheets"]), [s["hexahedra"] for s in r["sheets"]] == [9] * 9)')" = "('list', 0, 9, True)" ]
  # The layer x in [0, 1] (sheet 0) touches face x=0 (1), not x=3 (2).
  [ "$(json_value list.json '"face 1" in r["sheets"][0]["entities"], "face 2" in r["sheets"][0]["entities"]')" = "(True, False)" ]
  "$PY" - <<'PY'
import collections
import meshio
m = meshio.read("list.vtk")
hexes = [i for i, c in enumerate(m.cells) if c.type == "hexahedron"]
assert len(hexes) == 1 and len(m.cells[hexes[0]].data) == 27, [c.type for c in m.cells]
ids = [m.cell_data["hexsheet:sheet_" + d][hexes[0]] for d in "abc"]
count = collections.Counter()
for e in range(27):
    three = {int(ids[d][e]) for d in range(3)}
    assert len(three) == 3, (e, three)  # a hex is in three sheets
    count.update(three)
assert sorted(count) == list(range(9)) and set(count.values()) == {9}, count
# Quads and edges carry -1 (the corners' VERTEX cells are the writer's, with 0).
other = [i for i, c in enumerate(m.cells) if c.type in ("quad", "line")]
assert len(other) == 2
assert all((m.cell_data["hexsheet:sheet_a"][i] == -1).all() for i in other)
PY
}

@test "Figure 14 on a 3x3x3 block: one sheet removed and one split by id, valid, conforming, refs kept, the lineage whole" {
  block b 3 3 3
  # Sheet 3 is the middle layer across x; sheet 2 the bottom layer across z.
  run -0 "$BIN/hexsheet" -q -i b/mesh.mesh --model b/model.mesh -o out.mesh --remove 3 --split 2 \
    --json r.json --lineage l.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" r.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/lineage.schema.json" l.json
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["mode"] == "edit" and r["status"] == "done", r["status"]
ops = r["operations"]
assert [(o["operation"], o["sheet"], o["applied"]) for o in ops] == [("remove", 3, True), ("split", 2, True)], ops
assert ops[1]["parts"] == 2 and ops[1]["hexahedra"] == 6  # the bottom layer has 3 x 2 hexes after the removal
# 27 - 9 removed + 6 added; 64 - 16 merged + 12 new nodes; 9 - 1 + 1 sheets.
assert (r["before"]["hexahedra"], r["after"]["hexahedra"]) == (27, 24), (r["before"], r["after"])
assert (r["before"]["nodes"], r["after"]["nodes"]) == (64, 60)
assert r["after"]["sheets"] == 9
assert r["after"]["min_scaled_jacobian"] > 0.9, r["after"]
l = json.load(open("l.json"))
c = l["counts"]["nodes"]
assert (c["merged"], c["inserted"]) == (16, 12), c
assert l["input"]["nodes"] == 64 and l["output"]["nodes"] == 60
assert all(n["fate"] == "merged" and 0 <= n["into"] < 60 for n in l["removed_nodes"])
assert all(abs(sum(n["weights"]) - 1) < 1e-12 and len(n["from"]) == 2 for n in l["inserted"])
PY
  # Every corner's scaled Jacobian positive (exact validity), conforming,
  # boundary faces covered, refs kept, the volume kept, nodes on their entities.
  run -0 "$BIN/pam_check_invariants" out.mesh --reference b/mesh.mesh --lineage l.json \
    --volumes-preserved 1e-12 --model b/model.mesh
  run -0 "$BIN/quality" -q -i out.mesh --require "hex:scaled_jacobian>0.9" --require "inverted==0"
}

@test "a layer as thick as the block is not removed: exit 1 with the reason, the mesh written as it was" {
  block s 1 3 3
  run -1 --separate-stderr "$BIN/hexsheet" -i s/mesh.mesh --model s/model.mesh -o out.mesh --remove 0 --json r.json
  [[ "$stderr" == *"remove sheet 0 refused: hex 0 of sheet 0 has both faces across the sheet's axis on the boundary"* ]]
  [ "$(json_value r.json '(r["status"], r["operations"][0]["refusal"], r["after"]["hexahedra"])')" = "('an operation was refused', 'opposite_boundary_faces', 9)" ]
  run -0 "$BIN/pam_check_invariants" out.mesh --reference s/mesh.mesh --same-connectivity --model s/model.mesh
}

@test "bad input: a sheet id the mesh does not have, a mesh with tets: exit 3, one line, nothing written" {
  block b 3 3 3
  run -3 --separate-stderr "$BIN/hexsheet" -i b/mesh.mesh --model b/model.mesh -o out.mesh --remove 9 --json r.json
  [ "$stderr" = "hexsheet: error: cannot edit sheet 9 of 'b/mesh.mesh': the mesh has 9 sheets, ids 0 to 8" ]
  [ ! -e out.mesh ] && [ ! -e r.json ]
  run -3 --separate-stderr "$BIN/hexsheet" -i b/mesh.mesh --model b/model.mesh -o out.mesh --split 12:3
  [[ "$stderr" == "hexsheet: error: cannot edit sheet 12 of"* ]]
  [ ! -e out.mesh ]
  "$PY" - <<'PY'
# One hex cut into five tets, as a MEDIT file.
open("tets.mesh", "w").write("MeshVersionFormatted 2\nDimension 3\nVertices\n8\n"
    + "".join("%d %d %d 0\n" % (i & 1, (i >> 1) & 1, i >> 2) for i in range(8))
    + "Tetrahedra\n5\n1 2 4 5 1\n2 4 3 8 1\n2 5 6 8 1\n4 5 8 7 1\n2 4 5 8 1\nEnd\n")
PY
  run -3 --separate-stderr "$BIN/hexsheet" -i tets.mesh -o out.mesh --list --json r.json
  [[ "$stderr" == "hexsheet: error: cannot edit the sheets of 'tets.mesh': it has 5 tetrahedra and 0 triangles; whisker sheets need an all-hexahedral mesh" ]]
  [ ! -e out.mesh ] && [ ! -e r.json ]
  [ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ]
  run -2 "$BIN/hexsheet" -i b/mesh.mesh --model b/model.mesh -o out.mesh --split 1:1
  run -2 "$BIN/hexsheet" -i b/mesh.mesh -o out.mesh --remove 1
  run -2 "$BIN/hexsheet" -i b/mesh.mesh -o out.mesh
}

@test "--auto --no-resweep splits a stretched block's long layers and removes a pressed block's thin ones, until every sheet is within the bounds" {
  # The sheet edits alone (a block is a sweep stretched as a whole, which
  # --auto re-sweeps otherwise: the next test).
  block long 3 3 3 9 3 3   # hexes 3 x 1 x 1: the x sheets have AR 1/3
  run -0 "$BIN/hexsheet" -q -i long/mesh.mesh --model long/model.mesh -o long.mesh --auto --no-resweep --json long.json --lineage long-l.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" long.json
  [ "$(json_value long.json '[(o["operation"], o["parts"], round(o["aspect_ratio_before"], 6), round(o["aspect_ratio_after"], 6)) for o in r["operations"]]')" = "[('split', 3, 0.333333, 1.0), ('split', 3, 0.333333, 1.0), ('split', 3, 0.333333, 1.0)]" ]
  [ "$(json_value long.json '(r["after"]["hexahedra"], r["after"]["sheets"], r["out_of_bounds"], r["bounds"])')" = "(81, 15, [], {'max_aspect_ratio': 2.0, 'min_aspect_ratio': 0.6})" ]
  run -0 "$BIN/pam_check_invariants" long.mesh --reference long/mesh.mesh --lineage long-l.json \
    --volumes-preserved 1e-12 --model long/model.mesh
  block flat 3 3 3 0.9 3 3  # hexes 0.3 x 1 x 1: the x sheets have AR 10/3
  run -0 "$BIN/hexsheet" -q -i flat/mesh.mesh --model flat/model.mesh -o flat.mesh --auto --no-resweep --json flat.json --lineage flat-l.json
  # Two of the three layers go; the last is the block's whole thickness.
  [ "$(json_value flat.json '[(o["operation"], o["applied"]) for o in r["operations"]]')" = "[('remove', True), ('remove', True)]" ]
  [ "$(json_value flat.json '(r["after"]["hexahedra"], r["after"]["nodes"], r["out_of_bounds"])')" = "(9, 32, [])" ]
  run -0 "$BIN/pam_check_invariants" flat.mesh --reference flat/mesh.mesh --lineage flat-l.json \
    --volumes-preserved 1e-12 --model flat/model.mesh
  # Bounds that cannot be met: exit 1 naming the sheet left and why.
  run -1 --separate-stderr "$BIN/hexsheet" -i flat/mesh.mesh --model flat/model.mesh -o flat2.mesh --auto --no-resweep --max-ar 1.05 --json flat2.json
  [[ "$stderr" == *"left out of bounds: hex 0 of sheet 0 has both faces across the sheet's axis on the boundary"* ]]
  [ "$(json_value flat2.json 'r["status"]')" = "sheets left out of bounds" ]
}

@test "--auto --old-mesh: the size ratio of the change decides: no removal where nothing contracted, K from the ratio" {
  # Hexes 0.3 x 1 x 1 (x sheets at AR 10/3) copied from cubes of 0.3: the
  # x edges did not shrink, the hexes grew across x, so the removals are
  # refused (not_contracted) and the sheets left out of bounds, exit 1.
  block flat 3 3 3 0.9 3 3
  block small 3 3 3 0.9 0.9 0.9
  run -1 --separate-stderr "$BIN/hexsheet" -i flat/mesh.mesh --model flat/model.mesh -o flat.mesh --auto --no-resweep \
    --old-mesh small/mesh.mesh --json flat.json
  [[ "$stderr" == *"left out of bounds: sheet "*" did not contract along its axis (size ratio 1.000000"* ]]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" flat.json
  [ "$(json_value flat.json 'sorted(set((o["operation"], o["refusal"], round(o["size_ratio"], 9)) for o in r["operations"])), r["after"]["hexahedra"], len(r["out_of_bounds"])')" = "([('remove', 'not_contracted', 1.0)], 27, 3)" ]
  # --no-size-ratio: the AR alone decides, two layers go as without --old-mesh.
  run -0 "$BIN/hexsheet" -q -i flat/mesh.mesh --model flat/model.mesh -o flat2.mesh --auto --no-resweep \
    --old-mesh small/mesh.mesh --no-size-ratio --json flat2.json
  [ "$(json_value flat2.json '[(o["operation"], o["applied"]) for o in r["operations"]], r["after"]["hexahedra"]')" = "([('remove', True), ('remove', True)], 9)" ]
  # Hexes 4.5 wide (AR 0.22) copied from 1.5 wide ones (AR 0.67): the ratio
  # 3 gives three layers of the old shape; the AR alone would give 5.
  block long 3 3 3 13.5 3 3
  block old 3 3 3 4.5 3 3
  run -0 "$BIN/hexsheet" -q -i long/mesh.mesh --model long/model.mesh -o long.mesh --auto --no-resweep \
    --old-mesh old/mesh.mesh --json long.json --lineage long-l.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" long.json
  [ "$(json_value long.json '[(o["parts"], o["parts_from"], round(o["size_ratio"], 9)) for o in r["operations"]], r["after"]["hexahedra"]')" = "([(3, 'size_ratio', 3.0), (3, 'size_ratio', 3.0), (3, 'size_ratio', 3.0)], 81)" ]
  run -0 "$BIN/pam_check_invariants" long.mesh --reference long/mesh.mesh --lineage long-l.json \
    --volumes-preserved 1e-12 --model long/model.mesh
  run -0 "$BIN/hexsheet" -q -i long/mesh.mesh --model long/model.mesh -o long2.mesh --auto --no-resweep --max-growth 10 --json long2.json
  [ "$(json_value long2.json '[(o["parts"], o["parts_from"]) for o in r["operations"]]')" = "[(5, 'aspect_ratio'), (5, 'aspect_ratio'), (5, 'aspect_ratio')]" ]
}

@test "--auto re-sweeps a block stretched or pressed as a whole (a sweep): cube-shaped layers, no sheet edited, the lineage whole" {
  block long 3 3 3 9 3 3   # hexes 3 x 1 x 1: a sweep along x, layers 3 thick over a source face of unit edges
  run -0 "$BIN/hexsheet" -q -i long/mesh.mesh --model long/model.mesh -o long.mesh --auto --json long.json --lineage long-l.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" long.json
  [ "$(json_value long.json '[(x["volume"], x["criterion"], x["applied"], x["layers_before"], x["layers_after"], round(x["layer_aspect_ratio"], 6)) for x in r["resweeps"]]')" = "[(1, 'layer_aspect_ratio', True, 3, 9, 0.333333)]" ]
  [ "$(json_value long.json '(r["operations"], r["after"]["hexahedra"], r["out_of_bounds"], round(r["after"]["min_scaled_jacobian"], 12))')" = "([], 81, [], 1.0)" ]
  run -0 "$BIN/pam_check_invariants" long.mesh --reference long/mesh.mesh --lineage long-l.json \
    --volumes-preserved 1e-12 --model long/model.mesh
  block flat 3 3 3 0.9 3 3  # hexes 0.3 x 1 x 1: one layer of 0.9 is nearest cubes
  run -0 "$BIN/hexsheet" -q -i flat/mesh.mesh --model flat/model.mesh -o flat.mesh --auto --json flat.json
  [ "$(json_value flat.json '[(x["applied"], x["layers_before"], x["layers_after"]) for x in r["resweeps"]], r["operations"], r["after"]["hexahedra"]')" = "([(True, 3, 1)], [], 9)" ]
  # The unchanged block (cubes) is left alone.
  block cube 3 3 3
  run -0 "$BIN/hexsheet" -q -i cube/mesh.mesh --model cube/model.mesh -o cube.mesh --auto --json cube.json
  [ "$(json_value cube.json '[(x["tried"], x["reason"]) for x in r["resweeps"]], r["hexahedra_kept"]')" = "([(False, 'its layers are within bounds as a whole (mean AR along the sweep 1)')], 27)" ]
}

@test "--auto --old-mesh: a sweep narrowed across its sweep gets a sheet removed across it, one lengthened along it is re-swept" {
  # A block 3 x 1.5 x 3 of 6 x 3 x 4 hexes (0.5 x 0.5 x 0.75) whose profile
  # has one quad collapsed (hexsheet_collapsed_profile.py), so it is a sweep
  # along z only, as the crank's board.
  collapsed() { block "$1" 6 3 4 "$2" "$3" "$4" && "$PY" "$TOP/tests/e2e/hexsheet_collapsed_profile.py" "$1/mesh.mesh" "$1/c.mesh" 6 3 4 4 1; }
  collapsed old 3 1.5 3
  # Narrowed to 2 wide: hexes 1/3 x 0.5 x 0.75, deeper along the sweep than
  # wide (mean AR along it 0.585 < 0.6), its length 3 as in the old mesh:
  # left to the sheet edits, which remove one straight layer across x (size
  # ratio 2/3), after which the part is within bounds; no re-sweep (before,
  # it was re-swept 4 -> 5 layers and every hex replaced).
  collapsed narrow 2 1.5 3
  run -0 "$BIN/hexsheet" -q -i narrow/c.mesh --model narrow/model.mesh -o narrow.mesh --auto --old-mesh old/c.mesh \
    --json narrow.json --lineage narrow-l.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" narrow.json
  [ "$(json_value narrow.json '[(x["sweep"], x["narrowed"], x["tried"], x["applied"], round(x["old_length"], 9)) for x in r["resweeps"]]')" = "[(True, True, False, False, 3.0)]" ]
  [[ "$(json_value narrow.json 'r["resweeps"][0]["reason"]')" == *"holds its 4 layers at the old thickness: its cross-section changed, not its length; left to the sheet edits"* ]]
  [ "$(json_value narrow.json '[(o["operation"], o["criterion"], o["part"], o["applied"], round(o["size_ratio"], 9)) for o in r["operations"]]')" = "[('remove', 'narrowed_sweep', 1, True, 0.666666667)]" ]
  [ "$(json_value narrow.json 'r["status"], r["before"]["hexahedra"], r["after"]["hexahedra"], r["hexahedra_kept"]')" = "('every sheet within bounds', 68, 56, 44)" ]
  run -0 "$BIN/pam_check_invariants" narrow.mesh --reference narrow/c.mesh --lineage narrow-l.json \
    --volumes-preserved 1e-12 --model narrow/model.mesh
  # Without the removals (no trial budget) the sheet edits cannot mend it:
  # re-swept after all, from the mesh before, with what they found.
  run -0 "$BIN/hexsheet" -q -i narrow/c.mesh --model narrow/model.mesh -o n0.mesh --auto --old-mesh old/c.mesh \
    --removal-trials 0 --json n0.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" n0.json
  [ "$(json_value n0.json '[(x["narrowed"], x["applied"], x["layers_before"], x["layers_after"], x["sheet_edits_first"]) for x in r["resweeps"]]')" = "[(False, True, 4, 5, 'left to the sheet edits first (its length per layer did not change): no removal across its sweep tried; re-swept after all')]" ]
  # Lengthened along its sweep (3 -> 6): re-swept with 8 layers of the old
  # thickness, no sheet edited.
  collapsed long 3 1.5 6
  run -0 "$BIN/hexsheet" -q -i long/c.mesh --model long/model.mesh -o long.mesh --auto --old-mesh old/c.mesh --json long.json
  [ "$(json_value long.json '[(x["narrowed"], x["applied"], x["layers_before"], x["layers_after"]) for x in r["resweeps"]], r["operations"], r["after"]["hexahedra"]')" = "([(False, True, 4, 8)], [], 136)" ]
}

@test "a mesh that is no sweep (a cube inside a cube): --resweep refused with where its layers turn, --auto falls back to the sheets" {
  block m 1 1 1 9 3 3  # the box's model
  "$PY" "$TOP/tests/e2e/hexsheet_cube_in_cube.py" cic.mesh
  run -1 --separate-stderr "$BIN/hexsheet" -i cic.mesh --model m/model.mesh --resweep 1 -o r.mesh --json r.json
  [[ "$stderr" == *"re-sweep of volume 1 refused: volume 1 is not a sweep: along the first hex's direction 0: the layers turn at hex "*"(an inner sheet turns)"* ]]
  [ "$(json_value r.json '[(x["sweep"], x["applied"]) for x in r["resweeps"]], r["parts"][0]["sweep"], r["after"]["hexahedra"]')" = "([(False, False)], False, 7)" ]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" r.json
  run -0 "$BIN/hexsheet" -q -i cic.mesh --model m/model.mesh --auto -o a.mesh --json a.json --lineage a-l.json
  [ "$(json_value a.json '[(x["sweep"], x["tried"], x["reason"].endswith("left to the sheet edits")) for x in r["resweeps"]]')" = "[(False, False, True)]" ]
  [ "$(json_value a.json 'r["status"], sum(o["applied"] for o in r["operations"]) > 0')" = "('every sheet within bounds', True)" ]
  run -0 "$BIN/pam_check_invariants" a.mesh --reference cic.mesh --lineage a-l.json --volumes-preserved 1e-12
}

@test "--auto in a narrow band (--min-ar 0.95) stops at the hex budget instead of cascading: exit 1 naming it, the mesh valid" {
  # Hexes 4/3 x 1 x 1: the x sheets (AR 0.75) are split in two, which makes
  # the y sheets' hexes 0.83 and splits them, then the z sheets', then the
  # x sheets' again: without a bound the mesh grows without end.
  block b 3 3 3 4 3 3
  run -1 --separate-stderr timeout 120 "$BIN/hexsheet" -i b/mesh.mesh --model b/model.mesh -o b.mesh --auto --no-resweep \
    --min-ar 0.95 --json b.json --lineage b-l.json
  [[ "$stderr" == *"left out of bounds: a split would take the mesh past 108 hexes"* ]]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" b.json
  [ "$(json_value b.json 'r["status"], r["after"]["hexahedra"] <= 108, len(r["out_of_bounds"]) > 0')" = "('sheets left out of bounds', True, True)" ]
  run -0 "$BIN/pam_check_invariants" b.mesh --reference b/mesh.mesh --lineage b-l.json --volumes-preserved 1e-12 \
    --model b/model.mesh
  run -1 --separate-stderr timeout 120 "$BIN/hexsheet" -i b/mesh.mesh --model b/model.mesh -o b2.mesh --auto --no-resweep \
    --min-ar 0.95 --max-growth 2 --json b2.json
  [ "$(json_value b2.json 'r["after"]["hexahedra"] <= 54')" = True ]
}

@test "two runs give byte-identical outputs, reports and lineages" {
  block b 3 3 3 6 3 3
  for x in a b; do
    run -0 "$BIN/hexsheet" -q -i b/mesh.mesh --model b/model.mesh -o $x.mesh --auto --json $x.json --lineage $x-l.json
  done
  cmp a.mesh b.mesh
  cmp a-l.json b-l.json
  sed 's/"output": ".*"/X/' a.json > a2.json
  sed 's/"output": ".*"/X/' b.json > b2.json
  cmp a2.json b2.json
}
