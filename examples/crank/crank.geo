// crank (paper Figure 17): a crank-shaft along Z. A left tip (cylinder),
// the left wheel, a board between the wheels (off the axis, as a crank's
// pin), the right wheel and a right tip of its own radius. The left wheel's
// outer rim carries a blend (a chamfer of angle blend_angle, blend_h along
// the axis), narrower than the mesh size and suppressed in the mesh model.
//
// The parts are sweeps of one profile, the wheel's disk with the two tips'
// circles and the board's rectangle imprinted: each part is the sweep of
// the profile's regions it covers, so the design model comes decomposed
// into the paper's five sweepable parts (a wheel is four design volumes,
// the right tip two; crank.vt.json composes them), and the parts conform
// where they meet. The analysis mesh (analysis = 1) is the same sweeps with
// Layers, without the blend (README.md says how it is put on the model).
SetFactory("OpenCASCADE");

DefineConstant[
  wheel_r     = {5, Name "Parameters/wheel_r"},
  wheel_t     = {1.5, Name "Parameters/wheel_t"},
  tip_r_left  = {1, Name "Parameters/tip_r_left"},
  tip_h_left  = {3, Name "Parameters/tip_h_left"},
  tip_r_right = {1.8, Name "Parameters/tip_r_right"},
  tip_h_right = {3, Name "Parameters/tip_h_right"},
  board_w     = {3, Name "Parameters/board_w"},    // across the crank (X)
  board_t     = {1.5, Name "Parameters/board_t"},  // its thickness (Y)
  board_l     = {4, Name "Parameters/board_l"},    // between the wheels (Z)
  board_y     = {3, Name "Parameters/board_y"},    // its axis' offset from the shaft's
  blend_angle = {10, Name "Parameters/blend_angle"},
  blend_h     = {0.3, Name "Parameters/blend_h"},
  h        = {0.5, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];
R = wheel_r; e = 1e-6;
z1 = wheel_t; z2 = z1 + board_l; z3 = z2 + wheel_t;

// The profile at z = 0. The right tip is the wider (tip_r_right > tip_r_left)
// and the board clears it (board_y - board_t / 2 > tip_r_right), so the
// regions keep their order for every parameter set the example uses.
Disk(1) = {0, 0, 0, wheel_r};
Disk(2) = {0, 0, 0, tip_r_right};
Disk(3) = {0, 0, 0, tip_r_left};
Rectangle(4) = {-board_w / 2, board_y - board_t / 2, 0, board_w, board_t};
BooleanFragments{ Surface{1}; Delete; }{ Surface{2, 3, 4}; Delete; }
profile() = Surface{:};
inner() = Surface In BoundingBox{-tip_r_left - e, -tip_r_left - e, -e, tip_r_left + e, tip_r_left + e, e};

Mesh.MeshSizeMax = h;
If (analysis)
  Mesh.Algorithm = 6;
  Mesh.RecombineAll = 1;
  Mesh.RecombinationAlgorithm = 2;  // Blossom full-quad: the sweeps give all hexes
EndIf

Macro Sweep
  If (analysis)
    Extrude {0, 0, dz} { Surface{from()}; Layers{Round(Fabs(dz) / h)}; Recombine; }
  Else
    Extrude {0, 0, dz} { Surface{from()}; }
  EndIf
Return

// Left tip, left wheel, the board's span (all regions; the board is kept),
// right wheel, right tip (its two regions).
from() = inner(); dz = -tip_h_left; Call Sweep;
from() = profile(); dz = wheel_t; Call Sweep;
from() = Surface In BoundingBox{-R - e, -R - e, z1 - e, R + e, R + e, z1 + e}; dz = board_l; Call Sweep;
from() = Surface In BoundingBox{-R - e, -R - e, z2 - e, R + e, R + e, z2 + e}; dz = wheel_t; Call Sweep;
from() = Surface In BoundingBox{-tip_r_right - e, -tip_r_right - e, z3 - e, tip_r_right + e, tip_r_right + e, z3 + e};
dz = tip_h_right; Call Sweep;
// Between the wheels only the board stays (its span's other regions were
// swept so that the right wheel's profile is there to sweep).
between() = Volume In BoundingBox{-R - e, -R - e, z1 - e, R + e, R + e, z2 + e};
board() = Volume In BoundingBox{-board_w / 2 - e, board_y - board_t / 2 - e, z1 - e,
                                board_w / 2 + e, board_y + board_t / 2 + e, z2 + e};
gone() = between();
gone() -= board();
Recursive Delete { Volume{gone()}; }

If (!analysis)
  // The blend: a chamfer of the left wheel's outer rim (z = 0), on the
  // wheel's outer region (volume 4, bottom face 5), then the parts made
  // conforming again. OpenCASCADE renumbers what the chamfer touches;
  // params.mk's CONVERT names those entities for the analysis mesh.
  rim = -1;
  bottom() = Boundary{ Surface{5}; };
  For i In {0:#bottom() - 1}
    bb() = BoundingBox Curve{Abs(bottom(i))};
    If (bb(3) > R - e)
      rim = Abs(bottom(i));
    EndIf
  EndFor
  Chamfer{4}{rim}{5}{blend_h * Tan(blend_angle * Pi / 180), blend_h}
  BooleanFragments{ Volume{:}; Delete; }{}
EndIf
