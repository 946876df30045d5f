"""Writer for MEDIT ASCII meshes (MeshVersionFormatted 2), the analysis-mesh
format of the examples. Blocks are written in a fixed order so the output is
deterministic."""

import os

KEYWORDS = [
    ("line", "Edges"),
    ("triangle", "Triangles"),
    ("quad", "Quadrilaterals"),
    ("tetra", "Tetrahedra"),
    ("hexahedron", "Hexahedra"),
]


def write(path, points, point_refs, cells, corners, dimension=3):
    """points: list of (x, y, z); point_refs: list of ints, same length;
    cells: type name -> list of (0-based node indices, ref); corners: sorted
    0-based node indices of model vertices. Written to a temporary file and
    renamed, so a failed run leaves no fresh-looking output."""
    tmp = path + ".tmp.mesh"
    with open(tmp, "w") as f:
        f.write("MeshVersionFormatted 2\n\nDimension %d\n\n" % dimension)
        f.write("Vertices\n%d\n" % len(points))
        for p, r in zip(points, point_refs):
            coords = p[:dimension]
            f.write(" ".join("%.17g" % c for c in coords) + " %d\n" % r)
        for name, keyword in KEYWORDS:
            elements = cells.get(name, [])
            if not elements:
                continue
            f.write("\n%s\n%d\n" % (keyword, len(elements)))
            for nodes, ref in elements:
                f.write(" ".join(str(i + 1) for i in nodes) + " %d\n" % ref)
        if corners:
            f.write("\nCorners\n%d\n" % len(corners))
            for i in corners:
                f.write("%d\n" % (i + 1))
        f.write("\nEnd\n")
    os.replace(tmp, path)
