#!/usr/bin/python3
"""Where the gaps a packing pass left are: the tets of MESH (ASCII MEDIT)
whose circumradius exceeds the largest of their nodes' radii plus the mean
radius (the gap test at beta 1, gns from SPACING.sol, refine --packing
--size-field-out), counted by how many of their faces are boundary
triangles and, for those with one, by whether the circumcentre lies beyond
that face and whether the face is a gap itself (its circumradius over its
nodes' largest radius plus their mean).

    bench/packing/gaps_left.py MESH SPACING.sol"""
import collections
import sys


def read_medit(path):
    words = open(path).read().split()
    out, i = {}, 0
    sizes = {"Vertices": 4, "Triangles": 4, "Tetrahedra": 5}
    while i < len(words):
        key = words[i]
        if key in sizes:
            n, k = int(words[i + 1]), sizes[key]
            vals = words[i + 2:i + 2 + k * n]
            conv = float if key == "Vertices" else int
            out[key] = [tuple(conv(x) for x in vals[j * k:(j + 1) * k]) for j in range(n)]
            i += 2 + k * n
        else:
            i += 1
    return out


def sub(p, q):
    return (p[0] - q[0], p[1] - q[1], p[2] - q[2])


def dot(p, q):
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def cross(p, q):
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def tet_circumcentre(a, b, c, d):
    u, w, z = sub(b, a), sub(c, a), sub(d, a)
    det = dot(u, cross(w, z))
    if det == 0:
        return None
    num = [0.0, 0.0, 0.0]
    for coef, v in ((dot(u, u), cross(w, z)), (dot(w, w), cross(z, u)), (dot(z, z), cross(u, w))):
        for k in range(3):
            num[k] += coef * v[k]
    return tuple(a[k] + num[k] / (2 * det) for k in range(3))


def triangle_circumradius(a, b, c):
    ab, ac = sub(b, a), sub(c, a)
    n = cross(ab, ac)
    n2 = dot(n, n)
    x = tuple((dot(ac, ac) * cross(n, ab)[k] + dot(ab, ab) * cross(ac, n)[k]) / (2 * n2) for k in range(3))
    return dot(x, x) ** 0.5


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    m = read_medit(sys.argv[1])
    words = open(sys.argv[2]).read().split()
    j = words.index("SolAtVertices")
    n = int(words[j + 1])
    g = [float(x) for x in words[j + 4:j + 4 + n]]
    X = [v[:3] for v in m["Vertices"]]
    faces = {tuple(sorted(t[k] - 1 for k in range(3))) for t in m.get("Triangles", [])}
    gaps, by_faces, one_face = 0, collections.Counter(), collections.Counter()
    for t in m["Tetrahedra"]:
        v = [t[k] - 1 for k in range(4)]
        P = [X[k] for k in v]
        cc = tet_circumcentre(*P)
        if cc is None:
            continue
        gs = [g[k] for k in v]
        if dot(sub(cc, P[0]), sub(cc, P[0])) ** 0.5 <= 0.5 * max(gs) + 0.5 * sum(gs) / 4:
            continue
        gaps += 1
        bf = [opp for opp in range(4) if tuple(sorted(v[k] for k in range(4) if k != opp)) in faces]
        by_faces[len(bf)] += 1
        if len(bf) == 1:
            opp = bf[0]
            f = [P[k] for k in range(4) if k != opp]
            beyond = dot(sub(P[opp], f[0]), cross(sub(f[1], f[0]), sub(f[2], f[0]))) * \
                dot(sub(cc, f[0]), cross(sub(f[1], f[0]), sub(f[2], f[0]))) < 0
            gf = [gs[k] for k in range(4) if k != opp]
            face_gap = triangle_circumradius(*f) > 0.5 * max(gf) + 0.5 * sum(gf) / 3
            one_face[("circumcentre beyond the face" if beyond else "circumcentre on the tet's side",
                      "face a gap" if face_gap else "face no gap")] += 1
    print(f"{gaps} gap tets; by boundary faces: " + ", ".join(f"{k}: {by_faces[k]}" for k in sorted(by_faces)))
    for key, count in sorted(one_face.items()):
        print(f"  one boundary face, {key[0]}, {key[1]}: {count}")


if __name__ == "__main__":
    main()
