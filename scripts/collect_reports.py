#!/usr/bin/python3
"""Collects every stage's JSON report in a pipeline folder into one summary,
in pipeline order, with the final gate's verdict.

    collect_reports.py FOLDER [SUMMARY]

writes the summary to SUMMARY (through a temporary file renamed into place,
so a failed run leaves none behind for Make) or, without it, to stdout."""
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
    text = json.dumps(summary, indent=2) + "\n"
    if len(sys.argv) > 2:
        target = sys.argv[2]
        with open(target + ".tmp", "w") as f:
            f.write(text)
        os.replace(target + ".tmp", target)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
