# csgpart (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A):
# the pocket's sphere radius 2 -> 2.2 (small, +10%) and the box widened,
# its side faces moved out, 6 -> 9 along Y and 10 -> 13 along X (large).
H        := 0.4
HGEO     := 0.15
SETS     := old small large xlarge
SET_old   := -setnumber sphere_r 2 -setnumber lx 10 -setnumber ly 6
SET_small := -setnumber sphere_r 2.2 -setnumber lx 10 -setnumber ly 6
SET_large := -setnumber sphere_r 2 -setnumber lx 13 -setnumber ly 9
SET_xlarge := -setnumber sphere_r 2.6 -setnumber lx 10 -setnumber ly 6
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
