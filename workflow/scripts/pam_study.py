"""What one variant of a design study gave, read from its pipeline folder
(scripts/adapt's OUT): how it ended, coarsen's collapses, refine's
insertions, hexsheet's operations, the share remesh-region remeshed, the
final mesh's element count, worst quality and old elements kept, and the
invariants of ARCHITECTURE §5 on the final mesh. The workflow
(workflow/Snakefile) and bench/sweep both take their rows from here, so
the two give the same table."""

import json
import os
import subprocess

import meshio

# The pipeline's top-dimension element types, in pam's cell order.
ORDER = ("line", "triangle", "quad", "tetra", "hexahedron")


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def tail_of(path, lines=6):
    try:
        with open(path) as f:
            return " | ".join(f.read().strip().splitlines()[-lines:])
    except OSError:
        return ""


def top_type(path):
    """meshio's name of the mesh's top-dimension element type, the position
    of its first element in pam's cell order, and its count."""
    counts = {}
    for block in meshio.read(path).cells:
        counts[block.type] = counts.get(block.type, 0) + len(block.data)
    for t in ("tetra", "hexahedron", "triangle", "quad"):
        if counts.get(t):
            return t, sum(counts.get(u, 0) for u in ORDER[:ORDER.index(t)]), counts[t]
    return None, 0, 0


def elements(path):
    """The top-dimension elements of a mesh, as sorted node tuples."""
    cells = {}
    for block in meshio.read(path).cells:
        cells.setdefault(block.type, set()).update(tuple(sorted(e)) for e in block.data.tolist())
    for t in ("tetra", "hexahedron", "triangle", "quad"):
        if cells.get(t):
            return cells[t]
    return set()


def kept_through_lineage(old_mesh, lineage):
    """The share of the old mesh's top-dimension elements the lineage (old
    mesh -> final mesh) says are kept: coarsen, hexsheet and remesh-region
    renumber nodes, so node tuples do not say it."""
    _, first, n = top_type(old_mesh)
    source = read_json(lineage)["element_source"]
    return sum(1 for e in source if first <= e < first + n) / n if n else None


def geometry_tol(bin_dir, old_mesh, old_model, vt=None):
    """Three times the original mesh's distance from its own model (at least
    1e-6), as tests/e2e/pipeline.bats: the design model is a chordal
    approximation, and the original sits that far off it already."""
    cmd = [os.path.join(bin_dir, "pam_check_invariants"), old_mesh, "--model", old_model, "--json", "-"]
    if vt:
        cmd += ["--vt", vt]
    r = json.loads(subprocess.run(cmd, capture_output=True, text=True).stdout)
    return max(3 * next(c["value"] for c in r["checks"] if c["check"] == "nodes-on-model"), 1e-6)


def how_it_ended(rc, log):
    text = tail_of(log)
    if rc == 0:
        return "passed"
    if "vtcopy: error" in text:
        return "vtcopy refused"
    if "final gate failed" in text:
        return "final gate failed"
    return "error (exit %d): %s" % (rc, text)


def variant_result(bin_dir, old_mesh, new_model, run_dir, rc, log, tol):
    """The row of one variant whose pipeline ran into run_dir with exit rc
    and its output in log."""
    r = {"exit": rc, "ended": how_it_ended(rc, log)}
    refine = read_json(os.path.join(run_dir, "refine.json"))
    r["insertions"] = refine["insertions"]["total"] if refine else None
    coarsen = read_json(os.path.join(run_dir, "coarsen.json"))
    r["collapses"] = coarsen["collapses"]["total"] if coarsen else None
    sheets = read_json(os.path.join(run_dir, "hexsheet.json"))
    r["sheet_operations"] = len(sheets["operations"]) if sheets else None
    remesh = read_json(os.path.join(run_dir, "remesh-region.json"))
    r["remeshed"] = remesh["tets"]["remeshed_fraction"] if remesh and remesh["remeshed"] else None
    final = os.path.join(run_dir, "final.mesh")
    lineage = os.path.join(run_dir, "lineage.json")
    if not os.path.exists(final):
        return r
    if (coarsen or sheets or r["remeshed"] is not None) and os.path.exists(lineage):
        r["kept"] = kept_through_lineage(old_mesh, lineage)
    else:
        old, new = elements(old_mesh), elements(final)
        r["kept"] = len(old & new) / len(old) if old else None
    r["elements"] = top_type(final)[2]
    check = [os.path.join(bin_dir, "pam_check_invariants"), final, "--reference", old_mesh,
             "--model", new_model, "--vt", os.path.join(run_dir, "new.vt.json"), "--geometry-tol", "%g" % tol]
    if os.path.exists(lineage):
        check += ["--lineage", lineage]
    p = subprocess.run(check, capture_output=True, text=True)
    r["invariants"] = "ok" if p.returncode == 0 else p.stdout.strip().splitlines()[0][:160]
    gate = read_json(os.path.join(run_dir, "final-gate.json")) or {}
    r["missed"] = ["%s: %d (worst %.3g)" % (q["expr"], q["failing"], q["worst"])
                   for q in gate.get("requirements", []) if not q["passed"]]
    r["final_gate_passed"] = bool(gate) and all(q["passed"] for q in gate.get("requirements", []))
    metrics = gate.get("metrics", {})
    worst = {}
    for kind, metric, side in (("tetrahedra", "radius_edge", "max"), ("tetrahedra", "min_dihedral", "min"),
                               ("triangles", "radius_edge", "max"), ("hexahedra", "scaled_jacobian", "min"),
                               ("hexahedra", "edge_ratio", "max"), ("quadrilaterals", "scaled_jacobian", "min")):
        m = metrics.get(kind, {}).get(metric)
        if m and m.get(side) is not None:
            worst["%s_%s_%s" % (kind, metric, side)] = m[side]
    r["worst"] = worst
    return r


def markdown_table(rows):
    """bench/sweep's table: one row per (example, set)."""
    lines = ["| example | set | ended | wall | coarsen collapses | refine insertions | remesh-region: tets remeshed "
             "| elements | old elements kept | invariants | missed by the final gate |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        kept = "%.1f%%" % (100 * r["kept"]) if r.get("kept") is not None else "-"
        wall = "%.2f s" % r["wall"] if r.get("wall") is not None else "-"
        ins = "-" if r.get("insertions") is None else str(r["insertions"])
        col = "-" if r.get("collapses") is None else str(r["collapses"])
        rem = "-" if r.get("remeshed") is None else "%.1f%%" % (100 * r["remeshed"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["example"], r["set"], r["ended"], wall, col, ins, rem, r.get("elements", "-"), kept,
            r.get("invariants", "-"), "; ".join(r.get("missed", [])) or "-"))
    return "\n".join(lines)
