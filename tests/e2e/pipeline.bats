#!/usr/bin/env bats
# The whole pipeline (scripts/adapt over scripts/adapt.mk) on the paper's
# examples: the exit status each one really gives, every stage's output held
# to the invariants of ARCHITECTURE §5 by pam_check_invariants, the summary,
# byte-identical reruns, and a parallel parameter sweep with make -j2.
# Needs the example models: `make -C examples plate2d bracket lshape booster`.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  CHECK="$PAM_BIN/pam_check_invariants"
  PY=/usr/bin/python3
}

example_dir() { echo "$TOP/examples/$1/out"; }

need_example() {
  local ex
  ex=$(example_dir "$1")
  for f in mesh-old.mesh model-old.msh model-new.msh; do
    [ -f "$ex/$f" ] || { echo "missing $ex/$f: run make -C examples $1" >&2; return 1; }
  done
}

# adapt_to NAME SET OUT [MAKE_ARGS...]: the pipeline on example NAME, from
# its original mesh to its model-SET.msh, into OUT, with the example's
# .vt.json when it has one. Sets $status/$output as `run` does.
adapt_to() {
  local name=$1 set=$2 out=$3 ex vt=()
  shift 3
  ex=$(example_dir "$name")
  [ -f "$TOP/examples/$name/$name.vt.json" ] && vt=(--vt "$TOP/examples/$name/$name.vt.json")
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" \
    --from "$ex/model-old.msh" --to "$ex/model-$set.msh" "${vt[@]}" -o "$out" -- "$@"
}

# adapt NAME OUT [MAKE_ARGS...]: adapt_to the example's changed model (new).
adapt() {
  local name=$1 out=$2
  shift 2
  adapt_to "$name" new "$out" "$@"
}

json_value() {
  "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# no_worse_than_input REFINE_REPORT: no tet left under the floor, and the
# worst radius-edge and smallest dihedral no worse than the input's.
no_worse_than_input() {
  "$PY" - "$1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
q = r["quality"]
assert r["quality_floor"]["failing_after"] == 0, r["quality_floor"]
assert q["after"]["radius_edge"]["max"] <= q["before"]["radius_edge"]["max"], q
assert q["after"]["min_dihedral"]["min"] >= q["before"]["min_dihedral"]["min"], q
PY
}

# geometry_tol NAME: the distance a node may be from its entity, relative
# to the model's diagonal. The design model is a geometry mesh, a chordal
# approximation of the CAD surfaces; reassign places nodes with the MSH
# parametric coordinates, on the true surfaces, up to the chord's sag
# (HGEO^2 / 8R) off the geometry mesh. The original mesh has the same offset
# from its own model, so three times what it shows (and at least 1e-6)
# separates that sag from a node really off its entity.
geometry_tol() {
  local ex vt=() own
  ex=$(example_dir "$1")
  [ -f "$TOP/examples/$1/$1.vt.json" ] && vt=(--vt "$TOP/examples/$1/$1.vt.json")
  own=$("$CHECK" "$ex/mesh-old.mesh" --model "$ex/model-old.msh" "${vt[@]}" --json - 2>/dev/null |
        "$PY" -c 'import json,sys; r=json.load(sys.stdin); print(max(3 * next(c["value"] for c in r["checks"] if c["check"] == "nodes-on-model"), 1e-6))')
  echo "$own"
}

# check_stages NAME OUT: every stage output in OUT against §5.
#   copied, smoothed: same connectivity as the old mesh, nodes on the new model;
#   refined: refs kept, region volumes preserved, most elements kept, nodes on
#   the model; refined-smoothed: same connectivity as the refined mesh, and
#   the repair (a hard link to it);
#   without refine the repair is the smoothed mesh itself; final.mesh is the
#   repaired mesh in ASCII MEDIT.
check_stages() {
  local name=$1 out=$2 ex tol model stages
  ex=$(example_dir "$name")
  tol=$(geometry_tol "$name")
  model=(--model "$ex/model-new.msh" --vt "$out/new.vt.json" --geometry-tol "$tol")
  for stage in copied smoothed; do
    run -0 "$CHECK" "$out/$stage.meshb" --reference "$ex/mesh-old.mesh" --same-connectivity "${model[@]}"
  done
  local refine_input="$out/smoothed.meshb" coarsened=()
  if [ -f "$out/coarsened.meshb" ]; then
    # coarsen renumbers the nodes it keeps: compared through its lineage.
    run -0 "$CHECK" "$out/coarsened.meshb" --reference "$out/smoothed.meshb" --lineage "$out/coarsen-lineage.json" \
      "${model[@]}"
    run -0 "$CHECK" "$out/coarsened-smoothed.meshb" --reference "$out/coarsened.meshb" --same-connectivity "${model[@]}"
    refine_input="$out/coarsened-smoothed.meshb"
    coarsened=(coarsen smooth-after-coarsen)
  fi
  if [ -f "$out/sheeted.meshb" ]; then
    # hexsheet removes nodes (sheet removal) and adds them (split): compared
    # through its lineage. Splits move the volume only by the projection of
    # new face nodes onto the geometry mesh; a removal through a curved side
    # leaves its polygon two sides fewer, which loses the sag between them
    # (crank: 0.69% of the right tip, cone 8/2 0.62%), as a coarser
    # discretization of a curved boundary does (ARCHITECTURE §5 holds
    # volumes exactly only where the boundary is planar).
    local volume_tol=1e-3
    [ "$(json_value "$out/hexsheet.json" 'any(o["applied"] and o["operation"] == "remove" for o in r["operations"])')" = True ] &&
      volume_tol=1e-2
    run -0 "$CHECK" "$out/sheeted.meshb" --reference "$out/smoothed.meshb" --lineage "$out/hexsheet-lineage.json" \
      --volumes-preserved "$volume_tol" "${model[@]}"
    [ "$out/sheeted.meshb" -ef "$out/repaired.meshb" ]
    stages=(reassign smooth hexsheet)
  elif [ -f "$out/refined.meshb" ]; then
    # Boundary points inserted on curved faces are projected onto the
    # geometry mesh, not onto the old chords: the volume moves by the sag
    # over the split triangles, far below 1e-5 of a region.
    run -0 "$CHECK" "$out/refined.meshb" --reference "$refine_input" --volumes-preserved 1e-5 \
      --kept-fraction-min 0.5 "${model[@]}"
    # Smoothing after refine (guarded by the gate) is the repair; it moves
    # nodes only around refine's changes.
    run -0 "$CHECK" "$out/refined-smoothed.meshb" --reference "$out/refined.meshb" --same-connectivity "${model[@]}"
    stages=(reassign smooth "${coarsened[@]}" refine smooth-after-refine)
    # The gate after them: passed, the repair is the smoothed refinement;
    # failed, remesh-region (it renumbers its nodes: compared through its
    # lineage; the hole's surface is kept, so the volumes to rounding), refine
    # again and the guarded smoothing are.
    [ -f "$out/after-refine-gate.json" ]
    if [ -f "$out/remeshed.meshb" ]; then
      run -0 "$CHECK" "$out/remeshed.meshb" --reference "$out/refined-smoothed.meshb" \
        --lineage "$out/remesh-region-lineage.json" --volumes-preserved 1e-9 "${model[@]}"
      run -0 "$CHECK" "$out/remeshed-refined.meshb" --reference "$out/remeshed.meshb" --volumes-preserved 1e-5 \
        "${model[@]}"
      run -0 "$CHECK" "$out/remeshed-smoothed.meshb" --reference "$out/remeshed-refined.meshb" --same-connectivity \
        "${model[@]}"
      stages+=(remesh-region refine-after-remesh smooth-after-remesh)
      # A second round where the first left the gate failed, kept when it
      # does better.
      if [ -f "$out/remeshed-2-smoothed.meshb" ]; then
        run -0 "$CHECK" "$out/remeshed-2.meshb" --reference "$out/remeshed-smoothed.meshb" \
          --lineage "$out/remesh-region-2-lineage.json" --volumes-preserved 1e-5 "${model[@]}"
        run -0 "$CHECK" "$out/remeshed-2-smoothed.meshb" --reference "$out/remeshed-2-refined.meshb" --same-connectivity \
          "${model[@]}"
        [ "$out/remeshed-2-smoothed.meshb" -ef "$out/repaired.meshb" ]
        stages+=(remesh-region-2 refine-after-remesh-2 smooth-after-remesh-2)
      else
        [ "$out/remeshed-smoothed.meshb" -ef "$out/repaired.meshb" ]
      fi
    else
      [ "$out/refined-smoothed.meshb" -ef "$out/repaired.meshb" ]
    fi
  else
    [ "$out/smoothed.meshb" -ef "$out/repaired.meshb" ]
    stages=(reassign smooth)
  fi
  # OUT/lineage.json is the stages' lineages composed, and accounts for every
  # node of final.mesh (checked by a second implementation of the rules).
  run -0 "$PY" "$TOP/tests/tools/check_lineage.py" "$out" "$ex/mesh-old.mesh" "${stages[@]}"
  # No ASCII intermediates: the result is the only .mesh.
  [ "$(cd "$out" && ls -- *.mesh)" = final.mesh ]
  grep -q '^MeshVersionFormatted' "$out/final.mesh"
  run -0 "$PAM_BIN/quality" -q -i "$out/repaired.meshb" -o "$BATS_TEST_TMPDIR/repaired-ascii.mesh"
  cmp "$BATS_TEST_TMPDIR/repaired-ascii.mesh" "$out/final.mesh"
  run -0 "$CHECK" "$out/final.mesh" --reference "$ex/mesh-old.mesh" --lineage "$out/lineage.json" "${model[@]}"
}

# adapt_make NAME OUT MAKE_ARGS...: scripts/adapt.mk itself over example
# NAME into OUT, as scripts/adapt runs it.
adapt_make() {
  local name=$1 out=$2 ex
  shift 2
  ex=$(example_dir "$name")
  make --no-print-directory -f "$TOP/scripts/adapt.mk" BIN="$PAM_BIN" OUT="$out" \
    OLD_MESH="$ex/mesh-old.mesh" OLD_MODEL="$ex/model-old.msh" NEW_MODEL="$ex/model-new.msh" \
    $([ -f "$TOP/examples/$name/$name.vt.json" ] && echo OLD_VT="$TOP/examples/$name/$name.vt.json") "$@"
}

# up_to_date OUT NAME: a second make over a finished run has nothing to do
# (the repaired mesh's hard link does not look out of date).
up_to_date() {
  run -0 adapt_make "$2" "$1" -q "$1/summary.json"
}

# check_summary OUT STAGES...: summary.json lists exactly these stages, in order.
check_summary() {
  local out=$1
  shift
  run -0 "$PY" -c '
import json, sys
s = json.load(open(sys.argv[1]))
assert s["schema"] == "pam.adapt-summary/1", s["schema"]
got = [x["stage"] for x in s["stages"]]
assert got == sys.argv[2:], (got, sys.argv[2:])
for x in s["stages"]:
    assert x["report"]["schema"] == "pam.report/1", x["stage"]
' "$out/summary.json" "$@"
}

# rerun_identical NAME OUT [MAKE_ARGS...]: a second run into the same folder
# (the reports name their paths) gives byte-identical final.mesh and summary.json.
rerun_identical() {
  local name=$1 out=$2
  shift 2
  mkdir -p "$BATS_TEST_TMPDIR/first"
  cp "$out/final.mesh" "$out/summary.json" "$BATS_TEST_TMPDIR/first/"
  rm -rf "$out"
  adapt "$name" "$out" "$@"
  cmp "$BATS_TEST_TMPDIR/first/final.mesh" "$out/final.mesh"
  # On a difference, the differing lines (bats shows a failed test's output).
  cmp "$BATS_TEST_TMPDIR/first/summary.json" "$out/summary.json" ||
    { diff "$BATS_TEST_TMPDIR/first/summary.json" "$out/summary.json" | head -40; false; }
}

@test "plate2d: the smoothed copy meets the gate, every stage keeps the invariants, reruns are identical" {
  need_example plate2d
  out="$BATS_TEST_TMPDIR/plate2d"
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  [ "$(cat "$out/gate.status")" = 0 ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  check_stages plate2d "$out"
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density lineage-report final-gate
  up_to_date "$out" plate2d
  rerun_identical plate2d "$out"
  [ "$status" -eq 0 ]
}

@test "the summary embeds each report without its final newline, however make's \$(file <) reads it" {
  need_example plate2d
  local out="$BATS_TEST_TMPDIR/plate2d"
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  cp "$out/summary.json" "$BATS_TEST_TMPDIR/summary.json"
  # GNU make 4.3's $(file <) leaves a file's final newline when the read
  # moves make's buffer to a lower address; a report with one newline more
  # reads as such a read would. Only the summary is made again.
  printf '\n' >> "$out/vtcopy.json"
  rm "$out/summary.json"
  run -0 adapt_make plate2d "$out" "$out/summary.json"
  cmp "$BATS_TEST_TMPDIR/summary.json" "$out/summary.json"
}

@test "bracket: the smoothed copy meets the gate, every stage keeps the invariants, reruns are identical" {
  need_example bracket
  out="$BATS_TEST_TMPDIR/bracket"
  adapt bracket "$out"
  [ "$status" -eq 0 ]
  [ "$(cat "$out/gate.status")" = 0 ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  check_stages bracket "$out"
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density lineage-report final-gate
  rerun_identical bracket "$out"
  [ "$status" -eq 0 ]
}

@test "--final-format meshb writes the result as binary MEDIT with the same mesh, replaces the earlier format's, and a format it does not know is a usage error" {
  need_example bracket
  out="$BATS_TEST_TMPDIR/bracket-final"
  adapt bracket "$out"
  [ "$status" -eq 0 ]
  [ -f "$out/final.mesh" ]
  ex=$(example_dir bracket)
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$out" --final-format meshb
  [ "$status" -eq 0 ]
  [ -f "$out/final.meshb" ]
  [ ! -e "$out/final.mesh" ]
  [ "$(json_value "$out/summary.json" 'r["final_mesh"]')" = "$out/final.meshb" ]
  # meshio, an independent reader, finds the mesh the gate measured: its
  # counts in final-gate.json, and the repaired mesh's points.
  "$PY" - "$out" <<'PYEOF'
import json, sys
import meshio
out = sys.argv[1]
m = meshio.read(out + "/final.meshb")
r = meshio.read(out + "/repaired.meshb")
counts = json.load(open(out + "/final-gate.json"))["counts"]
assert sum(len(c.data) for c in m.cells if c.type == "tetra") == counts["tetrahedra"], counts
assert (m.points == r.points).all()
PYEOF
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$out" --final-format msh
  [ "$status" -eq 2 ]
  [ "$stderr" = "adapt: error: --final-format takes mesh, meshb or vtk, not 'msh'" ]
}

@test "an unchanged model gives back the original mesh, node for node, where the original meets the gate" {
  # bracket: a gmsh -3 original (tets); plate2d: planar triangles;
  # dodecahedron: a surface; shrink: planar triangles round a hole; crank,
  # notch and tube: hexes on virtual topology (crank's wheels and tips
  # curved). Reassign
  # keeps every node exactly where the geometry gives it the point it had,
  # and the first smoothing touches only what moved or fails the gate:
  # nothing here.
  for name in bracket plate2d dodecahedron shrink crank notch tube; do
    need_example "$name"
    out="$BATS_TEST_TMPDIR/$name-unchanged"
    adapt_to "$name" old "$out"
    [ "$status" -eq 0 ]
    run -0 "$PY" "$TOP/tests/tools/same_mesh.py" "$(example_dir "$name")/mesh-old.mesh" "$out/final.mesh"
    [ "$(json_value "$out/lineage-report.json" 'r["nodes"]["moved"], r["nodes"]["inserted"]')" = "(0, 0)" ]
    [ "$(json_value "$out/smooth.json" 'r["nodes"]["movable"]')" = 0 ]
  done
}

@test "lshape (Figure 2), the leg 2.5x: reassign keeps every node still on its entity, hexsheet splits the stretched end layer in 19, every other hex stays in place, with gmsh's fresh mesh's hex count and min scaled Jacobian" {
  # The example's profile is mapped block by block (the corner and the two
  # legs, as Cubit's submap meshes an L), so the layers run straight across
  # the leg (§5.2.2: the case the sheet edits are for). The usual copy
  # spreads the longer bottom edge's nodes by arc length and shears the
  # corner; every old node but the end face's still lies on its entity, so
  # reassign --local-hex keeps that copy instead: only the end face moves,
  # by 18, and the last layer is 19 long. The gate fails on it; hexsheet
  # --auto splits it in 19 from its size ratio and keeps the other 204 hexes
  # where they were. The result has the hex count, the worst scaled
  # Jacobian and the worst edge ratio of gmsh's fresh mesh of the new model
  # made the example's way (docs/hexsheet.md, "lshape").
  need_example lshape
  local ex w out
  ex=$(example_dir lshape)
  w="$BATS_TEST_TMPDIR/l"
  out="$w/out"
  mkdir -p "$w"
  gmsh "$TOP/examples/lshape/lshape.geo" -nopopup -format msh41 -3 -setnumber h 1 -setnumber analysis 1 \
    -setnumber leg_x 30 -o "$w/fresh.msh" > "$w/gmsh-fresh.log" 2>&1
  run -0 "$PY" "$TOP/examples/tools/msh2medit.py" "$w/fresh.msh" --model "$ex/model-new.msh" \
    --vt "$TOP/examples/lshape/lshape.vt.json" --decomposed --warp "$TOP/examples/lshape/fillet_warp.py" \
    --warp-arg t=4 --warp-arg r=0.4 -o "$w/fresh.mesh"
  adapt lshape "$out"
  [ "$status" -eq 0 ]
  [ "$(json_value "$out/reassign.json" 'r["local_copy"]["kept"], r["local_copy"]["inverted"], r["nodes"]["moved"]')" = "(True, 0, 20)" ]
  [ "$(json_value "$out/reassign.json" 'r["local_copy"]["min_scaled_jacobian"] > r["local_copy"]["usual_min_scaled_jacobian"]')" = True ]
  [ "$(cat "$out/gate.status")" = 1 ] && [ "$(cat "$out/final.status")" = 0 ]
  # One gate for every mesh, qualified by element type: the simplex entries
  # measure nothing here; the stretched layer's quads and hexes break the
  # edge-ratio ceiling.
  [ "$(json_value "$out/gate.json" '[q["expr"] for q in r["requirements"]]')" = "['inverted==0', 'tri:radius_edge<=2.5', 'tet:radius_edge<=2.5', 'tet:min_dihedral>=10', 'quad:scaled_jacobian>=0.2', 'quad:edge_ratio<=4', 'hex:scaled_jacobian>=0.2', 'hex:edge_ratio<=4']" ]
  [ "$(json_value "$out/gate.json" '[q["passed"] for q in r["requirements"]]')" = "[True, True, True, True, True, False, True, False]" ]
  [ "$(json_value "$out/gate.json" '[q["evaluated"] for q in r["requirements"]][1:4]')" = "[0, 0, 0]" ]
  [ ! -e "$out/refined.meshb" ]
  "$PY" - "$out/hexsheet.json" "$out/lineage-report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert (r["mode"], r["status"], r["exit_code"]) == ("auto", "every sheet within bounds", 0), r["status"]
assert r["before"]["hexahedra"] == 216, r["before"]
ops = [o for o in r["operations"] if o["applied"]]
assert len(ops) == 1 and ops[0]["operation"] == "split", ops  # no removal
o = ops[0]
assert o["criterion"] == "sheet_aspect_ratio" and o["aspect_ratio_before"] < 0.6 <= o["aspect_ratio_after"], o
assert o["parts_from"] == "size_ratio" and o["parts"] == 19 and o["hexahedra"] == 12, o
# Every hex outside the split sheet kept, the split one made 19 times.
assert r["hexahedra_kept"] == 216 - 12 and r["after"]["hexahedra"] == 216 + 12 * 18, r
assert 0.6 <= r["after"]["min_sheet_aspect_ratio"] and r["after"]["max_sheet_aspect_ratio"] <= 2, r["after"]
# Every node but the end face's where it was, bit for bit.
n = json.load(open(sys.argv[2]))["nodes"]
assert (n["kept"], n["moved"], n["merged"], n["deleted"]) == (360, 20, 0, 0), n
PY
  run -0 "$PAM_BIN/quality" -q -i "$out/final.mesh" --json "$w/final-q.json"
  run -0 "$PAM_BIN/quality" -q -i "$w/fresh.mesh" --json "$w/fresh-q.json"
  "$PY" - "$w/final-q.json" "$w/fresh-q.json" <<'PY'
import json, sys
pam, fresh = (json.load(open(f))["metrics"]["hexahedra"] for f in sys.argv[1:])
assert pam["scaled_jacobian"]["count"] == fresh["scaled_jacobian"]["count"] == 432, (pam["scaled_jacobian"], fresh["scaled_jacobian"])
assert pam["scaled_jacobian"]["min"] >= fresh["scaled_jacobian"]["min"] - 1e-12, (pam["scaled_jacobian"], fresh["scaled_jacobian"])
assert pam["edge_ratio"]["max"] <= fresh["edge_ratio"]["max"] + 1e-12, (pam["edge_ratio"], fresh["edge_ratio"])
PY
  check_stages lshape "$out"
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density hexsheet lineage-report final-gate
  # A rerun that changes only the bounds turns the verdicts: the repair's
  # identity holds the whole gate and the density bound, so it is redone
  # both ways.
  adapt lshape "$out" HEX_EDGE_RATIO=100 DENSITY_FRACTION=1
  [ "$status" -eq 0 ]
  [ -e "$out/final.mesh" ] && [ ! -e "$out/sheeted.meshb" ] && [ ! -e "$out/hexsheet.json" ]
  adapt lshape "$out"
  [ "$status" -eq 0 ]
  [ -e "$out/sheeted.meshb" ]
  # 4x (48 long): the end layer, 37 long, makes the L's sweep along Z out
  # of bounds as a whole (mean AR over 2) while its length holds its layers:
  # a cross-section that grew goes to the splits, not to a re-sweep.
  make -s -C "$TOP/examples/lshape" -f ../example.mk OUT="$w/m" TOOLS="$TOP/examples/tools" SETS=x4 \
    SET_x4="-setnumber leg_x 48" "$w/m/model-x4.msh" > "$w/make.log" 2>&1
  run -0 --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$w/m/model-x4.msh" --vt "$TOP/examples/lshape/lshape.vt.json" -o "$w/x4"
  "$PY" - "$w/x4/hexsheet.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
(sweep,) = r["resweeps"]
assert not sweep["applied"] and not sweep["narrowed"] and "cross-section grew" in sweep["reason"], sweep
assert sweep["layer_aspect_ratio"] > 2, sweep
ops = [o for o in r["operations"] if o["applied"]]
assert [(o["operation"], o["parts"], o["hexahedra"]) for o in ops] == [("split", 37, 12)], ops
assert (r["after"]["hexahedra"], r["hexahedra_kept"]) == (648, 204), r
PY
  # Onto its own model the copy is the old mesh: nothing long, no hexsheet.
  adapt_to lshape old "$w/same"
  [ "$status" -eq 0 ]
  [ "$(json_value "$w/same/density.json" 'r["long_edges"], r["under_dense"]')" = "(0, False)" ] && [ ! -e "$w/same/hexsheet.json" ]
  run -0 "$PY" "$TOP/tests/tools/same_mesh.py" "$ex/mesh-old.mesh" "$w/same/final.mesh"
}

@test "lshape paved (-setnumber mapped 0): the stretched leg's long hexes fail the hex gate, hexsheet splits the layers across the leg by its size ratio and removes none, sheared hexes still fail the final gate" {
  # The leg made 2.5x longer (Figure 2): the copied and smoothed hexes stay
  # valid (scaled Jacobian above the 0.2 floor) but their edge ratio passes
  # the gate's ceiling of 4 (the original's worst is 2.85). hexsheet --auto
  # splits the sheets stretched below AR 0.6 across the leg (§5.2.2), each
  # into K = 3 layers from its size ratio against the old mesh (about 3),
  # until every sheet is within its bounds. Nothing contracted, so nothing
  # is removed: the sheets whose hexes read pressed past AR 2 are pressed
  # because the leg grew across their axis (their size ratio along it is
  # about 1), and every hex outside the split sheets is kept. What is left
  # over 4 are hexes sheared where the profile's quad mesh runs diagonally
  # to the stretch, which a split cannot unshear (docs/hexsheet.md): adapt
  # exits 1 with the mesh written, names that missing stage, and every
  # stage keeps the invariants.
  # The profile paved (Blossom) instead of mapped: no layer runs across the
  # leg, the case §5.2.2 says the sheet edits are less effective for. The
  # local copy keeps the leg's end layer stretched through sheared quads,
  # worse than the usual copy, which reassign keeps (docs/hexsheet.md).
  need_example lshape
  local paved="$BATS_TEST_TMPDIR/paved"
  mkdir -p "$paved"
  cp "$(example_dir lshape)/model-old.msh" "$(example_dir lshape)/model-new.msh" "$paved/"
  gmsh "$TOP/examples/lshape/lshape.geo" -nopopup -format msh41 -3 -setnumber h 1 -setnumber analysis 1 \
    -setnumber mapped 0 -o "$paved/mesh-old.msh" > "$paved/gmsh.log" 2>&1
  run -0 "$PY" "$TOP/examples/tools/msh2medit.py" "$paved/mesh-old.msh" --model "$paved/model-old.msh" \
    --vt "$TOP/examples/lshape/lshape.vt.json" --decomposed --warp "$TOP/examples/lshape/fillet_warp.py" \
    --warp-arg t=4 --warp-arg r=0.4 -o "$paved/mesh-old.mesh"
  example_dir() { echo "$paved"; }
  out="$BATS_TEST_TMPDIR/lshape"
  adapt lshape "$out"
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"the pipeline finished but the final gate failed"* ]]
  [[ "$stderr" == *"the parts it could not re-sweep, and why, are under resweeps in"* ]]
  [ "$(cat "$out/gate.status")" = 1 ]
  # One gate for every mesh, qualified by element type: the simplex entries
  # measure nothing here; quads (the boundary) and hexes both break the ceiling.
  [ "$(json_value "$out/gate.json" '[q["expr"] for q in r["requirements"]]')" = "['inverted==0', 'tri:radius_edge<=2.5', 'tet:radius_edge<=2.5', 'tet:min_dihedral>=10', 'quad:scaled_jacobian>=0.2', 'quad:edge_ratio<=4', 'hex:scaled_jacobian>=0.2', 'hex:edge_ratio<=4']" ]
  [ "$(json_value "$out/gate.json" '[q["passed"] for q in r["requirements"]]')" = "[True, True, True, True, True, False, True, False]" ]
  [ "$(json_value "$out/gate.json" '[q["evaluated"] for q in r["requirements"]][1:4]')" = "[0, 0, 0]" ]
  [ ! -e "$out/refined.meshb" ]
  "$PY" - "$out/hexsheet.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert (r["mode"], r["status"], r["exit_code"]) == ("auto", "every sheet within bounds", 0), r["status"]
ops = [o for o in r["operations"] if o["applied"]]
splits = [o for o in ops if o["operation"] == "split"]
assert splits and len(splits) == len(ops), ops  # no removal
for o in splits:
    assert o["criterion"] == "sheet_aspect_ratio" and o["aspect_ratio_before"] < 0.6 <= o["aspect_ratio_after"], o
    assert o["parts_from"] == "size_ratio" and o["parts"] == 3 and 2.45 <= o["size_ratio"] < 3.47, o
assert r["before"]["hexahedra"] == 432, r["before"]
assert json.load(open(sys.argv[1].replace("hexsheet.json", "reassign.json")))["local_copy"]["kept"] is False
# Every hex outside the split sheets kept (same nodes), the split ones made K times.
assert r["hexahedra_kept"] == 432 - sum(o["hexahedra"] for o in splits), r["hexahedra_kept"]
assert r["after"]["hexahedra"] == 432 + sum(o["hexahedra"] * (o["parts"] - 1) for o in splits), r["after"]
assert 0.6 <= r["after"]["min_sheet_aspect_ratio"] and r["after"]["max_sheet_aspect_ratio"] <= 2, r["after"]
assert r["after"]["min_scaled_jacobian"] >= r["before"]["min_scaled_jacobian"], (r["before"], r["after"])
PY
  "$PY" - "$out/final-gate.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
failing = {q["expr"]: q["failing"] for q in r["requirements"] if not q["passed"]}
assert list(failing) == ["quad:edge_ratio<=4", "hex:edge_ratio<=4"], failing
PY
  check_stages lshape "$out"
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density hexsheet lineage-report final-gate
}

@test "lshape with a hex gate it cannot meet: hexsheet runs, the final gate fails, the mesh is written" {
  # A scaled-Jacobian floor of 0.99 fails the gate on purpose: hexsheet
  # brings its sheets into bounds, the final gate still fails, and
  # scripts/adapt exits 1 (a check failed, ARCHITECTURE §4) with the result
  # and its reports written.
  need_example lshape
  out="$BATS_TEST_TMPDIR/lshape-strict"
  adapt lshape "$out" SCALED_JACOBIAN=0.99 HEX_EDGE_RATIO=100
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"the pipeline finished but the final gate failed"* ]]
  [ "$(cat "$out/gate.status")" = 1 ] && [ "$(cat "$out/final.status")" = 1 ]
  [ -e "$out/final.mesh" ] && [ -e "$out/summary.json" ]
  [ "$(json_value "$out/final-gate.json" '[q["expr"] for q in r["requirements"] if not q["passed"]]')" = "['quad:scaled_jacobian>=0.99', 'hex:scaled_jacobian>=0.99']" ]
  check_stages lshape "$out"
}

@test "cone: hexsheet removes a layer pressed where the cone narrows, splits the top's tall layers, smooths, and the final gate passes" {
  # Radius 5 to 7 at the bottom and 3 at the top (Figure 15): the copied
  # hexes of the top layers get 0.6 as wide as they are tall and their
  # edge ratio passes 4. hexsheet first removes one of the disk's layers
  # that run the cone's height (its mean AR 1.34 within bounds, its hexes
  # at the narrow top pressed past 2; smoothed, it leaves 247 hexes out of
  # bounds where there were 338), then splits the two top layers still
  # under AR 0.6; each operation reports AR and scaled Jacobian before and
  # after.
  need_example cone
  out="$BATS_TEST_TMPDIR/cone"
  adapt cone "$out"
  [ "$status" -eq 0 ]
  [ "$(cat "$out/gate.status")" = 1 ]
  [ "$(json_value "$out/hexsheet.json" '[(o["operation"], o["criterion"], o["hexahedra"]) for o in r["operations"] if o["applied"]]')" = "[('remove', 'pressed_hexes', 100), ('split', 'sheet_aspect_ratio', 120), ('split', 'sheet_aspect_ratio', 120)]" ]
  "$PY" - "$out/hexsheet.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ops = [o for o in r["operations"] if o["applied"]]
remove = ops[0]
assert remove["most_pressed_hex_aspect_ratio"] > 2 >= remove["aspect_ratio_before"] > 1, remove
assert remove["hexahedra_out_of_bounds_after"] < remove["hexahedra_out_of_bounds_before"], remove
for o in ops:
    assert {"aspect_ratio_before", "min_scaled_jacobian_before", "min_scaled_jacobian_after",
            "sheet_min_scaled_jacobian_before", "changed_min_scaled_jacobian_after"} <= set(o), o
    assert o["min_scaled_jacobian_after"] >= o["min_scaled_jacobian_before"] - 1e-12, o
for o in ops[1:]:
    assert o["aspect_ratio_before"] < 0.6 <= o["aspect_ratio_after"], o
assert r["after"]["min_scaled_jacobian"] > r["before"]["min_scaled_jacobian"], (r["before"], r["after"])
assert r["after"]["hexahedra"] == 1300 - 100 + 2 * 120 and r["smoothing"]["nodes_moved"] > 0, r["after"]
PY
  [ "$(json_value "$out/final-gate.json" 'r["status"]')" = ok ]
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density hexsheet lineage-report final-gate
  # The copy's own nodes are up to 1.5e-3 off the cone's circles before
  # hexsheet (reassign's, docs/hexsheet.md), so the geometry is not checked
  # here. A removal through the curved side leaves its polygon two sides
  # fewer, which loses the sag between them (0.15% of the volume here).
  run -0 "$CHECK" "$out/sheeted.meshb" --reference "$out/smoothed.meshb" --lineage "$out/hexsheet-lineage.json" \
    --volumes-preserved 3e-3
  run -0 "$PY" "$TOP/tests/tools/check_lineage.py" "$out" "$(example_dir cone)/mesh-old.mesh" reassign smooth hexsheet
}

@test "crank (Figure 17): the lengthened right tip and the narrowed board re-swept, the other parts keep their hexes, the final gate passes" {
  # Board width 3 -> 2, right tip radius 1.8 -> 1.2 and height 3 -> 6, and
  # the left wheel's blend (suppressed in the mesh model) from 10 to 15
  # degrees. hexsheet finds the five parts are sweeps; the right tip's
  # layers (mean AR 0.25 along its sweep) and the board's (0.55) are out
  # of [0.6, 2] as a whole, so both are re-swept with layers of the old
  # shape (the old thickness scaled as their source faces' edges shrank):
  # the tip 6 -> 18 layers, the board 8 -> 9; no sheet needs an edit after
  # (examples/crank/README.md, docs/hexsheet.md). The board's length did not
  # change (8 layers at the old thickness), so it goes to the sheet edits
  # first, for a removal across its width (the paper's operation); none can
  # be removed there (the seven sheets across it cross themselves in the
  # wheels' or the board's profile, or turn and did not contract to
  # 1/sqrt(2)), so it is re-swept after all, and the report says so.
  need_example crank
  out="$BATS_TEST_TMPDIR/crank"
  adapt crank "$out"
  [ "$status" -eq 0 ]
  [ "$(json_value "$out/vtcopy.json" '[(c["old_id"], c["passed"], c["new_size"] > c["old_size"]) for c in r["checks"]["suppressed"]]')" = "[(47, True, True)]" ]
  [ "$(cat "$out/gate.status")" = 1 ]
  [ "$(json_value "$out/hexsheet.json" 'r["status"], r["out_of_bounds"]')" = "('every sheet within bounds', [])" ]
  [ "$(json_value "$out/hexsheet.json" '[(x["volume"], x["layers_before"], x["layers_after"]) for x in r["resweeps"] if x["applied"]]')" = "[(7, 8, 9), (102, 6, 18)]" ]
  [ "$(json_value "$out/hexsheet.json" '[p["volume"] for p in r["parts"] if p["sweep"]]')" = "[1, 7, 100, 101, 102]" ]
  [ "$(json_value "$out/hexsheet.json" '[(x["volume"], "sheet_edits_first" in x) for x in r["resweeps"] if x["applied"]]')" = "[(7, True), (102, False)]" ]
  [[ "$(json_value "$out/hexsheet.json" 'r["resweeps"][1]["sheet_edits_first"]')" == *"no sheet across the sweep of volume 7 left to remove (7 cross it, not tried before; 6 cross themselves; 1 did not contract to 1/sqrt(2) or less"*"; re-swept after all" ]]
  [ "$(json_value "$out/final-gate.json" 'r["status"]')" = ok ]
  # Hexes per part: the left tip (1) and both wheels (100, 101) as many as
  # before; the board (7) and the right tip (102) their layers' worth.
  "$PY" - "$(example_dir crank)/mesh-old.mesh" "$out/final.mesh" <<'PY'
import collections, sys
import meshio
def per_part(path):
    m = meshio.read(path)
    c = collections.Counter()
    for block, refs in zip(m.cells, m.cell_data["medit:ref"]):
        if block.type == "hexahedron":
            c.update(int(v) for v in refs)
    return c
old, new = per_part(sys.argv[1]), per_part(sys.argv[2])
assert sorted(old) == [1, 7, 100, 101, 102], old
for part in (1, 100, 101):
    assert new[part] == old[part], (part, old, new)
assert new[7] == old[7] // 8 * 9 and new[102] == old[102] // 6 * 18, (old, new)
PY
  check_stages crank "$out"
}

@test "cone at radii 8 and 2 (bench/sweep's): the removals where it narrows take the sheared hexes with them and the final gate passes" {
  # With splits alone 4 hexes of the disk stayed over edge ratio 4 (worst
  # 5.04): a quad of the disk with a short side, pressed to 0.4 of its
  # width at the top. The pressed-hexes removals take out layers through
  # the narrow end (docs/hexsheet.md), and every hex ends within the gate.
  need_example cone
  ex=$(example_dir cone)
  model="$BATS_TEST_TMPDIR/cone82.msh"
  gmsh "$TOP/examples/cone/cone.geo" -nopopup -format msh41 -2 -setnumber r_bottom 8 -setnumber r_top 2 \
    -setnumber h 0.25 -save_parametric -o "$model" >/dev/null
  out="$BATS_TEST_TMPDIR/cone82"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$model" -o "$out"
  [ "$status" -eq 0 ]
  [ "$(cat "$out/gate.status")" = 1 ]
  [ "$(json_value "$out/hexsheet.json" 'r["status"], sum(o["applied"] and o["criterion"] == "pressed_hexes" for o in r["operations"]) >= 1')" = "('every sheet within bounds', True)" ]
  [ "$(json_value "$out/final-gate.json" 'r["status"]')" = ok ]
  # Each removal leaves the side's polygon two sides fewer: the volume
  # loses the sag between them (0.62% after four).
  run -0 "$CHECK" "$out/sheeted.meshb" --reference "$out/smoothed.meshb" --lineage "$out/hexsheet-lineage.json" \
    --volumes-preserved 1e-2
  run -0 "$PY" "$TOP/tests/tools/check_lineage.py" "$out" "$ex/mesh-old.mesh" reassign smooth hexsheet
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/hexsheet-report.schema.json" "$out/hexsheet.json"
}

@test "booster: refine repairs the stretched slab to the gate, every stage keeps the invariants, reruns are identical" {
  # About 25 s per run on this machine (2 cores).
  need_example booster
  out="$BATS_TEST_TMPDIR/booster"
  adapt booster "$out"
  first_status=$status
  # The smoothed copy fails the radius-edge bound, so refine runs.
  [ "$(cat "$out/gate.status")" = 1 ]
  [ -f "$out/refined.meshb" ]
  check_stages booster "$out"
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density refine smooth-after-refine \
    after-refine-gate lineage-report final-gate
  # refine itself meets both bounds it was given (its status says so only
  # when they hold); the guarded second smoothing keeps them.
  [ "$(json_value "$out/refine.json" 'r["status"], r["exit_code"]')" = "('target met', 0)" ]
  run -0 "$PAM_BIN/quality" -q -i "$out/refined.meshb" --require "inverted==0" --require "radius_edge<=2.5" \
    --require "min_dihedral>=10"
  rerun_identical booster "$out"
  [ "$status" -eq "$first_status" ]
  # refine measures its input on threads: the same mesh and lineage for any count.
  for t in 1 3; do
    run -0 "$PAM_BIN/refine" -q --threads "$t" -i "$out/smoothed.meshb" --model "$(example_dir booster)/model-new.msh" \
      --vt "$out/new.vt.json" --radius-edge 2.5 --min-dihedral 10 -o "$BATS_TEST_TMPDIR/r$t.meshb" \
      --lineage "$BATS_TEST_TMPDIR/l$t.json"
  done
  cmp "$BATS_TEST_TMPDIR/r1.meshb" "$BATS_TEST_TMPDIR/r3.meshb"
  cmp "$BATS_TEST_TMPDIR/r1.meshb" "$out/refined.meshb"
  cmp "$BATS_TEST_TMPDIR/l1.json" "$BATS_TEST_TMPDIR/l3.json"
  # The contract: the repaired mesh (refined, then smoothed) meets the gate.
  [ "$(json_value "$out/final-gate.json" 'r["status"]')" = ok ] || {
    echo "final gate: $(json_value "$out/final-gate.json" '[(q["expr"], q["failing"], q["worst"]) for q in r["requirements"]]')" >&2
    false
  }
  [ "$first_status" -eq 0 ]
}

@test "a make -j2 sweep over booster's s125 and s200 models gives each run's own results" {
  need_example booster
  ex=$(example_dir booster)
  for s in s125 s200; do [ -f "$ex/model-$s.msh" ]; done
  sweep="$BATS_TEST_TMPDIR/sweep"
  mkdir -p "$sweep"
  # One adapt.mk run per parameter set, as ARCHITECTURE §6 describes, the
  # old model compiled once for both (adapt.mk uses a compiled model as it
  # is); the targets are the summaries, so a set whose final gate fails
  # still completes and says so in its final.status.
  cat > "$sweep/Makefile" <<EOF
SETS := s125 s200
all: \$(foreach s,\$(SETS),$sweep/\$(s)/summary.json)
$sweep/old.pamodel: $ex/model-old.msh
	$PAM_BIN/compile-model -q -i \$< -o \$@
$sweep/%/summary.json: $sweep/old.pamodel
	\$(MAKE) --no-print-directory -f $TOP/scripts/adapt.mk BIN=$PAM_BIN OUT=$sweep/\$* \\
	  OLD_MESH=$ex/mesh-old.mesh OLD_MODEL=$sweep/old.pamodel NEW_MODEL=$ex/model-\$*.msh \$@
EOF
  run -0 make --no-print-directory -j2 -C "$sweep"
  for s in s125 s200; do
    [ -f "$sweep/$s/final.mesh" ]
    [[ "$(cat "$sweep/$s/final.status")" =~ ^[01]$ ]]
    run -0 "$CHECK" "$sweep/$s/final.mesh" --reference "$ex/mesh-old.mesh" \
      --model "$ex/model-$s.msh" --vt "$sweep/$s/new.vt.json" --geometry-tol "$(geometry_tol booster)"
  done
  # The old model was compiled once, not once per run.
  for s in s125 s200; do [ ! -e "$sweep/$s/old.pamodel" ]; [ -f "$sweep/$s/new.pamodel" ]; done
  # The parallel run is the sequential one: s125 alone, from the geometry
  # meshes, gives the same mesh.
  run -0 make --no-print-directory -f "$TOP/scripts/adapt.mk" BIN="$PAM_BIN" OUT="$BATS_TEST_TMPDIR/alone" \
    OLD_MESH="$ex/mesh-old.mesh" OLD_MODEL="$ex/model-old.msh" NEW_MODEL="$ex/model-s125.msh" \
    "$BATS_TEST_TMPDIR/alone/summary.json"
  cmp "$sweep/s125/final.mesh" "$BATS_TEST_TMPDIR/alone/final.mesh"
  run -1 cmp -s "$sweep/s125/final.mesh" "$sweep/s200/final.mesh"
}

@test "a missing or unreadable input is bad input (exit 3), named on one line, and nothing is made" {
  local ex out="$BATS_TEST_TMPDIR/missing"
  ex=$(example_dir plate2d)
  run -3 --separate-stderr "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$BATS_TEST_TMPDIR/nope.msh" -o "$out"
  [ "$stderr" = "adapt: error: cannot read '$BATS_TEST_TMPDIR/nope.msh': no such file" ]
  [ ! -e "$out" ]
  run -3 --separate-stderr "$TOP/scripts/adapt" --mesh "$BATS_TEST_TMPDIR" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$out"
  [[ "$stderr" == "adapt: error: cannot read '$BATS_TEST_TMPDIR': not a readable file" ]]
  [ ! -e "$out" ]
}

@test "booster stretched 3x along X only: refine ends by itself, far under its budget, and the result keeps the invariants" {
  # The copied mesh cannot follow this stretch well (7,224 tets over 2.5
  # after smoothing). refine's interior points once piled up 0.06 below an
  # end face (531 nodes within 1e-3 of one point), each insertion making
  # worse tets to refine: 20,000 insertions were not done after 25 minutes.
  # Now it stops after about 3,200 insertions (its early stop; 3,950 before
  # it); the budget here is 12,000, which the old behaviour reaches (and
  # this test then fails on the count).
  need_example booster
  ex=$(example_dir booster)
  [ -f "$ex/model-x3.msh" ]
  out="$BATS_TEST_TMPDIR/x3"
  adapt_to booster x3 "$out" REFINE_FLAGS="--max-insertions 12000"
  # The final gate decides (it fails here: some tets stay over the bound).
  [[ "$status" =~ ^[01]$ ]]
  [ -f "$out/final.mesh" ]
  [ "$(json_value "$out/refine.json" 'r["options"]["max_insertions"]')" = 12000 ]
  total=$(json_value "$out/refine.json" 'r["insertions"]["total"]')
  [ "$total" -gt 1000 ]
  [ "$total" -lt 8000 ]
  # B is out of reach here; refine keeps every figure at least its input's
  # (the run without the loose last resort, docs/refine.md).
  no_worse_than_input "$out/refine.json"
  # Boundary splits projected onto the stretched bore and shell change the
  # region volumes by about 3e-4 here (docs/departures.md), not 1e-5 as at 1.5x.
  run -0 "$CHECK" "$out/refined.meshb" --reference "$out/smoothed.meshb" --volumes-preserved 1e-3 \
    --model "$ex/model-x3.msh" --vt "$out/new.vt.json" --geometry-tol "$(geometry_tol booster)"
  run -0 "$CHECK" "$out/final.mesh" --reference "$ex/mesh-old.mesh" --lineage "$out/lineage.json" \
    --model "$ex/model-x3.msh" --vt "$out/new.vt.json" --geometry-tol "$(geometry_tol booster)"
  # TetGen 1.5 itself fails on this smoothed copy (the tetgen program stops
  # on a failed assertion; the library dies of SIGSEGV). refine runs it in a
  # child process: an internal error (exit 4) in one line, no output, not a
  # crash of refine.
  run --separate-stderr "$PAM_BIN/refine" -q --engine tetgen -i "$out/smoothed.meshb" --model "$ex/model-x3.msh" \
    --vt "$out/new.vt.json" --radius-edge 2.5 --min-dihedral 10 -o "$BATS_TEST_TMPDIR/x3-tetgen.meshb"
  if [ "$status" -ne 0 ]; then
    [ "$status" -eq 4 ]
    [ "${#stderr_lines[@]}" -eq 1 ]
    [[ "$stderr" == "refine: error: internal error: tetgen died of signal"* ]]
    [ ! -e "$BATS_TEST_TMPDIR/x3-tetgen.meshb" ]
  fi
}

@test "bracket with thin-walled holes: refine leaves the few tets it cannot fix instead of feeding on its own" {
  # The smoothed copy has 2 tets over 2.5 next to the thin walls. refine
  # once answered them with 1,020 insertions (its whole budget), 683 of them
  # under no floor, and left 1,338 tets over 2.5 and 802 slivers below 10
  # degrees; now 9 insertions (refine's run without the loose last resort,
  # kept as the better), 1 tet stays over the bound and none under the floor.
  # That is with the first smoothing over the whole mesh; the default, over
  # what moved and what fails the gate, meets the gate with no refine at all.
  need_example bracket
  ex=$(example_dir bracket)
  [ -f "$ex/model-hole15.msh" ]
  adapt_to bracket hole15 "$BATS_TEST_TMPDIR/hole15-default"
  [ "$status" -eq 0 ]
  [ "$(cat "$BATS_TEST_TMPDIR/hole15-default/gate.status")" = 0 ]
  out="$BATS_TEST_TMPDIR/hole15"
  # Refine's case: the smart Laplacian over the whole mesh leaves the thin
  # walls failing the gate (the optimiser over the whole mesh, this test's
  # input before the curve nodes' tangents, now meets it; docs/smooth.md).
  adapt_to bracket hole15 "$out" FIRST_SMOOTH_REGION= SMOOTH_FLAGS="--method smart --iterations 2"
  [[ "$status" =~ ^[01]$ ]]
  # A final gate that fails says so, apart from a stage that could not finish.
  if [ "$status" -eq 1 ]; then
    [ "$(printf '%s\n' "${stderr_lines[@]}" | grep '^adapt: ')" = "adapt: the pipeline finished but the final gate failed (the mesh is written: $out/final.mesh): see $out/final-gate.json" ]
    [[ "$stderr" != *"*** ["*"] Error"* ]]
  fi
  [ "$(cat "$out/gate.status")" = 1 ]
  [ "$(json_value "$out/refine.json" 'r["insertions"]["total"] < 200')" = True ]
  [ "$(json_value "$out/refine.json" 'r["bad"]["radius_edge_after"] < 20')" = True ]
  [ "$(json_value "$out/refine.json" 'r["bad"]["slivers_below_bound_after"] < 10')" = True ]
  no_worse_than_input "$out/refine.json"
  run -0 "$CHECK" "$out/final.mesh" --reference "$ex/mesh-old.mesh" --lineage "$out/lineage.json" \
    --model "$ex/model-hole15.msh" --vt "$out/new.vt.json" --geometry-tol "$(geometry_tol bracket)"
}

@test "plate whose holes gmsh renumbered (bench/external/plate, large): vtcopy pairs them by geometry and the final gate passes" {
  # Edge holes 0.8 -> 1.2, centre hole 1.6 -> 1.2: gmsh numbers the hole
  # faces in another order (old face 9 is the centre hole, new face 9 the
  # edge hole at x = 12.8). Ids and incidences agree, and the identity map
  # carried the centre hole's nodes across the plate: reassign inverted a
  # fifth of the tets and the pipeline stopped at smooth. Coarser than the
  # bench (H 0.6, HGEO 0.25: the numbering is OpenCASCADE's, not the mesh's).
  local models="$BATS_TEST_TMPDIR/plate-models" out="$BATS_TEST_TMPDIR/plate-large"
  run -0 make -s -C "$TOP/bench/external/plate" -f "$TOP/examples/example.mk" OUT="$models" \
    TOOLS="$TOP/examples/tools" H=0.6 HGEO=0.25 SETS="old large" models "$models/mesh-old.mesh"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$models/mesh-old.mesh" \
    --from "$models/model-old.msh" --to "$models/model-large.msh" -o "$out"
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(json_value "$out/map.json" 'r["matched_by"], [r["old_to_new"]["faces"][f] for f in ("9", "10", "11")]')" = "('geometry', [11, 9, 10])" ]
  [ "$(json_value "$out/vtcopy.json" '[g["paired_by"] for g in r["symmetries"]], r["matched"]')" = "(['geometry'], {'geometry': 18, 'id': 51})" ]
  [ "$(json_value "$out/reassign.json" 'r["status"]')" = ok ]
  [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
  # Nodes on the new model within three times the original's own offset
  # from its model (geometry_tol).
  tol=$("$CHECK" "$models/mesh-old.mesh" --model "$models/model-old.msh" --json - 2>/dev/null |
        "$PY" -c 'import json,sys; r=json.load(sys.stdin); print(max(3 * next(c["value"] for c in r["checks"] if c["check"] == "nodes-on-model"), 1e-6))')
  run -0 "$CHECK" "$out/final.mesh" --reference "$models/mesh-old.mesh" --model "$models/model-large.msh" \
    --vt "$out/new.vt.json" --geometry-tol "$tol"
}

# tangling_bin DIR: the pam tools in DIR, but a smooth whose first
# smoothing (OUT/smoothed.meshb) reports that inverted elements remain and
# exits 1, as where a copy folds past what smoothing untangles.
tangling_bin() {
  mkdir -p "$1"
  for t in "$PAM_BIN"/*; do ln -sf "$t" "$1/"; done
  rm -f "$1/smooth"
  cat > "$1/smooth" <<SH
#!/bin/bash
"$PAM_BIN/smooth" "\$@" || exit \$?
for ((i = 1; i < \$#; i++)); do
  if [ "\${!i}" = -o ]; then j=\$((i + 1)); out=\${!j}; fi
  if [ "\${!i}" = --json ]; then j=\$((i + 1)); report=\${!j}; fi
done
case "\$out" in */smoothed.meshb) sed -i 's/^  "status": "[^"]*",\$/  "status": "inverted elements remain",/' "\$report"; exit 1 ;; esac
SH
  chmod +x "$1/smooth"
}

@test "where the first smoothing leaves elements inverted, a hex mesh and the packing repair stop there, named in one line; a tet mesh goes on to remesh-region" {
  need_example cone
  need_example booster
  tangling_bin "$BATS_TEST_TMPDIR/tbin"
  # hexsheet takes no tangled mesh: the run stops at smooth, as before.
  out="$BATS_TEST_TMPDIR/cone-tangled"
  adapt cone "$out" BIN="$BATS_TEST_TMPDIR/tbin"
  [ "$status" -eq 1 ]
  [ "${stderr_lines[-1]}" = "adapt: stage smooth could not finish (exit 1, a check failed); the stages after it did not run: see $out/smooth.json" ]
  [ "$(cat "$out/failed.stage")" = smooth ] && [ ! -e "$out/hexsheet.json" ] && [ ! -e "$out/final.mesh" ]
  # Nor does the packing repair (refine --packing).
  out="$BATS_TEST_TMPDIR/booster-tangled-packing"
  adapt booster "$out" BIN="$BATS_TEST_TMPDIR/tbin" PACKING=1
  [ "$status" -eq 1 ]
  [ "${stderr_lines[-1]}" = "adapt: stage smooth could not finish (exit 1, a check failed); the stages after it did not run: see $out/smooth.json" ]
  [ ! -e "$out/packing.json" ]
  # A tet mesh goes on from remesh-region, coarsen and refine skipped.
  out="$BATS_TEST_TMPDIR/booster-tangled"
  adapt booster "$out" BIN="$BATS_TEST_TMPDIR/tbin"
  [[ "$stderr" == *"adapt: the smoothing left elements inverted (see $out/smooth.json)"* ]]
  [ -e "$out/remesh-region.json" ] && [ ! -e "$out/refine.json" ] && [ ! -e "$out/coarsen.json" ]
}

@test "a stage that cannot finish is named in one line with its status and report, without make's noise" {
  need_example plate2d
  out="$BATS_TEST_TMPDIR/plate2d-bad-smooth"
  adapt plate2d "$out" SMOOTH_FLAGS="--method nope"
  [ "$status" -eq 2 ]
  [ "${stderr_lines[-1]}" = "adapt: stage smooth could not finish (exit 2, a usage error) and wrote no report; its message is above; the stages after it did not run" ]
  [[ "$stderr" == *"smooth: error: --method: nope not in {laplace,smart,optimize,regularized}"* ]]
  [[ "$stderr" != *"*** ["*"] Error"* ]]
  [ "$(cat "$out/failed.stage")" = smooth ]
  [ ! -e "$out/smoothed.meshb" ] && [ ! -e "$out/final.mesh" ]
  # The same folder, the stage fixed: it runs, and the failure is forgotten.
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  [ ! -e "$out/failed.stage" ]
}

@test "a lineage check that fails, beside the final gate, ends the run in one line and leaves no result" {
  need_example plate2d
  # The tools, with a compose-lineage that refuses its lineage.
  bin="$BATS_TEST_TMPDIR/bin-bad-lineage"
  mkdir -p "$bin"
  for t in "$PAM_BIN"/*; do ln -s "$t" "$bin/${t##*/}"; done
  rm "$bin/compose-lineage"
  printf '#!/bin/sh\necho "compose-lineage: error: the lineage does not describe these meshes (a stand-in)" >&2\nexit 3\n' \
    > "$bin/compose-lineage"
  chmod +x "$bin/compose-lineage"
  out="$BATS_TEST_TMPDIR/plate2d-bad-lineage"
  adapt plate2d "$out" BIN="$bin"
  [ "$status" -eq 3 ]
  [ "${stderr_lines[-1]}" = "adapt: stage lineage-report could not finish (exit 3, bad input) and wrote no report; its message is above; the stages after it did not run" ]
  [[ "$stderr" == *"compose-lineage: error: the lineage does not describe these meshes (a stand-in)"* ]]
  [[ "$stderr" != *"make: ***"* ]]
  [ "$(cat "$out/failed.stage")" = lineage-report ]
  [ -e "$out/repaired.meshb" ]
  for f in final.mesh final.status final-gate.json lineage.json summary.json; do [ ! -e "$out/$f" ]; done
}

@test "a rerun into the same folder with another model (older than the last run's outputs) or other flags redoes what they change" {
  need_example plate2d
  ex=$(example_dir plate2d)
  out="$BATS_TEST_TMPDIR/plate2d-reused"
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  # The original model as the new one, with a time stamp older than every
  # output of the first run: make's time stamps alone would keep them.
  cp "$ex/model-old.msh" "$BATS_TEST_TMPDIR/unchanged.msh"
  touch -d '2001-01-01' "$BATS_TEST_TMPDIR/unchanged.msh"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" \
    --from "$ex/model-old.msh" --to "$BATS_TEST_TMPDIR/unchanged.msh" -o "$out"
  [ "$status" -eq 0 ]
  fresh="$BATS_TEST_TMPDIR/plate2d-fresh"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" \
    --from "$ex/model-old.msh" --to "$BATS_TEST_TMPDIR/unchanged.msh" -o "$fresh"
  [ "$status" -eq 0 ]
  cmp "$out/final.mesh" "$fresh/final.mesh"
  cmp "$out/new.pamodel" "$fresh/new.pamodel"
  # Another flag of a stage redoes that stage and the ones after it, and
  # nothing before it.
  before=$(stat -c %Y.%N "$out/copied.meshb")
  run -0 make --no-print-directory -f "$TOP/scripts/adapt.mk" BIN="$PAM_BIN" OUT="$out" OLD_MESH="$ex/mesh-old.mesh" \
    OLD_MODEL="$ex/model-old.msh" NEW_MODEL="$BATS_TEST_TMPDIR/unchanged.msh" -q "$out/summary.json"
  run make --no-print-directory -f "$TOP/scripts/adapt.mk" BIN="$PAM_BIN" OUT="$out" OLD_MESH="$ex/mesh-old.mesh" \
    OLD_MODEL="$ex/model-old.msh" NEW_MODEL="$BATS_TEST_TMPDIR/unchanged.msh" SMOOTH_FLAGS="--method smart" \
    -q "$out/summary.json"
  [ "$status" -eq 1 ]  # not up to date
  run -0 make --no-print-directory -f "$TOP/scripts/adapt.mk" BIN="$PAM_BIN" OUT="$out" OLD_MESH="$ex/mesh-old.mesh" \
    OLD_MODEL="$ex/model-old.msh" NEW_MODEL="$BATS_TEST_TMPDIR/unchanged.msh" SMOOTH_FLAGS="--method smart" \
    "$out/smoothed.meshb"
  [ "$(stat -c %Y.%N "$out/copied.meshb")" = "$before" ]
  [ "$(json_value "$out/smooth.json" 'r["method"]')" = smart ]
}

@test "a rerun into the same folder that needs no refine reports no refine: the summary lists this run's stages only" {
  # bracket's hole15 fails the first gate (refine runs), its new model
  # passes it. Into one folder, hole15 then new: the summary listed the
  # hole15 run's refine and smooth-after-refine reports (it took every
  # report file in the folder) and their files stayed. (hole15 needs refine
  # with the smart Laplacian as the first smoothing, over the whole mesh.)
  need_example bracket
  out="$BATS_TEST_TMPDIR/bracket-reused"
  adapt_to bracket hole15 "$out" FIRST_SMOOTH_REGION= SMOOTH_FLAGS="--method smart --iterations 2"
  [[ "$status" =~ ^[01]$ ]]
  [ "$(cat "$out/gate.status")" = 1 ]
  [ -e "$out/refine.json" ] && [ -e "$out/refined.meshb" ]
  adapt_to bracket new "$out"
  [ "$status" -eq 0 ]
  [ "$(cat "$out/gate.status")" = 0 ]
  check_summary "$out" compile-old compile-new vtcopy reassign smooth gate density lineage-report final-gate
  for f in refined.meshb refine.json refine-lineage.json refined-smoothed.meshb smooth-after-refine.json \
           smooth-after-refine-lineage.json after-refine-gate.json; do
    [ ! -e "$out/$f" ] || { echo "$f is left from the hole15 run"; false; }
  done
  # The result and the lineage are the fresh run's.
  fresh="$BATS_TEST_TMPDIR/bracket-fresh"
  adapt_to bracket new "$fresh"
  [ "$status" -eq 0 ]
  cmp "$out/final.mesh" "$fresh/final.mesh"
  cmp "$out/lineage.json" "$fresh/lineage.json"
  check_stages bracket "$out"
  # The old model given compiled: this run compiles only the new one,
  # though the report of compiling the old one is still in OUT.
  ex=$(example_dir bracket)
  cp "$out/old.pamodel" "$BATS_TEST_TMPDIR/bracket-old.pamodel"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" \
    --from "$BATS_TEST_TMPDIR/bracket-old.pamodel" --to "$ex/model-new.msh" -o "$out"
  [ "$status" -eq 0 ]
  [ -e "$out/compile-old.json" ]
  check_summary "$out" compile-new vtcopy reassign smooth gate density lineage-report final-gate
  cmp "$out/final.mesh" "$fresh/final.mesh"
}

@test "a stage that cannot finish in a rerun into the same folder leaves no result of the run before" {
  # plate2d passes; rerun into its folder with a smoothing flag smooth
  # refuses: the stages after smooth do not run, and the final mesh,
  # summary and lineage the first run left stood for this one.
  need_example plate2d
  out="$BATS_TEST_TMPDIR/plate2d-then-bad"
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  cp "$out/final.mesh" "$BATS_TEST_TMPDIR/first.mesh"
  adapt plate2d "$out" SMOOTH_FLAGS="--method nope"
  [ "$status" -eq 2 ]
  [ "$(cat "$out/failed.stage")" = smooth ]
  for f in final.mesh final.status final-gate.json summary.json lineage.json lineage-report.json; do
    [ ! -e "$out/$f" ] || { echo "$f is left from the run before"; false; }
  done
  adapt plate2d "$out"
  [ "$status" -eq 0 ]
  cmp "$BATS_TEST_TMPDIR/first.mesh" "$out/final.mesh"
  # A stage that fails on a check keeps its own report, which adapt names:
  # notch's wide model grows a suppressed face past the mesh size.
  need_example notch
  [ -f "$(example_dir notch)/model-wide.msh" ]
  out="$BATS_TEST_TMPDIR/notch-then-wide"
  adapt_to notch new "$out"
  [ "$status" -eq 0 ]
  adapt_to notch wide "$out"
  [ "$status" -eq 1 ]
  [ "${stderr_lines[-1]}" = "adapt: stage vtcopy could not finish (exit 1, a check failed); the stages after it did not run: see $out/vtcopy.json" ]
  [ "$(json_value "$out/vtcopy.json" 'r["status"]')" = "suppressed feature grew" ]
  [ ! -e "$out/final.mesh" ] && [ ! -e "$out/summary.json" ]
}

@test "booster's fins widened (a change of part of the model): nodes beyond the change's reach keep their place, the final gate passes" {
  # fin_width 1.1 -> 1.3 moves the star's fin sides by 0.1 and nothing
  # else. With the pipeline's reach (REASSIGN_FLAGS=--reach 5) reassign
  # leaves the nodes far from the fins where they were, and the first
  # smoothing (elements with a moved node, and the gate's) with them; the
  # paper's whole-entity backgrounds (REASSIGN_FLAGS=) move nearly all.
  need_example booster
  ex=$(example_dir booster)
  [ -f "$ex/model-finw.msh" ]
  out="$BATS_TEST_TMPDIR/finw"
  adapt_to booster finw "$out"
  [ "$status" -eq 0 ]
  [ "$(json_value "$out/reassign.json" 'r["reach"]["factor"]')" = 5.0 ]
  [ "$(json_value "$out/reassign.json" 'r["reach"]["face_nodes_beyond"] > 2000')" = True ]
  kept=$(json_value "$out/lineage-report.json" 'r["nodes"]["kept"]')
  [ "$kept" -gt 2000 ]
  run -0 "$CHECK" "$out/final.mesh" --model "$ex/model-finw.msh" --vt "$out/new.vt.json" \
    --geometry-tol "$(geometry_tol booster)"
  whole="$BATS_TEST_TMPDIR/finw-whole"
  adapt_to booster finw "$whole" REASSIGN_FLAGS=
  [ "$status" -eq 0 ]
  [ "$(json_value "$whole/lineage-report.json" 'r["nodes"]["kept"]')" -lt $((kept / 4)) ]
}

@test "booster's fins widened: the gate measures only the elements that changed since the copy, with the same figures" {
  # reassign keeps the copy's figures (OUT/copied.figures); the gate takes
  # those of the elements the first smoothing left alone (REUSE_FIGURES).
  need_example booster
  out="$BATS_TEST_TMPDIR/finw"
  adapt_to booster finw "$out"
  [ "$status" -eq 0 ]
  [ -s "$out/copied.figures" ]
  reused=$(json_value "$out/gate.json" 'r["figures"]["reused"]')
  measured=$(json_value "$out/gate.json" 'r["figures"]["measured"]')
  [ "$reused" -gt 0 ] && [ "$measured" -gt 0 ]
  [ "$(json_value "$out/gate.json" 'r["figures"]["reused"] + r["figures"]["measured"] == sum(r["counts"].values())')" = True ]
  plain="$BATS_TEST_TMPDIR/finw-measured"
  adapt_to booster finw "$plain" REUSE_FIGURES=
  [ "$status" -eq 0 ]
  [ ! -e "$plain/copied.figures" ]
  cmp "$out/final.mesh" "$plain/final.mesh"
  "$PY" -c 'import json,sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop("figures")
for r in (a, b):
    r["input"] = ""
    for q in r["requirements"]: q["input"] = ""
sys.exit(a != b)' "$out/gate.json" "$plain/gate.json"
}

@test "booster's fins widened twice from one original (OLD_FIGURES): the second run measures only what the change moved, with the same results" {
  # A design study's original measured once: the first run writes the
  # file, the second reads it; reassign's copy figures, the gates and the
  # final gate take the figures of the elements left in place.
  need_example booster
  figures="$BATS_TEST_TMPDIR/old.figures"
  plain="$BATS_TEST_TMPDIR/plain"
  adapt_to booster finw "$plain"
  [ "$status" -eq 0 ]
  for k in 1 2; do
    adapt_to booster finw "$BATS_TEST_TMPDIR/study-$k" OLD_FIGURES="$figures"
    [ "$status" -eq 0 ]
    [ -s "$figures" ]
    cmp "$plain/final.mesh" "$BATS_TEST_TMPDIR/study-$k/final.mesh"
    cmp "$plain/lineage.json" "$BATS_TEST_TMPDIR/study-$k/lineage.json"
    cmp "$plain/copied.figures" "$BATS_TEST_TMPDIR/study-$k/copied.figures"
  done
  final="$BATS_TEST_TMPDIR/study-2/final-gate.json"
  [ "$(json_value "$final" 'r["figures"]["reused"] > 0 and r["figures"]["measured"] > 0')" = True ]
  "$PY" -c 'import json,sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop("figures")
for r in (a, b):
    r["input"] = r["output"] = ""
    for q in r["requirements"]: q["input"] = ""
sys.exit(a != b)' "$final" "$plain/final-gate.json"
  # A file of another original stops the run at reassign, in one line.
  ex=$(example_dir bracket)
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$BATS_TEST_TMPDIR/other" -- OLD_FIGURES="$figures"
  [ "$status" -eq 3 ]
  [[ "$stderr" == *"reassign"*"figures of another mesh"* ]]
  [ ! -e "$BATS_TEST_TMPDIR/other/final.mesh" ]
}

@test "booster's fins widened: the stages after reassign read its binary copy of the old mesh; an old mesh given as .meshb is read as it is, with the same results" {
  # reassign writes OUT/old.meshb, the mesh it parsed; the first smoothing's
  # region, the density gate and the lineage check read it, not the text.
  need_example booster
  ex=$(example_dir booster)
  out="$BATS_TEST_TMPDIR/finw"
  adapt_to booster finw "$out"
  [ "$status" -eq 0 ]
  run -0 "$PAM_BIN/quality" -q -i "$ex/mesh-old.mesh" -o "$BATS_TEST_TMPDIR/old-as-read.meshb"
  cmp "$out/old.meshb" "$BATS_TEST_TMPDIR/old-as-read.meshb"
  [ "$(json_value "$out/smooth.json" 'r["changed_from"]')" = "$out/old.meshb" ]
  [ "$(json_value "$out/density.json" 'r["options"]["size_from"]')" = "$out/old.meshb" ]
  binary="$BATS_TEST_TMPDIR/binary"
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$BATS_TEST_TMPDIR/old-as-read.meshb" \
    --from "$ex/model-old.msh" --to "$ex/model-finw.msh" -o "$binary"
  [ "$status" -eq 0 ]
  [ ! -e "$binary/old.meshb" ]
  [ "$(json_value "$binary/density.json" 'r["options"]["size_from"]')" = "$BATS_TEST_TMPDIR/old-as-read.meshb" ]
  cmp "$out/final.mesh" "$binary/final.mesh"
  cmp "$out/lineage.json" "$binary/lineage.json"
}
