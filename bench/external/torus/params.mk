# torus (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A): the
# tube's radius 1.2 -> 1.3 (small) and 1.8 (large); the ring's radius
# 4 -> 7 (xlarge).
H        := 0.35
HGEO     := 0.14
SETS     := old small large xlarge
SET_old   := -setnumber r 1.2
SET_small := -setnumber r 1.3
SET_large := -setnumber r 1.8
SET_xlarge := -setnumber r 1.2 -setnumber R 7
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
