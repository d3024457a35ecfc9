#!/usr/bin/python3
"""Chart and table of the 3-D pull-out DOF sweep (sweep.sh).

Reads OUT/np{1,2}/nN/{summary.json,history.csv,time.txt} and writes
docs/figures/pullout_3d_sweep.{png,svg}: the wall time of the whole 4 mm pull
and the wall time per Newton iteration against the number of DOFs, on 1 and 2
ranks, log-log, with the slope of each line between the smallest and the
largest level. Prints the markdown table of docs/performance.md §11g.

Usage: plot_sweep.py OUT [--figures DIR]   (DIR defaults to the repository's
docs/figures). Needs matplotlib (/usr/bin/python3 has it).
"""
import csv
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(run_dir, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    peak_mb = float("nan")
    time_txt = os.path.join(run_dir, "time.txt")
    if os.path.exists(time_txt):
        with open(time_txt) as f:
            words = f.read().split()
        if "KB" in words:
            peak_mb = float(words[words.index("KB") - 1]) / 1024
    force_key = "pull_force"
    return {
        "dofs": s["dofs"],
        "ranks": s["mpi_ranks"],
        "newton": s["newton_iterations"],
        "gmres": s["linear_iterations"],
        "increments": s["increments"],
        "cutbacks": s["cutbacks"],
        "wall": s["wall_seconds"],
        "timings": s.get("timings", {}),
        "force": float(rows[-1][force_key]) if rows and force_key in rows[-1] else float("nan"),
        "peak_mb": peak_mb,
        "level": os.path.basename(run_dir),
    }


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    out = argv[1]
    figures = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "figures")
    if "--figures" in argv:
        figures = argv[argv.index("--figures") + 1]
    series = {}
    for run in sorted(glob.glob(os.path.join(out, "np*", "n*"))):
        if os.path.exists(os.path.join(run, "summary.json")):
            r = load(run)
            series.setdefault(r["ranks"], []).append(r)
    for runs in series.values():
        runs.sort(key=lambda r: r["dofs"])

    print("| level | DOFs | ranks | increments | Newton it. | GMRES it. | wall s | s per Newton it. |"
          " elements | contact | linear setup | linear solve | peak MB per rank | force at 4 mm [N] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for ranks in sorted(series):
        for r in series[ranks]:
            t = r["timings"]
            print(f"| {r['level'].replace('n', 'n = ')} | {r['dofs']:,} | {ranks} | {r['increments']} | {r['newton']} |"
                  f" {r['gmres']} | {r['wall']:.1f} | {r['wall'] / r['newton']:.2f} |"
                  f" {t.get('elements_seconds', float('nan')):.1f} | {t.get('contact_seconds', float('nan')):.1f} |"
                  f" {t.get('linear_setup_seconds', float('nan')):.1f} | {t.get('linear_solve_seconds', float('nan')):.1f} |"
                  f" {r['peak_mb']:,.0f} | {r['force']:.6f} |")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ranks in sorted(series):
        runs = series[ranks]
        dofs = [r["dofs"] for r in runs]
        for ax, y in ((axes[0], [r["wall"] for r in runs]), (axes[1], [r["wall"] / r["newton"] for r in runs])):
            slope = (math.log(y[-1] / y[0]) / math.log(dofs[-1] / dofs[0])) if len(runs) > 1 else float("nan")
            ax.loglog(dofs, y, "o-", label=f"{ranks} rank{'s' if ranks > 1 else ''} (slope {slope:.2f})")
    axes[0].axhline(180, color="grey", ls=":", lw=1)
    axes[0].text(1.1e4, 190, "3 min", color="grey", fontsize=8)
    axes[0].set_title("whole 4 mm pull")
    axes[0].set_ylabel("wall time [s]")
    axes[1].set_title("per Newton iteration")
    axes[1].set_ylabel("wall time / Newton iterations [s]")
    for ax in axes:
        ax.set_xlabel("DOFs")
        ax.grid(True, which="both", lw=0.3)
        ax.legend()
    fig.suptitle("cases/pullout_3d, nts_stabilised + mohr_coulomb, 2 cores")
    fig.tight_layout()
    os.makedirs(figures, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figures, f"pullout_3d_sweep.{ext}"), dpi=120)


if __name__ == "__main__":
    main(sys.argv)
