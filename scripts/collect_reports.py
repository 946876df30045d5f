#!/usr/bin/python3
"""Collects every stage's JSON report in a pipeline folder into one summary,
in pipeline order, with the final gate's verdict on top."""
import json, os, sys

STAGES = ["vtcopy", "reassign", "smooth", "gate", "refine", "smooth-after-refine", "final-gate"]


def main():
    out = sys.argv[1]
    summary = {"schema": "pam.adapt-summary/1", "folder": out, "stages": []}
    for stage in STAGES:
        path = os.path.join(out, stage + ".json")
        if os.path.exists(path):
            with open(path) as f:
                summary["stages"].append({"stage": stage, "report": json.load(f)})
    status_path = os.path.join(out, "final.status")
    if os.path.exists(status_path):
        with open(status_path) as f:
            summary["final_gate_passed"] = f.read().strip() == "0"
    json.dump(summary, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
