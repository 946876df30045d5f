# sphereinbox (TetGen-style original: gmsh surface mesh + TetGen -pYq2.0A):
# the sphere's radius 2.5 -> 2.75 (small, +10%) and radius 3.5 with its
# centre moved 0.5 -> 0.6 of the box along X (large).
H        := 0.55
HGEO     := 0.2
SETS     := old small large xlarge
SET_old   := -setnumber sphere_r 2.5 -setnumber cx 0.5
SET_small := -setnumber sphere_r 2.75 -setnumber cx 0.5
SET_large := -setnumber sphere_r 3.5 -setnumber cx 0.6
SET_xlarge := -setnumber sphere_r 4.2 -setnumber cx 0.55
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
