#!/usr/bin/python3
"""Writes perturbed structured grids as VTK legacy files (double coordinates),
one per element type, for the agreement test against vtkMeshQuality:
  tets.vtk (6 tets per cube), tris.vtk (planar, 2 per square),
  surface_tris.vtk (a bumped surface in 3D), quads.vtk (planar),
  surface_quads.vtk (3D), hexes.vtk.
The perturbation is a fixed-seed fraction of the grid spacing, small enough
that no element inverts.

usage: make_random_meshes.py OUTDIR [N]   (N cells per side, default 12)
"""
import random
import sys

import vtk

VTK_TRIANGLE, VTK_QUAD, VTK_TETRA, VTK_HEXAHEDRON = 5, 9, 10, 12


def write(path, points, cells, cell_type):
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(*p)
    grid = vtk.vtkUnstructuredGrid()
    grid.SetPoints(pts)
    for c in cells:
        ids = vtk.vtkIdList()
        for i in c:
            ids.InsertNextId(i)
        grid.InsertNextCell(cell_type, ids)
    w = vtk.vtkUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    w.SetFileTypeToASCII()
    w.Write()


def grid2(n, amp, rng, surface):
    h = 1.0 / n
    pts = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = i * h, j * h
            if 0 < i < n and 0 < j < n:
                x += rng.uniform(-amp, amp) * h
                y += rng.uniform(-amp, amp) * h
            z = 0.3 * (x * x - y * y) + 0.2 * x * y if surface else 0.0
            pts.append((x, y, z))
    return pts


def grid3(n, amp, rng):
    h = 1.0 / n
    pts = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                p = [i * h, j * h, k * h]
                if 0 < i < n and 0 < j < n and 0 < k < n:
                    p = [c + rng.uniform(-amp, amp) * h for c in p]
                pts.append(tuple(p))
    return pts


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 12
    rng = random.Random(20011)
    node2 = lambda i, j: j * (n + 1) + i
    node3 = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i

    quads = [(node2(i, j), node2(i + 1, j), node2(i + 1, j + 1), node2(i, j + 1)) for j in range(n) for i in range(n)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    for surface in (False, True):
        prefix = "surface_" if surface else ""
        m = 4 * n if not surface else 3 * n
        big_quads = [(j * (m + 1) + i, j * (m + 1) + i + 1, (j + 1) * (m + 1) + i + 1, (j + 1) * (m + 1) + i)
                     for j in range(m) for i in range(m)]
        big_tris = []
        for a, b, c, d in big_quads:
            big_tris += [(a, b, c), (a, c, d)]
        write(f"{out}/{prefix}tris.vtk", grid2(m, 0.2, rng, surface), big_tris, VTK_TRIANGLE)
        write(f"{out}/{prefix}quads.vtk", grid2(m, 0.25, rng, surface), big_quads, VTK_QUAD)

    hexes = [(node3(i, j, k), node3(i + 1, j, k), node3(i + 1, j + 1, k), node3(i, j + 1, k),
              node3(i, j, k + 1), node3(i + 1, j, k + 1), node3(i + 1, j + 1, k + 1), node3(i, j + 1, k + 1))
             for k in range(n) for j in range(n) for i in range(n)]
    write(f"{out}/hexes.vtk", grid3(n, 0.2, rng), hexes, VTK_HEXAHEDRON)

    # Six tetrahedra around the main diagonal 0-6 of each cube (Kuhn split),
    # each listed positively oriented.
    tets = []
    paths = [(1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)]
    for hx in hexes:
        for a, b in paths:
            tets.append((hx[0], hx[a], hx[b], hx[6]))
    write(f"{out}/tets.vtk", grid3(n, 0.15, rng), tets, VTK_TETRA)


if __name__ == "__main__":
    main()
