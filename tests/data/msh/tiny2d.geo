// A small planar quad-dominant mesh for the MSH 4.1 reader tests: a square
// with a disk cut out, recombined into quadrangles (element type 3) with a
// few triangles left. Regenerate the samples with ./make_samples.sh.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.2};
BooleanDifference(3) = {Surface{1}; Delete;}{Surface{2}; Delete;};
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Mesh.RecombineAll = 1;
