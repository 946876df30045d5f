# tube: the original tube (height 2) and the tall one (height 5), Figure 11.
H        := 1
HGEO     := 0.25
SETS     := old new
SET_old  := -setnumber tube_height 2
SET_new  := -setnumber tube_height 5
