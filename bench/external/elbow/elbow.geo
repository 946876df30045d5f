// elbow: a pipe bent along a curved path, made as a CAD user sweeps a
// profile: an annulus (outer radius ro, wall w) swept along a B-spline
// from (0, 0, 0) to (len, 0, 0) whose middle control point is raised by
// rise.
SetFactory("OpenCASCADE");

DefineConstant[
  ro       = {1.2, Name "Parameters/ro"},
  w        = {0.4, Name "Parameters/w"},
  len      = {10, Name "Parameters/len"},
  rise     = {3, Name "Parameters/rise"},
  h        = {0.35, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Point(1) = {0, 0, 0};
Point(2) = {0.5 * len, 0, rise};
Point(3) = {len, 0, 0};
BSpline(1) = {1, 2, 3};
Wire(1) = {1};
// The profile in the plane normal to the path's start tangent, (tx, 0, tz).
tx = 0.5 * len; tz = rise;
Disk(10) = {0, 0, 0, ro};
Disk(11) = {0, 0, 0, ro - w};
BooleanDifference(12) = { Surface{10}; Delete; }{ Surface{11}; Delete; };
Rotate {{0, 1, 0}, {0, 0, 0}, Atan2(tx, tz)} { Surface{12}; }
Extrude { Surface{12}; } Using Wire {1}
Delete { Surface{12}; }
Mesh.MeshSizeMax = h;
