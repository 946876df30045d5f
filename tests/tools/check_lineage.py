#!/usr/bin/python3
"""Checks a pipeline folder's lineage against its meshes, independently of
lib/lineage: every stage's lineage and OUT/lineage.json follow
schemas/lineage.schema.json; composing the stages' lineages here (a second
implementation of lineage/compose.h's rules) gives OUT/lineage.json; and
OUT/lineage.json accounts for every node of final.mesh: node counts, kept
nodes at their old position exactly, ids of kept and moved nodes unchanged
(or, after a stage that removes nodes, in their old order with every
removed node merged into a node of final.mesh), inserted nodes' weights
on old nodes.

usage: check_lineage.py OUT OLD_MESH STAGE...   (exit 0 when all holds)
"""
import json
import subprocess
import sys
from pathlib import Path

import meshio
import numpy as np

HERE = Path(__file__).resolve().parent
SCHEMA = HERE.parent.parent / "schemas" / "lineage.schema.json"


def compose(a, b):
    a_ins = {n["node"]: n for n in a["inserted"]}
    fate, source, inserted = [], [], []
    b_ins = iter(b["inserted"])
    for z, (fb, y) in enumerate(zip(b["node_fate"], b["node_source"])):
        if fb != 2:
            if a["node_fate"][y] == 2:
                n = dict(a_ins[y], node=z)
                fate.append(2); source.append(-1); inserted.append(n)
            else:
                fate.append(0 if (fb == 0 and a["node_fate"][y] == 0) else 1)
                source.append(a["node_source"][y])
            continue
        n = next(b_ins)
        mix = {}
        for y, w in zip(n["from"], n["weights"]):
            if a["node_fate"][y] == 2:
                for x, v in zip(a_ins[y]["from"], a_ins[y]["weights"]):
                    mix[x] = mix.get(x, 0.0) + w * v
            else:
                x = a["node_source"][y]
                mix[x] = mix.get(x, 0.0) + w
        element = -1 if n["element"] == -1 else a["element_source"][n["element"]]
        inserted.append(dict(n, element=element, **{"from": list(mix), "weights": list(mix.values())}))
        fate.append(2); source.append(-1)
    elements = [-1 if e == -1 else a["element_source"][e] for e in b["element_source"]]
    # Removed nodes (coarsen): one of A's merged into y follows y through B
    # (into the node y became, or where B merged y); one B removed is A's
    # source of it, unless A had inserted it.
    y_to_z = {y: z for z, y in enumerate(b["node_source"]) if y != -1}
    b_removed = {r["node"]: r for r in b["removed_nodes"]}
    removed = []
    for r in a["removed_nodes"]:
        into, how = -1, "deleted"
        if r["fate"] == "merged":
            y = r["into"]
            if y in y_to_z:
                into, how = y_to_z[y], "merged"
            elif y in b_removed and b_removed[y]["fate"] == "merged":
                into, how = b_removed[y]["into"], "merged"
        removed.append({"node": r["node"], "fate": how, "into": into})
    for r in b["removed_nodes"]:
        if a["node_fate"][r["node"]] == 2:
            continue
        removed.append({"node": a["node_source"][r["node"]], "fate": r["fate"],
                        "into": r["into"] if r["fate"] == "merged" else -1})
    removed.sort(key=lambda r: r["node"])
    return {"stages": a["stages"] + b["stages"], "node_fate": fate, "node_source": source, "inserted": inserted,
            "element_source": elements, "removed_nodes": removed}


def main():
    out, old_mesh, stages = Path(sys.argv[1]), sys.argv[2], sys.argv[3:]
    files = [out / f"{s}-lineage.json" for s in stages] + [out / "lineage.json"]
    for f in files:
        r = subprocess.run(["/usr/bin/python3", str(HERE / "check_json_schema.py"), str(SCHEMA), str(f)],
                           capture_output=True, text=True)
        assert r.returncode == 0, f"{f}: {r.stdout}{r.stderr}"
    lineages = [json.load(open(f)) for f in files[:-1]]
    got = json.load(open(files[-1]))
    want = lineages[0]
    for nxt in lineages[1:]:
        want = compose(want, nxt)
    for key in ("stages", "node_fate", "node_source", "element_source"):
        assert got[key] == want[key], f"lineage.json's {key} is not the composition of the stages'"
    norm = lambda rs: [(r["node"], r["fate"], r.get("into", -1) if r["fate"] == "merged" else -1) for r in rs]
    assert norm(got["removed_nodes"]) == norm(want["removed_nodes"]), \
        "lineage.json's removed_nodes is not the composition of the stages'"
    assert len(got["inserted"]) == len(want["inserted"])
    for g, w in zip(got["inserted"], want["inserted"]):
        assert (g["node"], g["element"], g["from"], g["kind"], g["entity"]) == \
               (w["node"], w["element"], w["from"], w["kind"], w["entity"]), (g, w)
        assert np.allclose(g["weights"], w["weights"], rtol=0, atol=1e-12), (g, w)

    old, final = meshio.read(old_mesh), meshio.read(out / "final.mesh")
    assert got["input"]["nodes"] == len(old.points), "the lineage does not start from the old mesh"
    assert got["output"]["nodes"] == len(final.points), "the lineage does not end at final.mesh"
    fate, source = np.array(got["node_fate"]), np.array(got["node_source"])
    sourced = np.flatnonzero(fate != 2)
    if got["removed_nodes"]:
        # A stage removed nodes and numbered the rest densely, in order.
        assert (np.diff(source[sourced]) > 0).all(), "the nodes kept or moved are not in their old order"
        assert len(sourced) + len(got["removed_nodes"]) == len(old.points), "an old node is not accounted for"
        # Merged into a node of the final mesh, or deleted (a re-swept part's inner layers).
        assert all((r["fate"] == "merged" and 0 <= r["into"] < len(final.points)) or r["fate"] == "deleted"
                   for r in got["removed_nodes"])
    else:
        assert (source[sourced] == sourced).all(), "a kept or moved node changed its id"
    kept = np.flatnonzero(fate == 0)
    assert (final.points[kept] == old.points[source[kept]]).all(), "a kept node is not at its old position"
    ins = np.flatnonzero(fate == 2)
    assert (ins >= len(sourced)).all(), "an inserted node comes before a node of the old mesh"
    for n in got["inserted"]:
        assert abs(sum(n["weights"]) - 1) < 1e-9 and min(n["weights"]) >= 0, n
    counts = got["counts"]["nodes"]
    assert counts["kept"] + counts["moved"] + counts["inserted"] == len(final.points)
    print(f"{out}: {counts}")


if __name__ == "__main__":
    main()
