#!/usr/bin/python3
"""Writes the binary cases of the VTK/MSH bad-input corpus (the ASCII ones are
committed as text). Run from anywhere; the files land next to this script.
Each file is deterministic, so rerunning changes nothing."""
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)


# VTK BINARY tetrahedron whose CELLS block stops half way (big-endian int32).
points = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]
vtk = b"# vtk DataFile Version 3.0\nbinary, truncated in CELLS\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
vtk += b"POINTS 4 double\n" + struct.pack(">12d", *points) + b"\n"
vtk += b"CELLS 1 5\n" + struct.pack(">3i", 4, 0, 1)
write("vtk-binary-truncated.vtk", vtk)

# Bytes that are no text format at all (a fixed pseudo-random sequence).
state = 12345
garbage = bytearray()
for _ in range(600):
    state = (1103515245 * state + 12345) % 2**31
    garbage.append(state >> 23)
write("vtk-garbage.vtk", bytes(garbage))

# MSH 4.1 binary (little-endian, size_t = 8): $Nodes announces 4 nodes on one
# volume but the file ends after the first two coordinates.
msh = b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n"
msh += b"$Nodes\n" + struct.pack("<4Q", 1, 4, 1, 4) + struct.pack("<iiiQ", 3, 1, 0, 4)
msh += struct.pack("<4Q", 1, 2, 3, 4) + struct.pack("<6d", 0, 0, 0, 1, 0, 0)
write("msh-binary-truncated.msh", msh)
