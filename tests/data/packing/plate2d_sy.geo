// plate2d (examples/plate2d) stretched along Y by sy: the paper's Figure 9
// stretches its plate 2x in Y. The example's .geo stretches along X only;
// this adds the Y stretch after it, on the same entities (same tags).
Include "../../../examples/plate2d/plate2d.geo";
DefineConstant[ sy = {2, Name "Parameters/sy"} ];
Dilate {{0, 0, 0}, {1, sy, 1}} { Surface{1}; }
