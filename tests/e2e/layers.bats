#!/usr/bin/env bats
# scripts/check_layers: every include of lib/ goes to its own folder or a lower
# layer of docs/architecture.md's table, never to a peer stage; a lib/ folder
# missing from the table is an error too.

bats_require_minimum_version 1.5.0

setup() {
  ROOT="$BATS_TEST_DIRNAME/../.."
  CHECK="$ROOT/scripts/check_layers"
  FAKE="$BATS_TEST_TMPDIR/tree"
  # A small tree that follows its own table: core below mesh below the two
  # peer stages.
  mkdir -p "$FAKE/docs" "$FAKE/lib/core" "$FAKE/lib/mesh" "$FAKE/lib/refine" "$FAKE/lib/smooth"
  cat > "$FAKE/docs/architecture.md" <<'MD'
# Architecture of the code

## Layers

| layer | folders | what it owns |
|---|---|---|
| 1 | core | errors |
| 2 | mesh | the mesh |
| 3 | refine, smooth | the stages |

## Next section

| layer | folders | what it owns |
|---|---|---|
| 9 | ignored | not the layer table |
MD
  printf '#pragma once\n' > "$FAKE/lib/core/error.h"
  printf '#pragma once\n#include <vector>\n\n#include "core/error.h"\n' > "$FAKE/lib/mesh/x.h"
  printf '#include "mesh/x.h"\n\n#include "core/error.h"\n#include "mesh/x.h"\n' > "$FAKE/lib/mesh/x.cpp"
  printf '#pragma once\n#include "core/error.h"\n#include "mesh/x.h"\n' > "$FAKE/lib/refine/y.h"
  printf '#include "refine/y.h"\n' > "$FAKE/lib/refine/y.cpp"
  printf '#pragma once\n#include "mesh/x.h"\n' > "$FAKE/lib/smooth/z.h"
}

@test "the real tree follows docs/architecture.md (exit 0)" {
  run -0 --separate-stderr "$CHECK"
  [ "$stderr" = "" ] || { echo "$stderr"; false; }
}

@test "a tree that follows its table passes (exit 0), and --root checks that tree" {
  run -0 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "" ] || { echo "$stderr"; false; }
}

@test "a lower folder including a higher one fails (exit 1), naming the file, the line and both layers" {
  printf '#pragma once\n#include "core/error.h"\n#include "refine/y.h"\n' > "$FAKE/lib/mesh/x.h"
  run -1 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "lib/mesh/x.h:3: includes 'refine/y.h' (layer 3) from layer 2" ] || { echo "$stderr"; false; }
}

@test "a stage including a peer stage fails (exit 1), one line per include" {
  printf '#include "mesh/x.h"\n#include "smooth/z.h"\n#include "refine/y.h"\n#include "smooth/z.h"\n' > "$FAKE/lib/refine/y.cpp"
  run -1 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "lib/refine/y.cpp:2: includes 'smooth/z.h' (layer 3) from layer 3
lib/refine/y.cpp:4: includes 'smooth/z.h' (layer 3) from layer 3" ] || { echo "$stderr"; false; }
}

@test "a lib/ folder missing from the table fails (exit 1), and so does an include of it" {
  mkdir -p "$FAKE/lib/extra"
  printf '#pragma once\n#include "refine/y.h"\n' > "$FAKE/lib/extra/w.h"
  printf '#include "extra/w.h"\n' > "$FAKE/lib/smooth/z.cpp"
  run -1 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "lib/extra: folder not in the layer table of docs/architecture.md
lib/smooth/z.cpp:1: includes 'extra/w.h' (folder 'extra' not in the layer table)" ] || { echo "$stderr"; false; }
}

@test "a relative include is judged by the folder it reaches" {
  printf '#pragma once\n#include "../smooth/z.h"\n' > "$FAKE/lib/mesh/x.h"
  run -1 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "lib/mesh/x.h:2: includes '../smooth/z.h' (layer 3) from layer 2" ] || { echo "$stderr"; false; }
}

@test "no layer table: exit 2 and what is missing" {
  printf '# Architecture of the code\n' > "$FAKE/docs/architecture.md"
  run -2 --separate-stderr "$CHECK" --root "$FAKE"
  [ "$stderr" = "check_layers: error: $FAKE/docs/architecture.md has no '## Layers' section" ] || { echo "$stderr"; false; }
}
