// dodecahedron (paper Figure 8): the surface of a regular dodecahedron, 20
// vertices, 30 edges, 12 planar pentagons, meshed with triangles (a surface
// mesh: no volume). The changed model is stretched along X by sx.
// Vertices: (±1,±1,±1), (0,±1/φ,±φ), (±1/φ,±φ,0), (±φ,0,±1/φ), scaled by a;
// faces are the 5 vertices nearest each of the 12 directions (0,±φ,±1) and
// their cyclic permutations, in order around that direction.
SetFactory("OpenCASCADE");

DefineConstant[
  a  = {1, Name "Parameters/a"},
  sx = {1, Name "Parameters/sx"},
  h        = {0.3, Name "Mesh/h"},
  analysis = {0, Name "Mesh/analysis"}
];

Point(1) = {-1 * a, -1 * a, -1 * a};
Point(2) = {-1 * a, -1 * a, 1 * a};
Point(3) = {-1 * a, 1 * a, -1 * a};
Point(4) = {-1 * a, 1 * a, 1 * a};
Point(5) = {1 * a, -1 * a, -1 * a};
Point(6) = {1 * a, -1 * a, 1 * a};
Point(7) = {1 * a, 1 * a, -1 * a};
Point(8) = {1 * a, 1 * a, 1 * a};
Point(9) = {0 * a, -0.6180339887498948 * a, -1.618033988749895 * a};
Point(10) = {-0.6180339887498948 * a, -1.618033988749895 * a, 0 * a};
Point(11) = {-1.618033988749895 * a, 0 * a, -0.6180339887498948 * a};
Point(12) = {0 * a, -0.6180339887498948 * a, 1.618033988749895 * a};
Point(13) = {-0.6180339887498948 * a, 1.618033988749895 * a, 0 * a};
Point(14) = {-1.618033988749895 * a, 0 * a, 0.6180339887498948 * a};
Point(15) = {0 * a, 0.6180339887498948 * a, -1.618033988749895 * a};
Point(16) = {0.6180339887498948 * a, -1.618033988749895 * a, 0 * a};
Point(17) = {1.618033988749895 * a, 0 * a, -0.6180339887498948 * a};
Point(18) = {0 * a, 0.6180339887498948 * a, 1.618033988749895 * a};
Point(19) = {0.6180339887498948 * a, 1.618033988749895 * a, 0 * a};
Point(20) = {1.618033988749895 * a, 0 * a, 0.6180339887498948 * a};
Line(1) = {10, 16};
Line(2) = {1, 10};
Line(3) = {1, 9};
Line(4) = {5, 9};
Line(5) = {5, 16};
Line(6) = {11, 14};
Line(7) = {1, 11};
Line(8) = {2, 10};
Line(9) = {2, 14};
Line(10) = {9, 15};
Line(11) = {3, 11};
Line(12) = {3, 15};
Line(13) = {2, 12};
Line(14) = {6, 16};
Line(15) = {6, 12};
Line(16) = {4, 13};
Line(17) = {3, 13};
Line(18) = {4, 14};
Line(19) = {7, 15};
Line(20) = {7, 17};
Line(21) = {5, 17};
Line(22) = {13, 19};
Line(23) = {7, 19};
Line(24) = {17, 20};
Line(25) = {6, 20};
Line(26) = {12, 18};
Line(27) = {4, 18};
Line(28) = {8, 18};
Line(29) = {8, 19};
Line(30) = {8, 20};
Curve Loop(1 + 100) = {-1, -2, 3, -4, 5};
Curve Loop(2 + 100) = {-6, -7, 2, -8, 9};
Curve Loop(3 + 100) = {-10, -3, 7, -11, 12};
Curve Loop(4 + 100) = {-13, 8, 1, -14, 15};
Curve Loop(5 + 100) = {16, -17, 11, 6, -18};
Curve Loop(6 + 100) = {-19, 20, -21, 4, 10};
Curve Loop(7 + 100) = {19, -12, 17, 22, -23};
Curve Loop(8 + 100) = {21, 24, -25, 14, -5};
Curve Loop(9 + 100) = {18, -9, 13, 26, -27};
Curve Loop(10 + 100) = {-22, -16, 27, -28, 29};
Curve Loop(11 + 100) = {-29, 30, -24, -20, 23};
Curve Loop(12 + 100) = {-15, 25, -30, 28, -26};
Plane Surface(1) = {1 + 100};
Plane Surface(2) = {2 + 100};
Plane Surface(3) = {3 + 100};
Plane Surface(4) = {4 + 100};
Plane Surface(5) = {5 + 100};
Plane Surface(6) = {6 + 100};
Plane Surface(7) = {7 + 100};
Plane Surface(8) = {8 + 100};
Plane Surface(9) = {9 + 100};
Plane Surface(10) = {10 + 100};
Plane Surface(11) = {11 + 100};
Plane Surface(12) = {12 + 100};

Dilate {{0, 0, 0}, {sx, 1, 1}} { Surface{1:12}; }
Mesh.MeshSizeMax = h;
