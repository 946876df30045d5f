# cone (gmsh-style original: gmsh -3): the cone 4 -> 4.5 tall (small) and
# 8 (large); 1.5 tall on a base of radius 4, not 3 (xlarge).
H        := 0.4
HGEO     := 0.16
SETS     := old small large xlarge
SET_old   := -setnumber hc 4
SET_small := -setnumber hc 4.5
SET_large := -setnumber hc 8
SET_xlarge := -setnumber hc 1.5 -setnumber rb 4
