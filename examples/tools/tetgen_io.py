#!/usr/bin/python3
"""The TetGen leg of the booster example, in two steps:

  tetgen_io.py smesh SURFACE.msh -o OUT.smesh
      writes gmsh's surface mesh of the fragments as a TetGen PLC: every
      triangle a facet whose boundary marker is its face tag;
  tetgen_io.py medit SURFACE.msh BASE --model MODEL.msh -o OUT.mesh
      reads TetGen's BASE.node/BASE.ele (run with -A, so each tet carries the
      number of the region it lies in, and -Y, so the surface mesh and its
      node order are kept) and writes the MEDIT analysis mesh: tets with the
      id of the design volume of their region, and gmsh's triangles, lines
      and corners with their entity tags.

A region is matched to the design volume whose bounding faces are exactly the
faces its tets touch; no interior point per volume has to be given."""

import argparse
import os

import medit
import msh2medit
import msh41
from mesh_model import MeshModel

TOOL = "tetgen_io"


def write_smesh(msh, path):
    tags = sorted(msh.nodes)
    index = {t: i + 1 for i, t in enumerate(tags)}
    facets = [(nodes, etag) for dim, etag, name, elements in msh.blocks
              if name == "triangle" for nodes in elements]
    if not facets:
        raise ValueError("no triangles: mesh the model's surfaces (gmsh -2) first")
    tmp = path + ".tmp.smesh"
    with open(tmp, "w") as f:
        f.write("# nodes of gmsh's surface mesh, in node tag order\n")
        f.write("%d 3 0 0\n" % len(tags))
        for t in tags:
            f.write("%d %.17g %.17g %.17g\n" % ((index[t],) + msh.nodes[t]))
        f.write("# facets: one per triangle, marker = face tag\n%d 1\n" % len(facets))
        for nodes, etag in facets:
            f.write("3 %d %d %d %d\n" % (index[nodes[0]], index[nodes[1]], index[nodes[2]], etag))
        f.write("# no holes\n0\n# no region points: -A numbers the regions\n0\n")
    os.replace(tmp, path)


def read_table(path):
    with open(path) as f:
        rows = [line.split("#")[0].split() for line in f]
    rows = [r for r in rows if r]
    header = [int(v) for v in rows[0]]
    return header, rows[1:1 + header[0]]


def tets_by_volume(msh, base):
    header, node_rows = read_table(base + ".node")
    tags = sorted(msh.nodes)
    if header[0] < len(tags):
        raise ValueError(f"'{base}.node' has {header[0]} nodes, fewer than the {len(tags)} of the surface mesh")
    points = {}
    for r in node_rows:
        points[int(r[0])] = tuple(float(v) for v in r[1:4])
    first = min(points)
    # -Y keeps the input points, first and in order; check it rather than trust it.
    for i, t in enumerate(tags):
        p, q = points[first + i], msh.nodes[t]
        if max(abs(a - b) for a, b in zip(p, q)) > 1e-9 * (1 + max(abs(c) for c in q)):
            raise ValueError(f"TetGen moved or reordered surface node {t}: was it run with -Y?")
    ele_header, ele_rows = read_table(base + ".ele")
    if ele_header[1] != 4 or ele_header[2] < 1:
        raise ValueError(f"'{base}.ele' needs linear tets with a region attribute (TetGen -A)")
    face_of = {}
    for dim, etag, name, elements in msh.blocks:
        if name == "triangle":
            for nodes in elements:
                face_of[frozenset(nodes)] = etag
    tag_of_index = {first + i: t for i, t in enumerate(tags)}
    next_tag = max(tags) + 1
    for idx in sorted(points):
        if idx not in tag_of_index:
            tag_of_index[idx] = next_tag
            next_tag += 1
    nodes = {tag_of_index[i]: p for i, p in points.items()}
    regions = {}
    for r in ele_rows:
        tet = [tag_of_index[int(v)] for v in r[1:5]]
        attribute = int(float(r[5]))
        regions.setdefault(attribute, []).append(tet)
    volume_of = {}
    faces_of_volume = {tag: frozenset(abs(b) for b in e.bounding) for tag, e in msh.entities[3].items()}
    for attribute, tets in sorted(regions.items()):
        touched = set()
        for tet in tets:
            for a, b, c in ((0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)):
                face = face_of.get(frozenset((tet[a], tet[b], tet[c])))
                if face is not None:
                    touched.add(face)
        matches = [v for v, faces in faces_of_volume.items() if faces == touched]
        if len(matches) != 1:
            raise ValueError(f"TetGen region {attribute} touches faces {sorted(touched)}, "
                             f"which bound no single design volume")
        volume_of[attribute] = matches[0]
    if sorted(volume_of.values()) != sorted(faces_of_volume):
        raise ValueError(f"TetGen regions {sorted(volume_of)} do not cover the design volumes {sorted(faces_of_volume)}")
    return nodes, [(volume_of[a], tets) for a, tets in sorted(regions.items())]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="step", required=True)
    s = sub.add_parser("smesh")
    s.add_argument("surface")
    s.add_argument("-o", "--output", required=True)
    m = sub.add_parser("medit")
    m.add_argument("surface")
    m.add_argument("base", help="TetGen output without extension, e.g. out/tets.1")
    m.add_argument("--model", required=True)
    m.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    try:
        surface = msh41.read(args.surface)
        if args.step == "smesh":
            write_smesh(surface, args.output)
            return
        nodes, volumes = tets_by_volume(surface, args.base)
        surface.nodes = nodes
        surface.blocks = [b for b in surface.blocks if b[0] < 3]
        surface.blocks += [(3, v, "tetra", tets) for v, tets in volumes]
        model = MeshModel(msh41.read(args.model))
        labels = {(dim, tag): tag for dim in range(4) for tag in surface.entities[dim]}
        for key in labels:
            if key not in model.design_to_model:
                raise ValueError(f"entity {key[1]} of dimension {key[0]} is not in the design model '{args.model}'")
        points, refs, cells, corners = msh2medit.convert(surface, labels, None, model)
        medit.write(args.output, points, refs, cells, corners)
    except (msh41.MshError, OSError) as e:
        msh41.die(TOOL, str(e))
    except ValueError as e:
        msh41.die(TOOL, f"'{args.surface}': {e}")


if __name__ == "__main__":
    main()
