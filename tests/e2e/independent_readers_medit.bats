#!/usr/bin/env bats
# Readers we did not write agree with what pam writes as .mesh and .meshb:
# meshio (Debian's /usr/bin/python3) sees the same counts per cell type, refs
# and coordinates as in the source file, and gmsh opens our .mesh.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  DATA="$BATS_TEST_DIRNAME/../data"
  SRC="$DATA/mixed_small.mesh"
  CHECK=(/usr/bin/python3 "$BATS_TEST_DIRNAME/../tools/check_with_meshio.py")
  cat >"$BATS_TEST_TMPDIR/expected.json" <<'EOF'
{"points": 96, "dimension": 3,
 "cells": {"line": 40, "triangle": 24, "quad": 12, "tetra": 108, "hexahedron": 18}}
EOF
}

write_with_pam() {  # write_with_pam SOURCE OUTPUT
  run -0 --separate-stderr "$PAM_BIN/quality" -q -i "$1" -o "$2"
  [ -s "$2" ]
}

@test "meshio reads our .mesh with the source's counts, refs and coordinates" {
  write_with_pam "$SRC" "$BATS_TEST_TMPDIR/x.mesh"
  run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/x.mesh" --expect "$BATS_TEST_TMPDIR/expected.json"
  run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/x.mesh" --against "$SRC"
}

@test "meshio reads our .meshb with the source's counts, refs and coordinates" {
  write_with_pam "$SRC" "$BATS_TEST_TMPDIR/x.meshb"
  run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/x.meshb" --expect "$BATS_TEST_TMPDIR/expected.json"
  run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/x.meshb" --against "$SRC"
}

@test "the meshio check notices a changed node index" {
  write_with_pam "$SRC" "$BATS_TEST_TMPDIR/x.mesh"
  # Swap two node indices of the first hexahedron.
  /usr/bin/python3 - "$BATS_TEST_TMPDIR/x.mesh" "$BATS_TEST_TMPDIR/y.mesh" <<'EOF'
import sys
s = open(sys.argv[1]).read()
head, tail = s.split("\nHexahedra\n18\n", 1)
first, rest = tail.split("\n", 1)
v = first.split()
v[0], v[1] = v[1], v[0]
open(sys.argv[2], "w").write(head + "\nHexahedra\n18\n" + " ".join(v) + "\n" + rest)
EOF
  run -1 --separate-stderr "${CHECK[@]}" "$BATS_TEST_TMPDIR/y.mesh" --against "$SRC"
  [[ "$stderr" == *"hexahedron connectivity differs"* ]]
}

@test "meshio reads our two-dimensional .mesh and .meshb" {
  cat >"$BATS_TEST_TMPDIR/flat.mesh" <<'EOF'
MeshVersionFormatted 2
Dimension 2
Vertices
5
0 0 1
1 0 2
1 1 3
0 1 4
0.1 0.30000000000000004 0
Triangles
2
1 2 5 7
2 3 5 8
Quadrilaterals
1
1 5 3 4 9
Edges
1
1 2 5
End
EOF
  for ext in mesh meshb; do
    write_with_pam "$BATS_TEST_TMPDIR/flat.mesh" "$BATS_TEST_TMPDIR/flat_out.$ext"
    run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/flat_out.$ext" --against "$BATS_TEST_TMPDIR/flat.mesh"
    run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/flat_out.$ext" --summary
    [[ "$output" == *'"dimension": 2'* ]]
  done
}

@test "gmsh -check opens our .mesh and finds every element" {
  write_with_pam "$SRC" "$BATS_TEST_TMPDIR/x.mesh"
  run -0 gmsh -check "$BATS_TEST_TMPDIR/x.mesh"
  [[ "$output" != *"Error"* ]]
  for count in "96 nodes" "40 edges" "24 triangles" "12 quadrangles" "108 tetrahedra" "18 hexahedra"; do
    [[ "$output" == *"Info    : $count"* ]] || { echo "missing '$count'"; return 1; }
  done
}

@test "gmsh converts our .mesh to MSH with the same elements and refs" {
  write_with_pam "$SRC" "$BATS_TEST_TMPDIR/x.mesh"
  run -0 gmsh "$BATS_TEST_TMPDIR/x.mesh" -0 -format msh41 -o "$BATS_TEST_TMPDIR/x.msh"
  # gmsh renumbers nodes, regroups elements by entity (our refs become its
  # entity tags) and prints 16 significant digits.
  run -0 "${CHECK[@]}" "$BATS_TEST_TMPDIR/x.msh" --against "$SRC" --unordered --no-point-refs --tolerance 1e-15
}
