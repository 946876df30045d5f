#!/usr/bin/env bats
# reassign end to end on the example models: identity (a mesh onto its own
# model moves nothing), the bracket change (valid copy, connectivity and
# refs kept, boundary nodes on the new geometry), report schema, determinism,
# the reusable background mesh, lineage, exit 1 for inverted copies, and bad
# input (exit 3, one line, nothing written).

bats_require_minimum_version 1.5.0

setup_file() {
  # Incremental: instant when the examples are already built.
  make -s -C "$BATS_TEST_DIRNAME/../../examples" bracket lshape booster tube > "$BATS_FILE_TMPDIR/make.log" 2>&1 \
    || { cat "$BATS_FILE_TMPDIR/make.log" >&3; return 1; }
}

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  EX="$BATS_TEST_DIRNAME/../../examples"
  BR="$EX/bracket/out"
  SCHEMA="$BATS_TEST_DIRNAME/../../schemas/reassign-report.schema.json"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
  PY=/usr/bin/python3
}

json_value() {
  "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# same_connectivity A B: same cells, cell refs and point refs (meshio).
same_connectivity() {
  "$PY" - "$1" "$2" <<'PYEOF'
import sys, meshio, numpy as np
a, b = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
assert len(a.points) == len(b.points)
assert [c.type for c in a.cells] == [c.type for c in b.cells]
for ca, cb in zip(a.cells, b.cells):
    assert np.array_equal(ca.data, cb.data), ca.type
for ra, rb in zip(a.cell_data["medit:ref"], b.cell_data["medit:ref"]):
    assert np.array_equal(ra, rb)
assert np.array_equal(a.point_data["medit:ref"], b.point_data["medit:ref"])
PYEOF
}

@test "bracket onto its own model moves no node by more than 1e-12 of the model size" {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-old.msh" \
    -o "$OUT/id.mesh" --json "$OUT/id.json"
  [ "$(json_value "$OUT/id.json" 'r["displacement"]["max_relative"] <= 1e-12')" = True ]
  [ "$(json_value "$OUT/id.json" 'r["validity"]["inverted"]')" = 0 ]
  same_connectivity "$BR/mesh-old.mesh" "$OUT/id.mesh"
}

@test "bracket onto the changed model: valid, same connectivity and refs, boundary nodes on the new geometry" {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/new.mesh" --json "$OUT/new.json"
  [ "$(json_value "$OUT/new.json" 'r["status"]')" = ok ]
  [ "$(json_value "$OUT/new.json" 'r["validity"]["inverted"]')" = 0 ]
  [ "$(json_value "$OUT/new.json" 'r["nodes"]["by_entity_dimension"]["vertices"]')" = 20 ]
  same_connectivity "$BR/mesh-old.mesh" "$OUT/new.mesh"
  # Every node of a boundary triangle as close to the new geometry mesh's
  # triangles as the old mesh's nodes are to the old one's: the geometry
  # mesh is a chordal approximation of the CAD the analysis mesh was made
  # on, and that chord error is the geometry's tolerance.
  run -0 "$PY" - "$BR/mesh-old.mesh" "$BR/model-old.msh" "$OUT/new.mesh" "$BR/model-new.msh" "$EX/tools" <<'PYEOF'
import sys, meshio, numpy as np, vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
sys.path.insert(0, sys.argv[5])
import msh41

def worst_distance(mesh_path, model_path):
    m, g = meshio.read(mesh_path), msh41.read(model_path)
    tags = sorted(g.nodes)
    index = {t: i for i, t in enumerate(tags)}
    gpoints = np.array([g.nodes[t] for t in tags], dtype=float)
    tris = np.array([[index[t] for t in e] for dim, _, _, elems in g.blocks if dim == 2 for e in elems if len(e) == 3])
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints(); pts.SetData(numpy_to_vtk(gpoints, deep=True)); poly.SetPoints(pts)
    cells = vtk.vtkCellArray()
    conn = np.hstack([np.full((len(tris), 1), 3), tris]).astype(np.int64).ravel()
    cells.SetCells(len(tris), numpy_to_vtkIdTypeArray(conn, deep=True)); poly.SetPolys(cells)
    loc = vtk.vtkCellLocator(); loc.SetDataSet(poly); loc.BuildLocator()
    nodes = np.unique(np.vstack([c.data for c in m.cells if c.type == "triangle"]))
    worst = 0.0
    for n in nodes:
        cp = [0.0, 0.0, 0.0]; cid = vtk.reference(0); sub = vtk.reference(0); d2 = vtk.reference(0.0)
        loc.FindClosestPoint(m.points[n].tolist(), cp, cid, sub, d2)
        worst = max(worst, float(d2) ** 0.5)
    return worst, np.linalg.norm(gpoints.max(0) - gpoints.min(0))

old, _ = worst_distance(sys.argv[1], sys.argv[2])
new, size = worst_distance(sys.argv[3], sys.argv[4])
print(old / size, new / size)
assert new <= 1.5 * old + 1e-12 * size, (old, new)
assert new <= 1e-3 * size, new
PYEOF
}

@test "an old mesh with (u, v), a revolve swept from 90 to 120 and 200 degrees: the planes' (u, v) would fold them, the faces go to the other methods, no tet inverts" {
  # bench/external's revolve at h 0.6: gmsh's (u, v) of a plane is x and
  # y, which a sweep does not change affinely; the cylinders' (u, v) are
  # angle and height, which it does.
  local geo="$BATS_TEST_DIRNAME/../../bench/external/revolve/revolve.geo"
  cd "$OUT"
  for a in 90 120 200; do
    run -0 gmsh "$geo" -nopopup -format msh41 -2 -setnumber angle "$a" -setnumber h 0.6 -save_parametric -o "model-$a.msh"
  done
  run -0 gmsh "$geo" -nopopup -format msh41 -3 -setnumber angle 90 -setnumber h 0.6 -save_parametric -o mesh-old.msh
  for a in 120 200; do
    run -0 "$PAM_BIN/reassign" -q -i mesh-old.msh --from model-90.msh --to "model-$a.msh" -o "copy-$a.meshb" \
      --json "r-$a.json"
    [ "$(json_value "r-$a.json" 'r["validity"]["inverted"], r["faces"]["uv"]')" = "(0, 4)" ]
    run -0 "$PAM_BIN/pam_check_invariants" "copy-$a.meshb" --reference mesh-old.msh --same-connectivity \
      --model "model-$a.msh"
  done
}

@test "the report validates against its schema and reruns are byte-identical" {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/a.mesh" --json "$OUT/a.json" --lineage "$OUT/a.lineage.json"
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/b.mesh" --json "$OUT/b.json" --lineage "$OUT/b.lineage.json"
  cmp "$OUT/a.mesh" "$OUT/b.mesh"
  cmp "$OUT/a.lineage.json" "$OUT/b.lineage.json"
  diff <(sed 's/"[ab]\.mesh"//; s/[ab]\.mesh//' "$OUT/a.json") <(sed 's/"[ab]\.mesh"//; s/[ab]\.mesh//' "$OUT/b.json")
  run -0 "$PY" "$BATS_TEST_DIRNAME/../tools/check_json_schema.py" "$SCHEMA" "$OUT/a.json"
}

@test "--background is built once, then reused with the same result" {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/first.mesh" --background "$OUT/bg.json" --json "$OUT/first.json"
  [ -s "$OUT/bg.json" ]
  [ "$(json_value "$OUT/first.json" 'r["background"]["reused"]')" = False ]
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/second.mesh" --background "$OUT/bg.json" --json "$OUT/second.json"
  [ "$(json_value "$OUT/second.json" 'r["background"]["reused"]')" = True ]
  cmp "$OUT/first.mesh" "$OUT/second.mesh"
  # A background of another mesh is refused.
  run -3 --separate-stderr "$PAM_BIN/reassign" -q -i "$EX/lshape/out/mesh-old.mesh" --from "$EX/lshape/out/model-old.msh" \
    --to "$EX/lshape/out/model-new.msh" --vt "$EX/lshape/lshape.vt.json" -o "$OUT/l.mesh" --background "$OUT/bg.json"
  [[ "$stderr" == *"reassign: error: bad background mesh '$OUT/bg.json'"*"another mesh"* ]]
  [ ! -e "$OUT/l.mesh" ]
}

@test "--old-figures is measured once, then read; the copy's report and --figures are the same either way" {
  # booster's fins widened: with the pipeline's reach most of the copy is
  # the old mesh's, whose figures the second run reads instead of measuring.
  BO="$EX/booster/out"
  args=(-q -i "$BO/mesh-old.mesh" --from "$BO/model-old.msh" --to "$BO/model-finw.msh" --reach 5
        --figure-metrics radius_edge,min_dihedral,scaled_jacobian,edge_ratio)
  run -0 "$PAM_BIN/reassign" "${args[@]}" -o "$OUT/plain.meshb" --json "$OUT/plain.json" --figures "$OUT/plain.figures"
  run -0 "$PAM_BIN/reassign" "${args[@]}" -o "$OUT/first.meshb" --json "$OUT/first.json" --figures "$OUT/first.figures" \
    --old-figures "$OUT/old.figures"
  [ -s "$OUT/old.figures" ]
  cp "$OUT/old.figures" "$OUT/old.figures.first"
  run -0 "$PAM_BIN/reassign" "${args[@]}" -o "$OUT/second.meshb" --json "$OUT/second.json" --figures "$OUT/second.figures" \
    --old-figures "$OUT/old.figures"
  cmp "$OUT/old.figures" "$OUT/old.figures.first"  # read, not written again
  for run_name in first second; do
    cmp "$OUT/plain.meshb" "$OUT/$run_name.meshb"
    cmp "$OUT/plain.figures" "$OUT/$run_name.figures"
    "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); a["output"]=b["output"]; sys.exit(a != b)' \
      "$OUT/plain.json" "$OUT/$run_name.json"
  done
  # The copy's figures are those quality measures on it.
  run -0 "$PAM_BIN/quality" -q -i "$OUT/plain.meshb" --metrics radius_edge,min_dihedral,scaled_jacobian,edge_ratio \
    --json "$OUT/q.json" --reuse-figures "$OUT/plain.figures"
  run -0 "$PAM_BIN/quality" -q -i "$OUT/plain.meshb" --metrics radius_edge,min_dihedral,scaled_jacobian,edge_ratio \
    --json "$OUT/q-measured.json"
  "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a.pop("figures")["measured"] == 0; sys.exit(a != b)' \
    "$OUT/q.json" "$OUT/q-measured.json"
  # Figures of another mesh are refused, and nothing is written.
  run -3 --separate-stderr "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/br.mesh" --old-figures "$OUT/old.figures"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "reassign: error: figures of another mesh '$OUT/old.figures': they were not measured on $BR/mesh-old.mesh" ]]
  [ ! -e "$OUT/br.mesh" ]
}

@test "--old-mesh-out writes the old mesh as read: what quality -o writes of it, and what meshio reads in the original" {
  # The pipeline's later stages read this copy instead of the old mesh's
  # text: a gmsh .msh with its entities and a MEDIT .mesh.
  BO="$EX/booster/out"
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.msh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/br.meshb" --old-mesh-out "$OUT/br-old.meshb"
  run -0 "$PAM_BIN/reassign" -q -i "$BO/mesh-old.mesh" --from "$BO/model-old.msh" --to "$BO/model-finw.msh" \
    -o "$OUT/bo.meshb" --old-mesh-out "$OUT/bo-old.meshb"
  run -0 "$PAM_BIN/quality" -q -i "$BR/mesh-old.msh" -o "$OUT/br-quality.meshb"
  run -0 "$PAM_BIN/quality" -q -i "$BO/mesh-old.mesh" -o "$OUT/bo-quality.meshb"
  cmp "$OUT/br-old.meshb" "$OUT/br-quality.meshb"
  cmp "$OUT/bo-old.meshb" "$OUT/bo-quality.meshb"
  # meshio: the same points to the bit and the same tets as the original.
  "$PY" - "$BO/mesh-old.mesh" "$OUT/bo-old.meshb" <<'PY'
import sys, meshio, numpy as np
a, b = (meshio.read(f) for f in sys.argv[1:])
assert np.array_equal(a.points, b.points)
ta, tb = (m.get_cells_type("tetra") for m in (a, b))
assert len(ta) > 0 and np.array_equal(ta, tb)
PY
  # An output format it cannot write: exit 3 before any work, nothing written.
  run -3 --separate-stderr "$PAM_BIN/reassign" -q -i "$BO/mesh-old.mesh" --from "$BO/model-old.msh" \
    --to "$BO/model-finw.msh" -o "$OUT/none.meshb" --old-mesh-out "$OUT/old.txt"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "reassign: error: unknown format '$OUT/old.txt': 'txt'"* ]]
  [ ! -e "$OUT/none.meshb" ] && [ ! -e "$OUT/old.txt" ]
}

@test "--lineage writes the displacement per node as JSON or as VTK point data" {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/n.mesh" --lineage "$OUT/lin.json"
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/n.mesh" --lineage "$OUT/lin.vtk"
  run -0 "$PY" - "$BR/mesh-old.mesh" "$OUT/n.mesh" "$OUT/lin.json" "$OUT/lin.vtk" <<'PYEOF'
import sys, json, meshio, numpy as np
old, new = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
lin = json.load(open(sys.argv[3]))
assert lin["schema"] == "pam.lineage/1" and lin["stages"] == ["reassign"]
# Same connectivity: every node and element is itself, kept or moved.
assert lin["node_source"] == list(range(len(old.points))) and lin["inserted"] == [] and lin["removed_nodes"] == []
assert lin["element_source"] == list(range(lin["input"]["elements"]))
d = np.array(lin["reassign"]["displacement"])
moved = np.array(lin["node_fate"]) == 1
assert (moved == np.any(d != 0, axis=1)).all()
assert np.allclose(old.points + d, new.points, atol=1e-12)
v = meshio.read(sys.argv[4])
assert np.allclose(v.point_data["reassign:displacement"], d, atol=1e-12)
assert len(lin["reassign"]["method"]) == len(old.points)
assert (v.point_data["lineage:source"] == np.arange(len(old.points))).all()
PYEOF
}

@test "lshape hex mesh with its mesh model (composite face and edges): valid copy" {
  L="$EX/lshape/out"
  run -0 "$PAM_BIN/reassign" -q -i "$L/mesh-old.mesh" --from "$L/model-old.msh" --to "$L/model-new.msh" \
    --vt "$EX/lshape/lshape.vt.json" -o "$OUT/l.mesh" --json "$OUT/l.json"
  [ "$(json_value "$OUT/l.json" 'r["validity"]["inverted"]')" = 0 ]
  same_connectivity "$L/mesh-old.mesh" "$OUT/l.mesh"
}

@test "booster: one thread or three give the same copy, report and lineage" {
  # Face nodes are placed from placed nodes only, each on its own, so the
  # thread count (--threads) cannot change them.
  B="$EX/booster/out"
  for t in 1 3; do
    run -0 "$PAM_BIN/reassign" -q -i "$B/mesh-old.mesh" --from "$B/model-old.msh" --to "$B/model-new.msh" \
      --threads "$t" -o "$OUT/t$t.meshb" --json "$OUT/t$t.json" --lineage "$OUT/t$t.lineage.json"
  done
  cmp "$OUT/t1.meshb" "$OUT/t3.meshb"
  cmp "$OUT/t1.lineage.json" "$OUT/t3.lineage.json"
  diff <(sed 's/t[13]\.meshb//' "$OUT/t1.json") <(sed 's/t[13]\.meshb//' "$OUT/t3.json")
  # With a reach, on a change of part of the model (the fins widened), the
  # nodes within it are placed on the threads before those beyond it.
  [ -f "$B/model-finw.msh" ]
  for t in 1 3; do
    run -0 "$PAM_BIN/reassign" -q -i "$B/mesh-old.mesh" --from "$B/model-old.msh" --to "$B/model-finw.msh" \
      --reach 20 --threads "$t" -o "$OUT/r$t.meshb" --json "$OUT/r$t.json"
  done
  cmp "$OUT/r1.meshb" "$OUT/r3.meshb"
  diff <(sed 's/r[13]\.meshb//' "$OUT/r1.json") <(sed 's/r[13]\.meshb//' "$OUT/r3.json")
  [ "$(json_value "$OUT/r1.json" 'r["reach"]["interior_nodes_beyond"] > 0')" = True ]
}

@test "booster with interior nodes kept: inverted elements give exit 1 and the mesh is still written" {
  B="$EX/booster/out"
  run -1 --separate-stderr "$PAM_BIN/reassign" -i "$B/mesh-old.mesh" --from "$B/model-old.msh" --to "$B/model-new.msh" \
    --interior keep -o "$OUT/k.mesh" --json "$OUT/k.json"
  [ -s "$OUT/k.mesh" ]
  [[ "$stderr" == *"smooth may untangle them"* ]]
  [ "$(json_value "$OUT/k.json" 'r["status"]')" = inverted_elements ]
  [ "$(json_value "$OUT/k.json" 'r["validity"]["inverted"] > 0')" = True ]
}

@test "bad input: a map naming a missing entity, a mesh on entities the model lacks, a model without them" {
  cat > "$OUT/bad.map.json" <<'JSON'
{"schema": "pam.map/1", "complete": true, "checks": {"passed": true},
 "old_to_new": {"vertices": {}, "edges": {}, "faces": {"999": 1}, "volumes": {}}, "mesh_model": null}
JSON
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" \
    --to "$BR/model-new.msh" --map "$OUT/bad.map.json" -o "$OUT/x.mesh"
  [[ "$stderr" == "reassign: error: bad entity map '$OUT/bad.map.json'"*"face 999"* ]]
  [ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ]
  [ ! -e "$OUT/x.mesh" ]

  # A number no double holds: bad input too (it was an internal error, exit 4).
  sed 's/"complete": true/"complete": true, "scale": 31e400/' "$OUT/bad.map.json" > "$OUT/overflow.map.json"
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" \
    --to "$BR/model-new.msh" --map "$OUT/overflow.map.json" -o "$OUT/x.mesh"
  [[ "$stderr" == "reassign: error: bad entity map '$OUT/overflow.map.json': not JSON (number overflow"* ]]
  [ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ]
  [ ! -e "$OUT/x.mesh" ]

  # A boundary triangle on face 77, which the bracket does not have.
  "$PY" - "$BR/mesh-old.mesh" "$OUT/bad.mesh" <<'PYEOF'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("Triangles")
f = lines[i + 2].split(); f[-1] = "77"; lines[i + 2] = " ".join(f)
open(sys.argv[2], "w").write("\n".join(lines))
PYEOF
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$OUT/bad.mesh" --from "$BR/model-old.msh" \
    --to "$BR/model-new.msh" -o "$OUT/x.mesh"
  [[ "$stderr" == "reassign: error: mesh classified on entities the model does not have '$OUT/bad.mesh'"*"face 77"* ]]
  [ ! -e "$OUT/x.mesh" ]

  # The new model lacks the bracket's entities (another example's model).
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" \
    --to "$EX/lshape/out/model-new.msh" -o "$OUT/x.mesh"
  [[ "$stderr" == "reassign: error: the new model does not fit the mesh"*"no geometry in the new model"* ]]
  [ ! -e "$OUT/x.mesh" ]
}

@test "an old mesh saved with Physical groups but without -save_all: exit 3, one line saying to save it with -save_all" {
  # gmsh keeps only the Physical Volume's tets: no boundary triangle says
  # which nodes lie on the model's faces.
  cat > "$OUT/box.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume("solid", 1) = {1};
GEO
  gmsh -2 "$OUT/box.geo" -clmax 0.2 -save_parametric -save_all -format msh41 -o "$OUT/model.msh" -v 0
  gmsh -3 "$OUT/box.geo" -clmax 0.4 -format msh41 -o "$OUT/tets-only.msh" -v 0
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$OUT/tets-only.msh" --from "$OUT/model.msh" --to "$OUT/model.msh" \
    -o "$OUT/copy.mesh"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "reassign: error: the old mesh does not name its boundary '$OUT/tets-only.msh': "*"no boundary triangle"*"Physical groups"*"-save_all"* ]] || { echo "$stderr"; return 1; }
  [ ! -e "$OUT/copy.mesh" ]
  gmsh -3 "$OUT/box.geo" -clmax 0.4 -save_all -format msh41 -o "$OUT/all.msh" -v 0
  run -0 "$PAM_BIN/reassign" -q -i "$OUT/all.msh" --from "$OUT/model.msh" --to "$OUT/model.msh" -o "$OUT/copy.mesh"
}

@test "a gmsh mesh classified on the design model, given a mesh model that composites, is refused with the conversion that fixes it" {
  T="$EX/tube/out"
  VT="$EX/tube/tube.vt.json"
  # tube's gmsh mesh names the design model's entities; its .vt.json takes
  # some of them into composites, so the refs must be the mesh model's.
  run -3 --separate-stderr "$PAM_BIN/reassign" -i "$T/mesh-old.msh" --from "$T/model-old.msh" \
    --to "$T/model-new.msh" --vt "$VT" -o "$OUT/x.meshb"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "reassign: error: mesh classified on entities the model does not have '$T/mesh-old.msh'"* ]]
  [[ "$stderr" == *"is a design-model entity that the mesh model takes into its "*"so the mesh looks classified on the design model"* ]]
  [[ "$stderr" == *"examples/tools/msh2medit.py MESH.msh --model MODEL.msh --vt VT.json -o MESH.mesh"* ]]
  [ ! -e "$OUT/x.meshb" ]
  # The conversion the message names gives a mesh reassign takes.
  run -0 "$PY" "$EX/tools/msh2medit.py" "$T/mesh-old.msh" --model "$T/model-old.msh" --vt "$VT" -o "$OUT/tube.mesh"
  run "$PAM_BIN/reassign" -q -i "$OUT/tube.mesh" --from "$T/model-old.msh" --to "$T/model-new.msh" --vt "$VT" \
    -o "$OUT/x.meshb"
  [ "$status" -le 1 ]
  [ -s "$OUT/x.meshb" ]
}
