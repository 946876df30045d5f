# lbracket (gmsh-style original: gmsh -3): the upright leg 7 -> 7.7 tall
# (small, +10%) and the base leg 10 -> 18 long with the upright 7 -> 10
# (large).
H        := 0.4
HGEO     := 0.12
SETS     := old small large xlarge
SET_old   := -setnumber base_l 10 -setnumber upright 7
SET_small := -setnumber base_l 10 -setnumber upright 7.7
SET_large := -setnumber base_l 18 -setnumber upright 10
SET_xlarge := -setnumber base_l 25 -setnumber upright 14
