#!/usr/bin/env bats
# vtcopy (issue 3): the mesh model copied onto a changed design model, the
# entity map, the suppressed-feature check of paper §3 / Figure 4, renumbered
# tags, changed connectivity, bad .vt.json input and --suggest.

bats_require_minimum_version 1.5.0

setup_file() {
  ROOT="$BATS_TEST_DIRNAME/../.."
  # The notch, lshape and tube examples' design models (fast: a few seconds each).
  for e in notch lshape tube; do
    [ -f "$ROOT/examples/$e/out/model-new.msh" ] || make -s -C "$ROOT/examples" "$e" >&2
  done
}

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  ROOT="$BATS_TEST_DIRNAME/../.."
  DATA="$BATS_TEST_DIRNAME/../data/model"
  EX="$ROOT/examples"
  OUT="$BATS_TEST_TMPDIR"
}

# json FILE EXPR...: prints the Python expressions (comma-separated, printed
# space-separated) evaluated on the JSON in FILE (as j).
json() { /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }

@test "notch: the slot that stays narrower than the mesh size is copied (exit 0)" {
  run -0 --separate-stderr "$PAM_BIN/vtcopy" --from "$EX/notch/out/model-old.msh" --vt "$EX/notch/notch.vt.json" \
    --to "$EX/notch/out/model-new.msh" -o "$OUT/new.vt.json" --map "$OUT/new.map.json" --json "$OUT/r.json"
  [ "$(json "$OUT/r.json" "j['status']")" = "done" ]
  [ "$(json "$OUT/new.map.json" "j['schema'], j['complete'], j['checks']['passed']")" = "pam.map/1 True True" ]
  [ "$(json "$OUT/new.map.json" "j['checks']['suppressed'][0]['new_size']")" = "0.6" ] ||
    [ "$(json "$OUT/new.map.json" "round(j['checks']['suppressed'][0]['new_size'], 9)")" = "0.6" ]
  [ "$(json "$OUT/new.vt.json" "j['schema'], [e['id'] for e in j['entities']]")" = "pam.vt/1 [100, 200, 201]" ]
}

@test "notch: the slot grown past the mesh size is refused (exit 1), naming the face and the sizes" {
  run -1 --separate-stderr "$PAM_BIN/vtcopy" --from "$EX/notch/out/model-old.msh" --vt "$EX/notch/notch.vt.json" \
    --to "$EX/notch/out/model-wide.msh" -o "$OUT/wide.vt.json" --map "$OUT/wide.map.json" --json "$OUT/r.json"
  [[ "$stderr" == *"suppressed face 9 is 1.5 in the new model, not below the mesh size 1 (it was 0.3)"* ]] || { echo "$stderr"; false; }
  # Exit 1 still writes valid files for the user to look at.
  [ "$(json "$OUT/wide.map.json" "j['checks']['passed'], j['checks']['suppressed'][0]['passed']")" = "False False" ]
  [ "$(json "$OUT/r.json" "j['exit_code'], j['status']")" = "1 suppressed feature grew" ]
  [ -f "$OUT/wide.vt.json" ]
}

@test "lshape: the longer leg keeps the fillet suppressed (exit 0, matched by ids)" {
  run -0 "$PAM_BIN/vtcopy" --from "$EX/lshape/out/model-old.msh" --vt "$EX/lshape/lshape.vt.json" \
    --to "$EX/lshape/out/model-new.msh" -o "$OUT/l.vt.json" --map "$OUT/l.map.json" -q
  [ "$(json "$OUT/l.map.json" "j['matched_by'], set(m['how'] for m in j['matches'])")" = "ids {'id'}" ]
}

@test "renumbered tags: the graph match recovers the permutation, and the mesh model keeps its ids" {
  "$DATA/permute_msh_tags.py" "$DATA/plate-wide.msh" "$OUT/renumbered.msh" > "$OUT/perm.json"
  printf '%s\n' '{"schema": "pam.vt/1", "mesh_size": 0.5, "entities": [{"dim": 2, "id": 100, "of": [1, 3]}]}' > "$OUT/old.vt.json"
  run -0 --separate-stderr "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" --vt "$OUT/old.vt.json" --to "$OUT/renumbered.msh" \
    -o "$OUT/new.vt.json" --map "$OUT/map.json"
  /usr/bin/python3 - "$OUT/perm.json" "$OUT/map.json" "$OUT/new.vt.json" <<'PY'
import json, sys
perm = json.load(open(sys.argv[1]))
m = json.load(open(sys.argv[2]))
vt = json.load(open(sys.argv[3]))
names = ["vertices", "edges", "faces", "volumes"]
for d in range(4):
    assert m["old_to_new"][names[d]] == perm[str(d)], (d, m["old_to_new"][names[d]], perm[str(d)])
assert m["matched_by"] == "graph"
assert all(x["how"] in ("graph", "geometry") for x in m["matches"])
comp = [e for e in vt["entities"] if e["id"] == 100][0]
assert comp["of"] == [perm["2"]["1"], perm["2"]["3"]], comp
# every renamed design face keeps its old id as a one-member composite
aliases = {e["id"]: e["of"] for e in vt["entities"] if e["dim"] == 2 and e["id"] != 100}
assert aliases == {int(o): [n] for o, n in perm["2"].items() if o not in ("1", "3") and int(o) != n}, aliases
PY
}

@test "renumbered tags on tube (three volumes, composite volume and face): the right map, exit 0" {
  "$DATA/permute_msh_tags.py" "$EX/tube/out/model-new.msh" "$OUT/tube.msh" > "$OUT/perm.json"
  run -0 "$PAM_BIN/vtcopy" -q --from "$EX/tube/out/model-old.msh" --vt "$EX/tube/tube.vt.json" --to "$OUT/tube.msh" \
    -o "$OUT/t.vt.json" --map "$OUT/t.map.json"
  /usr/bin/python3 - "$OUT/perm.json" "$OUT/t.map.json" <<'PY'
import json, sys
perm = json.load(open(sys.argv[1]))
m = json.load(open(sys.argv[2]))
for d, name in enumerate(["vertices", "edges", "faces", "volumes"]):
    assert m["old_to_new"][name] == perm[str(d)], name
assert m["checks"]["passed"]
PY
}

@test "renumbered refs in MEDIT geometry meshes (no hierarchy in the file): the right map" {
  gmsh "$DATA/plate.geo" -2 -format mesh -o "$OUT/plate.mesh" > /dev/null
  gmsh "$DATA/plate.geo" -2 -format mesh -setnumber width 6 -o "$OUT/wide.mesh" > /dev/null
  # Reverse the edge refs (1..12) and face refs (1..6) of the wide plate.
  /usr/bin/python3 - "$OUT/wide.mesh" "$OUT/renumbered.mesh" <<'PY'
import sys
top = {"Edges": 12, "Triangles": 6}
lines = open(sys.argv[1]).read().split("\n")
out, i = [], 0
while i < len(lines):
    word = lines[i].strip()
    out.append(lines[i])
    i += 1
    if word in top:
        n = int(lines[i].split()[0])
        out.append(lines[i])
        i += 1
        for _ in range(n):
            f = lines[i].split()
            f[-1] = str(top[word] + 1 - int(f[-1]))
            out.append(" ".join(f))
            i += 1
open(sys.argv[2], "w").write("\n".join(out))
PY
  run -0 --separate-stderr "$PAM_BIN/vtcopy" --from "$OUT/plate.mesh" --to "$OUT/renumbered.mesh" -o "$OUT/r.vt.json" --map "$OUT/r.map.json"
  [ "$(json "$OUT/r.map.json" "j['matched_by'], [j['old_to_new']['faces'][str(f)] for f in range(1, 7)]")" = "graph [6, 5, 4, 3, 2, 1]" ]
  [ "$(json "$OUT/r.map.json" "all(j['old_to_new']['edges'][str(e)] == 13 - e for e in range(1, 13))")" = "True" ]
}

@test "a hole added: connectivity changed (exit 1), naming the new entities; no .vt.json written" {
  run -1 --separate-stderr "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" --to "$DATA/plate-hole.msh" \
    -o "$OUT/h.vt.json" --map "$OUT/h.map.json" --json "$OUT/r.json"
  [[ "$stderr" == *"connectivity differs"* ]] || { echo "$stderr"; false; }
  [[ "$stderr" == *"new in '$DATA/plate-hole.msh': vertex 8, vertex 10, edge 10, edge 14, edge 15, face 7"* ]] || { echo "$stderr"; false; }
  [ ! -e "$OUT/h.vt.json" ]
  [ "$(json "$OUT/h.map.json" "j['complete'], len(j['checks']['connectivity']['new_entities'])")" = "False 6" ]
  [ "$(json "$OUT/r.json" "j['status'], j['exit_code']")" = "connectivity changed 1" ]
}

@test "another model altogether: the changed boundaries are named in plain words" {
  run -1 --separate-stderr "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" --to "$DATA/cylinder.msh" \
    -o "$OUT/c.vt.json" --map "$OUT/c.map.json"
  [[ "$stderr" == *"is bounded by vertices {"* ]] || { echo "$stderr" | head -5; false; }
  [[ "$stderr" != *"vertexs"* ]]
  [ ! -e "$OUT/c.vt.json" ]
}

# bad_vt CONTENT TEXT: vtcopy with this .vt.json exits 3, one error line naming the file and TEXT, nothing written.
bad_vt() {
  printf '%s\n' "$1" > "$OUT/bad.vt.json"
  run -3 --separate-stderr "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" --vt "$OUT/bad.vt.json" --to "$DATA/plate-wide.msh" \
    -o "$OUT/o.vt.json" --map "$OUT/o.map.json" --json "$OUT/o.json"
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "$stderr"; return 1; }
  [[ "$stderr" == "vtcopy: error: bad virtual topology '$OUT/bad.vt.json'"* ]] || { echo "$stderr"; return 1; }
  [[ "$stderr" == *"$2"* ]] || { echo "no '$2': $stderr"; return 1; }
  [ ! -e "$OUT/o.vt.json" ] && [ ! -e "$OUT/o.map.json" ] && [ ! -e "$OUT/o.json" ]
}

@test "bad .vt.json: not JSON" {
  bad_vt '{"schema": "pam.vt/1", "entities": [' "not JSON"
}

@test "bad .vt.json: names an entity the design model does not have" {
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 100, "of": [1, 42]}]}' "names face 42, which the design model"
}

@test "bad .vt.json: composes faces that are not adjacent" {
  # faces 1 and 2 are the plate's opposite ends
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 100, "of": [1, 2]}]}' "not adjacent"
}

@test "--suggest: the notch's slot is suppressed and the suggestion copies onto the changed model" {
  run -0 --separate-stderr "$PAM_BIN/vtcopy" --suggest --from "$EX/notch/out/model-old.msh" --mesh-size 1 \
    -o "$OUT/start.vt.json" --json "$OUT/s.json"
  [ "$(json "$OUT/start.vt.json" "sorted(s['id'] for s in j['suppressed'] if s['dim'] == 2)")" = "[8, 9, 10]" ]
  [ "$(json "$OUT/s.json" "j['mesh_model_counts']")" = "{'vertices': 8, 'edges': 12, 'faces': 6, 'volumes': 1}" ]
  run -0 "$PAM_BIN/vtcopy" --from "$EX/notch/out/model-old.msh" --vt "$OUT/start.vt.json" \
    --to "$EX/notch/out/model-new.msh" -o "$OUT/n.vt.json" --map "$OUT/n.map.json" -q
  run -1 "$PAM_BIN/vtcopy" --from "$EX/notch/out/model-old.msh" --vt "$OUT/start.vt.json" \
    --to "$EX/notch/out/model-wide.msh" -o "$OUT/w.vt.json" --map "$OUT/w.map.json" -q
}

@test "usage errors exit 2 and write nothing" {
  run -2 "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" -o "$OUT/x.vt.json" --map "$OUT/x.map.json"
  [ ! -e "$OUT/x.vt.json" ]
  run -2 "$PAM_BIN/vtcopy" --suggest --from "$DATA/plate.msh" -o "$OUT/x.vt.json"
  [ ! -e "$OUT/x.vt.json" ]
}

@test "the same inputs give byte-identical outputs" {
  "$DATA/permute_msh_tags.py" "$DATA/plate-wide.msh" "$OUT/r.msh" >/dev/null
  for k in 1 2; do
    "$PAM_BIN/vtcopy" -q --from "$DATA/plate.msh" --to "$OUT/r.msh" -o "$OUT/d$k.vt.json" --map "$OUT/d$k.map.json"
  done
  cmp "$OUT/d1.vt.json" "$OUT/d2.vt.json"
  cmp "$OUT/d1.map.json" "$OUT/d2.map.json"
}

@test "bad .vt.json: suppressed features without a mesh_size are bad input (they were a usage error, exit 2)" {
  bad_vt '{"schema": "pam.vt/1", "suppressed": [{"dim": 2, "id": 1, "why": "narrow"}]}' \
    'it suppresses features but gives no "mesh_size" to check them against'
  # --mesh-size gives the size the file does not.
  run -0 "$PAM_BIN/vtcopy" -q --from "$DATA/plate.msh" --vt "$OUT/bad.vt.json" --to "$DATA/plate-wide.msh" \
    --mesh-size 100 -o "$OUT/m.vt.json" --map "$OUT/m.map.json"
}
