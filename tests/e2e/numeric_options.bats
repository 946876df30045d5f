#!/usr/bin/env bats
# Numeric options of every tool refuse NaN, infinity and out-of-range
# values as usage errors (exit 2, one error line naming the option, nothing
# written). CLI11's own checks let NaN through: `refine --size nan` used to
# run as if no size were given, `--radius-edge nan` failed as bad input.
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  DATA="$BATS_TEST_DIRNAME/../data"
  cd "$BATS_TEST_TMPDIR"
  CUBE="$DATA/quality/unit_cube.mesh"
  MODEL="$DATA/refine/cylinder-model.msh"
}

# refused TOOL OPTION VALUE WHY ARGS...: exit 2, one line, the option named.
refused() {
  local tool=$1 option=$2 value=$3 why=$4
  shift 4
  rm -f out.mesh out.json
  run -2 --separate-stderr "$BIN/$tool" "$@" "$option" "$value"
  [ "${#stderr_lines[@]}" -ge 1 ]
  [[ "${stderr_lines[0]}" == "$tool: error: $option: $why"* ]] || { echo "got: $stderr" >&2; return 1; }
  [ ! -e out.mesh ] && [ ! -e out.json ]
}

@test "refine: NaN, infinite, negative and unparsable numbers are usage errors" {
  refused refine --size nan "must be a finite number" -i "$CUBE" -o out.mesh
  refused refine --size inf "must be a finite number" -i "$CUBE" -o out.mesh
  refused refine --size 1e400 "must be a finite number" -i "$CUBE" -o out.mesh
  refused refine --size -1 "must be a positive number" -i "$CUBE" -o out.mesh
  refused refine --radius-edge nan "must be a finite number" -i "$CUBE" -o out.mesh
  refused refine --min-dihedral nan "must be a finite number" -i "$CUBE" -o out.mesh
  refused refine --min-dihedral 90 "must be in [0, 60], got 90" -i "$CUBE" -o out.mesh
  refused refine --threads 0 "must be a positive number" -i "$CUBE" -o out.mesh
  refused refine --threads 2x "must be a number, got '2x'" -i "$CUBE" -o out.mesh
}

@test "smooth, reassign, quality, vtcopy and coarsen: the same checks" {
  refused smooth --relaxation nan "must be a finite number" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused smooth --relaxation 2 "must be in [0, 1], got 2" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused smooth --iterations -1 "must be zero or more" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused smooth --layers nan "must be a finite number" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused smooth --untangling-epsilon 0 "must be a positive number, got 0" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused smooth --untangling-epsilon nan "must be a finite number" -i "$CUBE" --model "$MODEL" -o out.mesh
  refused reassign --radius-edge-bound nan "must be a finite number" -i "$CUBE" --from "$MODEL" --to "$MODEL" -o out.mesh
  refused quality --size inf "must be a finite number" -i "$CUBE" --json out.json
  refused vtcopy --mesh-size nan "must be a finite number" --from "$MODEL" --to "$MODEL" -o out.json
  refused coarsen --threads 0 "must be a positive number" -i "$CUBE" --size 1 -o out.mesh
}
