# stack (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A): the
# column 1.2x taller (3 -> 3.6, small) and 2.2x taller (3 -> 6.6, large).
H        := 0.4
HGEO     := 0.15
SETS     := old small large xlarge
SET_old   := -setnumber column_h 3
SET_small := -setnumber column_h 3.6
SET_large := -setnumber column_h 6.6
SET_xlarge := -setnumber column_h 12
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
