// plate2d (paper Figure 7): a 2D plate with a hole, meshed with a graded
// triangle mesh (fine at the hole, coarse at the outer edges). The changed
// model is the same plate stretched along X by sx.
SetFactory("OpenCASCADE");

DefineConstant[
  width  = {10, Name "Parameters/width"},
  height = {8, Name "Parameters/height"},
  radius = {1.2, Name "Parameters/radius"},
  sx     = {1, Name "Parameters/sx"},
  h        = {1.2, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Rectangle(1) = {0, 0, 0, width, height};
Disk(2) = {0.4 * width, 0.5 * height, 0, radius};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
// Found before the stretch: Dilate turns the circle into a spline whose
// bounding box is its control polygon's.
hole() = Curve In BoundingBox {0.4 * width - radius - 0.01, 0.5 * height - radius - 0.01, -1,
                               0.4 * width + radius + 0.01, 0.5 * height + radius + 0.01, 1};
Dilate {{0, 0, 0}, {sx, 1, 1}} { Surface{1}; }

Mesh.MeshSizeMax = h;
If (analysis)
  // The grading that makes Figure 7 a graded mesh: h/4 on the hole growing
  // to h at the plate's edges.
  Field[1] = Distance;
  Field[1].CurvesList = {hole()};
  Field[2] = Threshold;
  Field[2].InField = 1;
  Field[2].SizeMin = h / 4;
  Field[2].SizeMax = h;
  Field[2].DistMin = 0;
  Field[2].DistMax = 0.45 * width;
  Background Field = 2;
  Mesh.MeshSizeExtendFromBoundary = 0;
  Mesh.MeshSizeFromPoints = 0;
EndIf
