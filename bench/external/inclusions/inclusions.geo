// inclusions: a block holding three spherical inclusions, each a volume of
// its own, fragmented with the block so the four conform at the spheres'
// surfaces (a composite with particles). The spheres sit at fixed
// fractions of the block, so stretching it moves them.
SetFactory("OpenCASCADE");

DefineConstant[
  lx       = {10, Name "Parameters/lx"},
  ly       = {6, Name "Parameters/ly"},
  lz       = {4, Name "Parameters/lz"},
  r1       = {1.0, Name "Parameters/r1"},
  r2       = {1.2, Name "Parameters/r2"},
  r3       = {0.8, Name "Parameters/r3"},
  shift    = {0, Name "Parameters/shift"},
  h        = {0.5, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Box(1) = {0, 0, 0, lx, ly, lz};
Sphere(2) = {0.22 * lx + shift, 0.35 * ly, 0.5 * lz, r1};
Sphere(3) = {0.52 * lx + shift, 0.62 * ly, 0.45 * lz, r2};
Sphere(4) = {0.8 * lx, 0.4 * ly, 0.55 * lz, r3};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; }
Mesh.MeshSizeMax = h;
