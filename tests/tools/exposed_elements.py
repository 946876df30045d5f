#!/usr/bin/python3
"""Counts the elements whose nodes all touch one boundary entity: tets whose
four nodes are all on triangles of one ref, triangles whose three nodes are
all on segments of one ref (coarsen's rule (f), checked by a second
implementation on meshio's reading of the mesh). Exits 1 and lists the
first few when there are any.

    exposed_elements.py MESH
"""

import sys

import meshio


def touching(cells, refs):
    touch = {}
    for element, ref in zip(cells, refs):
        for v in element:
            touch.setdefault(int(v), set()).add(int(ref))
    return touch


def exposed(elements, touch):
    found = []
    for element in elements:
        common = None
        for v in element:
            t = touch.get(int(v), set())
            common = t if common is None else common & t
            if not common:
                break
        if common:
            found.append((list(map(int, element)), sorted(common)))
    return found


def main():
    mesh = meshio.read(sys.argv[1])
    cells, refs = mesh.cells_dict, mesh.cell_data_dict.get("medit:ref", {})
    if "tetra" in cells:
        found = exposed(cells["tetra"], touching(cells.get("triangle", []), refs.get("triangle", [])))
        kind = "tets"
    else:
        found = exposed(cells.get("triangle", []), touching(cells.get("line", []), refs.get("line", [])))
        kind = "triangles"
    print("%s: %d %s with all nodes on one boundary entity" % (sys.argv[1], len(found), kind))
    for element, on in found[:5]:
        print("  nodes %s (0-based), all on ref %s" % (element, on))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
