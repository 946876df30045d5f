#!/usr/bin/python3
"""Prints the few figures of a pipeline summary (scripts/adapt.mk's
summary.json) a person looks at first: what each stage did and whether the
final gate holds."""
import json, sys


def requirement_line(report):
    # The pipeline's one gate list has entries for element types a mesh does
    # not have (hex: on a tet mesh); they measured nothing and are left out.
    return ", ".join(f"{r['expr']}: {'ok' if r['passed'] else str(r['failing']) + ' failing'}"
                     for r in report.get("requirements", []) if r.get("evaluated", 1) > 0)


def main():
    with open(sys.argv[1]) as f:
        summary = json.load(f)
    for entry in summary["stages"]:
        stage, r = entry["stage"], entry["report"]
        line = f"{stage:22s} {r.get('status', '')}"
        if stage in ("gate", "final-gate"):
            line += "  " + requirement_line(r)
        elif stage == "refine":
            t, ins, bad = r.get("tets", {}), r.get("insertions", {}), r.get("bad", {})
            line += (f"  bad tets {bad.get('radius_edge_before')} -> {bad.get('radius_edge_after')},"
                     f" {ins.get('total')} insertions, {100 * t.get('kept_fraction', 0):.1f}% of tets kept")
        elif stage == "lineage-report":
            n = r.get("nodes", {})
            line += (f"  old mesh -> result: {n.get('kept')} nodes kept, {n.get('moved')} moved,"
                     f" {n.get('inserted')} inserted, {n.get('merged', 0) + n.get('deleted', 0)} removed")
        print(line)
    print("final gate:", "passed" if summary.get("final_gate_passed") else "FAILED")


if __name__ == "__main__":
    main()
