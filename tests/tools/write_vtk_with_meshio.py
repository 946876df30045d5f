#!/usr/bin/python3
"""Writes REFERENCE.msh (a gmsh MSH 4.1 file meshio can read) as a VTK legacy
file with meshio's own writer, so pam's reader is tested on files it did not
write. Entity tags become medit:ref (cells; points: the tag of the point
entity at corners, 0 elsewhere), as ARCHITECTURE §2.1 names them.

usage: write_vtk_with_meshio.py REFERENCE.msh OUT.vtk {4.2|5.1} {ascii|binary}
"""
import sys

import meshio
import meshio.vtk._vtk_42 as vtk42
import meshio.vtk._vtk_51 as vtk51
import numpy as np

ref_path, out_path, version, encoding = sys.argv[1:5]
ref = meshio.read(ref_path)
node_refs = np.zeros(len(ref.points), dtype=np.int32)
for block, refs in zip(ref.cells, ref.cell_data["gmsh:geometrical"]):
    if block.type == "vertex":
        node_refs[block.data[:, 0]] = refs
mesh = meshio.Mesh(
    ref.points,
    ref.cells,
    point_data={"medit:ref": node_refs},
    cell_data={"medit:ref": [np.asarray(r, dtype=np.int32) for r in ref.cell_data["gmsh:geometrical"]]},
)
writer = vtk42 if version == "4.2" else vtk51
writer.write(out_path, mesh, binary=(encoding == "binary"))
