// lshape (paper Figures 1-2): an L-shaped block, the profile in XY extruded
// along Z, with a fillet of radius r on the inner corner. The fillet is
// narrower than the mesh size and is suppressed in the mesh model
// (lshape.vt.json); the analysis mesh is all-hex. The changed model has the
// horizontal leg made 2.5x longer.
SetFactory("OpenCASCADE");

DefineConstant[
  leg_x     = {12, Name "Parameters/leg_x"},      // length of the horizontal leg
  leg_y     = {10, Name "Parameters/leg_y"},      // length of the vertical leg
  thickness = {4, Name "Parameters/thickness"},   // of both legs
  depth     = {3, Name "Parameters/depth"},       // extrusion along Z
  r         = {0.4, Name "Parameters/r"},         // fillet radius
  h        = {1, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"},
  mapped   = {1, Name "Mesh/mapped"}      // 1: the profile mapped block by block; 0: paved (Blossom)
];
t = thickness;

If (!analysis)
  Point(1) = {0, 0, 0};
  Point(2) = {leg_x, 0, 0};
  Point(3) = {leg_x, t, 0};
  Point(4) = {t + r, t, 0};
  Point(5) = {t + r, t + r, 0};  // centre of the fillet
  Point(6) = {t, t + r, 0};
  Point(7) = {t, leg_y, 0};
  Point(8) = {0, leg_y, 0};
  Line(1) = {1, 2};
  Line(2) = {2, 3};
  Line(3) = {3, 4};
  Circle(4) = {4, 5, 6};
  Line(5) = {6, 7};
  Line(6) = {7, 8};
  Line(7) = {8, 1};
  Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7};
  Plane Surface(1) = {1};
  Delete { Point{5}; }  // the fillet's centre is no vertex of the model
  Extrude {0, 0, depth} { Surface{1}; }
  Mesh.MeshSizeMax = h;
Else
  // The analysis mesh is made on a simplified copy: the profile without the
  // fillet, its corner at the fillet's end on the vertical leg (t, t + r).
  // fillet_warp.py then pulls the horizontal leg's top down onto the design
  // geometry (the top face and the fillet), so every node lies on the model.
  If (mapped)
    // Mapped as Cubit's submap meshes an L: the
    // profile cut into the corner and the two legs, each a transfinite
    // block, so the layers of hexes run straight across each leg and a
    // change of a leg's length is a change across its layers (§5.2.2).
    // msh2medit.py --decomposed drops the two cuts.
    Point(1) = {0, 0, 0};
    Point(2) = {t, 0, 0};
    Point(3) = {leg_x, 0, 0};
    Point(4) = {leg_x, t + r, 0};
    Point(5) = {t, t + r, 0};
    Point(6) = {t, leg_y, 0};
    Point(7) = {0, leg_y, 0};
    Point(8) = {0, t + r, 0};
    Line(1) = {1, 2};
    Line(2) = {2, 3};
    Line(3) = {3, 4};
    Line(4) = {4, 5};
    Line(5) = {5, 6};
    Line(6) = {6, 7};
    Line(7) = {7, 8};
    Line(8) = {8, 1};
    Line(9) = {2, 5};   // the cut between the corner and the horizontal leg
    Line(10) = {5, 8};  // the cut between the corner and the vertical leg
    Curve Loop(1) = {1, 9, 10, 8};
    Curve Loop(2) = {2, 3, 4, -9};
    Curve Loop(3) = {-10, 5, 6, 7};
    Plane Surface(1) = {1};
    Plane Surface(2) = {2};
    Plane Surface(3) = {3};
    Transfinite Curve{1, 10, 6} = Round(t / h) + 1;
    Transfinite Curve{8, 9, 3} = Round((t + r) / h) + 1;
    Transfinite Curve{2, 4} = Round((leg_x - t) / h) + 1;
    Transfinite Curve{5, 7} = Round((leg_y - t - r) / h) + 1;
    Transfinite Surface{1, 2, 3};
    Recombine Surface{1, 2, 3};
    Extrude {0, 0, depth} { Surface{1, 2, 3}; Layers{Round(depth / h)}; Recombine; }
  Else
    Point(1) = {0, 0, 0};
    Point(2) = {leg_x, 0, 0};
    Point(3) = {leg_x, t + r, 0};
    Point(4) = {t, t + r, 0};
    Point(5) = {t, leg_y, 0};
    Point(6) = {0, leg_y, 0};
    Line(1) = {1, 2};
    Line(2) = {2, 3};
    Line(3) = {3, 4};
    Line(4) = {4, 5};
    Line(5) = {5, 6};
    Line(6) = {6, 1};
    Curve Loop(1) = {1, 2, 3, 4, 5, 6};
    Plane Surface(1) = {1};
    Mesh.MeshSizeMax = h;
    Mesh.Algorithm = 6;            // frontal-Delaunay, then recombined
    Mesh.RecombineAll = 1;
    Mesh.RecombinationAlgorithm = 2; // Blossom full-quad: all quads, so the sweep gives all hexes
    Recombine Surface{1};
    Extrude {0, 0, depth} { Surface{1}; Layers{Round(depth / h)}; Recombine; }
  EndIf
EndIf
