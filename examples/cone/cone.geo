// cone (paper Figure 15): a hex-meshed cylinder of radius 5 whose changed
// model is a truncated cone, radius 7 at the bottom and 3 at the top. Both
// design models are the same loft through two circles, so their tags agree.
// The analysis mesh (analysis = 1) is the cylinder built as a sweep of a
// quad-meshed disk instead; its tags differ from the loft's, and msh2medit
// --match-bbox relabels them.
SetFactory("OpenCASCADE");

DefineConstant[
  r_bottom = {5, Name "Parameters/r_bottom"},
  r_top    = {5, Name "Parameters/r_top"},
  height   = {10, Name "Parameters/height"},
  h        = {1, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Mesh.MeshSizeMax = h;
If (!analysis)
  Circle(1) = {0, 0, 0, r_bottom};
  Curve Loop(1) = {1};
  Circle(2) = {0, 0, height, r_top};
  Curve Loop(2) = {2};
  ThruSections(1) = {1, 2};
Else
  Disk(1) = {0, 0, 0, r_bottom};
  Mesh.Algorithm = 6;
  Mesh.RecombineAll = 1;
  Mesh.RecombinationAlgorithm = 2;  // Blossom full-quad: the sweep gives all hexes
  Extrude {0, 0, height} { Surface{1}; Layers{Round(height / h)}; Recombine; }
EndIf
