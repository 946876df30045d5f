#!/usr/bin/python3
"""Draws the paper's Figure 9 for a 2D mesh as an SVG: each panel a mesh with
the packing's balls B(p, gns(p)/2) at its nodes and its gap triangles (the
circumcentre farther from the triangle's nodes than the largest ball radius
plus beta gns/2, lib/packing/packing_check.h) filled.

  figure9.py OUT.svg BETA TITLE MESH.mesh SPACING.sol [TITLE MESH.mesh SPACING.sol ...]

SPACING.sol: gns at every node of MESH (refine --packing --size-field-out
writes it for its output; spacing_sol.py the original's own for the copy)."""
import sys

sys.path.insert(0, __import__("os").path.dirname(__file__))
from spacing_sol import read_medit  # noqa: E402


def read_sol(path):
    words = open(path).read().split()
    i = words.index("SolAtVertices")
    n = int(words[i + 1])
    return [float(x) for x in words[i + 4:i + 4 + n]]


def circumcentre(a, b, c):
    d = 2 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))
    ux = ((a[0] ** 2 + a[1] ** 2) * (b[1] - c[1]) + (b[0] ** 2 + b[1] ** 2) * (c[1] - a[1]) + (c[0] ** 2 + c[1] ** 2) * (a[1] - b[1])) / d
    uy = ((a[0] ** 2 + a[1] ** 2) * (c[0] - b[0]) + (b[0] ** 2 + b[1] ** 2) * (a[0] - c[0]) + (c[0] ** 2 + c[1] ** 2) * (b[0] - a[0])) / d
    return ux, uy


def panel(title, points, tris, gns, beta, dx, scale, height):
    out, gaps = [], 0
    y = lambda v: height - v * scale  # noqa: E731
    for t in tris:
        a, b, c = (points[k] for k in t)
        cx, cy = circumcentre(a, b, c)
        r = ((cx - a[0]) ** 2 + (cy - a[1]) ** 2) ** 0.5
        g = [gns[k] for k in t]
        gap = r > max(g) / 2 + beta * sum(g) / 6
        gaps += gap
        pts = " ".join(f"{dx + p[0] * scale:.2f},{y(p[1]):.2f}" for p in (a, b, c))
        fill = "#f4a582" if gap else "none"
        out.append(f'<polygon points="{pts}" fill="{fill}" stroke="#404040" stroke-width="0.6"/>')
    for p, g in zip(points, gns):
        out.append(f'<circle cx="{dx + p[0] * scale:.2f}" cy="{y(p[1]):.2f}" r="{g / 2 * scale:.2f}" '
                   'fill="none" stroke="#2166ac" stroke-width="0.5" opacity="0.6"/>')
    out.append(f'<text x="{dx:.1f}" y="{height + 18:.1f}" font-family="sans-serif" font-size="12">'
               f'{title}: {len(tris)} triangles, {gaps} gaps</text>')
    return out


def main():
    if len(sys.argv) < 6 or (len(sys.argv) - 3) % 3:
        sys.exit(__doc__)
    out_path, beta = sys.argv[1], float(sys.argv[2])
    panels = [sys.argv[i:i + 3] for i in range(3, len(sys.argv), 3)]
    meshes = [(t, *read_medit(m)[1:], read_sol(s)) for t, m, s in panels]
    extent_x = max(max(p[0] for p in pts) for _, pts, _, _ in meshes)
    extent_y = max(max(p[1] for p in pts) for _, pts, _, _ in meshes)
    scale = 300 / extent_y
    width = (extent_x * scale + 30) * len(meshes)
    body = []
    for i, (title, pts, tris, gns) in enumerate(meshes):
        body += panel(title, pts, tris, gns, beta, 10 + i * (extent_x * scale + 30), scale, extent_y * scale + 10)
    with open(out_path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{extent_y * scale + 40:.0f}">\n')
        f.write("\n".join(body))
        f.write("\n</svg>\n")


if __name__ == "__main__":
    main()
