// nut: a hexagonal nut as it is usually modelled, a hexagonal prism
// (across flats s, height ht) with a through hole, its corners chamfered
// top and bottom by intersecting it with a double cone (the chamfer's
// angle set by cone_a).
SetFactory("OpenCASCADE");

DefineConstant[
  s        = {8, Name "Parameters/s"},
  ht       = {4, Name "Parameters/ht"},
  hole_r   = {2, Name "Parameters/hole_r"},
  cone_a   = {30, Name "Parameters/cone_a"},
  h        = {0.45, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

rc = s / Sqrt(3);  // the hexagon's corner radius
For k In {0:5}
  Point(k + 1) = {rc * Cos(k * Pi / 3), rc * Sin(k * Pi / 3), 0};
EndFor
For k In {0:5}
  Line(k + 1) = {k + 1, (k + 1) % 6 + 1};
EndFor
Curve Loop(1) = {1:6};
Plane Surface(1) = {1};
prism() = Extrude {0, 0, ht} { Surface{1}; };
// Each cone's small end, on the nut's top or bottom face, is a circle a
// little inside the flats (0.92 of the across-flats, as nuts are made), so
// the chamfer cuts every flat in an arc, at cone_a degrees to the face.
rt = 0.46 * s;
rb = rt + ht * Tan((90 - cone_a) * Pi / 180);
Cone(20) = {0, 0, 0, 0, 0, ht, rb, rt};
Cone(21) = {0, 0, ht, 0, 0, -ht, rb, rt};
BooleanIntersection(22) = { Volume{20}; Delete; }{ Volume{21}; Delete; };
BooleanIntersection(23) = { Volume{prism(1)}; Delete; }{ Volume{22}; Delete; };
Cylinder(24) = {0, 0, -1, 0, 0, ht + 2, hole_r};
BooleanDifference{ Volume{23}; Delete; }{ Volume{24}; Delete; }
Mesh.MeshSizeMax = h;
