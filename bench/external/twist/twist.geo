// twist: a rectangular bar (a x b) extruded len along Z while turning
// through `angle` degrees about its axis, as a twisted blade (gmsh's
// built-in kernel: OpenCASCADE has no twisting extrusion).
DefineConstant[
  a        = {2, Name "Parameters/a"},
  b        = {1, Name "Parameters/b"},
  len      = {8, Name "Parameters/len"},
  angle    = {30, Name "Parameters/angle"},
  h        = {0.25, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Point(1) = {-0.5 * a, -0.5 * b, 0};
Point(2) = {0.5 * a, -0.5 * b, 0};
Point(3) = {0.5 * a, 0.5 * b, 0};
Point(4) = {-0.5 * a, 0.5 * b, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Extrude {{0, 0, len}, {0, 0, 1}, {0, 0, 0}, angle * Pi / 180} { Surface{1}; }
Mesh.MeshSizeMax = h;
