MeshVersionFormatted 2
Dimension 2
SolAtVertices
1
2 2 3
1 2 3 4 5
End
