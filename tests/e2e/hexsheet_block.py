#!/usr/bin/python3
"""Writes a block of NX x NY x NZ hexes filling the box [0,LX]x[0,LY]x[0,LZ]
as MEDIT, with its model, for tests/e2e/hexsheet.bats:

  hexsheet_block.py OUT NX NY NZ [LX LY LZ]

OUT/mesh.mesh: the hexes (volume 1), the boundary quads (faces 1..6: x=0,
x=LX, y=0, y=LY, z=0, z=LZ), the box edges as edge elements (refs 1..12) and
the eight corners (node refs 1..8). OUT/model.mesh: the box's geometry mesh
(the same corners, edges and faces, two triangles a face)."""
import sys

out = sys.argv[1]
n = [int(v) for v in sys.argv[2:5]]
size = [float(v) for v in sys.argv[5:8]] if len(sys.argv) > 5 else [float(v) for v in n]


def write(path, nodes, blocks, corners):
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(nodes))
        for p, r in nodes:
            f.write("%r %r %r %d\n" % (p[0], p[1], p[2], r))
        for name, elems in blocks:
            f.write("%s\n%d\n" % (name, len(elems)))
            for e, r in elems:
                f.write(" ".join(str(v + 1) for v in e) + " %d\n" % r)
        f.write("Corners\n%d\n%s\nEnd\n" % (len(corners), "\n".join(str(c + 1) for c in corners)))


def corner_id(a, b, c):
    return a + 2 * b + 4 * c + 1


# The model: corners, the 12 box edges (ref by first corner and axis), faces.
edge_ref = {}
medges = []
for k in range(8):
    for axis, bit in enumerate((1, 2, 4)):
        if not k & bit:
            edge_ref[(k, axis)] = len(medges) + 1
            medges.append(((k, k | bit), len(medges) + 1))
mnodes = [((size[0] * (k & 1), size[1] * ((k >> 1) & 1), size[2] * (k >> 2)), k + 1) for k in range(8)]
faces = {1: (0, 4, 6, 2), 2: (1, 3, 7, 5), 3: (0, 1, 5, 4), 4: (2, 6, 7, 3), 5: (0, 2, 3, 1), 6: (4, 5, 7, 6)}
mtris = []
for f, (a, b, c, d) in faces.items():
    mtris += [((a, b, c), f), ((a, c, d), f)]
write(out + "/model.mesh", mnodes, [("Edges", medges), ("Triangles", mtris)], list(range(8)))


def idx(i, j, k):
    return (k * (n[1] + 1) + j) * (n[0] + 1) + i


nodes, corners = [], []
for k in range(n[2] + 1):
    for j in range(n[1] + 1):
        for i in range(n[0] + 1):
            ends = [v == 0 or v == m for v, m in zip((i, j, k), n)]
            ref = corner_id(i == n[0], j == n[1], k == n[2]) if all(ends) else 0
            if all(ends):
                corners.append(idx(i, j, k))
            nodes.append(((size[0] * i / n[0], size[1] * j / n[1], size[2] * k / n[2]), ref))
hexes, quads, edges = [], [], []
for k in range(n[2]):
    for j in range(n[1]):
        for i in range(n[0]):
            hexes.append(((idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                           idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)), 1))
for j in range(n[1]):
    for k in range(n[2]):
        quads += [((idx(0, j, k), idx(0, j, k + 1), idx(0, j + 1, k + 1), idx(0, j + 1, k)), 1),
                  ((idx(n[0], j, k), idx(n[0], j + 1, k), idx(n[0], j + 1, k + 1), idx(n[0], j, k + 1)), 2)]
for i in range(n[0]):
    for k in range(n[2]):
        quads += [((idx(i, 0, k), idx(i + 1, 0, k), idx(i + 1, 0, k + 1), idx(i, 0, k + 1)), 3),
                  ((idx(i, n[1], k), idx(i, n[1], k + 1), idx(i + 1, n[1], k + 1), idx(i + 1, n[1], k)), 4)]
for i in range(n[0]):
    for j in range(n[1]):
        quads += [((idx(i, j, 0), idx(i, j + 1, 0), idx(i + 1, j + 1, 0), idx(i + 1, j, 0)), 5),
                  ((idx(i, j, n[2]), idx(i + 1, j, n[2]), idx(i + 1, j + 1, n[2]), idx(i, j + 1, n[2])), 6)]
for (k, axis), r in sorted(edge_ref.items()):
    start = [(k >> t) & 1 for t in range(3)]
    for s in range(n[axis]):
        p = [start[t] * n[t] for t in range(3)]
        q = list(p)
        p[axis], q[axis] = s, s + 1
        edges.append(((idx(*p), idx(*q)), r))
write(out + "/mesh.mesh", nodes, [("Edges", edges), ("Quadrilaterals", quads), ("Hexahedra", hexes)], corners)
