// cone: a solid cone with its apex (a pole of its surface's (u, v)) on a
// cylindrical base.
SetFactory("OpenCASCADE");

DefineConstant[
  rb       = {3, Name "Parameters/rb"},
  hb       = {2, Name "Parameters/hb"},
  hc       = {4, Name "Parameters/hc"},
  h        = {0.4, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Cylinder(1) = {0, 0, 0, 0, 0, hb, rb};
Cone(2) = {0, 0, hb, 0, 0, hc, rb, 0};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.MeshSizeMax = h;
