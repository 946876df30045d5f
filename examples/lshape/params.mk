# lshape: the original L and the L with its horizontal leg 2.5x longer
# (Figures 1-2).
H        := 1
HGEO     := 0.1
SETS     := old new
SET_old  := -setnumber leg_x 12
SET_new  := -setnumber leg_x 30
CONVERT  := --decomposed --warp fillet_warp.py --warp-arg t=4 --warp-arg r=0.4
