#!/usr/bin/python3
"""Radius-edge ratios (circumradius / shortest edge) of the tets of a MEDIT
mesh, optionally after an affine stretch of the nodes, the copy a pure
stretch of the model gives. Prints tets, max ratio and the count above a
bound:  radius_edge.py MESH [--stretch SX SY SZ] [--bound 2.5]"""

import argparse

import numpy as np


def read_medit(path):
    with open(path) as f:
        words = f.read().split()
    i = 0
    points = tets = None
    while i < len(words):
        w = words[i]
        if w == "Vertices":
            n = int(words[i + 1])
            a = np.array(words[i + 2:i + 2 + 4 * n], float).reshape(n, 4)
            points = a[:, :3]
            i += 2 + 4 * n
        elif w == "Tetrahedra":
            n = int(words[i + 1])
            tets = np.array(words[i + 2:i + 2 + 5 * n], int).reshape(n, 5)[:, :4] - 1
            i += 2 + 5 * n
        else:
            i += 1
    return points, tets


def radius_edge(points, tets):
    p = points[tets]
    a = p[:, 1] - p[:, 0]
    b = p[:, 2] - p[:, 0]
    c = p[:, 3] - p[:, 0]
    # circumcentre offset from p0: solves 2 [a b c]^T x = [|a|^2 |b|^2 |c|^2]
    m = np.stack([a, b, c], axis=1)
    rhs = 0.5 * np.stack([(a * a).sum(1), (b * b).sum(1), (c * c).sum(1)], axis=1)
    x = np.linalg.solve(m, rhs[:, :, None])[:, :, 0]
    radius = np.linalg.norm(x, axis=1)
    edges = [p[:, i] - p[:, j] for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))]
    shortest = np.min([np.linalg.norm(e, axis=1) for e in edges], axis=0)
    return radius / shortest


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("mesh")
    ap.add_argument("--stretch", nargs=3, type=float, default=[1, 1, 1])
    ap.add_argument("--bound", type=float, default=2.5)
    args = ap.parse_args()
    points, tets = read_medit(args.mesh)
    ratio = radius_edge(points * np.array(args.stretch), tets)
    print(f"tets {len(tets)} max_radius_edge {ratio.max():.3f} "
          f"above_{args.bound:g} {(ratio > args.bound).sum()}")


if __name__ == "__main__":
    main()
