// A cylinder of radius 1 and height 2: the geometry mesh for the projection
// accuracy test (tests/unit/model/design_model_test.cpp).
// gmsh cylinder.geo -2 -format msh41 -save_parametric -o cylinder.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 2, 1};
Mesh.MeshSizeMin = 0.25;
Mesh.MeshSizeMax = 0.25;
