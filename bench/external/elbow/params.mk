# elbow (gmsh-style original: gmsh -3): the path's middle raised 3 -> 3.5
# (small) and 3 -> 8 (large, a sharper bend); the pipe nearly straight
# (rise 1) with its wall doubled, 0.4 -> 0.8 (xlarge).
H        := 0.35
HGEO     := 0.14
SETS     := old small large xlarge
SET_old   := -setnumber rise 3
SET_small := -setnumber rise 3.5
SET_large := -setnumber rise 8
SET_xlarge := -setnumber rise 1 -setnumber w 0.8
