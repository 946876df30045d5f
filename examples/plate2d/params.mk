# plate2d: the original plate and the plate stretched 2x along X (Figure 7).
H        := 1.5
HGEO     := 0.15
MESH_DIM := 2
SETS     := old new
SET_old  := -setnumber sx 1
SET_new  := -setnumber sx 2
CONVERT  := --planar
