#!/usr/bin/python3
"""lshape's leg, looked at through its profile (docs/hexsheet.md, "Why
splits alone do not bring the leg within the gate"):

    bench/hexsheet/lshape_leg.py chords MESH OLD_MESH
        the chords of MESH's profile (the quads at z = 0; ASCII MEDIT, node
        for node with OLD_MESH): per chord its quads, the mean, least and
        largest AR along its axis (equation (3) with the z thickness of 1),
        how many are below 0.6 and above 2, and its size ratio along the
        axis against OLD_MESH (least, geometric mean, largest); then the
        count of chords with hexes on both sides of [0.6, 2].
    bench/hexsheet/lshape_leg.py affine OLD_MESH LEG_X OUT
        OLD_MESH with the leg stretched affinely to length LEG_X (x > 4.4
        mapped from [4.4, 12] onto [4.4, LEG_X], the rest kept): a test
        input, the copy without the arc-length placement along the bottom.
    bench/hexsheet/lshape_leg.py end OLD_MESH LEG_X OUT
        OLD_MESH with only the leg's end face moved to x = LEG_X (the nodes at
        x = 12), every other node where it was: a test input, the copy a
        reassignment would make that keeps each node still on its entity.
    bench/hexsheet/lshape_leg.py perturb MESH SEED OUT
        MESH (ASCII MEDIT) with each coordinate that is not an integer moved
        by one ulp up or down, in two of three cases (a fixed pseudo-random
        pattern per SEED): inputs that differ by rounding only.

A survey, not a test.
"""
import math
import sys


def read_medit(path):
    toks = open(path).read().split()
    pts, quads, i = [], [], 0
    while i < len(toks):
        if toks[i] == "Vertices":
            n = int(toks[i + 1])
            i += 2
            for _ in range(n):
                pts.append(tuple(float(x) for x in toks[i:i + 3]))
                i += 4
        elif toks[i] == "Quadrilaterals":
            n = int(toks[i + 1])
            i += 2
            for _ in range(n):
                quads.append([int(x) - 1 for x in toks[i:i + 4]])
                i += 5
        else:
            i += 1
    return pts, quads


def chords(mesh, old_mesh):
    pts, quads = read_medit(mesh)
    old, _ = read_medit(old_mesh)
    profile = [q for q in quads if all(abs(pts[n][2]) < 1e-9 for n in q)]
    parent = {}

    def find(e):
        while parent.setdefault(e, e) != e:
            e = parent[e]
        return e

    def key(a, b):
        return (min(a, b), max(a, b))

    for q in profile:  # opposite edges of a quad are one chord's axis edges
        for i in (0, 1):
            parent[find(key(q[i], q[i + 1]))] = find(key(q[i + 2], q[(i + 3) % 4]))
    members = {}
    for q in profile:
        for i in (0, 1):
            members.setdefault(find(key(q[i], q[i + 1])), []).append((q, i))

    def length(p, a, b):
        return math.dist(p[a][:2], p[b][:2])

    rows = []
    for items in members.values():
        ars, ratios = [], []
        for q, i in items:
            along = (length(pts, q[i], q[i + 1]) + length(pts, q[i + 2], q[(i + 3) % 4])) / 2
            across = (length(pts, q[i + 1], q[i + 2]) + length(pts, q[(i + 3) % 4], q[i])) / 2
            ars.append((across + 1) / (2 * along))
            ratios.append(along / ((length(old, q[i], q[i + 1]) + length(old, q[i + 2], q[(i + 3) % 4])) / 2))
        gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
        rows.append((sum(ars) / len(ars), len(items), min(ars), max(ars), sum(a < 0.6 for a in ars),
                     sum(a > 2 for a in ars), min(ratios), gm, max(ratios)))
    rows.sort()
    print("| mean AR | quads | least | largest | below 0.6 | above 2 | size ratio (least / mean / largest) |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %.2f | %d | %.2f | %.2f | %d | %d | %.2f / %.2f / %.2f |" % r)
    both = sum(r[4] > 0 and r[5] > 0 for r in rows)
    only = sum(r[4] == r[1] for r in rows)
    print("%d chords; %d with every quad below 0.6; %d with quads both below 0.6 and above 2" % (len(rows), only, both))


def rewrite_vertices(mesh, out, vertex_line):
    """A copy of the MEDIT file with each Vertices line replaced by
    vertex_line(its tokens), every other line as it was."""
    lines = open(mesh).read().split("\n")
    o, i = [], 0
    while i < len(lines):
        o.append(lines[i])
        if lines[i].strip() == "Vertices":
            n = int(lines[i + 1])
            o.append(lines[i + 1])
            i += 2
            for _ in range(n):
                o.append(vertex_line(lines[i].split()))
                i += 1
            continue
        i += 1
    open(out, "w").write("\n".join(o))


def affine(old_mesh, leg_x, out):
    def stretched(t):
        x = float(t[0])
        if x > 4.4:
            x = 4.4 + (x - 4.4) * (leg_x - 4.4) / (12 - 4.4)
        return "%.17g %s %s %s" % (x, t[1], t[2], t[3])
    rewrite_vertices(old_mesh, out, stretched)


def end(old_mesh, leg_x, out):
    def moved(t):
        x = float(t[0])
        return "%.17g %s %s %s" % (leg_x if abs(x - 12) < 1e-9 else x, t[1], t[2], t[3])
    rewrite_vertices(old_mesh, out, moved)


def perturb(mesh, seed, out):
    state = [seed]

    def nudged(t):
        c = []
        for x in map(float, t[:3]):
            state[0] = (state[0] * 1103515245 + 12345) % 2**31
            k = state[0]
            if x != 0 and (k >> 8) % 3 != 0 and abs(x - round(x)) > 1e-12:
                x = math.nextafter(x, math.inf if (k >> 4) % 2 else -math.inf)
            c.append("%.17g" % x)
        return " ".join(c + [t[3]])
    rewrite_vertices(mesh, out, nudged)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "chords":
        chords(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 5 and sys.argv[1] == "affine":
        affine(sys.argv[2], float(sys.argv[3]), sys.argv[4])
    elif len(sys.argv) == 5 and sys.argv[1] == "end":
        end(sys.argv[2], float(sys.argv[3]), sys.argv[4])
    elif len(sys.argv) == 5 and sys.argv[1] == "perturb":
        perturb(sys.argv[2], int(sys.argv[3]), sys.argv[4])
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
