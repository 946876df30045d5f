#!/usr/bin/env bats
# The pipeline where the model shrank (paper §5.1.3, Figure 10): the density
# gate finds the copy over-dense against the old mesh's size and coarsen
# runs before refine. Counts are held against a fresh mesh of the new model
# made as the example's original was (gmsh for shrink; gmsh's surface and
# TetGen -pYq2.0A for booster), at the original size. Needs the examples'
# models: `make -C examples shrink booster` (sets new, s03, z05, z03).

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  CHECK="$PAM_BIN/pam_check_invariants"
  PY=/usr/bin/python3
}

example_dir() { echo "$TOP/examples/$1/out"; }

# run_adapt NAME SET OUT [MAKE_ARGS...]: the pipeline from the example's
# original mesh to its model-SET.msh.
run_adapt() {
  local name=$1 set=$2 out=$3 ex
  shift 3
  ex=$(example_dir "$name")
  [ -f "$ex/model-$set.msh" ] || { echo "missing $ex/model-$set.msh: run make -C examples $name" >&2; return 1; }
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" \
    --from "$ex/model-old.msh" --to "$ex/model-$set.msh" -o "$out" -- "$@"
}

json_value() { "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# count MESH TYPE: elements of meshio type TYPE (triangle, tetra).
count() { "$PY" -c 'import sys, meshio; print(len(meshio.read(sys.argv[1]).cells_dict[sys.argv[2]]))' "$1" "$2" | tail -1; }

# fresh_shrink SY: triangles of a gmsh mesh of the shrink plate at sy, at the original size h = 1.
fresh_shrink() {
  gmsh "$TOP/examples/shrink/shrink.geo" -nopopup -format msh41 -2 -setnumber sy "$1" -setnumber h 1 \
    -setnumber analysis 1 -o "$BATS_TEST_TMPDIR/fresh.msh" > /dev/null 2>&1
  count "$BATS_TEST_TMPDIR/fresh.msh" triangle
}

# fresh_booster SZ: tets of booster at sz meshed as examples/example.mk makes
# the original (gmsh's surface at H 0.55, TetGen with params.mk's flags).
fresh_booster() {
  local d="$BATS_TEST_TMPDIR/fresh-$1"
  mkdir -p "$d"
  gmsh "$TOP/examples/booster/booster.geo" -nopopup -format msh41 -2 -setnumber sx 1 -setnumber sz "$1" \
    -setnumber h 0.55 -setnumber analysis 1 -o "$d/surface.msh" > /dev/null 2>&1
  "$PY" "$TOP/examples/tools/tetgen_io.py" smesh "$d/surface.msh" -o "$d/tets.smesh" > /dev/null
  tetgen -pYq2.0AQ "$d/tets.smesh" > /dev/null 2>&1
  head -1 "$d/tets.1.ele" | awk '{print $1}'
}

# within COUNT FRESH PERCENT: |COUNT - FRESH| <= PERCENT% of FRESH.
within() { "$PY" -c 'import sys; c, f, p = map(float, sys.argv[1:]); sys.exit(0 if abs(c - f) <= p / 100 * f else 1)' "$@"; }

# shrunk_booster SZ SET ALONE_STATUS: booster shrunk to SZ along its axis
# (model-SET.msh) through the pipeline, which passes, into
# BATS_TEST_TMPDIR/SET (out), and with refine alone (the density gate off),
# which exits ALONE_STATUS; sets got and alone (their tets) and fresh (a
# fresh mesh's).
shrunk_booster() {
  fresh=$(fresh_booster "$1")
  out="$BATS_TEST_TMPDIR/$2"
  run_adapt booster "$2" "$out"
  [ "$status" -eq 0 ]
  got=$(count "$out/final.mesh" tetra)
  run_adapt booster "$2" "$BATS_TEST_TMPDIR/alone" DENSITY_FRACTION=1
  [ "$status" -eq "$3" ]
  alone=$(count "$BATS_TEST_TMPDIR/alone/final.mesh" tetra)
}

# check_coarsened NAME SET OUT: every stage of a coarsened run against §5:
# the coarsened mesh against the smoothed one through coarsen's lineage
# (it renumbers its nodes), its smoothing keeps its connectivity, the final
# mesh against the old one through OUT/lineage.json, and the lineage
# composed and checked by a second implementation.
check_coarsened() {
  local name=$1 set=$2 out=$3 ex
  ex=$(example_dir "$name")
  model=(--model "$ex/model-$set.msh" --vt "$out/new.vt.json" --geometry-tol 1e-4)
  run -0 "$CHECK" "$out/coarsened.meshb" --reference "$out/smoothed.meshb" --lineage "$out/coarsen-lineage.json" \
    "${model[@]}"
  run -0 "$CHECK" "$out/coarsened-smoothed.meshb" --reference "$out/coarsened.meshb" --same-connectivity "${model[@]}"
  # Rule (f), for the collapses and the flips after them.
  run -0 "$PY" "$TOP/tests/tools/exposed_elements.py" "$out/coarsened.meshb"
  # refine's boundary splits on curved faces move a region's volume by the
  # sag (docs/departures.md): on the coarsened booster at sz 0.3, 1.3e-4.
  run -0 "$CHECK" "$out/refined.meshb" --reference "$out/coarsened-smoothed.meshb" --volumes-preserved 1e-3 "${model[@]}"
  run -0 "$CHECK" "$out/final.mesh" --reference "$ex/mesh-old.mesh" --lineage "$out/lineage.json" "${model[@]}"
  run -0 "$PY" "$TOP/tests/tools/check_lineage.py" "$out" "$ex/mesh-old.mesh" \
    reassign smooth coarsen smooth-after-coarsen refine smooth-after-refine
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/coarsen-report.schema.json" "$out/coarsen.json"
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/coarsen-check-report.schema.json" "$out/density.json"
  [ "$(json_value "$out/density.json" 'r["over_dense"]')" = True ]
}

@test "shrink (Figure 10) at 0.5 and 0.3: refine alone keeps every copied triangle; with coarsen about a fresh mesh's count" {
  for set in new s03; do
    sy=$([ $set = new ] && echo 0.5 || echo 0.3)
    fresh=$(fresh_shrink "$sy")
    # Refine alone: the density gate off, the smoothed copy passes the gate
    # and keeps all 223 triangles of the original.
    run_adapt shrink $set "$BATS_TEST_TMPDIR/alone-$set" DENSITY_FRACTION=1
    [ "$status" -eq 0 ]
    [ "$(count "$BATS_TEST_TMPDIR/alone-$set/final.mesh" triangle)" -eq 223 ]
    out="$BATS_TEST_TMPDIR/shrink-$set"
    run_adapt shrink $set "$out"
    [ "$status" -eq 0 ]
    [ "$(json_value "$out/summary.json" 'r["final_gate_passed"]')" = True ]
    got=$(count "$out/final.mesh" triangle)
    echo "sy $sy: $got triangles, fresh $fresh" >&3
    within "$got" "$fresh" 15
    check_coarsened shrink $set "$out"
  done
}

@test "booster shrunk to 0.5 along its axis: the final gate passes with a fresh mesh's count, refine alone has half as many again" {
  shrunk_booster 0.5 z05 0
  echo "booster sz 0.5: $got tets, fresh $fresh, refine alone $alone" >&3
  within "$got" "$fresh" 15
  [ "$alone" -gt $((fresh * 3 / 2)) ]
  check_coarsened booster z05 "$out"
}

@test "booster shrunk to 0.3 along its axis: the final gate passes with a fresh mesh's count, refine alone with the copy's" {
  # Refine alone (the density gate off) left one boundary triangle and 12
  # tets over 2.5, which remesh-region's surface remesh now repairs
  # (docs/remesh.md): it passes too, with the over-dense copy's count.
  shrunk_booster 0.3 z03 0
  echo "booster sz 0.3: $got tets, fresh $fresh, refine alone $alone" >&3
  within "$got" "$fresh" 15
  [ "$got" -lt $((alone / 2)) ]
  check_coarsened booster z03 "$out"
}

@test "round trip: booster stretched 1.5x then back, two pipeline runs, ends with the original's count and many of its tets" {
  ex=$(example_dir booster)
  there="$BATS_TEST_TMPDIR/there" back="$BATS_TEST_TMPDIR/back"
  run_adapt booster new "$there"
  [ "$status" -eq 0 ]
  # Back: the first run's result on the stretched model to the original
  # one, its density measured against the original mesh through the first
  # run's lineage.
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$there/final.mesh" \
    --from "$ex/model-new.msh" --to "$ex/model-old.msh" -o "$back" -- \
    SIZE_FROM="$ex/mesh-old.mesh" SIZE_LINEAGE="$there/lineage.json"
  [ "$status" -eq 0 ]
  [ "$(json_value "$back/summary.json" 'r["final_gate_passed"]')" = True ]
  original=$(count "$ex/mesh-old.mesh" tetra)
  got=$(count "$back/final.mesh" tetra)
  within "$got" "$original" 10
  # The two runs' lineages composed: from the original mesh to the result.
  run -0 "$PAM_BIN/compose-lineage" -q -i "$there/lineage.json" -i "$back/lineage.json" \
    --check-meshes "$ex/mesh-old.mesh" "$back/final.mesh" -o "$BATS_TEST_TMPDIR/round.json"
  kept=$("$PY" - "$ex/mesh-old.mesh" "$BATS_TEST_TMPDIR/round.json" <<'PY'
import json, sys, meshio
m = meshio.read(sys.argv[1])
l = json.load(open(sys.argv[2]))
# Cell order: edges, triangles, tets; the original's tets are the last block.
first = sum(len(c.data) for c in m.cells if c.type != "tetra")
tets = sum(1 for e in l["element_source"] if e >= first)
print(tets)
PY
)
  echo "round trip: $got tets (original $original), $kept of the original's tets back unchanged" >&3
  [ "$kept" -gt $((original / 2)) ]
}

@test "a rerun into the same folder that no longer coarsens gives what a fresh run gives, not the coarsened result" {
  out="$BATS_TEST_TMPDIR/shrink-rerun"
  run_adapt shrink new "$out"
  [ "$status" -eq 0 ]
  [ -e "$out/coarsened.meshb" ]
  # The density gate off: the repair keeps the smoothed mesh, older than
  # the first run's final mesh and lineage, which must not stand.
  run_adapt shrink new "$out" DENSITY_FRACTION=1
  [ "$status" -eq 0 ]
  [ ! -e "$out/coarsened.meshb" ]
  fresh="$BATS_TEST_TMPDIR/shrink-fresh"
  run_adapt shrink new "$fresh" DENSITY_FRACTION=1
  [ "$status" -eq 0 ]
  cmp "$out/final.mesh" "$fresh/final.mesh"
  cmp "$out/lineage.json" "$fresh/lineage.json"
}

@test "booster shrunk to 0.5 from one original twice (OLD_TARGETS): the density gate reads the targets, made once, with the same results" {
  # A design study's original measured once for the density gate: the
  # first run makes the file, the second reads it; coarsen, which runs on
  # this over-dense copy, still reads the old mesh. The same final mesh,
  # lineage and gate counts as without the file.
  targets="$BATS_TEST_TMPDIR/old.targets"
  plain="$BATS_TEST_TMPDIR/plain"
  run_adapt booster z05 "$plain"
  [ "$status" -eq 0 ]
  for k in 1 2; do
    run_adapt booster z05 "$BATS_TEST_TMPDIR/study-$k" OLD_TARGETS="$targets"
    [ "$status" -eq 0 ]
    [ -s "$targets" ]
    [ "$k" -eq 2 ] || made=$(stat -c %Y.%s "$targets")
    out="$BATS_TEST_TMPDIR/study-$k"
    cmp "$plain/final.mesh" "$out/final.mesh"
    cmp "$plain/lineage.json" "$out/lineage.json"
    [ -s "$out/coarsen.json" ]
    [ "$(json_value "$out/density.json" 'r["options"]["targets"]')" = "$targets" ]
    "$PY" -c 'import json,sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for r in (a, b):
    r["input"] = ""
    r["options"] = {}
sys.exit(a != b)' "$out/density.json" "$plain/density.json"
  done
  [ "$(stat -c %Y.%s "$targets")" = "$made" ]
  # Targets of another original stop the run at the density gate, in one line.
  ex=$(example_dir shrink)
  run --separate-stderr env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$BATS_TEST_TMPDIR/other" -- OLD_TARGETS="$targets"
  [ "$status" -eq 3 ]
  [[ "$stderr" == *"density targets of another mesh"*"stage density"* ]]
  [ ! -e "$BATS_TEST_TMPDIR/other/final.mesh" ]
}
