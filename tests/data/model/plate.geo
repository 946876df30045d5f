// A 4 x 3 x 1 plate, with a hole through it when hole = 1: vtcopy must
// refuse the copy from the plate to the holed plate (connectivity changed).
// gmsh plate.geo -2 -format msh41 -setnumber hole H -o plate-H.msh
SetFactory("OpenCASCADE");
DefineConstant[ hole = 0, width = 4 ];
Box(1) = {0, 0, 0, width, 3, 1};
If (hole)
  Cylinder(2) = {width / 2, 1.5, 0, 0, 0, 1, 0.6};
  BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
EndIf
Mesh.MeshSizeMin = 0.3;
Mesh.MeshSizeMax = 0.3;
