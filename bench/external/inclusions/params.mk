# inclusions (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A):
# the middle sphere 1.2 -> 1.32 (small); two spheres moved 0.8 along X, the
# first grown 1 -> 1.2 (large); the block 10 -> 16 long, the spheres
# carried with it (xlarge).
H        := 0.5
HGEO     := 0.2
SETS     := old small large xlarge
SET_old   := -setnumber r2 1.2
SET_small := -setnumber r2 1.32
SET_large := -setnumber r2 1.2 -setnumber shift 0.8 -setnumber r1 1.2
SET_xlarge := -setnumber r2 1.2 -setnumber lx 16
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
