#!/usr/bin/python3
"""Writes a mesh's own spacing as a MEDIT .sol size map (SolAtVertices, one
scalar per node): the mean length of the edges at each node over the
triangles (2D) or tets, an edge counted once per element holding it, as
pam's size/local_edge_length.h measures it (refine --packing --size-from
takes the same for a 2D mesh; a volume mesh's surface nodes are measured
along its boundary triangles there, not here). For plain refine with the
spacing the packing uses: refine --size-field OUT.sol on a copy of MESH
(same node ids).

  spacing_sol.py MESH.mesh OUT.sol"""
import sys


def read_medit(path):
    """Vertices and the top-dimension elements of an ASCII MEDIT mesh."""
    words = open(path).read().split()
    i, dim, points, elements = 0, 3, [], {}
    sizes = {"Triangles": 3, "Tetrahedra": 4}
    while i < len(words):
        w = words[i]
        if w == "Dimension":
            dim = int(words[i + 1]); i += 2
        elif w == "Vertices":
            n = int(words[i + 1]); i += 2
            for _ in range(n):
                points.append([float(x) for x in words[i:i + dim]]); i += dim + 1
        elif w in sizes:
            n, k = int(words[i + 1]), sizes[w]; i += 2
            elements[w] = [[int(x) - 1 for x in words[i + j * (k + 1):i + j * (k + 1) + k]] for j in range(n)]
            i += n * (k + 1)
        else:
            i += 1
    return dim, points, elements.get("Tetrahedra") or elements.get("Triangles") or []


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    dim, points, elements = read_medit(sys.argv[1])
    total = [0.0] * len(points)
    count = [0] * len(points)
    for e in elements:
        for a in range(len(e)):
            for b in range(a + 1, len(e)):
                p, q = points[e[a]], points[e[b]]
                length = sum((x - y) ** 2 for x, y in zip(p, q)) ** 0.5
                for n in (e[a], e[b]):
                    total[n] += length
                    count[n] += 1
    measured = [t / c for t, c in zip(total, count) if c]
    mean = sum(measured) / len(measured)
    with open(sys.argv[2], "w") as f:
        f.write(f"MeshVersionFormatted 2\n\nDimension {dim}\n\nSolAtVertices\n{len(points)}\n1 1\n")
        for t, c in zip(total, count):
            f.write(f"{t / c if c else mean:.17g}\n")
        f.write("\nEnd\n")


if __name__ == "__main__":
    main()
