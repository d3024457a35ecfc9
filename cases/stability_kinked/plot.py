#!/usr/bin/python3
"""Charts of the kinked-master stability case (cases/stability_kinked).

Reads the history.csv and summary.json of one run per scheme and writes
docs/figures/stability_kinked.{png,svg}: the drag force (horizontal reaction
on the block's top) against the slide distance, and the Newton iterations and
pairing changes per increment, for each scheme. It also prints the table of
docs/verification.md ("Contact stability on a kinked master").

Force oscillation: the total variation of the drag force over the slide minus
the magnitude of its net change, sum |T_{k+1} - T_k| - |T_end - T_start|,
relative to the mean |T|; zero for a monotone force, and it grows with every
up-and-down wiggle. Also the RMS deviation from a smooth fit (a cubic in the
slide distance), relative to the mean |T|.

Usage: plot.py [--out OUT_DIR] LABEL=RUN_DIR ... (each RUN_DIR holds history.csv
and summary.json; a label that starts with "nts_stabilised" is drawn in blue,
others in red, a label with "offset" dashed; OUT_DIR defaults to docs/figures
of the repository).
Needs matplotlib and numpy (/usr/bin/python3 has them).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SLIDE_START = 1.0  # time at which the slide step starts (end of 'press')


def load(run_dir):
    with open(os.path.join(run_dir, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    hist = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}
    return hist, summary


def increments(summary):
    """The per-increment log (converged increments only)."""
    return summary.get("increment_log", [])


def oscillation(slide, force):
    """(total variation - |net change|) / mean|T|, and RMS deviation from a cubic / mean|T|."""
    if len(force) < 5:
        return float("nan"), float("nan")
    scale = max(np.mean(np.abs(force)), 1e-30)
    tv = np.sum(np.abs(np.diff(force))) - abs(force[-1] - force[0])
    fit = np.polyval(np.polyfit(slide, force, 3), slide)
    rms = np.sqrt(np.mean((force - fit) ** 2))
    return tv / scale, rms / scale


def table_row(name, hist, summary):
    inc = increments(summary)
    its = [i.get("newton_iterations", 0) for i in inc]
    cut = summary.get("cutbacks", sum(i.get("cutbacks", 0) for i in inc))
    pc = [i.get("pairing_changes", 0) for i in inc]
    t = hist.get("time", np.array([]))
    on_slide = t > SLIDE_START + 1e-12
    slide = hist["ux_top"][on_slide] if len(t) else np.array([])
    tv, rms = oscillation(slide, hist["T"][on_slide]) if len(t) else (float("nan"),) * 2
    status = summary.get("status", "?")
    return {
        "scheme": name,
        "status": status,
        "completed": status == "completed",
        "increments": int(summary.get("increments", len(inc))),
        "newton_total": int(summary.get("newton_iterations", sum(its))),  # failed attempts included
        "newton_max": int(max(its)) if its else 0,
        "cutbacks": int(cut),
        "pairing_changes": int(sum(pc)),
        "pairing_changes_max": int(max(pc)) if pc else 0,
        "slide_reached": float(slide[-1]) if len(slide) else 0.0,
        "tv": tv,
        "rms": rms,
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    args = sys.argv[1:]
    out = os.path.join(here, "..", "..", "docs", "figures")
    if len(args) >= 2 and args[0] == "--out":
        out, args = args[1], args[2:]
    runs = [a.split("=", 1) for a in args]
    if not runs or any(len(r) != 2 for r in runs):
        sys.exit(__doc__)
    os.makedirs(out, exist_ok=True)
    data = [(label, *load(d)) for label, d in runs]

    def style(label):
        colour = "tab:blue" if label.startswith("nts_stabilised") else "tab:red"
        return colour, ("--" if "offset" in label else "-")

    fig, (ax_f, ax_i, ax_p) = plt.subplots(3, 1, figsize=(7.5, 9.5), sharex=True)
    for label, hist, summary in data:
        colour, line = style(label)
        t = hist["time"]
        on = t > SLIDE_START + 1e-12
        status = summary.get("status", "?")
        if not on.any():  # stopped before the slide: say so on the chart
            ax_f.plot([], [], line, color=colour, label=f"{label}: {status} in the press, t = {t[-1]:.3f}")
            continue
        ax_f.plot(hist["ux_top"][on], hist["T"][on], line, marker="o", ms=2.5, color=colour, label=f"{label} ({status})")
        inc = [i for i in increments(summary) if i.get("time", 0.0) > SLIDE_START + 1e-12]
        x = [slide_at(i["time"]) for i in inc]
        ax_i.plot(x, [i.get("newton_iterations", 0) for i in inc], line, marker="o", ms=2.5, color=colour, label=label)
        ax_p.plot(x, [i.get("pairing_changes", 0) for i in inc], line, marker="o", ms=2.5, color=colour, label=label)
        cut_x = [xx for xx, i in zip(x, inc) if i.get("cutbacks", 0) > 0]
        if cut_x:
            ax_i.plot(cut_x, [0.5] * len(cut_x), "v", color=colour, ms=6, label=f"{label}: after a cut-back")
    ax_f.set_ylabel("drag force T [N/m]")
    ax_f.set_title("soft block dragged across a coarse polygonal bump\n(cases/stability_kinked)")
    ax_f.legend(fontsize=8)
    ax_i.set_ylabel("Newton iterations\nper increment")
    ax_i.legend(fontsize=8)
    ax_p.set_ylabel("pairing changes\nper increment")
    ax_p.set_xlabel("slide of the block's top [m]")
    for ax in (ax_f, ax_i, ax_p):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"stability_kinked.{ext}"), dpi=110)

    print("| run | completed? | increments | Newton iterations (total, failed attempts included / max per converged increment) | cut-backs "
          "| pairing changes (total / max per increment) | force oscillation (TV - net) / mean | RMS from cubic / mean |")
    print("|---|---|---|---|---|---|---|---|")
    for label, hist, summary in data:
        r = table_row(label, hist, summary)
        done = "yes" if r["completed"] else f"no: stopped at t = {hist['time'][-1]:.4f}"
        print(f"| {label} | {done} | {r['increments']} | {r['newton_total']} / {r['newton_max']} | {r['cutbacks']} "
              f"| {r['pairing_changes']} / {r['pairing_changes_max']} | {r['tv']:.3f} | {r['rms']:.4f} |")


def slide_at(time):
    """The prescribed slide of the block's top at `time` (0.4 m over the slide step)."""
    return 0.4 * (time - SLIDE_START)


if __name__ == "__main__":
    main()
