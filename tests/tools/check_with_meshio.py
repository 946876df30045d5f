#!/usr/bin/python3
"""Reads a mesh with meshio (an independent reader) and checks what it finds.

  check_with_meshio.py FILE --summary
      prints {"points", "dimension", "cells": {type: count}, "point_refs",
      "cell_refs": {type: [...]}} as JSON on stdout.
  check_with_meshio.py FILE --expect EXPECTED.json
      compares against a JSON file of that shape; keys it leaves out are not
      checked ("coordinates" may be given as a list of [x, y(, z)]).
  check_with_meshio.py FILE --against OTHER [--tolerance T]
      reads OTHER with meshio too and compares counts per cell type,
      connectivity, point and cell refs ("medit:ref") and coordinates
      (bit-exactly unless a relative tolerance is given, e.g. for float32).
  --ignore-type TYPE leaves out meshio cells of that type (repeatable);
  --unordered matches nodes by position and compares each type's cells as a
  set of (nodes, ref) rows, and
  --no-point-refs skips point refs, for files gmsh wrote.

Exit status 0 when everything agrees, 1 with one line per difference on
stderr otherwise, 2 for usage errors. Cell blocks of the same type are
concatenated in file order, so files that group cells differently compare
equal when the per-type sequences agree.
"""
import argparse
import contextlib
import io
import json
import sys

import meshio
import numpy as np

CELL_ORDER = ["vertex", "line", "triangle", "quad", "tetra", "hexahedron"]


def load(path, ignored_types=()):
    # meshio prints "doesn't know keyword ... Skipping" for Corners, Ridges and
    # RequiredVertices on stderr; those are expected, so they are kept quiet.
    with contextlib.redirect_stderr(io.StringIO()):
        m = meshio.read(path)
    cells, cell_refs = {}, {}
    # gmsh keeps MEDIT refs as elementary entity tags.
    ref_blocks = m.cell_data.get("medit:ref", m.cell_data.get("gmsh:geometrical"))
    for k, block in enumerate(m.cells):
        if block.type in ignored_types:
            continue
        cells.setdefault(block.type, []).append(np.asarray(block.data, dtype=np.int64))
        if ref_blocks is not None:
            cell_refs.setdefault(block.type, []).append(np.asarray(ref_blocks[k]).astype(np.int64).ravel())
    cells = {t: np.concatenate(v) for t, v in cells.items()}
    cell_refs = {t: np.concatenate(v) for t, v in cell_refs.items()}
    point_refs = m.point_data.get("medit:ref")
    points = np.asarray(m.points, dtype=np.float64)
    return {
        "points": points,
        "cells": cells,
        "cell_refs": cell_refs,
        "point_refs": None if point_refs is None else np.asarray(point_refs).astype(np.int64).ravel(),
    }


def summary(mesh):
    return {
        "points": int(mesh["points"].shape[0]),
        "dimension": int(mesh["points"].shape[1]),
        "cells": {t: int(mesh["cells"][t].shape[0]) for t in sorted(mesh["cells"], key=order)},
        "point_refs": None if mesh["point_refs"] is None else mesh["point_refs"].tolist(),
        "cell_refs": {t: mesh["cell_refs"][t].tolist() for t in sorted(mesh["cell_refs"], key=order)},
    }


def order(t):
    return CELL_ORDER.index(t) if t in CELL_ORDER else len(CELL_ORDER)


def same_coordinates(a, b, tolerance):
    """Compares the first min(dim) columns; extra columns must be zero (2D vs 3D)."""
    d = min(a.shape[1], b.shape[1])
    for extra in (a[:, d:], b[:, d:]):
        if extra.size and np.any(extra != 0):
            return False
    if tolerance:
        return np.allclose(a[:, :d], b[:, :d], rtol=tolerance, atol=tolerance)
    return np.array_equal(a[:, :d].view(np.uint64), b[:, :d].view(np.uint64)) or np.array_equal(a[:, :d], b[:, :d])


def node_map(got, want, tolerance):
    """got node index -> want node index, matching positions rounded to 9
    decimals (gmsh prints 16 significant digits, so exact matching is too
    strict for its files); None when the point sets do not match one to one."""
    def keys(p):
        return [tuple(np.round(row, 9).tolist()) for row in p]
    d = min(got.shape[1], want.shape[1])
    where = {}
    for i, k in enumerate(keys(want[:, :d])):
        if k in where:
            return None
        where[k] = i
    mapping = np.empty(got.shape[0], dtype=np.int64)
    for i, k in enumerate(keys(got[:, :d])):
        if k not in where:
            return None
        mapping[i] = where[k]
    if not same_coordinates(got, want[mapping], tolerance):
        return None
    return mapping


def sorted_rows(cells, refs):
    """Connectivity rows with their ref appended, in lexicographic order."""
    rows = np.column_stack([cells, refs if refs is not None else np.zeros(len(cells), dtype=np.int64)])
    return rows[np.lexsort(rows.T[::-1])] if len(rows) else rows


def compare(got, want, tolerance, errors, unordered=False, point_refs=True):
    mapping = None
    if got["points"].shape[0] != want["points"].shape[0]:
        errors.append(f"points: {got['points'].shape[0]} vs {want['points'].shape[0]}")
    elif unordered:
        mapping = node_map(got["points"], want["points"], tolerance)
        if mapping is None:
            errors.append("the two point sets do not match one to one")
            return
    elif not same_coordinates(got["points"], want["points"], tolerance):
        diff = np.abs(got["points"][:, :2] - want["points"][:, :2]).max()
        errors.append(f"coordinates differ (max |difference| in x, y: {diff:g})")
    types = sorted(set(got["cells"]) | set(want["cells"]), key=order)
    for t in types:
        g, w = got["cells"].get(t), want["cells"].get(t)
        if g is None or w is None or g.shape != w.shape:
            errors.append(f"{t} cells: {None if g is None else g.shape[0]} vs {None if w is None else w.shape[0]}")
            continue
        gr, wr = got["cell_refs"].get(t), want["cell_refs"].get(t)
        if unordered:
            if not np.array_equal(sorted_rows(mapping[g], gr), sorted_rows(w, wr)):
                errors.append(f"{t} cells (matched by node position, with refs, in any order) differ")
        else:
            if not np.array_equal(g, w):
                errors.append(f"{t} connectivity differs")
            if gr is None or wr is None or not np.array_equal(gr, wr):
                errors.append(f"{t} medit:ref differs")
    gp, wp = got["point_refs"], want["point_refs"]
    if unordered and wp is not None:
        wp = wp[mapping]
    if point_refs and (gp is None) != (wp is None) or (gp is not None and not np.array_equal(gp, wp)):
        errors.append("point medit:ref differs")


def check_expected(got, expected, errors):
    s = summary(got)
    for key in ("points", "dimension"):
        if key in expected and expected[key] != s[key]:
            errors.append(f"{key}: {s[key]} vs expected {expected[key]}")
    if "cells" in expected and expected["cells"] != s["cells"]:
        errors.append(f"cells: {s['cells']} vs expected {expected['cells']}")
    if "point_refs" in expected and expected["point_refs"] != s["point_refs"]:
        errors.append("point medit:ref differs from the expected list")
    for t, refs in expected.get("cell_refs", {}).items():
        if s["cell_refs"].get(t) != refs:
            errors.append(f"{t} medit:ref differs from the expected list")
    if "coordinates" in expected:
        want = np.asarray(expected["coordinates"], dtype=np.float64)
        if want.shape[0] != got["points"].shape[0] or not same_coordinates(got["points"], want, 0.0):
            errors.append("coordinates differ from the expected list")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("file")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--summary", action="store_true", help="print what meshio read as JSON")
    g.add_argument("--expect", metavar="JSON", help="compare with an expected summary")
    g.add_argument("--against", metavar="MESH", help="compare with another mesh file, also read by meshio")
    p.add_argument("--tolerance", type=float, default=0.0, help="relative coordinate tolerance (default: exact)")
    p.add_argument("--unordered", action="store_true",
                   help="nodes and cells may be renumbered (gmsh does): compare cells by their nodes' coordinates")
    p.add_argument("--no-point-refs", action="store_true", help="do not compare point refs (MSH has none)")
    p.add_argument("--ignore-type", action="append", default=[], metavar="TYPE",
                   help="leave out meshio cells of TYPE (e.g. vertex: corners written as VTK_VERTEX)")
    a = p.parse_args()

    got = load(a.file, a.ignore_type)
    if a.summary:
        json.dump(summary(got), sys.stdout)
        sys.stdout.write("\n")
        return 0
    errors = []
    if a.expect:
        with open(a.expect) as f:
            check_expected(got, json.load(f), errors)
    else:
        compare(got, load(a.against, a.ignore_type), a.tolerance, errors, a.unordered, not a.no_point_refs)
    for e in errors:
        print(f"{a.file}: {e}", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
