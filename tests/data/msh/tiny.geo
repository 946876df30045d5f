// A small solid for the MSH 4.1 reader tests: a box with a cylindrical hole,
// so there are curved edges and faces (parametric u, u v that are not just x, y)
// and a closed circular edge. Regenerate the samples with ./make_samples.sh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Cylinder(2) = {1, 0.5, 0, 0, 0, 1, 0.25};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Mesh.MeshSizeMin = 0.45;
Mesh.MeshSizeMax = 0.45;
