#!/usr/bin/env python3
"""Charts of a `rhizo study` (matplotlib): accuracy against cost, and the
overlaid history curves. Reads DIR/study.csv and DIR/<variant>/history.csv;
writes DIR/accuracy_vs_cost.{png,svg} and DIR/curves.{png,svg}.

A variant that did not complete is drawn with an 'x' marker and labelled
"failed", at the cost it spent; if its accuracy metric is undefined it sits on
the top edge of the chart.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return math.nan
    return x


def main():
    p = argparse.ArgumentParser()
    p.add_argument("directory")
    p.add_argument("--accuracy", default="")
    p.add_argument("--color", default="")
    p.add_argument("--curve-x", default="")
    p.add_argument("--curve-y", default="")
    a = p.parse_args()
    rows = read_rows(os.path.join(a.directory, "study.csv"))
    if not rows:
        return 0
    groups = sorted({r.get(a.color, "") for r in rows}) if a.color else [""]
    colours = {g: plt.cm.tab10(i % 10) for i, g in enumerate(groups)}
    others = [k for k in rows[0].keys() if k not in ("variant", "status", "dofs", "increments",
              "newton_iterations", "cutbacks", "wall_seconds", "directory", "message", a.color)]

    def label_of(r):
        return ", ".join(r[k] for k in others if k in r and k != a.accuracy and not k.startswith("m_")
                         and k in variation_names)

    variation_names = [k for k in rows[0].keys()][1:list(rows[0].keys()).index("status")]
    variation_names = [k for k in variation_names if k != a.color]

    # 1. Accuracy against cost.
    if a.accuracy and a.accuracy in rows[0]:
        fig, ax = plt.subplots(figsize=(7, 5))
        finite = [number(r[a.accuracy]) for r in rows if math.isfinite(number(r[a.accuracy]))]
        top = max(finite) * 3 if finite else 1.0
        for r in rows:
            cost = number(r["wall_seconds"])
            acc = number(r[a.accuracy])
            ok = r["status"] == "completed"
            y = acc if math.isfinite(acc) and acc > 0 else top
            ax.scatter([cost], [y], color=colours.get(r.get(a.color, ""), "k"), marker="o" if ok else "x",
                       s=60, zorder=3)
            text = ", ".join(r[k] for k in variation_names)
            ax.annotate(text + ("" if ok else " (failed)"), (cost, y), textcoords="offset points", xytext=(5, 4),
                        fontsize=7)
        for g in groups:
            ax.scatter([], [], color=colours[g], marker="o", label=f"{a.color} = {g}" if a.color else g)
        ax.scatter([], [], color="k", marker="x", label="did not complete")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(a.accuracy)
        ax.set_title("accuracy against cost")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(a.directory, f"accuracy_vs_cost.{ext}"), dpi=150)
        plt.close(fig)

    # 2. Overlaid history curves.
    if a.curve_x and a.curve_y:
        fig, ax = plt.subplots(figsize=(7, 5))
        for r in rows:
            path = os.path.join(a.directory, r["directory"], "history.csv")
            if not os.path.exists(path):
                continue
            h = read_rows(path)
            if not h or a.curve_x not in h[0] or a.curve_y not in h[0]:
                continue
            xs = [number(x[a.curve_x]) for x in h]
            ys = [number(x[a.curve_y]) for x in h]
            ok = r["status"] == "completed"
            text = ", ".join(r[k] for k in [a.color] + variation_names if k)
            ax.plot(xs, ys, color=colours.get(r.get(a.color, ""), "k"), linestyle="-" if ok else ":",
                    marker=None if ok else "x", label=text + ("" if ok else " (failed)"), lw=1.2)
        ax.set_xlabel(a.curve_x)
        ax.set_ylabel(a.curve_y)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(a.directory, f"curves.{ext}"), dpi=150)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
