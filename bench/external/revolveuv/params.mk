# revolveuv: bench/external/revolve as a gmsh user saves it (README): the
# analysis mesh in MSH 4.1 with its nodes' (u, v) (-save_parametric), read
# by the pipeline as it is (ORIGINAL := msh, not converted to MEDIT), and
# the design models at the mesh's own size h 0.6. The sector's angle
# 90 -> 200 (small), 300 (large) and 340 degrees (xlarge): past 270 the
# copy's faces, placed in their (u, v), cross each other (docs/remesh.md,
# "The last resort").
H          := 0.6
HGEO       := 0.6
SETS       := old small large xlarge
SET_old    := -setnumber angle 90
SET_small  := -setnumber angle 200
SET_large  := -setnumber angle 300
SET_xlarge := -setnumber angle 340
MESH_FLAGS := -save_parametric
ORIGINAL   := msh
