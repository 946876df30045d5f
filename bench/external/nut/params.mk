# nut (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A): the hole
# 2 -> 2.2 (small); across flats 8 -> 10, the chamfers with them (large);
# 4 -> 1.8 tall, a thin nut whose two chamfers nearly meet (xlarge).
H        := 0.45
HGEO     := 0.18
SETS     := old small large xlarge
SET_old   := -setnumber hole_r 2
SET_small := -setnumber hole_r 2.2
SET_large := -setnumber hole_r 2 -setnumber s 10
SET_xlarge := -setnumber hole_r 2 -setnumber ht 1.8
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
