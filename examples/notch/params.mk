# notch: the original slot (0.3 wide), a changed slot that stays narrower than
# the mesh size (0.6, vtcopy accepts) and one that grows wider (1.5, vtcopy
# must refuse): out/model-new.msh and out/model-wide.msh.
H        := 1
HGEO     := 0.1
SETS     := old new wide
SET_old  := -setnumber notch_width 0.3
SET_new  := -setnumber notch_width 0.6
SET_wide := -setnumber notch_width 1.5
CONVERT  := --match-bbox
