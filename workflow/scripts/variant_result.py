"""One variant's row of the study (result.json): its parameter values, how
the pipeline ended and what each stage did (pam_study.variant_result, the
same row bench/sweep prints), the pipeline's wall and CPU time (Snakemake's
benchmark file of the adapt rule), each stage's wall and CPU time
(stage_timer's log) and the stages summary.json lists."""

import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pam_study  # noqa: E402
import stage_timer  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    for flag in ("--bin", "--old-mesh", "--old-model", "--new-model", "--run", "--status", "--log", "--benchmark",
                 "--stages", "--name", "-o"):
        ap.add_argument(flag, required=True)
    ap.add_argument("--value", action="append", default=[], metavar="NAME=NUMBER", help="the variant's parameters")
    ap.add_argument("--vt")
    a = ap.parse_args()
    with open(a.status) as f:
        rc = int(f.read().strip())
    tol = pam_study.geometry_tol(a.bin, a.old_mesh, a.old_model, a.vt)
    row = {"variant": a.name, "params": {k: float(v) for k, v in (item.split("=", 1) for item in a.value)}}
    row.update(pam_study.variant_result(a.bin, a.old_mesh, a.new_model, a.run, rc, a.log, tol))
    with open(a.benchmark) as f:
        bench = next(csv.DictReader(f, delimiter="\t"))
    row["wall"] = float(bench["s"])
    row["stage_times"] = {name: {"wall": w, "cpu": c} for name, w, c in stage_timer.stage_times(a.stages)}
    summary = pam_study.read_json(os.path.join(a.run, "summary.json"))
    row["stages"] = [s["stage"] for s in summary["stages"]] if summary else []
    failed = os.path.join(a.run, "failed.stage")
    row["failed_stage"] = open(failed).read().strip() if os.path.exists(failed) else None
    with open(a.o, "w") as f:
        json.dump(row, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
