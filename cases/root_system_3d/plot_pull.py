#!/usr/bin/env python3
"""Charts of the vertical pull on the lupin root system (cases/root_system_3d,
geostatic.yaml): (a) the pull force and (b) the interface's normal force
against the collar's rise, for the runs given, each the output folder of
`rhizo run` (its history.csv).

    python3 plot_pull.py FIGURE.png LABEL=OUT_DIR [LABEL=OUT_DIR ...]

The runs of docs/figures/root_system_3d_pull.png (README, "The pull at 1.1M
DOFs"; the 1.1M-DOF run's command is in docs/performance.md §23):

    rhizo run geostatic.yaml --set 'mesh.generate.0.cells=[10, 10, 20]' --out out/implicit_8k
    rhizo run geostatic.yaml --set 'mesh.generate.0.cells=[10, 10, 20]' \\
        --set bodies.soil.material.integration=implex --set interfaces.root_soil.law.integration=implex \\
        --set steps.1.dt=0.025 --set steps.1.dt_max=0.025 --out out/implex_8k_0.025
    (the same with 0.005: out/implex_8k_0.005)
    python3 plot_pull.py ../../docs/figures/root_system_3d_pull.png "implicit, 8k DOFs=out/implicit_8k" ...
"""
import csv, os, sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

figure, runs = sys.argv[1], [a.rsplit("=", 1) for a in sys.argv[2:]]

fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.4))
styles = ("k-", "C3o-", "C0s-", "C2^-", "C1d-", "C4v-")
for (label, out), style in zip(runs, styles):
    with open(os.path.join(out, "history.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    uz = [1e3 * r["collar_uz"] for r in rows]
    kw = dict(ms=3, lw=1.2, label=label, markevery=max(1, len(rows) // 25))
    ax.plot(uz, [r["pull_force"] for r in rows], style, **kw)
    bx.plot(uz, [r["normal_force"] for r in rows], style, **kw)
ax.set_xlabel("collar rise [mm]")
ax.set_ylabel("pull force [N]")
ax.set_title("(a) pull force")
bx.set_xlabel("collar rise [mm]")
bx.set_ylabel("interface normal force [N]")
bx.set_title("(b) normal force on the roots")
for a in (ax, bx):
    a.grid(alpha=0.3)
    a.set_xlim(left=0)
ax.legend(fontsize=8, loc="upper left")
fig.tight_layout()
fig.savefig(figure, dpi=130)
print("wrote", figure)
