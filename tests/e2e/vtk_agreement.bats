#!/usr/bin/env bats
# Our metrics agree with VTK's vtkMeshQuality (python3-vtk9, Verdict inside)
# on perturbed grids with thousands of elements of each type, for every metric
# whose definition agrees; the others (radius_edge, max_dihedral, and the
# three where VTK 9.1 differs, see docs/metrics.md) are checked against an
# independent computation through VTK's cell classes.

bats_require_minimum_version 1.5.0

setup_file() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  export MESHES="$BATS_FILE_TMPDIR/meshes"
  mkdir -p "$MESHES"
  /usr/bin/python3 "$BATS_TEST_DIRNAME/../tools/make_random_meshes.py" "$MESHES" 12
}

agrees() {
  local name="$1" min_cells="$2"
  run -0 "$PAM_BIN/quality" -q -i "$MESHES/$name.vtk" -o "$MESHES/$name.out.vtk"
  run /usr/bin/python3 "$BATS_TEST_DIRNAME/../tools/vtk_quality_compare.py" "$MESHES/$name.out.vtk" --tol 1e-9
  echo "$output"
  [ "$status" -eq 0 ]
  # Enough elements were compared.
  local cells
  cells=$(echo "$output" | awk '/max rel diff/ && /cells/ {print $4; exit}')
  [ "$cells" -ge "$min_cells" ]
}

@test "tetrahedra agree with vtkMeshQuality" { agrees tets 10000; }
@test "planar triangles agree with vtkMeshQuality" { agrees tris 4000; }
@test "surface triangles agree with vtkMeshQuality" { agrees surface_tris 2000; }
@test "planar quadrilaterals agree with vtkMeshQuality" { agrees quads 2000; }
@test "surface quadrilaterals agree with vtkMeshQuality" { agrees surface_quads 1000; }
@test "hexahedra agree with vtkMeshQuality" { agrees hexes 1500; }

@test "binary VTK output carries the same arrays" {
  run -0 "$PAM_BIN/quality" -q -i "$MESHES/hexes.vtk" -o "$MESHES/hexes.bin.vtk" --vtk-binary
  grep -q "^BINARY" "$MESHES/hexes.bin.vtk"
  run /usr/bin/python3 "$BATS_TEST_DIRNAME/../tools/vtk_quality_compare.py" "$MESHES/hexes.bin.vtk"
  echo "$output"
  [ "$status" -eq 0 ]
}

@test "the comparison fails on a metric that disagrees" {
  run -0 "$PAM_BIN/quality" -q -i "$MESHES/quads.vtk" -o "$MESHES/q.vtk"
  # Scale one of our arrays: the checker must notice.
  /usr/bin/python3 - "$MESHES/q.vtk" "$MESHES/q-bad.vtk" <<'PY'
import sys, vtk
r = vtk.vtkUnstructuredGridReader(); r.SetFileName(sys.argv[1]); r.ReadAllFieldsOn(); r.ReadAllScalarsOn(); r.Update()
g = r.GetOutput(); a = g.GetCellData().GetArray("quality:skew")
for i in range(a.GetNumberOfTuples()):
    a.SetValue(i, a.GetValue(i) * 1.001)
w = vtk.vtkUnstructuredGridWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(g); w.Write()
PY
  run -1 /usr/bin/python3 "$BATS_TEST_DIRNAME/../tools/vtk_quality_compare.py" "$MESHES/q-bad.vtk"
  [[ "$output" == *"skew"*"DIFFERS"* ]]
}
