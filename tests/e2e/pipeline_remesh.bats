#!/usr/bin/env bats
# remesh-region in the pipeline on bench/external's large changes, at the
# bench's sizes (docs/remesh.md): holeblock with its fillets at 1.4 (the
# region is most of the part, and the surface remesh once folded its
# fillets over each other at a corner, where TetGen died), and revolve at
# 300 degrees (its collar mapped in its (u, v), the pipeline passes; with
# the plane's interpolation kept there, --faces background, the copy's own
# boundary crosses itself: no region can be filled, and the last round
# fills the whole part inside the model's own surface), lbracket at base 25
# and upright 14 (each ring more fills worse: the search stops), and the
# revolve as a gmsh user saves it at h 0.6, swept to 300 and 340 degrees
# (the last round passes the gate; at 340 the first smoothing leaves tets
# inverted and the repair starts at remesh-region).

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  CHECK="$PAM_BIN/pam_check_invariants"
  PY=/usr/bin/python3
}

json_value() { "$PY" -c 'import json, sys; r = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# models NAME SET: bench/external/NAME's original and its SET model, made
# by examples/example.mk at the bench's sizes, into $models.
models() {
  models="$BATS_TEST_TMPDIR/$1-models"
  run -0 make -s -C "$TOP/bench/external/$1" -f "$TOP/examples/example.mk" OUT="$models" \
    TOOLS="$TOP/examples/tools" SETS="old $2" models "$models/mesh-old.mesh"
}

# adapt_to_xlarge OUT: the pipeline from $models's original to its xlarge
# model, into OUT. Sets $status/$output/$stderr as `run` does.
adapt_to_xlarge() {
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$models/mesh-old.mesh" \
    --from "$models/model-old.msh" --to "$models/model-xlarge.msh" -o "$1"
}

# invariants OUT SET: the final mesh against the original, through the
# lineage, on the new model within three times the original's own offset.
invariants() {
  local tol
  tol=$("$CHECK" "$models/mesh-old.mesh" --model "$models/model-old.msh" --json - 2>/dev/null |
        "$PY" -c 'import json,sys; r=json.load(sys.stdin); print(max(3 * next(c["value"] for c in r["checks"] if c["check"] == "nodes-on-model"), 1e-6))')
  run -0 "$CHECK" "$1/final.mesh" --reference "$models/mesh-old.mesh" --lineage "$1/lineage.json" \
    --model "$models/model-$2.msh" --vt "$1/new.vt.json" --geometry-tol "$tol"
}

@test "holeblock xlarge: the surface remesh's fold is caught before TetGen, the region is filled and the final gate passes" {
  models holeblock xlarge
  local out="$BATS_TEST_TMPDIR/hb"
  adapt_to_xlarge "$out"
  [ "$status" -eq 0 ] || { echo "$stderr"; cat "$out/remesh-region.json"; false; }
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  # refine could not finish and gave up at its early stop, without sliver
  # removal (docs/refine.md); remesh-region filled its region (no attempt
  # failed on a surface TetGen could not take) and the surface remesh took
  # nearly every boundary triangle over the bound off (188 -> 3; the
  # refine after it splits the rest, and the final gate above has none).
  [ "$(json_value "$out/refine.json" 'r["exit_code"], r["stop"]["reason"], r["perturbations"]')" = "(1, 'gave up', 0)" ]
  [ "$(json_value "$out/after-refine-gate.json" 'r["exit_code"]')" = 1 ]
  [ "$(json_value "$out/remesh-region.json" 'r["remeshed"], r["region"]["failure"]')" = "(True, '')" ]
  [ "$(json_value "$out/remesh-region.json" 'r["surface"]["bad_triangles_after"] * 20 < r["surface"]["bad_triangles_before"]')" = True ]
  # The first ring already takes more than half the tets: that attempt
  # takes the whole mesh, and no ring after it is tried (docs/remesh.md,
  # "Most of the mesh").
  [ "$(json_value "$out/remesh-region.json" 'r["region"]["attempts"], r["region"]["whole"], r["tets"]["kept"]')" = "(1, True, 0)" ]
  invariants "$out" xlarge
}

@test "lbracket xlarge: a filling of a larger region that does worse ends the search; the first is kept and the final gate passes" {
  models lbracket xlarge
  local out="$BATS_TEST_TMPDIR/lb"
  adapt_to_xlarge "$out"
  [ "$status" -eq 0 ] || { echo "$stderr"; cat "$out/remesh-region.json"; false; }
  # refine cannot finish here but makes headway, so it does not give up
  # (docs/refine.md); remesh-region's second ring filled worse than its
  # first (docs/remesh.md), and no third or fourth was tried.
  [ "$(json_value "$out/refine.json" 'r["exit_code"], r["stop"]["reason"]')" = "(1, 'no progress')" ]
  [ "$(json_value "$out/remesh-region.json" 'r["remeshed"], r["region"]["attempts"], r["region"]["layers"]')" = "(True, 2, 1)" ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  # The first refine may give up; the refines after each remesh round keep
  # going (REMESH_REFINE_FLAGS, docs/pipeline.md: nothing comes after them).
  [ "$(json_value "$out/refine.json" 'r["options"]["give_up"]')" = True ]
  [ "$(json_value "$out/refine-after-remesh.json" 'r["options"]["give_up"]')" = False ]
  [ "$(json_value "$out/refine-after-remesh-2.json" 'r["options"]["give_up"]')" = False ]
  invariants "$out" xlarge
}

@test "revolve xlarge: the collar that leaves its old plane is mapped in its (u, v), remesh-region fills and the final gate passes" {
  models revolve xlarge
  local out="$BATS_TEST_TMPDIR/rv"
  adapt_to_xlarge "$out"
  [ "$status" -eq 0 ] || { echo "$stderr"; cat "$out/remesh-region.json"; false; }
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  # The collar cylinders and the end faces swept from 90 to 300 degrees no
  # longer lie in their old patches' planes: four faces go to the (u, v)
  # map, and the copy's boundary does not cross itself (with the plane
  # kept there it does: the next test).
  [ "$(json_value "$out/reassign.json" 'r["faces"]["harmonic"] >= 4')" = True ]
  [ "$(json_value "$out/remesh-region.json" 'r["remeshed"], r["region"]["failure"]')" = "(True, '')" ]
  invariants "$out" xlarge
}

@test "revolve xlarge with reassign's --faces background: no region can be filled where the copy's boundary crosses itself; the last round fills the whole part inside the model's own surface and the final gate passes" {
  models revolve xlarge
  local out="$BATS_TEST_TMPDIR/rv"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$models/mesh-old.mesh" \
    --from "$models/model-old.msh" --to "$models/model-xlarge.msh" -o "$out" -- \
    REASSIGN_FLAGS="--reach 5 --local-hex --faces background"
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  [ "$(json_value "$out/reassign.json" 'r["faces"]["harmonic"]')" = 2 ]
  # One clear reason, found before any surface remesh or TetGen run, and
  # no larger region tried after it.
  [ "$(json_value "$out/remesh-region.json" 'r["status"], r["remeshed"], r["region"]["attempts"]')" = "('not remeshed', False, 1)" ]
  json_value "$out/remesh-region.json" 'r["region"]["failure"]' | grep -q "the mesh's boundary crosses itself in the region ([0-9]* pairs of its triangles"
  # The last round: the whole part inside the new model's own surface,
  # coarsened to the original's sizes first; no old element kept, and the
  # pipeline says so.
  [ "$(json_value "$out/remesh-model.json" 'r["remeshed"], r["region"]["from_model_surface"], r["tets"]["kept"]')" = "(True, True, 0)" ]
  [ "$(json_value "$out/remesh-model.json" 'r["region"]["model_surface_collapses"] > 0')" = True ]
  [[ "$stderr" == *"adapt: the repair left the gate failed"*"the whole mesh was made again inside the new model's own surface"*"no old element is kept"* ]]
  [ ! -e "$out/remeshed.meshb" ] && [ ! -e "$out/remesh-region-lineage.json" ] && [ ! -e "$out/remesh-model-sizes.json" ]
  # The filling coarsened where its edges are short of the original's sizes
  # (through the lineages composed), before refine.
  [ "$(json_value "$out/coarsen-after-remesh-model.json" 'r["collapses"]["total"] > 0')" = True ]
  [ "$out/remeshed-model-smoothed.meshb" -ef "$out/repaired.meshb" ]
  [ "$(json_value "$out/summary.json" '[s["stage"] for s in r["stages"]][-8:]')" = "['after-refine-gate', 'remesh-region', 'remesh-model', 'coarsen-after-remesh-model', 'refine-after-remesh-model', 'smooth-after-remesh-model', 'lineage-report', 'final-gate']" ]
  invariants "$out" xlarge
}

# revolve_user_case OUT ANGLE: bench/external's revolve as a gmsh user
# saves it (README): the models and the mesh in MSH 4.1 with their (u, v),
# here all at the mesh's size h 0.6, the old swept 90 degrees and the new
# ANGLE; then the pipeline into OUT.
revolve_user_case() {
  local geo="$TOP/bench/external/revolve/revolve.geo" d="$BATS_TEST_TMPDIR/user"
  mkdir -p "$d"
  for a in 90 "$2"; do
    [ -f "$d/model-$a.msh" ] || run -0 gmsh "$geo" -nopopup -format msh41 -2 -setnumber angle "$a" -setnumber h 0.6 \
      -save_parametric -o "$d/model-$a.msh" -v 0
  done
  [ -f "$d/mesh-old.msh" ] || run -0 gmsh "$geo" -nopopup -format msh41 -3 -setnumber angle 90 -setnumber h 0.6 \
    -save_parametric -o "$d/mesh-old.msh" -v 0
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$d/mesh-old.msh" --from "$d/model-90.msh" \
    --to "$d/model-$2.msh" -o "$1"
}

@test "revolve from a gmsh user's files, 90 to 340 degrees: the first smoothing leaves tets inverted, coarsen and refine are skipped, the whole part is filled inside the model's surface and the final gate passes" {
  local out="$BATS_TEST_TMPDIR/u340"
  revolve_user_case "$out" 340
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(json_value "$out/smooth.json" 'r["status"]')" = "inverted elements remain" ]
  [[ "$stderr" == *"adapt: the smoothing left elements inverted"*"remesh-region takes the smoothed copy"* ]]
  [ ! -e "$out/refine.json" ] && [ ! -e "$out/coarsen.json" ] && [ ! -e "$out/after-refine-gate.json" ]
  [ "$(json_value "$out/summary.json" '[s["stage"] for s in r["stages"]][7:]')" = "['remesh-region', 'remesh-model', 'coarsen-after-remesh-model', 'refine-after-remesh-model', 'smooth-after-remesh-model', 'lineage-report', 'final-gate']" ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  run -0 "$CHECK" "$out/final.mesh" --reference "$BATS_TEST_TMPDIR/user/mesh-old.msh" --lineage "$out/lineage.json" \
    --model "$BATS_TEST_TMPDIR/user/model-340.msh"
}

@test "revolve from a gmsh user's files, 90 to 300 degrees: the rounds of remesh-region leave the gate failed, the last round passes it" {
  local out="$BATS_TEST_TMPDIR/u300"
  revolve_user_case "$out" 300
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(json_value "$out/remesh-region.json" 'r["remeshed"]')" = True ]
  [ "$(json_value "$out/remesh-model.json" 'r["region"]["from_model_surface"]')" = True ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  run -0 "$CHECK" "$out/final.mesh" --reference "$BATS_TEST_TMPDIR/user/mesh-old.msh" --lineage "$out/lineage.json" \
    --model "$BATS_TEST_TMPDIR/user/model-300.msh"
}
