// tube (paper Figure 11): a square block with a cylindrical tube standing on
// it, both swept along Z into hexes. The block is built as the sweep of its
// base (a square with the tube's footprint imprinted), so it comes as two
// design volumes, the core under the tube and the rest; the mesh model
// (tube.vt.json) composes them back into one block, which with the tube gives
// the paper's two sweepable parts. The changed model has a taller tube.
SetFactory("OpenCASCADE");

DefineConstant[
  block_width  = {10, Name "Parameters/block_width"},
  block_height = {3, Name "Parameters/block_height"},
  tube_radius  = {2, Name "Parameters/tube_radius"},
  tube_height  = {2, Name "Parameters/tube_height"},
  h        = {1, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];
c = block_width / 2;

Rectangle(1) = {0, 0, 0, block_width, block_width};
Disk(2) = {c, c, 0, tube_radius};
BooleanFragments{ Surface{1}; Delete; }{ Surface{2}; Delete; }
base() = Surface{:};

Mesh.MeshSizeMax = h;
If (analysis)
  Mesh.Algorithm = 6;
  Mesh.RecombineAll = 1;
  Mesh.RecombinationAlgorithm = 2;  // Blossom full-quad: the sweeps give all hexes
  Extrude {0, 0, block_height} { Surface{base()}; Layers{Round(block_height / h)}; Recombine; }
Else
  Extrude {0, 0, block_height} { Surface{base()}; }
EndIf
e = 1e-6;
footprint() = Surface In BoundingBox {c - tube_radius - e, c - tube_radius - e, block_height - e,
                                      c + tube_radius + e, c + tube_radius + e, block_height + e};
If (analysis)
  Extrude {0, 0, tube_height} { Surface{footprint()}; Layers{Round(tube_height / h)}; Recombine; }
Else
  Extrude {0, 0, tube_height} { Surface{footprint()}; }
EndIf
