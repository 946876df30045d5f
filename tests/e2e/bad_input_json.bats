#!/usr/bin/env bats
# The JSON files the tools exchange (.vt.json read by vtcopy, .map.json read
# by reassign) with content that is not what they hold: ids that no 32-bit
# id is (they wrapped: 2^40 was id 0), a "schema" of another kind (it was an
# internal error, exit 4), control bytes the message would echo. Each is bad
# input: exit 3, one line naming the file, nothing written.

bats_require_minimum_version 1.5.0

setup_file() {
  # Incremental: instant when the example is already built.
  make -s -C "$BATS_TEST_DIRNAME/../../examples" bracket > "$BATS_FILE_TMPDIR/make.log" 2>&1 \
    || { cat "$BATS_FILE_TMPDIR/make.log" >&3; return 1; }
}

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  DATA="$BATS_TEST_DIRNAME/../data/model"
  BR="$BATS_TEST_DIRNAME/../../examples/bracket/out"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
}

# one_clean_line TEXT: stderr is one line holding TEXT, with no byte outside printable ASCII.
one_clean_line() {
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "stderr has ${#stderr_lines[@]} lines: $stderr"; return 1; }
  [[ "$stderr" == *"$1"* ]] || { echo "no '$1': $stderr"; return 1; }
  ! LC_ALL=C grep -q '[^ -~]' <<< "$stderr" || { echo "control bytes: $(printf '%s' "$stderr" | od -c | head)"; return 1; }
}

# bad_vt CONTENT TEXT: vtcopy with this .vt.json exits 3 naming the file and TEXT, writing nothing.
bad_vt() {
  printf '%s\n' "$1" > "$OUT/in.vt.json"
  run -3 --separate-stderr "$PAM_BIN/vtcopy" --from "$DATA/plate.msh" --vt "$OUT/in.vt.json" --to "$DATA/plate-wide.msh" \
    -o "$OUT/o.vt.json" --map "$OUT/o.map.json" --json "$OUT/o.json"
  one_clean_line "$2" || return 1
  [[ "$stderr" == "vtcopy: error: bad virtual topology '$OUT/in.vt.json'"* ]] || { echo "$stderr"; return 1; }
  [ ! -e "$OUT/o.vt.json" ] && [ ! -e "$OUT/o.map.json" ] && [ ! -e "$OUT/o.json" ]
}

# bad_map CONTENT TEXT: reassign with this .map.json exits 3 naming the file and TEXT, writing nothing.
bad_map() {
  printf '%s\n' "$1" > "$OUT/in.map.json"
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" \
    --to "$BR/model-new.msh" --map "$OUT/in.map.json" -o "$OUT/x.mesh" --json "$OUT/x.json"
  one_clean_line "$2" || return 1
  [[ "$stderr" == "reassign: error: bad entity map '$OUT/in.map.json'"* ]] || { echo "$stderr"; return 1; }
  [ ! -e "$OUT/x.mesh" ] && [ ! -e "$OUT/x.json" ]
}

# A map of the bracket's faces 1 -> FACE1, the rest empty, with this schema.
map_with() {
  printf '{"schema": %s, "complete": true, "checks": {"passed": true}, "old_to_new": {"vertices": {}, "edges": {}, "faces": {"1": %s}, "volumes": {}}, "mesh_model": null}' "$1" "$2"
}

range="must be an integer from -2147483648 to 2147483647, not"

@test ".vt.json: an id past 32 bits is no id (2^40 was id 0, 2^32+100 was 100)" {
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 1099511627776, "of": [1, 3]}]}' \
    "entities[0].id $range 1099511627776"
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 4294967396, "of": [1, 3]}]}' \
    "entities[0].id $range 4294967396"
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 100, "of": [1, 4294967299]}]}' \
    "entities[0].of[1] $range 4294967299"
  bad_vt '{"schema": "pam.vt/1", "mesh_size": 1, "suppressed": [{"dim": 2, "id": 1e308}]}' \
    "suppressed[0].id $range 1e+308"
  bad_vt '{"schema": "pam.vt/1", "entities": [{"dim": 1, "id": 7, "split_of": false}]}' \
    "entities[0].split_of $range false"
}

@test ".map.json: a new id that is no 32-bit integer (1e308 was 'face -2147483648', false was 0, 1.5 was 1)" {
  bad_map "$(map_with '"pam.map/1"' 1e308)" "old_to_new.faces.1 $range 1e+308"
  bad_map "$(map_with '"pam.map/1"' false)" "old_to_new.faces.1 $range false"
  bad_map "$(map_with '"pam.map/1"' 1.5)" "old_to_new.faces.1 $range 1.5"
  bad_map "$(map_with '"pam.map/1"' 1099511627777)" "old_to_new.faces.1 $range 1099511627777"
}

@test ".map.json: a schema of another kind is the wrong schema (it was exit 4)" {
  for schema in false 0 null '[]' '{}'; do
    bad_map "$(map_with "$schema" 1)" "'$OUT/in.map.json': \"schema\" must be \"pam.map/1\"" || { echo "schema $schema"; false; }
  done
}

@test ".map.json: a key with control bytes is shown printable" {
  bad_map "$(map_with '"pam.map/1"' 1 | sed 's/"1": 1/"1\\u001b[2J\\u0000": 1/')" "old_to_new.faces: '1?[2J?' is not an id"
}

@test "JSON syntax errors quote no control bytes" {
  bad_vt "$(printf '{"schema": "pam.vt/1", "entities": [\x7f\x9b2J]}')" "not JSON (syntax error"
  bad_map "$(printf '{"schema": "pam.map/1", "complete": \x9b31m}')" "not JSON (syntax error"
}
