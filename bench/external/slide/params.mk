# slide (gmsh-style original: gmsh -3): the hole's centre slid along the
# plate, 3.5 -> 4 (small), 6 (large) and 8.5 (xlarge, four radii: the
# copy's top and bottom faces fold over the new hole, docs/remesh.md).
H        := 0.3
HGEO     := 0.12
SETS     := old small large xlarge
SET_old   := -setnumber hole_x 3.5
SET_small := -setnumber hole_x 4
SET_large := -setnumber hole_x 6
SET_xlarge := -setnumber hole_x 8.5
