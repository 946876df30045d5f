// thinwall: a tray as a CAD user models one, a box hollowed from the top
// by a smaller box (walls and floor of thickness t), with a round hole
// through one long side wall: thin walls with two or three tets across.
SetFactory("OpenCASCADE");

DefineConstant[
  lx       = {10, Name "Parameters/lx"},
  ly       = {6, Name "Parameters/ly"},
  lz       = {3, Name "Parameters/lz"},
  t        = {0.6, Name "Parameters/t"},
  hole_r   = {0.8, Name "Parameters/hole_r"},
  h        = {0.3, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Box(1) = {0, 0, 0, lx, ly, lz};
Box(2) = {t, t, t, lx - 2 * t, ly - 2 * t, lz};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {0.5 * lx, -1, 0.55 * lz, 0, t + 2, 0, hole_r};
BooleanDifference{ Volume{3}; Delete; }{ Volume{4}; Delete; }
Mesh.MeshSizeMax = h;
