"""The study's results: results.csv (one row per variant, in the
parameter table's order), table.md (bench/sweep's table) and plots of the
share of old elements kept and of the worst quality against each parameter
that varies (plots/*.png and .svg, matplotlib)."""

import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pam_study  # noqa: E402

FIGURES = ["ended", "exit", "failed_stage", "final_gate_passed", "elements", "kept", "collapses", "insertions",
           "sheet_operations", "remeshed", "invariants", "missed", "wall", "transfer", "transfer_nodes_interpolated"]
# Worst-quality columns, in the order they are written when present.
WORST = ["tetrahedra_radius_edge_max", "tetrahedra_min_dihedral_min", "triangles_radius_edge_max",
         "hexahedra_scaled_jacobian_min", "hexahedra_edge_ratio_max", "quadrilaterals_scaled_jacobian_min"]
LABELS = {"tetrahedra_radius_edge_max": "worst tet radius-edge", "tetrahedra_min_dihedral_min": "smallest dihedral (deg)",
          "triangles_radius_edge_max": "worst triangle radius-edge",
          "hexahedra_scaled_jacobian_min": "smallest hex scaled Jacobian", "hexahedra_edge_ratio_max": "worst hex edge ratio",
          "quadrilaterals_scaled_jacobian_min": "smallest quad scaled Jacobian"}


def plot(rows, columns, worst, folder, name):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(folder, exist_ok=True)
    varying = [c for c in columns if len({r["params"][c] for r in rows}) > 1] or columns[:1]
    # Columns that move together (sx = sz in every row) share one plot.
    groups = []
    for c in varying:
        same = next((g for g in groups if all(r["params"][g[0]] == r["params"][c] for r in rows)), None)
        if same:
            same.append(c)
        else:
            groups.append([c])
    for what, keys, ylabel in (("kept", ["kept"], "old elements kept (share)"), ("worst-quality", worst, None)):
        fig, axes = plt.subplots(1, len(groups), figsize=(5.5 * len(groups), 3.6), squeeze=False)
        for ax, group in zip(axes[0], groups):
            c = group[0]
            for k in keys:
                pts = sorted(((r["params"][c], r.get("kept") if k == "kept" else r.get("worst", {}).get(k))
                              for r in rows), key=lambda p: p[0])
                xs = [x for x, y in pts if y is not None]
                ys = [y for x, y in pts if y is not None]
                ax.plot(xs, ys, "o-", label=LABELS.get(k, k))
                refused = [x for x, y in pts if y is None]
                for x in refused:
                    ax.axvline(x, color="0.8", linestyle=":")
            ax.set_xlabel(" = ".join(group))
            ax.set_ylabel(ylabel or "worst quality")
            ax.grid(True, alpha=0.3)
            if k != "kept":
                ax.legend(fontsize=8)
        fig.suptitle("%s: %s" % (name, "share of the old mesh's elements kept" if what == "kept"
                                 else "worst quality of the final mesh") + " (dotted: no final mesh)", fontsize=10)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(folder, "%s.%s" % (what, ext)), dpi=110)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--name", required=True)
    ap.add_argument("--params", required=True, help="the study's parameter table (its column order)")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--table", required=True)
    ap.add_argument("--plots", required=True)
    ap.add_argument("results", nargs="+")
    a = ap.parse_args()
    with open(a.params) as f:
        columns = next(csv.reader(f, delimiter="\t"))
    rows = [json.load(open(p)) for p in a.results]
    # A field carried to each final mesh (the workflow's field=), when there.
    for p, r in zip(a.results, rows):
        t = pam_study.read_json(os.path.join(os.path.dirname(p), "transfer.json"))
        if t is not None:
            r["transfer"] = t.get("status")
            nodes = t.get("nodes", {})
            r["transfer_nodes_interpolated"] = nodes.get("interpolated")
    worst = [k for k in WORST if any(k in r.get("worst", {}) for r in rows)]
    stages = []
    for r in rows:
        stages += [s for s in r.get("stage_times", {}) if s not in stages]
    with open(a.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant"] + columns + FIGURES + worst + ["stages"] + ["%s_wall_s" % s for s in stages]
                   + ["%s_cpu_s" % s for s in stages])
        for r in rows:
            figures = []
            for k in FIGURES:
                v = r.get(k)
                figures.append("; ".join(v) if isinstance(v, list) else ("" if v is None else v))
            w.writerow([r["variant"]] + [r["params"][c] for c in columns] + figures
                       + [r.get("worst", {}).get(k, "") for k in worst] + [" ".join(r.get("stages", []))]
                       + [r.get("stage_times", {}).get(s, {}).get("wall", "") for s in stages]
                       + [r.get("stage_times", {}).get(s, {}).get("cpu", "") for s in stages])
    with open(a.table, "w") as f:
        f.write(pam_study.markdown_table([dict(r, example=a.name, set=r["variant"]) for r in rows]) + "\n")
    plot(rows, columns, worst, a.plots, a.name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
