#!/usr/bin/env bats
# refine --packing (docs/packing.md, paper §5.1.2 and Figure 9): the copy's
# nodes taken as a packing of balls B(p, gns(p)/2); gaps filled by
# insertions, overlapping nodes removed by coarsen's contraction, in one
# pass. Invariants by pam_check_invariants, the report by its schema, bad
# input as for refine. Needs the example models: `make -C examples plate2d
# shrink`; the plate stretched 2x in Y is made here with gmsh from
# tests/data/packing/plate2d_sy.geo.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  PLATE="$TOP/examples/plate2d/out"
  cd "$BATS_TEST_TMPDIR"
}

# The plate stretched 2x in Y (Figure 9) and the old mesh copied onto it: sy2.msh, copied.mesh.
plate_sy2() {
  [ -f "$PLATE/mesh-old.mesh" ] || { echo "missing $PLATE/mesh-old.mesh: run make -C examples plate2d" >&2; return 1; }
  gmsh "$TOP/tests/data/packing/plate2d_sy.geo" -nopopup -format msh41 -2 -setnumber sx 1 -setnumber sy 2 \
    -setnumber h 0.15 -save_parametric -o sy2.msh > gmsh.log 2>&1
  "$PAM_BIN/reassign" -q -i "$PLATE/mesh-old.mesh" --from "$PLATE/model-old.msh" --to sy2.msh -o copied.mesh
}

@test "Figure 9: plate2d stretched 2x in Y gets its gaps filled, no triangle over the bound, fewer insertions than refine" {
  plate_sy2
  run -0 --separate-stderr "$PAM_BIN/refine" --packing -i copied.mesh --model sy2.msh --size-from "$PLATE/mesh-old.mesh" \
    -o packed.mesh --json packed.json --lineage packed-lineage.json --size-field-out packed.sol
  [[ "$stderr" == *"packing (beta 1):"*"gaps"*"0 and 0 after"* ]]
  run -0 "$PAM_BIN/pam_check_invariants" packed.mesh --reference copied.mesh --lineage packed-lineage.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/refine-packing-report.schema.json" packed.json
  # Plain refine with the same spacing as a size map, on the same copy.
  "$PY" "$TOP/bench/packing/spacing_sol.py" "$PLATE/mesh-old.mesh" old.sol
  run -0 "$PAM_BIN/refine" -i copied.mesh --model sy2.msh --size-field old.sol -o refined.mesh --json refined.json
  "$PY" - <<'PY'
import json
p = json.load(open("packed.json"))
r = json.load(open("refined.json"))
k = p["packing"]
assert p["method"] == "packing" and p["status"] == "target met", p["status"]
assert k["before"]["gaps"] > 50, k["before"]            # the stretch opened gaps
assert k["after"]["gaps"] == 0 and k["after"]["overlaps"] == 0, k["after"]
assert k["after"]["beta_reached"] <= p["options"]["beta"], k["after"]
assert p["quality"]["after"]["over_radius_edge"] == 0, p["quality"]
assert p["quality"]["after"]["worst_radius_edge"] < 1.5, p["quality"]
assert p["insertions"]["edge"] > 0, p["insertions"]      # the long sides split on the model
ins, plain = p["insertions"]["total"], r["insertions"]["total"]
assert 0 < 3 * ins < plain, (ins, plain)                 # far fewer than refinement to the same spacing
assert p["elements"]["kept"] > r["triangles"]["kept"], (p["elements"], r["triangles"])
PY
  # The figure's script counts the same gaps from the files.
  "$PY" "$TOP/bench/packing/figure9.py" fig.svg 1 copy copied.mesh old.sol packing packed.mesh packed.sol
  grep -q "290 triangles, [1-9][0-9]* gaps" fig.svg
  grep -q "packing: [0-9]* triangles, 0 gaps" fig.svg
}

@test "the original on its own model is a packing already: nothing inserted or removed" {
  run -0 --separate-stderr "$PAM_BIN/refine" --packing -i "$PLATE/mesh-old.mesh" --model "$PLATE/model-old.msh" \
    --size-from "$PLATE/mesh-old.mesh" -o same.mesh --json same.json
  "$PY" - <<'PY'
import json
p = json.load(open("same.json"))
assert p["packing"]["before"]["gaps"] == 0 and p["packing"]["before"]["overlaps"] == 0, p["packing"]
assert p["insertions"]["total"] == 0 and p["removals"]["total"] == 0
assert p["elements"]["kept"] == p["elements"]["before"] == p["elements"]["after"]
PY
  run -0 "$PY" "$TOP/tests/tools/same_mesh.py" same.mesh "$PLATE/mesh-old.mesh"
}

@test "the shrink example pressed to half: the overlapping nodes are removed, the count near a fresh mesh's" {
  local S="$TOP/examples/shrink/out"
  "$PAM_BIN/reassign" -q -i "$S/mesh-old.mesh" --from "$S/model-old.msh" --to "$S/model-new.msh" -o shrunk.mesh
  run --separate-stderr "$PAM_BIN/refine" --packing -i shrunk.mesh --model "$S/model-new.msh" --size-from "$S/mesh-old.mesh" \
    -o packed.mesh --json packed.json --lineage l.json
  [ "$status" -le 1 ]
  run -0 "$PAM_BIN/pam_check_invariants" packed.mesh --reference shrunk.mesh --lineage l.json
  "$PY" - <<'PY'
import json
p = json.load(open("packed.json"))
k = p["packing"]
assert k["before"]["overlaps"] > 100, k["before"]
assert p["removals"]["total"] > 40 and k["after"]["overlaps"] < k["before"]["overlaps"] / 10, (p["removals"], k["after"])
assert k["after"]["gaps"] == 0, k["after"]
assert p["quality"]["after"]["over_radius_edge"] == 0, p["quality"]
# A fresh gmsh mesh of the plate pressed to half has 120 triangles (docs/coarsen.md).
assert abs(p["elements"]["after"] - 120) <= 0.15 * 120, p["elements"]
PY
}

@test "bad input exits 3 with one line and no output; a missing spacing or a stray flag is usage" {
  printf 'MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n' > broken.mesh
  run -3 --separate-stderr "$PAM_BIN/refine" --packing -i broken.mesh --size 1 -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"broken.mesh"* ]]
  [ "${#lines[@]}" -eq 0 ]
  # A --size-from mesh that is not the one the input was copied from.
  run -3 --separate-stderr "$PAM_BIN/refine" --packing -i "$PLATE/mesh-old.mesh" \
    --size-from "$TOP/examples/shrink/out/mesh-old.mesh" -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "refine: error:"*"nodes"* ]]
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  run -2 "$PAM_BIN/refine" --packing -i "$PLATE/mesh-old.mesh" -o out.mesh
  [[ "$output" == *"needs a spacing"* ]]
  run -2 "$PAM_BIN/refine" -i "$PLATE/mesh-old.mesh" --beta 0.5 -o out.mesh
  [[ "$output" == *"need --packing"* ]]
  run -2 "$PAM_BIN/refine" --packing --no-insert -i "$PLATE/mesh-old.mesh" --size 1 -o out.mesh
  [[ "$output" == *"do not apply to --packing"* ]]
  [ ! -e out.mesh ]
}

@test "the same bytes from one run to the next" {
  plate_sy2
  for i in 1 2; do
    "$PAM_BIN/refine" -q --packing -i copied.mesh --model sy2.msh --size-from "$PLATE/mesh-old.mesh" \
      -o run$i.mesh --json run$i.json --lineage run$i-lineage.json
  done
  cmp run1.mesh run2.mesh
  cmp run1-lineage.json run2-lineage.json
  diff <(grep -v '"output"' run1.json) <(grep -v '"output"' run2.json)
}

@test "booster stretched 1.5x in X and pressed 0.6x along its axis: one packing pass passes the final gate, near a fresh mesh's count" {
  local B="$TOP/examples/booster/out"
  [ -f "$B/mesh-old.mesh" ] || { echo "missing $B/mesh-old.mesh: run make -C examples booster" >&2; return 1; }
  gmsh "$TOP/examples/booster/booster.geo" -nopopup -format msh41 -2 -setnumber sx 1.5 -setnumber sz 0.6 \
    -setnumber h 0.2 -save_parametric -o mixed.msh > gmsh.log 2>&1
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$B/mesh-old.mesh" --from "$B/model-old.msh" --to mixed.msh -o pipe
  run --separate-stderr "$PAM_BIN/refine" --packing -i pipe/smoothed.meshb --model pipe/new.pamodel --vt pipe/new.vt.json \
    --size-from "$B/mesh-old.mesh" --radius-edge 2.5 --min-dihedral 10 -o packed.meshb --json packed.json \
    --lineage packed-lineage.json
  [ "$status" -le 1 ]
  [[ "$stderr" == *"insertions"*"removals"* ]]
  run -0 "$PAM_BIN/pam_check_invariants" packed.meshb --reference pipe/smoothed.meshb --lineage packed-lineage.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/refine-packing-report.schema.json" packed.json
  # The pass alone (its last step the guarded smoothing) meets the pipeline's final gate.
  run -0 "$PAM_BIN/quality" -q -i packed.meshb --require "inverted==0" --require "tri:radius_edge<=2.5" \
    --require "tet:radius_edge<=2.5" --require "tet:min_dihedral>=10" --json gate.json
  # refine alone on the same copy, for the count.
  run -0 "$PAM_BIN/refine" -q -i pipe/smoothed.meshb --model pipe/new.pamodel --vt pipe/new.vt.json \
    --radius-edge 2.5 --min-dihedral 10 -o refined.meshb --json refined.json
  "$PY" - <<'PY'
import json
p = json.load(open("packed.json"))
g = json.load(open("gate.json"))
r = json.load(open("refined.json"))
k = p["packing"]
assert k["before"]["gaps"] > 1000 and k["before"]["overlaps"] > 1000, k["before"]  # both changes at once
assert p["insertions"]["total"] > 1000 and p["removals"]["total"] > 1000, (p["insertions"], p["removals"])
assert k["after"]["gaps"] < k["before"]["gaps"] / 20 and k["after"]["overlaps"] < k["before"]["overlaps"] / 2, k
assert p["quality"]["after"]["under_min_dihedral"] == 0, p["quality"]
assert p["quality"]["after"]["over_radius_edge"] == 0, p["quality"]
assert p["smoothing"]["ran"] and p["smoothing"]["quality_before"]["over_radius_edge"] > 0, p["smoothing"]
tets = g["counts"]["tetrahedra"]
fresh = 31309  # gmsh's surface at 0.55 and TetGen -pYq2.0A of the changed model (docs/packing.md)
assert abs(tets - fresh) <= 0.15 * fresh, tets
assert r["tets"]["after"] > 1.15 * fresh, r["tets"]  # refine alone over-refines
PY
}
