// A cylinder of radius 1 for the refine tests: height h (1 for the analysis
// mesh, 2 for the stretched model), meshed at size s. Regenerate with
//   gmsh -3 -setnumber h 1 -setnumber s 0.35 -format msh41 cylinder.geo -o cylinder-mesh.msh
//   gmsh -2 -setnumber h 2 -setnumber s 0.08 -format msh41 cylinder.geo -o cylinder-model.msh
SetFactory("OpenCASCADE");
DefineConstant[ h = {1, Name "height"}, s = {0.35, Name "size"} ];
Cylinder(1) = {0, 0, 0, 0, 0, h, 1};
Mesh.MeshSizeMin = s;
Mesh.MeshSizeMax = s;
Mesh.Binary = 0;
