#!/usr/bin/python3
"""Linear fields for tests/e2e/transfer.bats, written and checked
independently of lib/transfer (meshio reads the meshes, the lineage is read
as JSON here).

  linear_field.py write OLD_MESH OUT.vtk OUT.sol
      OLD_MESH with point fields u (a x + b y + c z + d), g (a vector of
      three linear functions) and m (a symmetric tensor of six), and cell
      field c (a linear function at each element's centroid), as VTK; the
      point fields also as a MEDIT .sol (scalar, vector, symmetric tensor).
  linear_field.py check OLD_MESH NEW_FILE (--lineage LINEAGE.json | --probe NEW_MESH)
      NEW_FILE (.vtk: point data u, g, m; .sol: three fields) holds, at every
      node of the new mesh, the linear fields at the point its values come
      from: through a lineage, a kept or moved node's old node, an inserted
      node's mix of old nodes (its weights on old positions); with --probe,
      the node's own position in NEW_MESH. To 1e-12 relative: each value
      within 1e-12 of the largest magnitude the field has on the old mesh.
      Prints the largest relative error; exit 0 when all hold.
"""
import json
import sys

import meshio
import numpy as np

U = np.array([0.7, -1.3, 2.1]), 5.0
G = np.array([[0.7, -1.3, 2.1], [2.0, 1.0, 0.0], [0.0, 3.0, -1.0]]), np.array([5.0, 0.0, -1.0])
M = (np.array([[1.0, 0.5, 0.0], [0.2, 0.0, 0.3], [2.0, -1.0, 1.0], [0.0, 0.0, 0.4], [-0.3, 0.6, 0.0], [1.1, 0.0, -0.7]]),
     np.array([10.0, 0.0, 12.0, 0.0, 0.5, 11.0]))


def fields_at(points):
    return {"u": points @ U[0] + U[1], "g": points @ G[0].T + G[1], "m": points @ M[0].T + M[1]}


def write(old_path, vtk_path, sol_path):
    old = meshio.read(old_path)
    f = fields_at(old.points)
    cell_data = {"c": [old.points[b.data].mean(axis=1) @ U[0] + U[1] for b in old.cells]}
    if "medit:ref" in old.cell_data:
        cell_data["medit:ref"] = old.cell_data["medit:ref"]
    meshio.Mesh(old.points, old.cells, point_data=f, cell_data=cell_data).write(vtk_path, binary=False)
    with open(sol_path, "w") as out:
        out.write("MeshVersionFormatted 2\n\nDimension 3\n\nSolAtVertices\n%d\n3 1 2 3\n" % len(old.points))
        for k in range(len(old.points)):
            out.write(" ".join(repr(float(v)) for v in [f["u"][k], *f["g"][k], *f["m"][k]]) + "\n")
        out.write("\nEnd\n")


def read_sol(path):
    tokens = open(path).read().split()
    at = tokens.index("SolAtVertices")
    count, nfields = int(tokens[at + 1]), int(tokens[at + 2])
    types = [int(t) for t in tokens[at + 3: at + 3 + nfields]]
    width = sum({1: 1, 2: 3, 3: 6}[t] for t in types)
    values = np.array([float(t) for t in tokens[at + 3 + nfields: at + 3 + nfields + count * width]]).reshape(count, width)
    return {"u": values[:, 0], "g": values[:, 1:4], "m": values[:, 4:10]}


def material_points(old_points, lineage):
    out = np.empty((len(lineage["node_fate"]), 3))
    inserted = {n["node"]: n for n in lineage["inserted"]}
    for n, (fate, source) in enumerate(zip(lineage["node_fate"], lineage["node_source"])):
        name = lineage["node_fates"][fate]
        if name in ("kept", "moved"):
            out[n] = old_points[source]
        elif name == "inserted":
            mix = inserted[n]
            out[n] = np.asarray(mix["weights"]) @ old_points[np.asarray(mix["from"])]
        else:
            raise SystemExit("node %d is %s" % (n, name))
    return out


def check(old_path, new_path, how, where):
    old = meshio.read(old_path)
    if how == "--lineage":
        points = material_points(old.points, json.load(open(where)))
    else:
        points = meshio.read(where).points
    got = read_sol(new_path) if new_path.endswith(".sol") else meshio.read(new_path).point_data
    want = fields_at(points)
    scale = fields_at(old.points)
    worst = 0.0
    for name in ("u", "g", "m"):
        g = np.asarray(got[name], dtype=float).reshape(want[name].shape)
        if g.shape[0] != points.shape[0]:
            raise SystemExit("%s has %d values for %d nodes" % (name, g.shape[0], points.shape[0]))
        err = np.abs(g - want[name]).max() / np.abs(scale[name]).max()
        worst = max(worst, err)
        print("%s: largest error %.3g relative (%d nodes)" % (name, err, points.shape[0]))
    return 0 if worst <= 1e-12 else 1


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(*sys.argv[2:5])
        sys.exit(0)
    sys.exit(check(*sys.argv[2:6]))
