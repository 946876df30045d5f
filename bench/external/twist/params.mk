# twist (gmsh-style original: gmsh -3): the bar's twist 30 -> 40 degrees
# (small), 90 (large) and 180 (xlarge).
H        := 0.25
HGEO     := 0.1
SETS     := old small large xlarge
SET_old   := -setnumber angle 30
SET_small := -setnumber angle 40
SET_large := -setnumber angle 90
SET_xlarge := -setnumber angle 180
