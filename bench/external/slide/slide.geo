// slide: a 12 x 6 x 1.5 plate with a round hole whose centre is a
// parameter: a feature slid across the part (a design study's position
// variable), the plate itself unchanged.
SetFactory("OpenCASCADE");

DefineConstant[
  lx       = {12, Name "Parameters/lx"},
  ly       = {6, Name "Parameters/ly"},
  lz       = {1.5, Name "Parameters/lz"},
  hole_x   = {3.5, Name "Parameters/hole_x"},
  hole_r   = {1.2, Name "Parameters/hole_r"},
  h        = {0.3, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Box(1) = {0, 0, 0, lx, ly, lz};
Cylinder(2) = {hole_x, 0.5 * ly, -1, 0, 0, lz + 2, hole_r};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.MeshSizeMax = h;
