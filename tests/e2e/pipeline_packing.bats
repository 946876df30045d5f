#!/usr/bin/env bats
# scripts/adapt --packing (PACKING=1 in scripts/adapt.mk): the sphere-packing
# pass (refine --packing, docs/packing.md) as the repair of a simplex mesh
# instead of coarsen and refine, then the guarded smoothing where it changed
# the mesh. The pass keeps the ids of the nodes it keeps, so that smoothing's
# --changed-from region is what the pass changed, not the whole mesh, and the
# stages' lineages compose. Needs booster's example: `make -C examples booster`.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  B="$TOP/examples/booster/out"
  [ -f "$B/mesh-old.mesh" ] || { echo "missing $B/mesh-old.mesh: run make -C examples booster" >&2; return 1; }
  cd "$BATS_TEST_TMPDIR"
}

@test "adapt --packing: booster's fins widened 1.1 -> 1.3, the packing pass and a local smoothing, the final gate passed" {
  gmsh "$TOP/examples/booster/booster.geo" -nopopup -format msh41 -2 -setnumber fin_width 1.3 -setnumber h 0.2 \
    -save_parametric -o fin13.msh > gmsh.log 2>&1
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$B/mesh-old.mesh" --from "$B/model-old.msh" --to fin13.msh \
    -o out --packing
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/refine-packing-report.schema.json" out/packing.json
  "$PY" - <<'PY'
import json
s = json.load(open("out/summary.json"))
stages = [x["stage"] for x in s["stages"]]
assert s["final_gate_passed"], s
assert "packing" in stages and "smooth-after-packing" in stages, stages
assert not {"coarsen", "refine", "remesh-region"} & set(stages), stages
p = json.load(open("out/packing.json"))
assert p["insertions"]["total"] > 0 and p["removals"]["total"] > 0, (p["insertions"], p["removals"])
tets = p["elements"]["after"]
sm = json.load(open("out/smooth-after-packing.json"))
# The region is what the pass made (its created tets) and the few kept tets
# it moved a node of, not every tet (a renumbered output shows every tet changed).
assert p["elements"]["created"] <= sm["changed_elements"] < 0.85 * tets, (p["elements"], sm["changed_elements"], tets)
l = json.load(open("out/lineage-report.json"))
assert l["status"] == "done", l
assert l["stages"][:3] == ["reassign", "smooth", "refine"] and l["stages"][-1] == "smooth", l["stages"]
PY
}

@test "adapt without --packing keeps its coarsen and refine route" {
  gmsh "$TOP/examples/booster/booster.geo" -nopopup -format msh41 -2 -setnumber fin_width 1.3 -setnumber h 0.2 \
    -save_parametric -o fin13.msh > gmsh.log 2>&1
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$B/mesh-old.mesh" --from "$B/model-old.msh" --to fin13.msh -o out
  "$PY" - <<'PY'
import json, os
stages = [x["stage"] for x in json.load(open("out/summary.json"))["stages"]]
assert "packing" not in stages and "refine" in stages, stages
assert not os.path.exists("out/packing.json")
PY
  # The same folder with --packing, then without again: no report of the other route is left or listed.
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$B/mesh-old.mesh" --from "$B/model-old.msh" --to fin13.msh -o out --packing
  [ -f out/packing.json ] && [ ! -f out/refine.json ]
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$B/mesh-old.mesh" --from "$B/model-old.msh" --to fin13.msh -o out
  [ ! -f out/packing.json ] && [ -f out/refine.json ]
}
