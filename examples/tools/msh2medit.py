#!/usr/bin/python3
"""Convert a gmsh MSH 4.1 analysis mesh into the MEDIT mesh pam reads, with
refs that are mesh-model entity ids (ARCHITECTURE §2.2):

  tets/hexes -> volume id, triangles/quads -> face id, edges -> curve id,
  Corners at the model vertices, whose node ref is the vertex id.

gmsh's own `-format mesh` writer is not used: it writes no Corners, and the
vertex refs it writes are the tags of whatever entity each node lies on, mixing
dimensions.

Labels come from one of:
  default        the mesh was made on the design model: its entity tags are
                 design ids, mapped through --vt composites (absorbed
                 entities dropped);
  --match-bbox   the mesh was made on a different construction of the same
                 shape (a simplified copy, an extrusion instead of a loft):
                 each entity is matched to the mesh-model entity of the same
                 dimension with the nearest bounding box, one to one.
  --decomposed   the mesh was made on the shape cut into blocks (each block
                 mapped, as a user of gmsh's Transfinite or Cubit's submap
                 does): each entity is labelled by the mesh-model entity of
                 the same dimension whose bounding box holds it (several
                 blocks' faces make one model face); an entity that no such
                 box holds is a cut between blocks, inside the model, and is
                 dropped (its nodes keep the ref 0 of interior nodes).
  --rename       the mesh was made on the design model's construction but
                 for a feature the mesh model suppresses, which renumbered
                 the entities it touched (crank's blend): those entities are
                 named by their design tags (DIM:TAG=DESIGN_TAG), the others
                 keep theirs, then the default applies.

The result is checked: every boundary and interface face of the volume mesh is
present with a ref, every mesh-model entity carries elements."""

import argparse
import math
import runpy
import sys

import medit
import msh41
from mesh_model import MeshModel, VtError, load_vt

TOOL = "msh2medit"

SURFACE_TYPES = ("triangle", "quad")
VOLUME_FACES = {
    "tetra": [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)],
    "hexahedron": [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4),
                   (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}


def bbox_distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def match_by_bbox(msh, model):
    """(dim, input tag) -> mesh-model id, one to one, nearest boxes first."""
    labels = {}
    diag = max(bbox_distance(b[:3], b[3:]) for b in model.ids[3].values()) \
        if model.ids[3] else max(bbox_distance(b[:3], b[3:]) for b in model.ids[2].values())
    for dim in range(4):
        mine = msh.entities[dim]
        theirs = model.ids[dim]
        if len(mine) != len(theirs):
            raise ValueError(f"dimension {dim}: the mesh has {len(mine)} entities, "
                             f"the mesh model {len(theirs)}; not the same shape")
        pairs = sorted((bbox_distance(e.bbox, box), tag, mid)
                       for tag, e in mine.items() for mid, box in theirs.items())
        used = set()
        for d, tag, mid in pairs:
            if (dim, tag) in labels or mid in used:
                continue
            if d > 0.1 * diag:
                raise ValueError(f"dimension {dim}: entity {tag} has no mesh-model entity "
                                 f"near its bounding box (nearest free one {mid} at {d:.3g})")
            labels[(dim, tag)] = mid
            used.add(mid)
    return labels


def protrusion(inner, outer):
    """How far the box `inner` sticks out of the box `outer` (0 inside it)."""
    return max(max(outer[i] - inner[i], inner[i + 3] - outer[i + 3], 0.0) for i in range(3))


def match_decomposed(msh, model):
    """(dim, input tag) -> mesh-model id or None. A cut between the blocks of
    a decomposition sticks out of every model entity of its dimension by about
    a block's size; a block's part of a model entity only by what a --warp
    moves later (the example's fillet), so a tolerance of 5% of the model's
    size tells them apart on the examples' shapes. The tightest holding box
    wins: a block's edge lies in one model curve's box, and in a face's box
    too only at a higher dimension."""
    boxes = list(model.ids[3].values()) or list(model.ids[2].values())
    lo = [min(b[i] for b in boxes) for i in range(3)]
    hi = [max(b[i + 3] for b in boxes) for i in range(3)]
    tolerance = 0.05 * bbox_distance(lo, hi)
    labels = {}
    for dim in range(4):
        for tag, e in msh.entities[dim].items():
            holding = sorted((protrusion(e.bbox, box), bbox_distance(box[:3], box[3:]), mid)
                             for mid, box in model.ids[dim].items())
            labels[(dim, tag)] = holding[0][2] if holding and holding[0][0] <= tolerance else None
    return labels


def parse_renames(items, msh):
    """(dim, mesh tag) -> design tag from DIM:TAG=DESIGN_TAG items; each mesh
    entity named once and present in the mesh."""
    renamed = {}
    for item in items:
        try:
            left, design = item.split("=")
            dim, tag = (int(v) for v in left.split(":"))
            design = int(design)
        except ValueError:
            raise ValueError(f"--rename '{item}': expected DIM:TAG=DESIGN_TAG") from None
        if dim not in range(4) or tag not in msh.entities[dim]:
            raise ValueError(f"--rename '{item}': the mesh has no entity {tag} of dimension {dim}")
        if (dim, tag) in renamed:
            raise ValueError(f"--rename '{item}': entity {tag} of dimension {dim} is renamed twice")
        renamed[(dim, tag)] = design
    return renamed


# What to say when elements are missing from a file with Physical groups.
SAVE_ALL_HINT = (": the mesh has Physical groups, so gmsh saved only their elements; "
                 "save it with -save_all (Mesh.SaveAll = 1)")


def check(cells, corners, model, maxdim, physical=False):
    hint = SAVE_ALL_HINT if physical else ""

    surface = {}
    for name in SURFACE_TYPES:
        for nodes, ref in cells.get(name, []):
            surface[frozenset(nodes)] = ref
    faces = {}
    for name, local_faces in VOLUME_FACES.items():
        for nodes, ref in cells.get(name, []):
            for lf in local_faces:
                key = frozenset(nodes[i] for i in lf)
                faces.setdefault(key, []).append(ref)
    missing = [f for f, refs in faces.items()
               if (len(refs) == 1 or len(set(refs)) > 1) and f not in surface]
    if missing:
        raise ValueError(f"{len(missing)} boundary or interface faces of the volume mesh "
                         f"have no triangle/quad with a face ref{hint}")
    if model is None:
        return
    present = {0: set(corners.values()), 1: set(), 2: set(), 3: set()}
    for name, dim in (("line", 1), ("triangle", 2), ("quad", 2), ("tetra", 3), ("hexahedron", 3)):
        present[dim].update(ref for _, ref in cells.get(name, []))
    for dim in range(maxdim + 1):
        lost = sorted(set(model.ids[dim]) - present[dim])
        if lost:
            raise ValueError(f"mesh-model entities of dimension {dim} without elements: {lost}{hint}")


def convert(msh, labels, warp=None, model=None, planar=False):
    tags = sorted(msh.nodes)
    index = {t: i for i, t in enumerate(tags)}
    points = [msh.nodes[t] for t in tags]
    if warp is not None:
        points = [tuple(warp(*p)) for p in points]
    point_refs = [0] * len(points)
    cells = {}
    corners = {}
    maxdim = 0
    for dim, etag, name, elements in msh.blocks:
        label = labels.get((dim, etag), etag)
        if label is None:
            continue
        maxdim = max(maxdim, dim)
        if name == "point":
            for (n,) in elements:
                corners[index[n]] = label
                point_refs[index[n]] = label
            continue
        cells.setdefault(name, []).extend(([index[n] for n in nodes], label) for nodes in elements)
    check(cells, corners, model, maxdim, msh.physical)
    if planar and any(abs(p[2]) > 0 for p in points):
        raise ValueError("--planar asked for, but some nodes have z != 0")
    return points, point_refs, cells, sorted(corners)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input", help="analysis mesh, MSH 4.1 ASCII")
    ap.add_argument("-o", "--output", required=True, help="MEDIT .mesh to write")
    ap.add_argument("--model", help="design model (geometry mesh, MSH 4.1) the refs refer to")
    ap.add_argument("--vt", help="pam.vt/1 virtual topology on top of --model")
    ap.add_argument("--match-bbox", action="store_true", help="label entities by bounding-box match to the mesh model")
    ap.add_argument("--decomposed", action="store_true",
                    help="the mesh was made on the shape cut into blocks: label entities by the model box holding them")
    ap.add_argument("--warp", help="python file defining warp(x, y, z) -> (x, y, z), applied to every node")
    ap.add_argument("--warp-arg", action="append", default=[], metavar="NAME=VALUE",
                    help="a number passed to warp() as a keyword argument (repeatable)")
    ap.add_argument("--rename", action="append", default=[], metavar="DIM:TAG=DESIGN_TAG",
                    help="the design tag of the mesh's entity TAG of dimension DIM (repeatable)")
    ap.add_argument("--planar", action="store_true", help="write a 2D mesh (Dimension 2)")
    args = ap.parse_args()
    try:
        msh = msh41.read(args.input)
        model = None
        if args.model:
            design = msh41.read(args.model)
            model = MeshModel(design, load_vt(args.vt) if args.vt else None)
        elif args.vt or args.match_bbox or args.decomposed:
            raise ValueError("--vt, --match-bbox and --decomposed need --model")
        if args.match_bbox and args.decomposed:
            raise ValueError("--match-bbox and --decomposed are two ways of labelling; give one")
        if args.match_bbox:
            labels = match_by_bbox(msh, model)
        elif args.decomposed:
            labels = match_decomposed(msh, model)
        elif model is not None:
            renamed = parse_renames(args.rename, msh)
            labels = {}
            for dim in range(4):
                for tag in msh.entities[dim]:
                    design = (dim, renamed.get((dim, tag), tag))
                    if design not in model.design_to_model:
                        raise ValueError(f"entity {design[1]} of dimension {dim} is not in the design model '{args.model}'")
                    labels[(dim, tag)] = model.design_to_model[design]
        else:
            if args.rename:
                raise ValueError("--rename needs --model")
            labels = {}
        warp = None
        if args.warp:
            warp_function = runpy.run_path(args.warp)["warp"]
            warp_args = {}
            for item in args.warp_arg:
                name, _, value = item.partition("=")
                warp_args[name] = float(value)
            warp = lambda x, y, z: warp_function(x, y, z, **warp_args)
        points, refs, cells, corners = convert(msh, labels, warp, model, args.planar)
        medit.write(args.output, points, refs, cells, corners, 2 if args.planar else 3)
    except (msh41.MshError, VtError, OSError) as e:
        msh41.die(TOOL, str(e))
    except ValueError as e:
        msh41.die(TOOL, f"'{args.input}': {e}")


if __name__ == "__main__":
    main()
