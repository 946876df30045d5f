# shrink: the original plate and the plate shrunk to 1/2 along Y (Figure 10).
H        := 1
HGEO     := 0.25
MESH_DIM := 2
SETS     := old new
SET_old  := -setnumber sy 1
SET_new  := -setnumber sy 0.5
CONVERT  := --planar
