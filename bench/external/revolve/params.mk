# revolve (gmsh-style original: gmsh -3): the sector's angle 90 -> 120
# degrees (small) and 90 -> 200 (large: past a half turn).
H        := 0.3
HGEO     := 0.15
SETS     := old small large xlarge
SET_old   := -setnumber angle 90
SET_small := -setnumber angle 120
SET_large := -setnumber angle 200
SET_xlarge := -setnumber angle 300
