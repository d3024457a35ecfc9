#!/usr/bin/env python3
"""Charts of a `rhizo study` (matplotlib): accuracy against cost, and the
overlaid history curves. Reads DIR/study.csv and DIR/<variant>/history.csv;
writes DIR/accuracy_vs_cost.{png,svg} and DIR/curves.{png,svg}.

--accuracy takes one metric or several separated by commas: one panel each,
sharing the wall-time axis. Markers and curves are coloured by the --color
variation; on the curves the other variations change the line style (solid,
dashed, dotted, ... in the order of their values), and the colour groups drawn
first are drawn wider, so curves that coincide stay visible. --curve-reference
draws reference curves (CSV: x,y per line, '#' comments; several separated by
'|', labels likewise) in grey and black; --curve-zoom X adds a second panel
with x from 0 to X.

A variant that did not complete is drawn with an 'x' marker and labelled
"failed", at the cost it spent; if its accuracy metric is undefined it sits on
the top edge of the panel.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIXED = ("variant", "status", "dofs", "increments", "newton_iterations", "cutbacks", "wall_seconds",
         "directory", "message")
STYLES = ["-", "--", ":", "-."]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_reference(path):
    xs, ys = [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split(",")
            a, b = number(parts[0]), number(parts[1]) if len(parts) > 1 else math.nan
            if math.isfinite(a) and math.isfinite(b):
                xs.append(a)
                ys.append(b)
    return xs, ys


def main():
    p = argparse.ArgumentParser()
    p.add_argument("directory")
    p.add_argument("--accuracy", default="")
    p.add_argument("--color", default="")
    p.add_argument("--curve-x", default="")
    p.add_argument("--curve-y", default="")
    p.add_argument("--curve-reference", default="")
    p.add_argument("--curve-reference-label", default="")
    p.add_argument("--curve-x-label", default="")
    p.add_argument("--curve-y-label", default="")
    p.add_argument("--curve-zoom", type=float, default=0.0)
    a = p.parse_args()
    rows = read_rows(os.path.join(a.directory, "study.csv"))
    if not rows:
        return 0
    columns = list(rows[0].keys())
    variation_names = columns[1:columns.index("status")]
    # Colour groups in the order of first appearance (the study's order).
    groups = []
    for r in rows:
        g = r.get(a.color, "") if a.color else ""
        if g not in groups:
            groups.append(g)
    colours = {g: plt.cm.tab10(i % 10) for i, g in enumerate(groups)}
    others = [k for k in variation_names if k != a.color]
    # Line style by the first other variation's value.
    style_values = []
    for r in rows:
        v = r[others[0]] if others else ""
        if v not in style_values:
            style_values.append(v)
    style = {v: STYLES[i % len(STYLES)] for i, v in enumerate(style_values)}

    # 1. Accuracy against cost: one panel per accuracy metric.
    metrics = [m for m in a.accuracy.split(",") if m and m in rows[0]]
    if metrics:
        fig, axes = plt.subplots(1, len(metrics), figsize=(6.5 * len(metrics), 5), squeeze=False)
        for ax, metric in zip(axes[0], metrics):
            finite = [number(r[metric]) for r in rows if math.isfinite(number(r[metric])) and number(r[metric]) > 0]
            top = max(finite) * 3 if finite else 1.0
            for r in rows:
                cost = number(r["wall_seconds"])
                acc = number(r[metric])
                ok = r["status"] == "completed"
                y = acc if math.isfinite(acc) and acc > 0 else top
                ax.scatter([cost], [y], color=colours.get(r.get(a.color, ""), "k"), marker="o" if ok else "x",
                           s=60 if ok else 90, zorder=3, linewidths=2)
                text = ", ".join(r[k] for k in others)
                ax.annotate(text + ("" if ok else " (failed)"), (cost, y), textcoords="offset points",
                            xytext=(5, 4), fontsize=7)
            # Join the mesh sequence of each colour group.
            for g in groups:
                pts = sorted((number(r["wall_seconds"]), number(r[metric])) for r in rows
                             if r.get(a.color, "") == g and r["status"] == "completed"
                             and math.isfinite(number(r[metric])) and number(r[metric]) > 0)
                if len(pts) > 1:
                    ax.plot([q[0] for q in pts], [q[1] for q in pts], color=colours[g], lw=0.8, alpha=0.6)
            for g in groups:
                ax.scatter([], [], color=colours[g], marker="o", label=f"{a.color} = {g}" if a.color else g)
            if any(r["status"] != "completed" for r in rows):
                ax.scatter([], [], color="k", marker="x", label="did not complete")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("wall time [s]")
            ax.set_ylabel(metric)
            ax.set_title(f"{metric} against cost")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(a.directory, f"accuracy_vs_cost.{ext}"), dpi=150)
        plt.close(fig)

    # 2. Overlaid history curves (and a zoom on the start).
    if a.curve_x and a.curve_y:
        panels = 2 if a.curve_zoom > 0 else 1
        fig, axes = plt.subplots(1, panels, figsize=(8 * panels, 5.5), squeeze=False)
        refs = [x for x in a.curve_reference.split("|") if x]
        ref_labels = a.curve_reference_label.split("|") if a.curve_reference_label else []
        ref_styles = [dict(color="0.55", lw=5, alpha=0.5), dict(color="k", lw=1.2, linestyle=(0, (1, 2)))]
        histories = []
        for r in rows:
            path = os.path.join(a.directory, r["directory"], "history.csv")
            h = read_rows(path) if os.path.exists(path) else []
            if h and a.curve_x in h[0] and a.curve_y in h[0]:
                histories.append((r, [0.0] + [number(x[a.curve_x]) for x in h],
                                  [0.0] + [number(x[a.curve_y]) for x in h]))
        for pi, ax in enumerate(axes[0]):
            for i, path in enumerate(refs):
                if os.path.exists(path):
                    rx, ry = read_reference(path)
                    ax.plot(rx, ry, zorder=1, label=ref_labels[i] if i < len(ref_labels) else "reference",
                            **ref_styles[i % len(ref_styles)])
            for r, xs, ys in histories:
                ok = r["status"] == "completed"
                g = r.get(a.color, "")
                width = 1.0 + 0.9 * (len(groups) - 1 - groups.index(g)) if g in groups else 1.2
                text = ", ".join(r[k] for k in [a.color] + others if k)
                ax.plot(xs, ys, color=colours.get(g, "k"), linestyle=style.get(r[others[0]] if others else "", "-"),
                        lw=width, alpha=0.85, zorder=2, label=text + ("" if ok else " (failed)"))
                if not ok:
                    ax.scatter([xs[-1]], [ys[-1]], color=colours.get(g, "k"), marker="x", s=80, zorder=3)
            if pi == 1:
                ax.set_xlim(0, a.curve_zoom)
                ax.set_title(f"zoom: {a.curve_x} up to {a.curve_zoom:g}")
            ax.set_xlabel(a.curve_x_label or a.curve_x)
            ax.set_ylabel(a.curve_y_label or a.curve_y)
            ax.grid(True, alpha=0.3)
            if pi == 0:
                ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(a.directory, f"curves.{ext}"), dpi=150)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
