// booster (paper Figure 16): a slab of a booster rocket's solid propellant,
// a cylinder with a star-shaped cavity along its axis; both the propellant
// and the cavity are meshed and conform at their interface
// (BooleanFragments). The star is a central bore with `fins` radial slots,
// each about two analysis elements wide. The changed model is the same
// assembly stretched by sx along X and sz along Z (the axis).
SetFactory("OpenCASCADE");

DefineConstant[
  radius      = {10, Name "Parameters/radius"},
  length      = {8, Name "Parameters/length"},
  bore        = {3, Name "Parameters/bore"},        // radius of the star's centre
  fins        = {6, Name "Parameters/fins"},
  fin_width   = {1.1, Name "Parameters/fin_width"},
  fin_reach   = {7, Name "Parameters/fin_reach"},   // radius of the fin tips
  sx = {1, Name "Parameters/sx"},
  sz = {1, Name "Parameters/sz"},
  h        = {0.55, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Cylinder(1) = {0, 0, 0, 0, 0, length, radius};
Cylinder(2) = {0, 0, 0, 0, 0, length, bore};
For i In {0 : fins - 1}
  Box(10 + i) = {0, -fin_width / 2, 0, fin_reach, fin_width, length};
  Rotate {{0, 0, 1}, {0, 0, 0}, 2 * Pi * i / fins} { Volume{10 + i}; }
EndFor
BooleanUnion(3) = { Volume{2}; Delete; }{ Volume{10 : 10 + fins - 1}; Delete; };
BooleanFragments{ Volume{1}; Delete; }{ Volume{3}; Delete; }
Dilate {{0, 0, 0}, {sx, 1, sz}} { Volume{:}; }
Mesh.MeshSizeMax = h;
