#!/usr/bin/python3
"""A box [0,4] x [0,4] x [0,4*sz] of n^3 Kuhn cubes (six positive tets
each), classified on the box model as tests/e2e/invariants.bats makes it:
tets ref 1, boundary triangles on face 1 + 2*axis + side, edges on edge
1 + 4*axis + offsets, corners = vertex 1 + ix + 2 iy + 4 iz (node refs).
n = 1 is the model's geometry mesh.

usage: make_box.py OUT.mesh N SZ
"""
import itertools
import sys

path, n, sz = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
L = (4.0, 4.0, 4.0 * sz)
idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
nodes = [(i * L[0] / n, j * L[1] / n, k * L[2] / n) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]


def det(a, b, c, d):
    u = [b[t] - a[t] for t in range(3)]; v = [c[t] - a[t] for t in range(3)]; w = [d[t] - a[t] for t in range(3)]
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])


tets = []
for i, j, k in itertools.product(range(n), repeat=3):
    for perm in itertools.permutations(range(3)):
        p = [i, j, k]; t = [idx(*p)]
        for a in perm:
            p[a] += 1; t.append(idx(*p))
        if det(*[nodes[v] for v in t]) < 0: t[2], t[3] = t[3], t[2]
        tets.append((t, 1))
faces = {}
for t, r in tets:
    for f in ((t[1], t[2], t[3]), (t[0], t[3], t[2]), (t[0], t[1], t[3]), (t[0], t[2], t[1])):
        faces.setdefault(tuple(sorted(f)), []).append(f)
on = lambda v, a: nodes[v][a] in (0.0, L[a])
tris = []
for key in sorted(faces):
    if len(faces[key]) != 1: continue
    f = faces[key][0]
    a = next(a for a in range(3) if all(nodes[v][a] == nodes[f[0]][a] for v in f) and on(f[0], a))
    tris.append((f, 1 + 2 * a + (nodes[f[0]][a] == L[a])))
edges = []
for a in range(3):
    b, c = [x for x in range(3) if x != a]
    for sb, sc in itertools.product((0, 1), repeat=2):
        for s in range(n):
            p = [0, 0, 0]; p[b] = sb * n; p[c] = sc * n; p[a] = s; q = list(p); q[a] += 1
            edges.append(((idx(*p), idx(*q)), 1 + 4 * a + sb + 2 * sc))
corners = [idx(i * n, j * n, k * n) for k in (0, 1) for j in (0, 1) for i in (0, 1)]
refs = [0] * len(nodes)
for c in corners:
    x, y, z = nodes[c]; refs[c] = 1 + int(x == L[0]) + 2 * int(y == L[1]) + 4 * int(z == L[2])
with open(path, "w") as out:
    out.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(nodes))
    for p, r in zip(nodes, refs): out.write("%r %r %r %d\n" % (p + (r,)))
    for name, elems in (("Edges", edges), ("Triangles", tris), ("Tetrahedra", tets)):
        out.write("%s\n%d\n" % (name, len(elems)))
        for e, r in elems: out.write(" ".join(str(v + 1) for v in e) + " %d\n" % r)
    out.write("Corners\n%d\n%s\nEnd\n" % (len(corners), "\n".join(str(c + 1) for c in corners)))
