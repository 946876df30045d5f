# holeblock (gmsh-style original: gmsh -3): fillet radius 0.5 -> 0.55
# (small) and 0.5 -> 1 (large, doubled).
H        := 0.4
HGEO     := 0.15
SETS     := old small large xlarge
SET_old   := -setnumber fillet_r 0.5
SET_small := -setnumber fillet_r 0.55
SET_large := -setnumber fillet_r 1
SET_xlarge := -setnumber fillet_r 1.4
