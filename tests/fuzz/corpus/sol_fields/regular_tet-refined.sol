MeshVersionFormatted 2

Dimension 3

SolAtVertices
5
1 1
0.4
0.4
0.4
0.4
0.4

End
