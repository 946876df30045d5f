// bracket (paper Figure 6): an angle bracket, a base plate with an upright
// plate on one end, a blend along the inside of the joint, two holes through
// the base and one through the upright. Tet-meshed. The changed model has
// slightly larger holes and blend and a slightly wider base.
SetFactory("OpenCASCADE");

DefineConstant[
  base_length = {12, Name "Parameters/base_length"},  // along X
  base_width  = {8, Name "Parameters/base_width"},    // along Y
  thickness   = {1.5, Name "Parameters/thickness"},
  upright     = {7, Name "Parameters/upright"},       // height of the upright plate
  hole_r      = {1, Name "Parameters/hole_r"},
  blend_r     = {1, Name "Parameters/blend_r"},
  h        = {0.8, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];
t = thickness;

Box(1) = {0, 0, 0, base_length, base_width, t};
Box(2) = {0, 0, t, t, base_width, upright - t};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
e = 1e-6;
joint() = Curve In BoundingBox {t - e, -e, t - e, t + e, base_width + e, t + e};
Fillet{3}{joint()}{blend_r}
Cylinder(10) = {0.6 * base_length, 0.3 * base_width, -1, 0, 0, t + 2, hole_r};
Cylinder(11) = {0.6 * base_length, 0.7 * base_width, -1, 0, 0, t + 2, hole_r};
Cylinder(12) = {-1, 0.5 * base_width, 0.65 * upright, t + 2, 0, 0, hole_r};
BooleanDifference{ Volume{:}; Delete; }{ Volume{10, 11, 12}; Delete; }
Mesh.MeshSizeMax = h;
If (analysis)
  Mesh.Optimize = 1;
EndIf
