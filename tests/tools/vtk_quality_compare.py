#!/usr/bin/python3
"""Compares the quality arrays pam's `quality -o out.vtk` wrote ("quality:<metric>")
with VTK's own vtkMeshQuality (Verdict) on the same cells, or, for metrics VTK
does not have, with an independent computation through VTK's cell classes.

Prints one line per (element type, metric): the largest relative difference
|ours - reference| / max(|reference|, scale), scale 1 for dimensionless metrics
and the largest |reference| for dimensional ones (volume, area, jacobian).
Exits 1 when any difference exceeds --tol (default 1e-9), 2 when a compared
metric is missing from the file.

usage: vtk_quality_compare.py OUT.vtk [--tol T] [--list]
"""
import argparse
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

VTK_TRIANGLE, VTK_QUAD, VTK_TETRA, VTK_HEXAHEDRON = 5, 9, 10, 12

# (cell type, pam metric) -> vtkMeshQuality measure (Set<Kind>QualityMeasureTo<Measure>)
VERDICT = {
    (VTK_TETRA, "radius_ratio"): ("Tet", "RadiusRatio"),
    (VTK_TETRA, "aspect_ratio"): ("Tet", "AspectRatio"),
    (VTK_TETRA, "mean_ratio"): ("Tet", "Shape"),
    (VTK_TETRA, "scaled_jacobian"): ("Tet", "ScaledJacobian"),
    (VTK_TETRA, "jacobian"): ("Tet", "Jacobian"),
    (VTK_TETRA, "edge_ratio"): ("Tet", "EdgeRatio"),
    (VTK_TETRA, "volume"): ("Tet", "Volume"),
    (VTK_TRIANGLE, "min_angle"): ("Triangle", "MinAngle"),
    (VTK_TRIANGLE, "max_angle"): ("Triangle", "MaxAngle"),
    (VTK_TRIANGLE, "aspect_ratio"): ("Triangle", "AspectRatio"),
    (VTK_TRIANGLE, "scaled_jacobian"): ("Triangle", "ScaledJacobian"),
    (VTK_TRIANGLE, "edge_ratio"): ("Triangle", "EdgeRatio"),
    (VTK_TRIANGLE, "area"): ("Triangle", "Area"),
    (VTK_QUAD, "scaled_jacobian"): ("Quad", "ScaledJacobian"),
    (VTK_QUAD, "shape"): ("Quad", "Shape"),
    (VTK_QUAD, "skew"): ("Quad", "Skew"),
    (VTK_QUAD, "condition"): ("Quad", "Condition"),
    (VTK_QUAD, "edge_ratio"): ("Quad", "EdgeRatio"),
    (VTK_QUAD, "taper"): ("Quad", "Taper"),
    (VTK_QUAD, "stretch"): ("Quad", "Stretch"),
    (VTK_QUAD, "jacobian"): ("Quad", "Jacobian"),
    (VTK_QUAD, "area"): ("Quad", "Area"),
    (VTK_HEXAHEDRON, "scaled_jacobian"): ("Hex", "ScaledJacobian"),
    (VTK_HEXAHEDRON, "shape"): ("Hex", "Shape"),
    (VTK_HEXAHEDRON, "skew"): ("Hex", "Skew"),
    (VTK_HEXAHEDRON, "condition"): ("Hex", "Condition"),
    (VTK_HEXAHEDRON, "taper"): ("Hex", "Taper"),
    (VTK_HEXAHEDRON, "stretch"): ("Hex", "Stretch"),
    (VTK_HEXAHEDRON, "jacobian"): ("Hex", "Jacobian"),
}
# Metrics whose VTK 9.1 definition differs from ours (docs/metrics.md says
# why): compared against an independent computation, and VTK's difference is
# printed for information only.
VTK_DIFFERS = {
    (VTK_TETRA, "min_dihedral"): ("Tet", "MinAngle"),
    (VTK_HEXAHEDRON, "volume"): ("Hex", "Volume"),
    (VTK_HEXAHEDRON, "edge_ratio"): ("Hex", "EdgeRatio"),
}
DIMENSIONAL = {"volume", "area", "jacobian"}
TYPE_NAMES = {VTK_TRIANGLE: "triangles", VTK_QUAD: "quadrilaterals", VTK_TETRA: "tetrahedra",
              VTK_HEXAHEDRON: "hexahedra"}


def verdict_values(grid, kind, measure):
    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    getattr(q, f"Set{kind}QualityMeasureTo{measure}")()
    q.Update()
    return vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality")).astype(float)


def cell_points(grid, c):
    ids = grid.GetCell(c).GetPointIds()
    return np.array([grid.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())])


def tet_radius_edge(p):
    centre = [0.0, 0.0, 0.0]
    r2 = vtk.vtkTetra.Circumsphere(*[tuple(x) for x in p], centre)
    edges = [np.linalg.norm(p[i] - p[j]) for i in range(4) for j in range(i + 1, 4)]
    return math.sqrt(r2) / min(edges)


def tri_radius_edge(p):
    # vtkTriangle.Circumcircle works in 2D: project onto the triangle's plane.
    e1 = p[1] - p[0]
    n = np.cross(e1, p[2] - p[0])
    u = e1 / np.linalg.norm(e1)
    v = np.cross(n / np.linalg.norm(n), u)
    q = [(float(np.dot(x - p[0], u)), float(np.dot(x - p[0], v))) for x in p]
    centre = [0.0, 0.0]
    r2 = vtk.vtkTriangle.Circumcircle(q[0], q[1], q[2], centre)
    edges = [np.linalg.norm(p[i] - p[(i + 1) % 3]) for i in range(3)]
    return math.sqrt(r2) / min(edges)


def tet_max_dihedral(p):
    best = 0.0
    for i in range(4):
        for j in range(i + 1, 4):
            k, l = [m for m in range(4) if m not in (i, j)]
            e = p[j] - p[i]
            n1, n2 = np.cross(e, p[k] - p[i]), np.cross(e, p[l] - p[i])
            c = np.dot(n1, n2) / (np.linalg.norm(n1) * np.linalg.norm(n2))
            best = max(best, math.degrees(math.acos(max(-1.0, min(1.0, c)))))
    return best


def tet_min_dihedral(p):
    best = 180.0
    for i in range(4):
        for j in range(i + 1, 4):
            k, l = [m for m in range(4) if m not in (i, j)]
            e = p[j] - p[i]
            n1, n2 = np.cross(e, p[k] - p[i]), np.cross(e, p[l] - p[i])
            c = np.dot(n1, n2) / (np.linalg.norm(n1) * np.linalg.norm(n2))
            best = min(best, math.degrees(math.acos(max(-1.0, min(1.0, c)))))
    return best


def hex_trilinear_volume(p):
    # The integral of det J of the trilinear map: 2x2x2 Gauss points are exact
    # (det J has degree at most 2 in each parametric coordinate).
    g = 1.0 / math.sqrt(3.0)
    signs = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                      [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)
    total = 0.0
    for r in (-g, g):
        for s in (-g, g):
            for t in (-g, g):
                dn = np.empty((8, 3))
                for i, (a, b, c) in enumerate(signs):
                    dn[i] = [a * (1 + b * s) * (1 + c * t), b * (1 + a * r) * (1 + c * t), c * (1 + a * r) * (1 + b * s)]
                total += np.linalg.det(p.T @ (dn / 8.0))
    return total


def hex_edge_ratio(p):
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
    lengths = [np.linalg.norm(p[a] - p[b]) for a, b in edges]
    return max(lengths) / min(lengths)


INDEPENDENT = {
    (VTK_TETRA, "min_dihedral"): tet_min_dihedral,
    (VTK_HEXAHEDRON, "volume"): hex_trilinear_volume,
    (VTK_HEXAHEDRON, "edge_ratio"): hex_edge_ratio,
    (VTK_TETRA, "radius_edge"): tet_radius_edge,
    (VTK_TRIANGLE, "radius_edge"): tri_radius_edge,
    (VTK_TETRA, "max_dihedral"): tet_max_dihedral,
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--tol", type=float, default=1e-9)
    args = ap.parse_args()

    reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(args.mesh)
    reader.ReadAllScalarsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    grid = reader.GetOutput()
    types = np.array([grid.GetCellType(c) for c in range(grid.GetNumberOfCells())])
    cd = grid.GetCellData()
    ours_by_name = {}
    for a in range(cd.GetNumberOfArrays()):
        name = cd.GetArrayName(a)
        if name and name.startswith("quality:"):
            ours_by_name[name[len("quality:"):]] = vtk_to_numpy(cd.GetArray(a)).astype(float)
    if not ours_by_name:
        print(f"{args.mesh}: no quality:* cell arrays", file=sys.stderr)
        return 2

    status = ours_by_name.get("status")
    valid = np.ones(len(types), dtype=bool) if status is None else status == 0
    skipped = int((~valid).sum())
    if skipped:
        print(f"{args.mesh}: {skipped} degenerate or inverted cells left out (VTK clamps their values differently)")
    failed = False
    compared = 0
    for (ctype, metric) in list(VERDICT) + list(INDEPENDENT):
        mask = (types == ctype) & valid
        if not mask.any():
            continue
        if metric not in ours_by_name:
            print(f"{TYPE_NAMES[ctype]} {metric}: missing from {args.mesh}", file=sys.stderr)
            return 2
        ours = ours_by_name[metric][mask]
        if (ctype, metric) in VERDICT:
            ref = verdict_values(grid, *VERDICT[(ctype, metric)])[mask]
            source = "vtkMeshQuality " + "".join(VERDICT[(ctype, metric)])
        else:
            fn = INDEPENDENT[(ctype, metric)]
            ref = np.array([fn(cell_points(grid, c)) for c in np.nonzero(mask)[0]])
            source = "independent (vtk cell classes)"
        scale = np.max(np.abs(ref)) if metric in DIMENSIONAL else 1.0
        rel = np.abs(ours - ref) / np.maximum(np.abs(ref), scale)
        worst = float(np.max(rel))
        status = "ok" if worst <= args.tol else "DIFFERS"
        failed |= worst > args.tol
        compared += 1
        print(f"{TYPE_NAMES[ctype]:15s} {metric:16s} cells {int(mask.sum()):6d}  max rel diff {worst:.3e}  {status}  ({source})")
    for (ctype, metric), measure in VTK_DIFFERS.items():
        mask = (types == ctype) & valid
        if not mask.any() or metric not in ours_by_name:
            continue
        ref = verdict_values(grid, *measure)[mask]
        rel = np.abs(ours_by_name[metric][mask] - ref) / np.maximum(np.abs(ref), 1e-300)
        print(f"{TYPE_NAMES[ctype]:15s} {metric:16s} vs vtkMeshQuality {''.join(measure)}: max rel diff "
              f"{float(np.max(rel)):.3e}, {int((rel > args.tol).sum())} cells differ (documented, not a failure)")
    if compared == 0:
        print(f"{args.mesh}: nothing to compare", file=sys.stderr)
        return 2
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
