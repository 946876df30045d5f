# crank: the crank-shaft of Figure 17. Changed model: board width 3 -> 2 (by
# a third), right tip radius 1.8 -> 1.2 (by a third) and height 3 -> 6, the
# left wheel's blend angle 10 -> 15 degrees.
H        := 0.5
HGEO     := 0.125
SETS     := old new
SET_old  := -setnumber board_w 3 -setnumber tip_r_right 1.8 -setnumber tip_h_right 3 -setnumber blend_angle 10
SET_new  := -setnumber board_w 2 -setnumber tip_r_right 1.2 -setnumber tip_h_right 6 -setnumber blend_angle 15
# The design model's chamfer renumbered the left wheel's outer region and
# what bounds it (README.md): the analysis mesh's entities there get the
# design's tags, then blend_warp.py puts the rim on the chamfer.
CONVERT  := --rename 0:1=34 --rename 0:14=33 --rename 1:1=60 --rename 1:20=59 --rename 1:21=58 \
            --rename 2:5=49 --rename 2:16=46 --rename 2:18=48 --rename 3:4=16 \
            --warp blend_warp.py --warp-arg R=5 --warp-arg r0=4.2 --warp-arg blend_h=0.3 --warp-arg blend_angle=10
