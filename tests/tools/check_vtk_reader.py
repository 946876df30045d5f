#!/usr/bin/python3
"""Checks a .vtk file pam wrote with two readers pam does not share code with:
meshio and VTK's own vtkUnstructuredGridReader.

usage: check_vtk_reader.py OURS.vtk REFERENCE.msh [--binary] [--no-refs]

--no-refs: the mesh came from a file without refs (gmsh's own .vtk), so
medit:ref is all zeros and only geometry and connectivity are compared.

REFERENCE.msh is the same mesh as gmsh itself saved it (MSH 4.1 without
parametric coordinates, which meshio cannot read); meshio reads it as the
reference. Exits 0 when everything agrees, 1 with one line per disagreement.
"""
import sys

import meshio
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def cells_with_refs(mesh, ref_name):
    """Sorted (type, sorted node ids, ref) of every cell: order-free."""
    rows = []
    for block, refs in zip(mesh.cells, mesh.cell_data[ref_name]):
        for nodes, ref in zip(block.data, np.asarray(refs).reshape(-1)):
            rows.append((block.type, tuple(sorted(int(n) for n in nodes)), int(ref)))
    return sorted(rows)


def main():
    ours_path, ref_path = sys.argv[1], sys.argv[2]
    want_binary = "--binary" in sys.argv[3:]
    check_refs = "--no-refs" not in sys.argv[3:]
    problems = []

    with open(ours_path, "rb") as f:
        header = f.read(200).split(b"\n")
    mode = header[2].strip() if len(header) > 2 else b""
    if mode != (b"BINARY" if want_binary else b"ASCII"):
        problems.append(f"line 3 is {mode!r}, expected {'BINARY' if want_binary else 'ASCII'}")

    ours = meshio.read(ours_path)
    ref = meshio.read(ref_path)

    # Coordinates: pam writes the shortest round-trip text or raw doubles, so
    # they must match what gmsh wrote to the last bit gmsh kept.
    if ours.points.shape != ref.points.shape:
        problems.append(f"points: meshio reads {ours.points.shape}, reference {ref.points.shape}")
    else:
        scale = max(1.0, float(np.abs(ref.points).max()))
        diff = float(np.abs(ours.points - ref.points).max())
        if diff > 1e-15 * scale:
            problems.append(f"coordinates differ from the reference by {diff}")

    def counts(m):
        c = {}
        for b in m.cells:
            c[b.type] = c.get(b.type, 0) + len(b.data)
        return c

    if counts(ours) != counts(ref):
        problems.append(f"cell counts: ours {counts(ours)}, reference {counts(ref)}")

    if "medit:ref" not in ours.cell_data:
        problems.append("meshio finds no medit:ref cell data")
    else:
        ours_cells = cells_with_refs(ours, "medit:ref")
        ref_cells = cells_with_refs(ref, "gmsh:geometrical")
        if not check_refs:
            ours_cells = [(t, n, 0) for t, n, _ in ours_cells]
            ref_cells = sorted((t, n, 0) for t, n, _ in ref_cells)
        if ours_cells != ref_cells:
            problems.append("cells or their medit:ref differ from the reference's entity tags")

    # A corner's node carries its point entity's tag; every other node 0.
    node_refs = ours.point_data.get("medit:ref")
    if node_refs is None:
        problems.append("meshio finds no medit:ref point data")
    else:
        expected = np.zeros(len(ref.points), dtype=np.int64)
        for block, refs in zip(ref.cells, ref.cell_data["gmsh:geometrical"]):
            if block.type == "vertex":
                expected[block.data[:, 0]] = refs
        # meshio gives SCALARS arrays as (n, 1) columns
        if not check_refs:
            expected[:] = 0
        if not np.array_equal(np.asarray(node_refs).reshape(-1).astype(np.int64), expected):
            problems.append("point medit:ref is not the point entity tag at corners and 0 elsewhere")

    # VTK's own reader: same point and cell counts, and the same refs in file order.
    reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(ours_path)
    reader.ReadAllScalarsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    grid = reader.GetOutput()
    n_cells = sum(len(b.data) for b in ours.cells)
    if grid.GetNumberOfPoints() != len(ref.points) or grid.GetNumberOfCells() != n_cells:
        problems.append(f"vtkUnstructuredGridReader reads {grid.GetNumberOfPoints()} points and "
                        f"{grid.GetNumberOfCells()} cells, expected {len(ref.points)} and {n_cells}")
    array = grid.GetCellData().GetArray("medit:ref")
    if array is None:
        problems.append("vtkUnstructuredGridReader finds no medit:ref cell data")
    else:
        meshio_refs = np.concatenate([np.asarray(r).reshape(-1) for r in ours.cell_data["medit:ref"]])
        if not np.array_equal(vtk_to_numpy(array).astype(np.int64), meshio_refs.astype(np.int64)):
            problems.append("VTK and meshio read different medit:ref values")
    points = vtk_to_numpy(grid.GetPoints().GetData()) if grid.GetPoints() else np.zeros((0, 3))
    if points.shape == ours.points.shape and not np.array_equal(points, ours.points):
        problems.append("VTK and meshio read different coordinates")

    for p in problems:
        print(f"{ours_path}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
