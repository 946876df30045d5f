#!/usr/bin/env bats
# refine's status agrees with the gate after it: exit 0 and "target met" only
# when every bound it was asked for holds on its output; otherwise exit 1,
# and the report's "left" says what is left. The case: booster's TetGen
# original at H = 0.45 (made here as examples/example.mk makes the bundled
# one at 0.55) carried over to the bundled s200 model. refine once said
# "target met" there against its relaxed sliver bound (the input's worst,
# 5.2 degrees) and left 8 tets between 7.4 and 10 degrees; the final gate
# failed on 4 of them (7.40 degrees). And booster's x3 copy, far from its
# model: refine stops with its reason, making no edge far under the input's
# local size (docs/refine.md gives the figures).
# Needs the booster example: `make -C examples booster`.

bats_require_minimum_version 1.5.0

setup_file() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  export TOP
  export EX="$TOP/examples/booster/out"
  for f in model-old.msh model-s200.msh model-x3.msh mesh-old.mesh; do
    [ -f "$EX/$f" ] || { echo "missing $EX/$f: run make -C examples booster" >&3; return 1; }
  done
  # The original at H = 0.45: gmsh's surface mesh and TetGen -pYq2.0A, by
  # the examples' own rules; the bundled old model is the design model.
  local src="$BATS_FILE_TMPDIR/examples"
  mkdir -p "$src/booster/out"
  cp -r "$TOP/examples/example.mk" "$TOP/examples/tools" "$src/"
  cp "$TOP/examples/booster/booster.geo" "$TOP/examples/booster/params.mk" "$src/booster/"
  cp "$EX/model-old.msh" "$src/booster/out/"
  touch "$src/booster/out/model-old.msh"
  make -s -C "$src/booster" -f ../example.mk H=0.45 out/mesh-old.mesh > "$BATS_FILE_TMPDIR/make.log" 2>&1 \
    || { cat "$BATS_FILE_TMPDIR/make.log" >&3; return 1; }
  export OLD045="$src/booster/out/mesh-old.mesh"
  export S200="$BATS_FILE_TMPDIR/s200"
  local rc=0
  env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$OLD045" --from "$EX/model-old.msh" --to "$EX/model-s200.msh" \
    -o "$S200" > "$BATS_FILE_TMPDIR/s200.log" 2>&1 || rc=$?
  echo "$rc" > "$BATS_FILE_TMPDIR/s200.status"
}

json_value() {
  /usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

@test "booster at H 0.45 to s200: refine meets every bound itself, and the final gate passes" {
  [ "$(grep -c . "$OLD045")" -gt 0 ]
  [ "$(json_value "$S200/refine.json" 'r["status"], r["exit_code"], r["left"]')" = "('target met', 0, [])" ]
  # Its output holds the gate's tet bounds without the second smoothing's help.
  run -0 "$PAM_BIN/quality" -q -i "$S200/refined.meshb" --require "inverted==0" --require "tet:radius_edge<=2.5" \
    --require "tet:min_dihedral>=10"
  [ "$(cat "$BATS_FILE_TMPDIR/s200.status")" = 0 ] || { tail -3 "$BATS_FILE_TMPDIR/s200.log"; false; }
  [ "$(json_value "$S200/final-gate.json" 'r["status"]')" = ok ]
}

@test "refine's exit status and report agree with a gate of the bounds it was given" {
  # D = 10 is met here; D = 25 is not within a budget of 500 insertions
  # (refine cannot lift every tet so far in it: it stops on the budget). It
  # met 25 without one (2,066 insertions) once reassign kept nodes on
  # unchanged curved faces and curve nodes smoothed along the curve's
  # tangent (docs/smooth.md); 28 and 30 then ran for minutes.
  local budget
  for d in 10 25; do
    budget=()
    [ "$d" = 25 ] && budget=(--max-insertions 500)
    run "$PAM_BIN/refine" -q -i "$S200/smoothed.meshb" --model "$S200/new.pamodel" --vt "$S200/new.vt.json" \
      --radius-edge 2.5 --min-dihedral "$d" "${budget[@]}" -o "$BATS_TEST_TMPDIR/r$d.meshb" \
      --json "$BATS_TEST_TMPDIR/r$d.json"
    refine_status=$status
    [[ "$refine_status" =~ ^[01]$ ]]
    run "$PAM_BIN/quality" -q -i "$BATS_TEST_TMPDIR/r$d.meshb" --require "tet:radius_edge<=2.5" \
      --require "tet:min_dihedral>=$d" --json "$BATS_TEST_TMPDIR/q$d.json"
    [ "$status" -eq "$refine_status" ]
    /usr/bin/python3 - "$BATS_TEST_TMPDIR/r$d.json" "$BATS_TEST_TMPDIR/q$d.json" "$refine_status" <<'PY'
import json, sys
r, q, rc = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), int(sys.argv[3])
assert r["exit_code"] == rc and (r["status"] == "target met") == (rc == 0), (r["status"], rc)
assert (r["left"] == []) == (rc == 0), r["left"]
gate = {x["expr"].split(":")[1].split("<")[0].split(">")[0]: x for x in q["requirements"]}
for left in r["left"]:
    g = gate[left["metric"]]
    assert not g["passed"] and g["failing"] == left["failing"], (left, g)
    assert abs(g["worst"] - left["worst"]) < 1e-9, (left, g)
for metric, g in gate.items():
    assert g["passed"] == all(x["metric"] != metric for x in r["left"]), (metric, g, r["left"])
PY
  done
  # D = 25 is missed: what is left names the dihedral bound (the radius-edge
  # bound may be left too, near the slivers refine could not lift).
  [ "$(json_value "$BATS_TEST_TMPDIR/r25.json" '"min_dihedral" in [x["metric"] for x in r["left"]]')" = True ]
}

@test "booster x3, far from its copy: refine stops with its reason and makes no edge under a tenth of the input's local size" {
  local out="$BATS_TEST_TMPDIR/x3"
  run env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$EX/mesh-old.mesh" --from "$EX/model-old.msh" \
    --to "$EX/model-x3.msh" -o "$out"
  # refine cannot finish here; remesh-region and its second round lift the
  # mesh to the final gate (docs/remesh.md).
  [ "$status" -eq 0 ]
  [ "$(json_value "$out/refine.json" 'r["exit_code"], r["status"]')" = "(1, 'target not met')" ]
  [ "$(json_value "$out/refine.json" 'r["stop"]["reason"] in ("no progress", "no tet left to refine")')" = True ]
  [ "$(json_value "$out/refine.json" 'len(r["left"]) > 0 and r["insertions"]["total"] < 5000')" = True ]
  # Every edge at a node refine added is at least 0.1 of the smallest local
  # edge length (the mean of a node's edges) of refine's input; without
  # the guard the shortest was 0.0073, 50 times shorter.
  run -0 "$PAM_BIN/quality" -q -i "$out/smoothed.meshb" -o "$BATS_TEST_TMPDIR/in.mesh"
  run -0 "$PAM_BIN/quality" -q -i "$out/refined.meshb" -o "$BATS_TEST_TMPDIR/out.mesh"
  run -0 /usr/bin/python3 - "$BATS_TEST_TMPDIR/in.mesh" "$BATS_TEST_TMPDIR/out.mesh" <<'PY'
import sys, meshio, numpy as np
pairs = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
def tets(m):
    return np.vstack([c.data for c in m.cells if c.type == "tetra"])
a, b = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
t = tets(a)
s, n = np.zeros(len(a.points)), np.zeros(len(a.points))
for i, j in pairs:
    L = np.linalg.norm(a.points[t[:, i]] - a.points[t[:, j]], axis=1)
    for k in (i, j):
        np.add.at(s, t[:, k], L)
        np.add.at(n, t[:, k], 1)
smallest = (s / n).min()
t = tets(b)
e = np.unique(np.sort(np.vstack([t[:, [i, j]] for i, j in pairs]), axis=1), axis=0)
e = e[(e >= len(a.points)).any(axis=1)]
shortest = np.linalg.norm(b.points[e[:, 0]] - b.points[e[:, 1]], axis=1).min()
assert len(e) > 0 and shortest >= 0.1 * smallest, (shortest, smallest)
PY
}
