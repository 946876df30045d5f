# thinwall (gmsh-style original: gmsh -3): walls 0.6 -> 0.66 thick (small);
# 0.9 with the side hole 0.8 -> 0.6 (large; a hole of 0.8 would cut into
# the thicker floor, a change of topology); walls and floor halved, 0.6 ->
# 0.3, so the copy's two or three tets across are squeezed (xlarge).
H        := 0.3
HGEO     := 0.12
SETS     := old small large xlarge
SET_old   := -setnumber t 0.6
SET_small := -setnumber t 0.66
SET_large := -setnumber t 0.9 -setnumber hole_r 0.6
SET_xlarge := -setnumber t 0.3
