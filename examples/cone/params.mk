# cone: the cylinder of radius 5 and the cone of radii 7 (bottom) and 3 (top),
# Figure 15.
H        := 1
HGEO     := 0.25
SETS     := old new
SET_old  := -setnumber r_bottom 5 -setnumber r_top 5
SET_new  := -setnumber r_bottom 7 -setnumber r_top 3
CONVERT  := --match-bbox
