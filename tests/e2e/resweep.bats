#!/usr/bin/env bats
# The partial re-sweep (paper §5.2.1, Figure 11) on the tube example: block
# 100 and tube 3, two sweepable parts; the tube's height from 2 to 5, 4 and
# 8. The pipeline re-sweeps the tube with a layer count that matches its new
# height (from the original's layer thickness) and keeps every hex of the
# block by id and position; the final gate passes with a min scaled Jacobian
# at least that of gmsh's fresh hex mesh of the new model made the example's
# way (measured here). hexsheet --resweep by hand: the layer count given,
# the report and its schema, the lineage, identical reruns, the default
# count with and without --old-mesh, and bad input.
bats_require_minimum_version 1.5.0

setup_file() {
  local ex
  ex="$BATS_TEST_DIRNAME/../../examples/tube"
  [ -f "$ex/out/model-new.msh" ] && [ -f "$ex/out/mesh-old.mesh" ] || make -s -C "$ex/.." tube >&2
  # The changed models (height 4 and 8) the way examples/example.mk makes them.
  for height in 4 8; do
    gmsh "$ex/tube.geo" -nopopup -format msh41 -2 -setnumber tube_height $height -setnumber h 0.25 \
      -save_parametric -o "$BATS_FILE_TMPDIR/model-$height.msh" > "$BATS_FILE_TMPDIR/model-$height.log" 2>&1
  done
}

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  EX="$TOP/examples/tube/out"
  VT="$TOP/examples/tube/tube.vt.json"
  cd "$BATS_TEST_TMPDIR"
}

# 3 times the original mesh's own distance off its model (gmsh's nodes on
# the circles are up to 3.8e-3 off OpenCASCADE's), as pipeline.bats does.
geometry_tol() {
  "$BIN/pam_check_invariants" "$EX/mesh-old.mesh" --model "$EX/model-old.msh" --vt "$VT" --json - 2>/dev/null |
    "$PY" -c 'import json,sys; r=json.load(sys.stdin); print(max(3 * next(c["value"] for c in r["checks"] if c["check"] == "nodes-on-model"), 1e-6))'
}

json_value() { "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

model_of() { if [ "$1" = 5 ]; then echo "$EX/model-new.msh"; else echo "$BATS_FILE_TMPDIR/model-$1.msh"; fi; }

# The hexes of volume 100 in OLD each found in NEW (through the lineage's
# element_source when given) with the same nodes at the same coordinates.
same_block() {
  "$PY" - "$@" <<'PY'
import json, sys
import meshio
def hexes(path):
    m = meshio.read(path)
    offset = 0
    for block, refs in zip(m.cells, m.cell_data["medit:ref"]):
        if block.type == "hexahedron":
            return m.points, block.data, refs, offset
        offset += len(block.data)
old_p, old_h, old_r, old_off = hexes(sys.argv[1])
new_p, new_h, new_r, new_off = hexes(sys.argv[2])
block = [k for k in range(len(old_h)) if old_r[k] == 100]
assert len(block) == 720, len(block)
if len(sys.argv) > 3:  # by id: the lineage's element source
    source = json.load(open(sys.argv[3]))["element_source"]
    at = {source[new_off + i]: i for i in range(len(new_h)) if source[new_off + i] >= 0}
    pairs = [(k, at[old_off + k]) for k in block]
else:  # by position alone
    where = {tuple(map(tuple, new_p[new_h[i]])): i for i in range(len(new_h))}
    pairs = [(k, where[tuple(map(tuple, old_p[old_h[k]]))]) for k in block]
for k, i in pairs:
    assert new_r[i] == 100, (k, i)
    assert (old_p[old_h[k]] == new_p[new_h[i]]).all(), (k, i, old_p[old_h[k]], new_p[new_h[i]])
assert sum(1 for r in new_r if r == 100) == 720
PY
}

@test "tube (Figure 11), height 2 -> 5, 4 and 8: the pipeline re-sweeps the tube, keeps every block hex by id and position, passes the final gate, min SJ at least gmsh's fresh mesh" {
  for height in 5 4 8; do
    out="$BATS_TEST_TMPDIR/tube-$height"
    run --separate-stderr env BIN="$BIN" "$TOP/scripts/adapt" --mesh "$EX/mesh-old.mesh" --from "$EX/model-old.msh" \
      --to "$(model_of $height)" --vt "$VT" -o "$out"
    [ "$status" -eq 0 ]
    [ "$(cat "$out/gate.status")" = 1 ]  # the copy's stretched tube fails the first gate
    [ "$(json_value "$out/final-gate.json" 'r["status"]')" = ok ]
    run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/hexsheet-report.schema.json" "$out/hexsheet.json"
    # The tube re-swept with one layer per unit of height (the original's
    # thickness), the block left alone, no sheet edited.
    [ "$(json_value "$out/hexsheet.json" '[(x["volume"], x["tried"], x["applied"], x.get("layers_before"), x.get("layers_after")) for x in r["resweeps"]]')" = "[(3, True, True, 2, $height), (100, False, False, 3, 3)]" ]
    [ "$(json_value "$out/hexsheet.json" 'r["operations"], r["hexahedra_kept"], r["after"]["hexahedra"]')" = "([], 720, $((720 + 32 * height)))" ]
    [ "$(json_value "$out/hexsheet.json" '[(p["volume"], p["sweep"], p["source_faces"], p["target_faces"], p["linking_faces"]) for p in r["parts"]]')" = "[(3, True, [5], [12], [11]), (100, True, [101], [5, 10], [6, 7, 8, 9])]" ]
    same_block "$EX/mesh-old.mesh" "$out/final.mesh" "$out/lineage.json"
    run -0 "$PY" "$TOP/tests/tools/check_lineage.py" "$out" "$EX/mesh-old.mesh" reassign smooth hexsheet
    run -0 "$BIN/pam_check_invariants" "$out/sheeted.meshb" --reference "$out/smoothed.meshb" \
      --lineage "$out/hexsheet-lineage.json" --model "$(model_of $height)" --vt "$out/new.vt.json" \
      --geometry-tol "$(geometry_tol)"
    # gmsh's fresh hex mesh of the new model, the example's way.
    gmsh "$TOP/examples/tube/tube.geo" -nopopup -format msh41 -3 -setnumber tube_height $height -setnumber h 1 \
      -setnumber analysis 1 -o "$out/fresh.msh" > "$out/fresh.log" 2>&1
    (cd "$TOP/examples/tube" && "$PY" ../tools/msh2medit.py "$out/fresh.msh" --model "$(model_of $height)" \
      --vt tube.vt.json -o "$out/fresh.mesh")
    run -0 "$BIN/quality" -q -i "$out/fresh.mesh" --json "$out/fresh-quality.json"
    run -0 "$BIN/quality" -q -i "$out/final.mesh" --json "$out/final-quality.json"
    fresh=$(json_value "$out/fresh-quality.json" 'r["metrics"]["hexahedra"]["scaled_jacobian"]["min"]')
    ours=$(json_value "$out/final-quality.json" 'r["metrics"]["hexahedra"]["scaled_jacobian"]["min"]')
    "$PY" -c "import sys; assert $ours >= $fresh, ($ours, $fresh)"
  done
}

@test "hexsheet --resweep 3:7 on the copy: seven layers, the block unchanged, the report and lineage valid; an unknown volume is bad input" {
  out="$BATS_TEST_TMPDIR/adapt"
  run --separate-stderr env BIN="$BIN" "$TOP/scripts/adapt" --mesh "$EX/mesh-old.mesh" --from "$EX/model-old.msh" \
    --to "$EX/model-new.msh" --vt "$VT" -o "$out"
  [ "$status" -eq 0 ]
  run -0 --separate-stderr "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3:7 -o r.mesh --json r.json --lineage l.json
  [[ "$stderr" == *"volume 3 re-swept: 2 -> 7 layers"* ]]
  # A second run gives the same bytes.
  run -0 "$BIN/hexsheet" -q -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3:7 -o r2.mesh --lineage l2.json
  cmp r.mesh r2.mesh
  cmp l.json l2.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/hexsheet-report.schema.json" r.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/lineage.schema.json" l.json
  [ "$(json_value r.json '[(x["criterion"], x["applied"], x["layers_after"], x["hexahedra_removed"], x["hexahedra_added"]) for x in r["resweeps"]]')" = "[('requested', True, 7, 64, 224)]" ]
  # The copy's block is the original's (the block did not change), so every
  # block hex is found by position in the re-swept mesh.
  same_block "$EX/mesh-old.mesh" r.mesh
  run -0 "$BIN/pam_check_invariants" r.mesh --reference "$out/copied.meshb" --lineage l.json \
    --model "$EX/model-new.msh" --vt "$out/new.vt.json" --geometry-tol "$(geometry_tol)"
  # The new nodes' sources: each inserted node a mix of old column nodes.
  [ "$(json_value l.json 'r["counts"]["nodes"]["inserted"], r["counts"]["nodes"]["deleted"]')" = "(246, 41)" ]
  # Without a layer count: the new length over the old layer thickness
  # (--old-mesh), else over the source face's mean edge length.
  run -0 "$BIN/hexsheet" -q -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3 --old-mesh "$EX/mesh-old.mesh" -o r5.mesh --json r5.json
  [ "$(json_value r5.json 'r["resweeps"][0]["layers_after"], r["resweeps"][0]["layer_thickness"]')" = "(5, 1.0)" ]
  run -0 "$BIN/hexsheet" -q -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3 -o r8.mesh --json r8.json
  [ "$(json_value r8.json 'r["resweeps"][0]["layers_after"], round(r["resweeps"][0]["layer_thickness"], 3)')" = "(8, 0.621)" ]
  run -3 --separate-stderr "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 7 -o bad.mesh
  [[ "$stderr" == "hexsheet: error: cannot re-sweep volume 7 of '$out/copied.meshb'"*"no hexahedron has that ref (the mesh's volumes: 3, 100)"* ]]
  [ ! -e bad.mesh ]
  # An old mesh that is not the input's original, or an unsmoothed one.
  run -3 --separate-stderr "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3 --old-mesh "$TOP/examples/lshape/out/mesh-old.mesh" -o bad.mesh
  [[ "$stderr" == "hexsheet: error: cannot take the old layer thickness from"*"give the mesh the input was copied from" ]]
  run -3 --separate-stderr "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --vt "$out/new.vt.json" \
    --resweep 3 --unsmoothed "$TOP/examples/lshape/out/mesh-old.mesh" -o bad.mesh
  [[ "$stderr" == "hexsheet: error: cannot take the unsmoothed positions from"* ]]
  [ ! -e bad.mesh ]
  run -2 "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --resweep 3:0 -o bad.mesh
  run -2 "$BIN/hexsheet" -i "$out/copied.meshb" --model "$out/new.pamodel" --resweep 3 --split 1 -o bad.mesh
}
