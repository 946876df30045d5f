# shrink: the original plate and the plate shrunk to 1/2 along Y (Figure 10),
# and to 0.3 (s03) for coarsen's pipeline test.
H        := 1
HGEO     := 0.25
MESH_DIM := 2
SETS     := old new s03
SET_old  := -setnumber sy 1
SET_new  := -setnumber sy 0.5
SET_s03  := -setnumber sy 0.3
CONVERT  := --planar
