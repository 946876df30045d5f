#!/usr/bin/env bats
# A tool's outputs are all or nothing: when one of them cannot be written
# (here a --json, --lineage, --map, --plot, --background or
# --size-field-out into a folder that does not exist), the run exits 3
# naming it and leaves none of the others either, nor a temporary file. The
# outputs were renamed into place one by one, so the mesh (or .vt.json,
# .pamodel) was already there when the report failed (core/output_set.h).

bats_require_minimum_version 1.5.0

setup_file() {
  make -s -C "$BATS_TEST_DIRNAME/../../examples" bracket > "$BATS_FILE_TMPDIR/make.log" 2>&1 \
    || { cat "$BATS_FILE_TMPDIR/make.log" >&3; return 1; }
}

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  DATA="$BATS_TEST_DIRNAME/../data"
  BR="$BATS_TEST_DIRNAME/../../examples/bracket/out"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
  NO="$OUT/no/such/folder"
}

# nothing_written TOOL ARGS...: the run exits 3 with one line naming the
# unwritable output, and $OUT holds nothing at all.
nothing_written() {
  local tool=$1
  shift
  run -3 --separate-stderr "$PAM_BIN/$tool" "$@"
  [ "${#stderr_lines[@]}" -eq 1 ] || { echo "stderr has ${#stderr_lines[@]} lines: $stderr"; return 1; }
  [[ "$stderr" == "$tool: error: cannot write '$NO/"* ]] || { echo "stderr: $stderr"; return 1; }
  [ -z "$(ls -A "$OUT")" ] || { echo "left: $(cd "$OUT" && find . -mindepth 1)"; return 1; }
}

@test "quality: --json or --plot unwritable: no mesh (MEDIT written while measuring, or VTK), no report" {
  nothing_written quality -q -i "$DATA/quality/unit_cube.mesh" -o "$OUT/m.mesh" --json "$NO/r.json"
  nothing_written quality -q -i "$DATA/quality/unit_cube.mesh" -o "$OUT/m.mesh" --threads 1 --json "$NO/r.json"
  nothing_written quality -q -i "$DATA/quality/unit_cube.mesh" -o "$OUT/m.vtk" --json "$NO/r.json"
  nothing_written quality -q -i "$DATA/quality/unit_cube.mesh" -o "$OUT/m.mesh" --json "$OUT/r.json" --plot "$NO/p.svg"
}

@test "smooth: --json or --lineage unwritable: no mesh" {
  nothing_written smooth -q -i "$BR/mesh-old.mesh" --model "$BR/model-old.msh" --iterations 1 -o "$OUT/m.mesh" \
    --json "$NO/r.json"
  nothing_written smooth -q -i "$BR/mesh-old.mesh" --model "$BR/model-old.msh" --iterations 1 -o "$OUT/m.mesh" \
    --json "$OUT/r.json" --lineage "$NO/l.json"
}

# sizes_for MESH: a .sol with one size (0.4) per node of the MEDIT file MESH.
sizes_for() {
  local n
  n=$(awk '$1 == "Vertices" { getline; print $1; exit }' "$1")
  { printf 'MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%s\n1 1\n' "$n"
    for _ in $(seq "$n"); do echo 0.4; done
    echo End; } > "$BATS_TEST_TMPDIR/$(basename "$1" .mesh).sol"
  echo "$BATS_TEST_TMPDIR/$(basename "$1" .mesh).sol"
}

@test "refine (tets, triangles, tetgen): --json, --lineage or --size-field-out unwritable: no mesh" {
  local cyl=("$DATA/refine/cylinder-mesh.msh" --model "$DATA/refine/cylinder-model.msh" --size 0.3)
  local tet="$DATA/quality/regular_tet.mesh" tri="$DATA/quality/equilateral_triangle.mesh"
  nothing_written refine -q -i "${cyl[@]}" -o "$OUT/m.mesh" --json "$NO/r.json"
  nothing_written refine -q -i "${cyl[@]}" -o "$OUT/m.mesh" --json "$OUT/r.json" --lineage "$NO/l.json"
  nothing_written refine -q -i "$tet" --size-field "$(sizes_for "$tet")" -o "$OUT/m.mesh" --lineage "$OUT/l.json" \
    --size-field-out "$NO/s.sol"
  nothing_written refine -q -i "$tri" --size 0.3 -o "$OUT/m.mesh" --json "$NO/r.json"
  nothing_written refine -q -i "$tri" --size-field "$(sizes_for "$tri")" -o "$OUT/m.mesh" --size-field-out "$NO/s.sol"
  nothing_written refine -q -i "$tri" --size 0.3 -o "$OUT/m.mesh" --json "$OUT/r.json" --lineage "$NO/l.json"
  nothing_written refine -q -i "$tet" --engine tetgen -o "$OUT/m.mesh" --json "$NO/r.json"
}

@test "reassign: --json, --lineage or --background unwritable: no mesh" {
  local args=(-i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" -o "$OUT/m.mesh")
  nothing_written reassign -q "${args[@]}" --json "$NO/r.json"
  nothing_written reassign -q "${args[@]}" --json "$OUT/r.json" --lineage "$NO/l.json"
  nothing_written reassign -q "${args[@]}" --json "$OUT/r.json" --background "$NO/b.json"
}

@test "vtcopy: --map or --json unwritable: no .vt.json; --suggest likewise" {
  local m="$DATA/model"
  nothing_written vtcopy -q --from "$m/plate.msh" --to "$m/plate-wide.msh" -o "$OUT/o.vt.json" --map "$NO/o.map.json"
  nothing_written vtcopy -q --from "$m/plate.msh" --to "$m/plate-wide.msh" -o "$OUT/o.vt.json" \
    --map "$OUT/o.map.json" --json "$NO/r.json"
  nothing_written vtcopy -q --suggest --from "$m/plate.msh" --mesh-size 0.5 -o "$OUT/o.vt.json" --json "$NO/r.json"
}

@test "compile-model: --json unwritable: no .pamodel" {
  nothing_written compile-model -q -i "$DATA/model/plate.msh" -o "$OUT/p.pamodel" --json "$NO/r.json"
}

@test "compose-lineage: --json unwritable: no lineage" {
  local cyl=("$DATA/refine/cylinder-mesh.msh" --model "$DATA/refine/cylinder-model.msh")
  local t=$BATS_TEST_TMPDIR
  "$PAM_BIN/refine" -q -i "${cyl[@]}" --size 0.3 -o "$t/1.mesh" --lineage "$t/1.json" || true  # exit 1: target not met
  "$PAM_BIN/refine" -q -i "$t/1.mesh" --model "$DATA/refine/cylinder-model.msh" --size 0.2 -o "$t/2.mesh" \
    --lineage "$t/2.json" || true
  [ -s "$t/1.json" ] && [ -s "$t/2.json" ]
  nothing_written compose-lineage -q -i "$t/1.json" -i "$t/2.json" -o "$OUT/c.lineage.json" --json "$NO/r.json"
}

@test "all outputs written when all can be (the same runs, the folder made)" {
  mkdir -p "$NO"
  run -0 "$PAM_BIN/quality" -q -i "$DATA/quality/unit_cube.mesh" -o "$OUT/m.mesh" --json "$NO/r.json" --plot "$NO/p.svg"
  [ -s "$OUT/m.mesh" ] && [ -s "$NO/r.json" ] && [ -s "$NO/p.svg" ]
  run -0 "$PAM_BIN/compile-model" -q -i "$DATA/model/plate.msh" -o "$OUT/p.pamodel" --json "$NO/c.json"
  [ -s "$OUT/p.pamodel" ] && [ -s "$NO/c.json" ]
  # No temporary file left anywhere.
  [ -z "$(find "$OUT" -name '.*.tmp.*')" ]
}

@test "coarsen: --json or --lineage unwritable: no mesh" {
  nothing_written coarsen -q -i "$BR/mesh-old.mesh" --model "$BR/model-old.msh" --size 3 -o "$OUT/m.mesh" \
    --json "$NO/r.json"
  nothing_written coarsen -q -i "$BR/mesh-old.mesh" --model "$BR/model-old.msh" --size 3 -o "$OUT/m.mesh" \
    --json "$OUT/r.json" --lineage "$NO/l.json"
}

@test "hexsheet: --json or --lineage unwritable: no mesh" {
  blk="$BATS_TEST_TMPDIR/block"
  mkdir -p "$blk"
  /usr/bin/python3 "$BATS_TEST_DIRNAME/hexsheet_block.py" "$blk" 3 3 3 6 3 3
  nothing_written hexsheet -q -i "$blk/mesh.mesh" --model "$blk/model.mesh" --auto -o "$OUT/m.mesh" --json "$NO/r.json"
  nothing_written hexsheet -q -i "$blk/mesh.mesh" --model "$blk/model.mesh" --split 0 -o "$OUT/m.vtk" \
    --json "$OUT/r.json" --lineage "$NO/l.json"
}
