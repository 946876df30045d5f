#!/usr/bin/env bats
# transfer (docs/transfer.md): fields of the old mesh carried onto final.mesh
# through the pipeline's OUT/lineage.json, and with --probe. Linear fields
# (a scalar, a vector, a symmetric tensor) written on booster's old mesh by
# tests/tools/linear_field.py and checked there, independently of
# lib/transfer: through the lineage each node of final.mesh has the fields
# at its old material point (its old node, or its mix of old nodes); with
# --probe at its own position; both to 1e-12 relative. The pipeline runs
# twice: booster stretched 1.5x (reassign, smoothing, refine) and shrunk
# to 0.5 along its axis (coarsen too); the tube (hexes) for the
# conservative remap of hex cells. Needs `make -C examples booster tube`.

bats_require_minimum_version 1.5.0

setup_file() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  local top ex set
  top=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  ex="$top/examples/booster/out"
  for set in new z05; do
    [ -f "$ex/model-$set.msh" ] || { echo "missing $ex/model-$set.msh: run make -C examples booster" >&2; return 1; }
    env BIN="$PAM_BIN" "$top/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
      --to "$ex/model-$set.msh" -o "$BATS_FILE_TMPDIR/$set" > "$BATS_FILE_TMPDIR/$set.log" 2>&1 ||
      { cat "$BATS_FILE_TMPDIR/$set.log" >&2; return 1; }
  done
  /usr/bin/python3 "$top/tests/tools/linear_field.py" write "$ex/mesh-old.mesh" "$BATS_FILE_TMPDIR/old.vtk" \
    "$BATS_FILE_TMPDIR/old.sol" 2> /dev/null
}

setup() {
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  OLD="$TOP/examples/booster/out/mesh-old.mesh"
  RUNS="$BATS_FILE_TMPDIR"
  OUT="$BATS_TEST_TMPDIR"
  PY=/usr/bin/python3
  FIELD="$TOP/tests/tools/linear_field.py"
}

valid() { run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/transfer-report.schema.json" "$1"; }
json_value() { "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# exact SET: through SET's lineage, as VTK and as .sol, and with --probe.
exact() {
  local set=$1 run="$RUNS/$1"
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --lineage "$run/lineage.json" --to "$run/final.mesh" \
    -o "$OUT/$set.vtk" --json "$OUT/$set.json" --timing
  valid "$OUT/$set.json"
  run -0 "$PY" "$FIELD" check "$OLD" "$OUT/$set.vtk" --lineage "$run/lineage.json"
  echo "$output"
  run -0 "$PAM_BIN/transfer" -q -i "$OLD" --sol "$RUNS/old.sol" --lineage "$run/lineage.json" --to "$run/final.mesh" \
    -o "$OUT/$set.sol"
  run -0 "$PY" "$FIELD" check "$OLD" "$OUT/$set.sol" --lineage "$run/lineage.json"
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --probe --to "$run/final.mesh" -o "$OUT/$set-probe.vtk" \
    --json "$OUT/$set-probe.json"
  valid "$OUT/$set-probe.json"
  run -0 "$PY" "$FIELD" check "$OLD" "$OUT/$set-probe.vtk" --probe "$run/final.mesh"
  echo "$output"
}

@test "booster stretched 1.5x (reassign, refine, smoothing): linear fields exact at every node of final.mesh, through the lineage and with --probe" {
  run -0 json_value "$RUNS/new/lineage.json" 'r["stages"]'
  [[ "$output" == *refine* && "$output" == *smooth* && "$output" == *reassign* ]]
  [ "$(json_value "$RUNS/new/lineage.json" 'r["counts"]["nodes"]["inserted"]')" -gt 0 ]
  exact new
  [ "$(json_value "$OUT/new.json" 'r["nodes"]["interpolated"]')" -eq "$(json_value "$RUNS/new/lineage.json" 'r["counts"]["nodes"]["inserted"]')" ]
  # The stretched model's nodes lie outside the old mesh: the probe extrapolates them.
  [ "$(json_value "$OUT/new-probe.json" 'r["nodes"]["probed_extrapolated"]')" -gt 0 ]
}

@test "booster shrunk to 0.5 (coarsen ran): linear fields exact at every node of final.mesh, through the lineage and with --probe" {
  run -0 json_value "$RUNS/z05/lineage.json" 'r["stages"]'
  [[ "$output" == *coarsen* ]]
  [ "$(json_value "$RUNS/z05/lineage.json" 'r["counts"]["nodes"]["merged"]')" -gt 0 ]
  exact z05
  [ "$(json_value "$OUT/z05.json" 'r["nodes"]["old_nodes_merged"]')" -eq "$(json_value "$RUNS/z05/lineage.json" 'r["counts"]["nodes"]["merged"]')" ]
  # --merged average is not exact for a linear field (a node takes its merged neighbours' mean), and says so.
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --lineage "$RUNS/z05/lineage.json" --to "$RUNS/z05/final.mesh" \
    --merged average --fields u -o "$OUT/avg.vtk" --json "$OUT/avg.json"
  [ "$(json_value "$OUT/avg.json" 'r["nodes"]["averaged"]')" -gt 0 ]
}

@test "cell fields: a kept element keeps its value, the others inherit; the report's integrals per region" {
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --lineage "$RUNS/new/lineage.json" --to "$RUNS/new/final.mesh" \
    --fields c,u -o "$OUT/c.vtk" --json "$OUT/c.json"
  valid "$OUT/c.json"
  run -0 "$PY" - "$RUNS/old.vtk" "$OUT/c.vtk" "$RUNS/new/lineage.json" "$OUT/c.json" <<'PY'
import json, sys
import meshio, numpy as np
old, new = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
lineage, report = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
# pam's VTK writes the corners as VTK_VERTEX cells after the elements: not elements of the lineage
cells = lambda m: np.concatenate([c for b, c in zip(m.cells, m.cell_data["c"]) if b.type != "vertex"])
c_old, c_new = cells(old), cells(new)
source = np.asarray(lineage["element_source"])
kept = source >= 0
assert (c_new[kept] == c_old[source[kept]]).all()
# an inherited value is some old element's value
assert np.isin(c_new[~kept], c_old).all()
assert report["elements"] == {"total": len(source), "kept": int(kept.sum()), "inherited": int((~kept).sum()), "remapped": 0}
assert report["cavities"] is None
names = [f["name"] for f in report["fields"]]
assert names == ["u", "c"], names
for f in report["fields"]:
    assert f["regions"] and all(r["before"] is not None and r["after"] is not None for r in f["regions"])
PY
}

@test "--cells conservative: a cell field's integral over every region (recomputed here) and every cavity preserved to 1e-12, stretched and shrunk" {
  for set in new z05; do
    run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --lineage "$RUNS/$set/lineage.json" --to "$RUNS/$set/final.mesh" \
      --fields c --cells conservative -o "$OUT/$set-cons.vtk" --json "$OUT/$set-cons.json"
    valid "$OUT/$set-cons.json"
    run -0 "$PY" - "$OLD" "$RUNS/old.vtk" "$OUT/$set-cons.vtk" "$RUNS/$set/lineage.json" "$OUT/$set-cons.json" <<'PY'
import json, sys
import meshio, numpy as np
old_mesh, old, new = meshio.read(sys.argv[1]), meshio.read(sys.argv[2]), meshio.read(sys.argv[3])
lineage, report = json.load(open(sys.argv[4])), json.load(open(sys.argv[5]))
# material points: a kept or moved node at its old node, an inserted one at its mix
inserted = {n["node"]: n for n in lineage["inserted"]}
mat = np.array([old.points[s] if s >= 0 else np.asarray(inserted[n]["weights"]) @ old.points[inserted[n]["from"]]
                for n, s in enumerate(lineage["node_source"])])
def integrals(points, mesh):
    out = {}
    for b, c, r in zip(mesh.cells, mesh.cell_data["c"], mesh.cell_data["medit:ref"]):
        if b.type != "tetra":
            continue
        c, r = np.asarray(c, dtype=float).reshape(-1), np.asarray(r).reshape(-1)
        p = points[b.data]
        vol = np.abs(np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))) / 6
        for ref in np.unique(r):
            out[int(ref)] = float((vol * c)[r == ref].sum())
    return out
before, after = integrals(old.points, old), integrals(mat, new)
assert before.keys() == after.keys() and before, (before, after)
for ref in before:
    assert abs(after[ref] - before[ref]) <= 1e-12 * abs(before[ref]), (ref, before[ref], after[ref])
assert report["cavities"]["count"] > 0 and report["cavities"]["without_old_cells"] == 0
assert report["cavities"]["old_cells_without_cavity"] == 0
assert report["fields"][0]["remap"]["largest_cavity_error"] <= 1e-12, report["fields"][0]["remap"]
assert report["elements"]["remapped"] > 0
print(before, after, report["fields"][0]["remap"])
PY
    echo "$output"
  done
}

@test "hexes: tube made taller (hexsheet re-swept the tube): linear point fields exact at every node (the re-swept ones interpolated along their columns), --cells conservative keeps each region's integral (recomputed here) to 1e-12" {
  local ex="$TOP/examples/tube/out"
  [ -f "$ex/model-new.msh" ] || { echo "missing $ex/model-new.msh: run make -C examples tube" >&2; return 1; }
  run -0 env BIN="$PAM_BIN" "$TOP/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" --vt "$TOP/examples/tube/tube.vt.json" -o "$OUT/tube"
  "$PY" "$FIELD" write "$ex/mesh-old.mesh" "$OUT/tube-old.vtk" "$OUT/tube-old.sol" 2> /dev/null
  run -0 "$PAM_BIN/transfer" -q -i "$OUT/tube-old.vtk" --lineage "$OUT/tube/lineage.json" --to "$OUT/tube/final.mesh" \
    --fields u,g,m,c --cells conservative -o "$OUT/tube-cons.vtk" --json "$OUT/tube-cons.json"
  valid "$OUT/tube-cons.json"
  [ "$(json_value "$OUT/tube/hexsheet.json" 'any(x["applied"] for x in r["resweeps"])')" = True ]
  [ "$(json_value "$OUT/tube-cons.json" 'r["nodes"]["interpolated"] > 0')" = True ]
  run -0 "$PY" "$FIELD" check "$ex/mesh-old.mesh" "$OUT/tube-cons.vtk" --lineage "$OUT/tube/lineage.json"
  run -0 "$PY" - "$OUT/tube-old.vtk" "$OUT/tube-cons.vtk" "$OUT/tube/lineage.json" "$OUT/tube-cons.json" <<'PY'
import json, sys
import meshio, numpy as np
old, new = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
lineage, report = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
inserted = {n["node"]: n for n in lineage["inserted"]}
mat = np.array([old.points[s] if s >= 0 else np.asarray(inserted[n]["weights"]) @ old.points[inserted[n]["from"]]
                for n, s in enumerate(lineage["node_source"])])
# A hex measured by its six tets around the diagonal 0-6 (docs/transfer.md).
SPLIT = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]
def integrals(points, mesh):
    out = {}
    for b, c, r in zip(mesh.cells, mesh.cell_data["c"], mesh.cell_data["medit:ref"]):
        if b.type != "hexahedron":
            continue
        c, r = np.asarray(c, dtype=float).reshape(-1), np.asarray(r).reshape(-1)
        vol = np.zeros(len(b.data))
        for t in SPLIT:
            p = points[b.data[:, list(t)]]
            vol += np.abs(np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))) / 6
        for ref in np.unique(r):
            out[int(ref)] = float((vol * c)[r == ref].sum())
    return out
before, after = integrals(old.points, old), integrals(mat, new)
assert before.keys() == after.keys() and len(before) == 2, (before, after)
for ref in before:
    assert abs(after[ref] - before[ref]) <= 1e-12 * abs(before[ref]), (ref, before[ref], after[ref])
cav = report["cavities"]
assert cav["cell_type"] == "hexahedron" and cav["count"] > 0, cav
assert cav["without_old_cells"] == 0 and cav["old_cells_without_cavity"] == 0, cav
remap = [f for f in report["fields"] if f["name"] == "c"][0]["remap"]
assert remap["largest_cavity_error"] <= 1e-12, remap
assert report["elements"]["remapped"] > 0
print(before, after, cav, remap)
PY
  echo "$output"
}

@test "--probe gives the same bytes for any thread count" {
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --probe --to "$RUNS/z05/final.mesh" -o "$OUT/one.vtk" --threads 1
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --probe --to "$RUNS/z05/final.mesh" -o "$OUT/two.vtk" --threads 2
  cmp "$OUT/one.vtk" "$OUT/two.vtk"
}

# refused WHAT ARGS...: exit 3, one line naming WHAT, nothing written.
refused() {
  local what=$1
  shift
  run --separate-stderr "$PAM_BIN/transfer" "$@" -o "$OUT/out.vtk" --json "$OUT/out.json"
  [ "$status" -eq 3 ]
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "transfer: error: "*"$what"* ]]
  [ ! -e "$OUT/out.vtk" ] && [ ! -e "$OUT/out.json" ]
}

@test "bad input: a lineage of other meshes (counts, ids), a field of the wrong length: exit 3, one line, nothing written" {
  # The stretched run's lineage with the shrunk run's final mesh: counts.
  refused "lineage.json" -i "$RUNS/old.vtk" --lineage "$RUNS/new/lineage.json" --to "$RUNS/z05/final.mesh"
  [[ "$stderr" == *"7951 nodes"* ]]
  # The same counts, two nodes' sources swapped: ids.
  "$PY" - "$RUNS/new/lineage.json" "$OUT/swapped.json" <<'PY'
import json, sys
l = json.load(open(sys.argv[1]))
s = l["node_source"]
s[0], s[1] = s[1], s[0]
json.dump(l, open(sys.argv[2], "w"))
PY
  refused "swapped.json" -i "$RUNS/old.vtk" --lineage "$OUT/swapped.json" --to "$RUNS/new/final.mesh"
  [[ "$stderr" == *"kept from input element"* ]]
  # A lineage whose input is another mesh (the stretched run's final mesh as the old one).
  run -0 "$PAM_BIN/transfer" -q -i "$RUNS/old.vtk" --probe --fields u --to "$RUNS/new/final.mesh" -o "$OUT/on-final.vtk"
  refused "lineage.json" -i "$OUT/on-final.vtk" --lineage "$RUNS/new/lineage.json" --to "$RUNS/new/final.mesh"
  [[ "$stderr" == *"starts from 7927 nodes"* ]]
  # A .sol of the wrong length, named at its count's line.
  head -c 2000 "$RUNS/old.sol" | sed 's/^7927$/7926/' > "$OUT/short.sol"
  refused "short.sol':6" -i "$OLD" --sol "$OUT/short.sol" --lineage "$RUNS/new/lineage.json" --to "$RUNS/new/final.mesh"
  # A field that is not there.
  refused "no field 'nope'" -i "$RUNS/old.vtk" --fields nope --lineage "$RUNS/new/lineage.json" --to "$RUNS/new/final.mesh"
}

@test "usage: no lineage and no --probe, both, or an output that holds no fields: exit 2" {
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --to "$RUNS/new/final.mesh" -o "$OUT/x.vtk"
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --probe --lineage "$RUNS/new/lineage.json" --to "$RUNS/new/final.mesh" -o "$OUT/x.vtk"
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --probe --to "$RUNS/new/final.mesh" -o "$OUT/x.mesh"
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --probe --fields c --to "$RUNS/new/final.mesh" -o "$OUT/x.sol"
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --probe --cells conservative --to "$RUNS/new/final.mesh" -o "$OUT/x.vtk"
  run -2 "$PAM_BIN/transfer" -i "$RUNS/old.vtk" --probe --cells average --to "$RUNS/new/final.mesh" -o "$OUT/x.vtk"
  [ ! -e "$OUT/x.vtk" ] && [ ! -e "$OUT/x.sol" ]
}
