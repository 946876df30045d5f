# dodecahedron: the original surface and the surface stretched 2x along X
# (Figure 8). The analysis mesh is a triangle surface mesh (MESH_DIM 2).
H        := 0.42
HGEO     := 0.105
MESH_DIM := 2
SETS     := old new
SET_old  := -setnumber sx 1
SET_new  := -setnumber sx 2
