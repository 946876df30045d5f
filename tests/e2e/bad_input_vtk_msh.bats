#!/usr/bin/env bats
# Every malformed VTK/MSH file in tests/data/bad/ is rejected with exit 3,
# one error line naming the file (and the line, where the file is text), and
# no output written. Binary cases come from tests/data/bad/make_vtk_msh_cases.py.

bats_require_minimum_version 1.5.0

setup() {
  BAD="$BATS_TEST_DIRNAME/../data/bad"
  OUT="$BATS_TEST_TMPDIR/out"  # bats keeps its own files in BATS_TEST_TMPDIR
  mkdir "$OUT"
}

# expect_bad FILE WHERE PHRASE: WHERE is ":<line>: " for text files, ": " otherwise.
expect_bad() {
  local file="$BAD/$1" where="$2" phrase="$3"
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$file" --json "$OUT/r.json" -o "$OUT/o.mesh"
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "stderr: $stderr"; return 1; }
  [[ "$stderr" == "quality: error: cannot read mesh '$file'$where"* ]] || { echo "stderr: $stderr"; return 1; }
  [[ "$stderr" == *"$phrase"* ]] || { echo "stderr: $stderr (expected: $phrase)"; return 1; }
  [ -z "$output" ]
  [ ! -e "$OUT/r.json" ]
  [ ! -e "$OUT/o.mesh" ]
  # not even a temporary file left behind
  [ -z "$(ls -A "$OUT")" ]
}

@test "vtk: empty file" {
  expect_bad vtk-empty.vtk ": " "empty file"
}

@test "vtk: DATASET POLYDATA is not an unstructured grid" {
  expect_bad vtk-polydata.vtk ":4: " "DATASET POLYDATA is not supported"
}

@test "vtk: truncated POINTS" {
  expect_bad vtk-truncated-points.vtk ":5: " "POINTS value count 12 does not fit"
}

@test "vtk: CELLS count larger than the file" {
  expect_bad vtk-cells-count-too-big.vtk ":10: " "CELLS value count 25000 does not fit"
}

@test "vtk: 10^12 points in a small file" {
  expect_bad vtk-huge-point-count.vtk ":5: " "point count 1000000000000 out of range"
}

@test "vtk: point index out of range" {
  expect_bad vtk-index-out-of-range.vtk ":12: " "cell 1 has point index 4 out of range [0, 3]"
}

@test "vtk: unknown cell type 42" {
  expect_bad vtk-cell-type-42.vtk ":15: " "cell 1 has VTK cell type 42"
}

@test "vtk: a wedge (13) is named" {
  expect_bad vtk-wedge.vtk ":15: " "VTK cell type 13 (wedge)"
}

@test "vtk: NaN coordinate" {
  expect_bad vtk-nan-point.vtk ":8: " "non-finite coordinate of point 2"
}

@test "vtk: cell data array longer than the cell count" {
  expect_bad vtk-cell-data-length.vtk ":18: " "FIELD array 'quality' has 3 tuples but CELL_DATA has 2"
}

@test "vtk: point data too short" {
  expect_bad vtk-point-data-short.vtk ":15: " "SCALARS medit:ref value count 4 does not fit"
}

@test "vtk: BINARY file truncated inside CELLS" {
  expect_bad vtk-binary-truncated.vtk ":" "CELLS value count 5 does not fit"
}

@test "vtk: binary garbage" {
  expect_bad vtk-garbage.vtk ":1: " "not a VTK legacy file"
}

@test "msh: truncated \$Nodes" {
  expect_bad msh-truncated-nodes.msh ":6: " "node count 4 does not fit"
}

@test "msh: element with an unknown node tag" {
  expect_bad msh-unknown-node-tag.msh ":19: " "element 1 refers to node tag 9, which \$Nodes does not define"
}

@test "msh: unsupported element type is named" {
  expect_bad msh-unknown-element-type.msh ":18: " "element type 11 (10-node second-order tetrahedron) is not supported"
}

@test "msh: 10^12 nodes in a small file" {
  expect_bad msh-huge-node-count.msh ":5: " "node count 1000000000000 does not fit"
}

@test "msh: binary file truncated inside \$Nodes" {
  expect_bad msh-binary-truncated.msh ":" "node count 4 does not fit"
}

@test "msh: missing \$EndElements" {
  expect_bad msh-missing-end-elements.msh ":16: " "\$Elements has no \$EndElements"
}

# expect_bad_here NAME CONTENT WHERE PHRASE: expect_bad on a file written here
# (printf's format CONTENT), its message free of control bytes too.
expect_bad_here() {
  BAD="$BATS_TEST_TMPDIR"
  printf "$2" > "$BAD/$1"
  expect_bad "$1" "$3" "$4" || return 1
  ! LC_ALL=C grep -q '[^ -~]' <<< "$stderr" || { echo "control bytes: $(printf '%s' "$stderr" | od -c | head)"; return 1; }
}

vtk_triangle='# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\nPOINT_DATA 3\n'

@test "vtk: an array name with an encoded newline and escape stays on one printable line" {
  # %0A decodes to a newline: the message was two lines, with the escape raw.
  expect_bad_here name.vtk "${vtk_triangle}SCALARS a%%0Ab%%1B[2J double 1\nLOOKUP_TABLE default\n1 2 x\n" \
    ":14: " "expected SCALARS a?b?[2J, found 'x'"
  expect_bad_here field.vtk "${vtk_triangle}FIELD f 1\nn%%0Am\x1b 1 3 double\n1 2\n" ":13: " "FIELD array n?m? value count 3"
  expect_bad_here raw.vtk "${vtk_triangle}FIELD f 1\nn\x1b[2J\n" ":13: " "n?[2J needs a component count"
}

@test "msh: a section name with control bytes is shown printable" {
  expect_bad_here esc.msh '$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Foo\x1b[2J\x7f\n1\n' ":4: " '$Foo?[2J? has no $EndFoo?[2J?'
  expect_bad_here esc2.msh '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Foo\x1b[2J\n1\n' ":4: " '$Foo?[2J has no $EndFoo?[2J'
}
