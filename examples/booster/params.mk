# booster: the original slab and the slab stretched 1.5x along X and Z
# (Figure 16), plus 1.25x and 2x for a sweep, and 3x along X only, where
# refine's insertions once piled up without end (tests/e2e/pipeline.bats);
# and shrunk along its axis Z to 0.5 and 0.3 (z05, z03), where the copy is
# over-dense and the pipeline coarsens it (tests/e2e/pipeline_coarsen.bats);
# and the star's fins widened 1.1 -> 1.3 (finw), a change of part of the
# model, where nodes far from it keep their place (docs/reassign.md, "Reach").
H        := 0.55
HGEO     := 0.2
SETS     := old new s125 s200 x3 z05 z03 finw
SET_old  := -setnumber sx 1 -setnumber sz 1
SET_new  := -setnumber sx 1.5 -setnumber sz 1.5
SET_s125 := -setnumber sx 1.25 -setnumber sz 1.25
SET_s200 := -setnumber sx 2 -setnumber sz 2
SET_x3   := -setnumber sx 3 -setnumber sz 1
SET_z05  := -setnumber sx 1 -setnumber sz 0.5
SET_z03  := -setnumber sx 1 -setnumber sz 0.3
SET_finw := -setnumber sx 1 -setnumber sz 1 -setnumber fin_width 1.3
MESHER   := tetgen
TETGEN_FLAGS := -pYq2.0AQ
