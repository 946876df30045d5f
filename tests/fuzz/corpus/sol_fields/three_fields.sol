MeshVersionFormatted 2

Dimension 3

SolAtVertices
2
3 1 2 3
0.5 1 2 3 1 0 0 1 0 1
-2e-300 4 5 6 2 0.25 3 0.5 0.125 4

End
