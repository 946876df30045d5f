// shrink (paper Figure 10): a 2D plate with a hole, meshed with uniform
// triangles; the changed model is the plate shrunk to sy = 1/2 along Y. A
// refinement-only method keeps every old node and over-refines the squashed
// mesh; this is the case for coarsening (edge contraction).
SetFactory("OpenCASCADE");

DefineConstant[
  width  = {10, Name "Parameters/width"},
  height = {10, Name "Parameters/height"},
  radius = {2, Name "Parameters/radius"},
  sy     = {1, Name "Parameters/sy"},
  h        = {1, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Rectangle(1) = {0, 0, 0, width, height};
Disk(2) = {width / 2, height / 2, 0, radius};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Dilate {{0, 0, 0}, {1, sy, 1}} { Surface{1}; }
Mesh.MeshSizeMax = h;
