#!/usr/bin/python3
"""Writes the box [0,9]x[0,3]x[0,3] meshed as a cube inside a cube, for
tests/e2e/hexsheet.bats: the inner hex [3,6]x[1,2]x[1,2] and one hex between
each of its faces and the box's (volume 1), the box's faces as quads (refs
1..6: x=0, x=9, y=0, y=3, z=0, z=3), as MEDIT. The layers around the inner
hex turn at each of its edges, so the mesh is no sweep in any direction.

  hexsheet_cube_in_cube.py OUT.mesh

The box's model: hexsheet_block.py OUT 1 1 1 9 3 3."""
import sys

inner = [(3, 6), (1, 2), (1, 2)]
outer = [(0, 9), (0, 3), (0, 3)]
nodes = []
for box in (inner, outer):
    for k in range(2):
        for j in range(2):
            for i in range(2):
                nodes.append((box[0][i], box[1][j], box[2][k]))
c = lambda i, j, k: i + 2 * j + 4 * k
hexes = [[c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0), c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1)]]
quads = []
for axis in range(3):
    for side in range(2):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        q = []
        for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = [0, 0, 0]
            p[axis], p[u], p[v] = side, a, b
            q.append(c(*p))
        if side == 0:
            q[1], q[3] = q[3], q[1]
        hexes.append(q + [x + 8 for x in q])
        quads.append(([x + 8 for x in q], 2 * axis + side + 1))
with open(sys.argv[1], "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(nodes))
    f.writelines("%g %g %g 0\n" % p for p in nodes)
    f.write("Quadrilaterals\n%d\n" % len(quads))
    f.writelines(" ".join(str(x + 1) for x in q) + " %d\n" % r for q, r in quads)
    f.write("Hexahedra\n%d\n" % len(hexes))
    f.writelines(" ".join(str(x + 1) for x in h) + " 1\n" for h in hexes)
    f.write("End\n")
