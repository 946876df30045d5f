// torus: a ring (major radius R, tube radius r), periodic both ways: a
// surface whose two (u, v) seams meet.
SetFactory("OpenCASCADE");

DefineConstant[
  R        = {4, Name "Parameters/R"},
  r        = {1.2, Name "Parameters/r"},
  h        = {0.35, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Torus(1) = {0, 0, 0, R, r};
Mesh.MeshSizeMax = h;
