#!/usr/bin/env bash
# Writes the fuzzers' seed corpus, tests/fuzz/corpus/NAME/, from the
# project's own test data and what pam's tools write from it (small files
# only: libFuzzer mutates small inputs fastest). Committed; run again when a
# format changes.   tests/fuzz/make_corpus.sh [BIN]   (BIN: build/bin)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$top/build/bin}
data=$top/tests/data
out=$top/tests/fuzz/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$out"
mkdir -p "$out"/{medit_ascii,medit_binary,vtk,msh,sol,vt_json,entity_map,lineage_json,background,pamodel,figures,density_targets}

meshes=("$data"/quality/*.mesh "$data/mixed_small.mesh")
for m in "${meshes[@]}"; do
  b=$(basename "$m" .mesh)
  cp "$m" "$out/medit_ascii/$b.mesh"
  "$bin/quality" -q -i "$m" -o "$out/medit_binary/$b.meshb"
  "$bin/quality" -q -i "$m" -o "$out/vtk/$b.vtk"
  "$bin/quality" -q -i "$m" --vtk-binary -o "$out/vtk/$b-binary.vtk"
done
cp "$data"/bad/medit-*.mesh "$out/medit_ascii/"
cp "$data"/bad/medit-*.meshb "$out/medit_binary/"
cp "$data"/bad/vtk-*.vtk "$out/vtk/"
cp "$data"/msh/tiny2d_*.msh "$data"/bad/msh-*.msh "$out/msh/"
# A 2.2 file with an element in two physical groups, as gmsh writes it.
cat > "$tmp/groups.geo" <<'GEO'
Point(1) = {0, 0, 0, 1}; Point(2) = {1, 0, 0, 1}; Point(3) = {1, 1, 0, 1}; Point(4) = {0, 1, 0, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface(10) = {1}; Physical Surface(11) = {1}; Physical Curve(20) = {1, 2}; Physical Point(30) = {1};
GEO
gmsh -2 -format msh22 "$tmp/groups.geo" -o "$out/msh/groups_v22.msh" > /dev/null

# Size maps: one size per node of the square and the cube, and what
# refine --size-field-out writes when refining to them.
for m in equilateral_triangle regular_tet; do
  n=$(awk '$1 == "Vertices" { getline; print $1; exit }' "$data/quality/$m.mesh")
  { printf 'MeshVersionFormatted 2\n\nDimension 3\n\nSolAtVertices\n%s\n1 1\n' "$n"
    for _ in $(seq "$n"); do echo 0.4; done
    printf '\nEnd\n'; } > "$out/sol/$m.sol"
  "$bin/refine" -q -i "$data/quality/$m.mesh" --size-field "$out/sol/$m.sol" -o "$tmp/$m.mesh" \
    --size-field-out "$out/sol/$m-refined.sol" --lineage "$out/lineage_json/$m-refine.json" || true  # exit 1 too
done
"$bin/refine" -q -i "$tmp/regular_tet.mesh" --size 0.3 -o "$tmp/again.mesh" --lineage "$tmp/again.json" || true  # exit 1: target not met, written
"$bin/compose-lineage" -q -i "$out/lineage_json/regular_tet-refine.json" -i "$tmp/again.json" \
  -o "$out/lineage_json/regular_tet-composed.json"

# Virtual topologies and entity maps: vtcopy on the plate test models.
"$bin/vtcopy" -q --suggest --from "$data/model/plate.msh" --mesh-size 1.2 -o "$out/vt_json/plate-suggested.vt.json"
# Composites and a split, as a user writes them.
printf '%s\n' '{"schema": "pam.vt/1", "mesh_size": 1, "entities": [{"dim": 2, "id": 100, "of": [1, 3], "note": "top"}, {"dim": 1, "id": 7, "split_of": 2}], "suppressed": [{"dim": 1, "id": 4, "why": "short", "size": 0.5}]}' \
  > "$out/vt_json/composite.vt.json"
"$bin/vtcopy" -q --from "$data/model/plate.msh" --vt "$out/vt_json/plate-suggested.vt.json" --to "$data/model/plate-wide.msh" \
  -o "$out/vt_json/plate-wide.vt.json" --map "$out/entity_map/plate-wide.map.json" || true
"$bin/vtcopy" -q --from "$data/model/plate.msh" --to "$data/model/plate-hole.msh" \
  -o "$tmp/hole.vt.json" --map "$out/entity_map/plate-hole.map.json" 2> /dev/null || true

# The figures of figures_fuzz's cube (its six tets and one triangle, in the
# same order), every metric and the gate's alone, and of another mesh.
cat > "$tmp/cube.mesh" <<'MESH'
MeshVersionFormatted 2
Dimension 3
Vertices
8
0 0 0 0
1 0 0 0
0 1 0 0
1 1 0 0
0 0 1 0
1 0 1 0
0 1 1 0
1 1 1 0
Triangles
1
1 2 4 2
Tetrahedra
6
1 2 4 8 1
1 4 3 8 1
1 3 7 8 1
1 7 5 8 1
1 5 6 8 1
1 6 2 8 1
End
MESH
"$bin/quality" -q -i "$tmp/cube.mesh" --figures-out "$out/figures/cube-all.figures"
"$bin/quality" -q -i "$tmp/cube.mesh" --metrics radius_edge,min_dihedral,scaled_jacobian,edge_ratio \
  --figures-out "$out/figures/cube-gate.figures"
"$bin/quality" -q -i "$data/quality/regular_tet.mesh" --figures-out "$out/figures/regular_tet.figures"
# The density targets of the same cube, and of another mesh.
"$bin/coarsen" -q --targets-out "$out/density_targets/cube.targets" -i "$tmp/cube.mesh"
"$bin/coarsen" -q --targets-out "$out/density_targets/regular_tet.targets" -i "$data/quality/regular_tet.mesh"

# A background over the harness's old mesh (a cube's corners and centre):
# six tets and the centre placed in one of them. The harness fits the
# fingerprint; the one here is a placeholder.
printf '%s\n' '{"schema":"pam.background/1","nodes":9,"fingerprint":"0000000000000000","tets":[[0,1,3,7],[0,3,2,7],[0,2,6,7],[0,6,4,7],[0,4,5,7],[0,5,1,7]],"placements":[[8,0,1,3,7,0.25,0.25,0.25,0.25]]}' \
  > "$out/background/cube.json"

# Compiled models of the small gmsh test models.
"$bin/compile-model" -q -i "$data/msh/tiny2d_ascii.msh" -o "$out/pamodel/tiny2d.pamodel"
"$bin/compile-model" -q -i "$data/msh/tiny_ascii.msh" -o "$out/pamodel/tiny.pamodel"

du -sh "$out"/* >&2
