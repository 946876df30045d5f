// notch (paper Figure 4): a block with a slot cut across its top. A slot
// narrower than the mesh size is suppressed in the mesh model (notch.vt.json
// composes its faces with the top face); the parameter check of vtcopy must
// refuse the changed model where the slot has grown wider than the mesh size.
SetFactory("OpenCASCADE");

DefineConstant[
  length = {10, Name "Parameters/length"},
  width  = {4, Name "Parameters/width"},
  height = {3, Name "Parameters/height"},
  notch_x     = {4.5, Name "Parameters/notch_x"},
  notch_width = {0.3, Name "Parameters/notch_width"},
  notch_depth = {0.8, Name "Parameters/notch_depth"},
  h        = {1, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

If (!analysis)
  Box(1) = {0, 0, 0, length, width, height};
  Box(2) = {notch_x - notch_width / 2, -1, height - notch_depth, notch_width, width + 2, 1 + notch_depth};
  BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
  Mesh.MeshSizeMax = h;
Else
  // The analysis mesh is made on the mesh model, where the slot is not: a
  // plain block swept into hexes with h-spaced layers. With notch_x at the
  // middle of a layer no node falls inside the slot, so every node lies on
  // the design geometry; msh2medit --match-bbox relabels the block's
  // entities with the mesh-model ids.
  Point(1) = {0, 0, 0};
  edge[] = Extrude {length, 0, 0} { Point{1}; Layers{Round(length / h)}; };
  side[] = Extrude {0, width, 0} { Curve{edge[1]}; Layers{Round(width / h)}; Recombine; };
  Extrude {0, 0, height} { Surface{side[1]}; Layers{Round(height / h)}; Recombine; }
EndIf
