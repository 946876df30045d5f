#!/usr/bin/python3
"""Checks a pipeline folder's lineage against its meshes, independently of
lib/lineage: every stage's lineage and OUT/lineage.json follow
schemas/lineage.schema.json; composing the stages' lineages here (a second
implementation of lineage/compose.h's rules) gives OUT/lineage.json; and
OUT/lineage.json accounts for every node of final.mesh: node counts, kept
nodes at their old position exactly, ids of kept and moved nodes unchanged
(no stage removes nodes yet), inserted nodes' weights on old nodes.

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
    return {"stages": a["stages"] + b["stages"], "node_fate": fate, "node_source": source, "inserted": inserted,
            "element_source": elements, "removed_nodes": a["removed_nodes"] + b["removed_nodes"]}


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
    for key in ("stages", "node_fate", "node_source", "element_source", "removed_nodes"):
        assert got[key] == want[key], f"lineage.json's {key} is not the composition of the stages'"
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
    assert (source[sourced] == sourced).all(), "a kept or moved node changed its id"
    kept = np.flatnonzero(fate == 0)
    assert (final.points[kept] == old.points[source[kept]]).all(), "a kept node is not at its old position"
    ins = np.flatnonzero(fate == 2)
    assert (ins >= len(old.points)).all(), "an inserted node has an old node's id"
    for n in got["inserted"]:
        assert abs(sum(n["weights"]) - 1) < 1e-9 and min(n["weights"]) >= 0, n
    counts = got["counts"]["nodes"]
    assert counts["kept"] + counts["moved"] + counts["inserted"] == len(final.points)
    print(f"{out}: {counts}")


if __name__ == "__main__":
    main()
