#!/usr/bin/env bats
# Every MEDIT bad-input file is rejected with exit 3, one line on stderr that
# names the file (and, for ASCII, the line), and no output left behind.
# The corpus is written by tests/data/bad/make_medit_cases.py.

bats_require_minimum_version 1.5.0

setup() {
  BAD="$BATS_TEST_DIRNAME/../data/bad"
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
}

# rejects FILE [LINE|byte N] [TEXT]: runs quality on FILE and checks the
# outcome; LINE is the line number the message must name (":LINE:"), or
# "byte N" for binary files; TEXT must appear in the message.
rejects() {
  local file="$BAD/$1" where="$2" text="$3"
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$file" --json "$OUT/r.json" -o "$OUT/o.vtk"
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "stderr has ${#stderr_lines[@]} lines: $stderr"; return 1; }
  [[ "$stderr" == "quality: error: "* ]] || { echo "stderr: $stderr"; return 1; }
  [[ "$stderr" == *"'$file'"* ]] || { echo "file not named: $stderr"; return 1; }
  if [[ "$where" == byte* ]]; then
    [[ "$stderr" == *"'$file': $where: "* ]] || { echo "no '$where': $stderr"; return 1; }
  elif [ -n "$where" ]; then
    [[ "$stderr" == *"'$file':$where: "* ]] || { echo "no line $where: $stderr"; return 1; }
  fi
  if [ -n "$text" ]; then
    [[ "$stderr" == *"$text"* ]] || { echo "no '$text': $stderr"; return 1; }
  fi
  [ -z "$output" ] || { echo "stdout not empty: $output"; return 1; }
  [ ! -e "$OUT/r.json" ] || { echo "report written"; return 1; }
  [ ! -e "$OUT/o.vtk" ] || { echo "output mesh written"; return 1; }
  # No temporary file left behind either.
  [ -z "$(ls -A "$OUT")" ] || { echo "left: $(ls -A "$OUT")"; return 1; }
}

@test "medit: empty file" {
  rejects medit-empty.mesh "" "empty file"
}

@test "medit: truncated vertices" {
  rejects medit-truncated-vertices.mesh 7 "unexpected end of file"
}

@test "medit: truncated element list" {
  rejects medit-truncated-elements.mesh 12 "unexpected end of file"
}

@test "medit: negative count" {
  rejects medit-negative-count.mesh 10 "negative triangle count -2"
}

@test "medit: 10^12 count in a tiny file" {
  rejects medit-huge-count.mesh 14 "tetrahedron count 1000000000000 does not fit"
}

@test "medit: vertex index 0" {
  rejects medit-index-zero.mesh 12 "triangle 2: vertex index 0 out of range [1, 4]"
}

@test "medit: vertex index past the vertex count" {
  rejects medit-index-past-count.mesh 15 "tetrahedron 1: vertex index 5 out of range [1, 4]"
}

@test "medit: NaN coordinate" {
  rejects medit-nan.mesh 6 "non-finite coordinate 'nan'"
}

@test "medit: Inf coordinate" {
  rejects medit-inf.mesh 8 "non-finite coordinate 'inf'"
}

@test "medit: missing MeshVersionFormatted" {
  rejects medit-no-version.mesh 1 "expected 'MeshVersionFormatted'"
}

@test "medit: garbage bytes" {
  rejects medit-garbage.mesh 1 "expected 'MeshVersionFormatted'"
}

@test "meshb: bad code word" {
  rejects medit-bad-code.meshb "byte 0" "bad code word 7"
}

@test "meshb: truncated" {
  rejects medit-truncated.meshb "byte 24" "past the end of the file (80 bytes; truncated"
}

@test "meshb: next-keyword offset past the end" {
  rejects medit-offset-past-end.meshb "byte 24" "next-keyword offset 1048576 is past the end"
}

@test "meshb: 10^12 count in a tiny file" {
  rejects medit-huge-count.meshb "byte 36" "vertex count 1000000000000"
}

@test "medit: a directory as input" {
  mkdir "$BATS_TEST_TMPDIR/in.mesh"
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$BATS_TEST_TMPDIR/in.mesh" --json "$OUT/r.json" -o "$OUT/o.vtk"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: "*"'$BATS_TEST_TMPDIR/in.mesh'"*"directory"* ]]
  [ -z "$(ls -A "$OUT")" ]
}

# rejects_here NAME CONTENT TEXT: rejects on a file written here (printf's format CONTENT).
rejects_here() {
  BAD="$BATS_TEST_TMPDIR"
  printf "$2" > "$BAD/$1"
  rejects "$1" "" "$3"
}

@test "medit: a tet listed twice (a repeated Tetrahedra section) is bad input" {
  # Every face is then shared by two tets, so no other check saw it, and
  # refine spent seconds on two tets.
  local head='MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n'
  rejects_here twice.mesh "${head}Tetrahedra\n1\n1 2 3 4 1\nTetrahedra\n1\n1 2 3 4 1\nEnd\n" \
    "tetrahedra 1 and 2 have the same nodes (an element listed twice)"
  rejects_here turned.mesh "${head}Tetrahedra\n2\n1 2 3 4 1\n4 3 1 2 5\nEnd\n" \
    "tetrahedra 1 and 2 have the same nodes"
  rejects_here tris.mesh "${head}Triangles\n3\n1 2 3 1\n1 2 4 1\n3 1 2 1\nEnd\n" \
    "triangles 1 and 3 have the same nodes"
  for tool in refine smooth; do
    run -3 --separate-stderr "$PAM_BIN/$tool" -i "$BAD/twice.mesh" -o "$OUT/o.mesh" \
      $([ $tool = smooth ] && echo --model "$BAD/twice.mesh")
    [[ "$stderr" == "$tool: error: cannot read mesh '$BAD/twice.mesh': tetrahedra 1 and 2 have the same nodes"* ]] || { echo "$stderr"; false; }
    [ ! -e "$OUT/o.mesh" ]
  done
}

@test "medit: a device as input (/dev/zero never ends) is refused, not read until memory runs out" {
  ln -s /dev/zero "$BATS_TEST_TMPDIR/zero.mesh"
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$BATS_TEST_TMPDIR/zero.mesh" --json "$OUT/r.json" -o "$OUT/o.vtk"
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "$stderr"; false; }
  [[ "$stderr" == "quality: error: cannot read '$BATS_TEST_TMPDIR/zero.mesh': is a device, not a file"* ]] || { echo "$stderr"; false; }
  [ -z "$(ls -A "$OUT")" ]
  # A pipe is still read.
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n' |
    run -0 "$PAM_BIN/quality" -q -i /dev/stdin --input-format mesh -o "$OUT/p.mesh"
  [ -s "$OUT/p.mesh" ]
}
