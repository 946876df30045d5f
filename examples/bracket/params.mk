# bracket: the original and the changed bracket (Figure 6): hole radii
# 1 -> 1.1, blend radius 1 -> 1.2, base width 8 -> 8.5; and holes of
# radius 1.5 (`hole15`), whose walls get thin, where refine's insertions
# once fed on their own tets (tests/e2e/pipeline.bats).
H        := 0.8
HGEO     := 0.2
SETS     := old new hole15
SET_old  := -setnumber hole_r 1 -setnumber blend_r 1 -setnumber base_width 8
SET_new  := -setnumber hole_r 1.1 -setnumber blend_r 1.2 -setnumber base_width 8.5
SET_hole15 := -setnumber hole_r 1.5 -setnumber blend_r 1 -setnumber base_width 8
