#!/usr/bin/python3
"""Collapses one quad of the profile of a block written by hexsheet_block.py
(NX x NY x NZ hexes), for tests/e2e/hexsheet.bats: the hexes of column (I, J)
(the quad from node (I, J) to (I+1, J+1), every level along z) go, and the
quad's two opposite corners (I, J) and (I+1, J+1) become one node at its
centre. The profile then has two nodes of valence 3 and one of 6, so its
layers across z turn there and the block is a sweep along z only (as the
crank's board, whose profile is a paved quad mesh); the layers that do not
pass the collapsed quad stay straight. The quads on z=0 and z=LZ follow;
the other faces, edges and corners are the block's.

  hexsheet_collapsed_profile.py BLOCK.mesh OUT.mesh NX NY NZ I J"""
import sys

src, out = sys.argv[1], sys.argv[2]
nx, ny, nz, ci, cj = (int(v) for v in sys.argv[3:8])
assert 0 < ci < nx - 1 and 0 < cj < ny - 1, "the collapsed quad must be inside the profile"

lines = open(src).read().split("\n")
sections, order, corners = {}, [], []
i = 0
while i < len(lines):
    word = lines[i].strip()
    if word in ("Vertices", "Edges", "Quadrilaterals", "Hexahedra", "Corners"):
        n = int(lines[i + 1])
        rows = [lines[i + 2 + k].split() for k in range(n)]
        sections[word] = rows
        order.append(word)
        i += 2 + n
    else:
        i += 1


def idx(i, j, k):
    return (k * (ny + 1) + j) * (nx + 1) + i + 1  # MEDIT numbers from 1


merge = {}  # node -> the node it becomes
points = [[float(v) for v in r[:3]] + [int(r[3])] for r in sections["Vertices"]]
for k in range(nz + 1):
    a, c = idx(ci, cj, k), idx(ci + 1, cj + 1, k)
    pa, pc = points[a - 1], points[c - 1]
    points[a - 1] = [(pa[t] + pc[t]) / 2 for t in range(3)] + [0]
    merge[c] = a
gone = set(merge)
new_id, n = {}, 0
for v in range(1, len(points) + 1):
    if v not in gone:
        n += 1
        new_id[v] = n
for c, a in merge.items():
    new_id[c] = new_id[a]
dropped_hexes = {tuple(sorted((idx(ci, cj, k), idx(ci + 1, cj, k), idx(ci + 1, cj + 1, k), idx(ci, cj + 1, k))))
                 for k in range(nz + 1)}


def keep(word, r):
    nodes = [int(v) for v in r[:-1]]
    if word == "Hexahedra":
        return tuple(sorted(nodes[:4])) not in dropped_hexes
    if word == "Quadrilaterals":
        return tuple(sorted(nodes)) not in dropped_hexes
    return True


with open(out, "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % n)
    for v, p in enumerate(points, 1):
        if v not in gone:
            f.write("%r %r %r %d\n" % (p[0], p[1], p[2], p[3]))
    for word in ("Edges", "Quadrilaterals", "Hexahedra"):
        rows = [r for r in sections.get(word, []) if keep(word, r)]
        f.write("%s\n%d\n" % (word, len(rows)))
        for r in rows:
            f.write(" ".join(str(new_id[int(v)]) for v in r[:-1]) + " " + r[-1] + "\n")
    cs = sections.get("Corners", [])
    f.write("Corners\n%d\n%s\nEnd\n" % (len(cs), "\n".join(str(new_id[int(r[0])]) for r in cs)))
