"""The tet meshes the remeshing benchmark compares, in and out of the files
each mesher speaks: MEDIT .mesh (pam, gmsh) and TetGen .node/.ele/.face.

A mesh here is a TetMesh: 0-based node coordinates, tets as 0-based node
index 4-tuples with a region ref each, and (when the file has them) boundary
triangles with their face refs. Only what the benchmark measures is kept."""

import os

# MEDIT keywords and the number of integers/reals per entry (3D files).
MEDIT_ENTRY_SIZE = {
    "Vertices": 4, "Edges": 3, "Triangles": 4, "Quadrilaterals": 5,
    "Tetrahedra": 5, "Hexahedra": 9, "Corners": 1, "Ridges": 1,
    "RequiredVertices": 1, "RequiredEdges": 1, "RequiredTriangles": 1,
}


class TetMesh:
    def __init__(self, points, tets, tet_refs, triangles=(), triangle_refs=()):
        self.points = points            # list of (x, y, z)
        self.tets = tets                # list of 4-tuples of 0-based node indices
        self.tet_refs = tet_refs        # list of ints, one per tet
        self.triangles = list(triangles)
        self.triangle_refs = list(triangle_refs)


def read_medit(path):
    with open(path) as f:
        text = f.read()
    if "#" in text:
        text = "\n".join(line.split("#", 1)[0] for line in text.splitlines())
    tokens = text.split()
    blocks = {}
    i = 0
    while i < len(tokens):
        word = tokens[i]
        if word == "End":
            break
        if word in ("MeshVersionFormatted", "Dimension"):
            if word == "Dimension" and tokens[i + 1] != "3":
                raise ValueError(f"'{path}': dimension {tokens[i + 1]}; the benchmark reads 3D meshes")
            i += 2
            continue
        if word not in MEDIT_ENTRY_SIZE:
            raise ValueError(f"'{path}': unexpected MEDIT keyword '{word}'")
        count = int(tokens[i + 1])
        size = MEDIT_ENTRY_SIZE[word]
        start = i + 2
        blocks[word] = tokens[start:start + count * size]
        i = start + count * size
    values = blocks.get("Vertices", [])
    points = [(float(values[k]), float(values[k + 1]), float(values[k + 2]))
              for k in range(0, len(values), 4)]
    values = blocks.get("Tetrahedra", [])
    tets = [(int(values[k]) - 1, int(values[k + 1]) - 1, int(values[k + 2]) - 1, int(values[k + 3]) - 1)
            for k in range(0, len(values), 5)]
    tet_refs = [int(values[k]) for k in range(4, len(values), 5)]
    values = blocks.get("Triangles", [])
    triangles = [(int(values[k]) - 1, int(values[k + 1]) - 1, int(values[k + 2]) - 1)
                 for k in range(0, len(values), 4)]
    triangle_refs = [int(values[k]) for k in range(3, len(values), 4)]
    return TetMesh(points, tets, tet_refs, triangles, triangle_refs)


def write_medit_tets(path, mesh):
    """Nodes and tets only: quality's counts and gates then see tets alone."""
    tmp = path + ".tmp.mesh"
    with open(tmp, "w") as f:
        f.write("MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n%d\n" % len(mesh.points))
        f.write("".join("%.17g %.17g %.17g 0\n" % p for p in mesh.points))
        f.write("\nTetrahedra\n%d\n" % len(mesh.tets))
        f.write("".join("%d %d %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1, r)
                        for t, r in zip(mesh.tets, mesh.tet_refs)))
        f.write("\nEnd\n")
    os.replace(tmp, path)


def write_tetgen(base, mesh):
    """base.node, base.ele (region ref as the tet attribute) and base.face
    (every boundary and interface triangle, its face ref as the marker), all
    1-based, which is what `tetgen -r` needs to rebuild the mesh with its
    boundary and regions."""
    with open(base + ".node", "w") as f:
        f.write("%d 3 0 0\n" % len(mesh.points))
        f.write("".join("%d %.17g %.17g %.17g\n" % ((i + 1,) + p) for i, p in enumerate(mesh.points)))
    with open(base + ".ele", "w") as f:
        f.write("%d 4 1\n" % len(mesh.tets))
        f.write("".join("%d %d %d %d %d %d\n" % (i + 1, t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1, r)
                        for i, (t, r) in enumerate(zip(mesh.tets, mesh.tet_refs))))
    with open(base + ".face", "w") as f:
        f.write("%d 1\n" % len(mesh.triangles))
        f.write("".join("%d %d %d %d %d\n" % (i + 1, t[0] + 1, t[1] + 1, t[2] + 1, r)
                        for i, (t, r) in enumerate(zip(mesh.triangles, mesh.triangle_refs))))


def _table(path):
    with open(path) as f:
        rows = [line.split("#", 1)[0].split() for line in f]
    rows = [r for r in rows if r]
    return [int(v) for v in rows[0]], rows[1:]


def read_tetgen(base):
    """TetGen's base.node/base.ele, renumbered from TetGen's first index
    (0 or 1, as its input) to 0-based; the tet's first attribute is its ref."""
    header, rows = _table(base + ".node")
    rows = rows[:header[0]]
    first = int(rows[0][0])
    points = [(float(r[1]), float(r[2]), float(r[3])) for r in rows]
    header, rows = _table(base + ".ele")
    rows = rows[:header[0]]
    if header[1] != 4:
        raise ValueError(f"'{base}.ele': {header[1]} nodes per tet; the benchmark reads linear tets")
    tets = [tuple(int(v) - first for v in r[1:5]) for r in rows]
    tet_refs = [int(float(r[5])) if header[2] > 0 else 0 for r in rows]
    return TetMesh(points, tets, tet_refs)
