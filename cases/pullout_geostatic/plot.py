#!/usr/bin/env python3
"""Charts of cases/pullout_geostatic: the interface pressure along the root
over the k0 stress, after gravity and at the end of the pull, for the line
element (pressure from the soil) and the meshed root (nts_stabilised), with
Lame's closure factor; and the pull-out curves against mu K0 gamma pi D L^2/2.

    python3 plot.py OUT_LINE_ELEMENT OUT_MESHED FIGURE.png
(the output folders of `rhizo run line_element.yaml` and `rhizo run meshed.yaml`)
"""
import csv, math, os, sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out_le, out_m, figure = sys.argv[1:4]
K0, gamma, mu, D, L = 0.5, 1800 * 9.81, 0.45, 2.0e-3, 0.1
G, R, eps_N, E_r = 1.0e7 / 2.6, 1.0e-3, 1.0e12, 1.0e10
lame = 1 / (1 + 2 * G / (R * eps_N) + 2 * G / E_r)
P = mu * K0 * gamma * math.pi * D * L**2 / 2

fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
for out, label, color in ((out_le, "line_element, pressure: soil", "C0"), (out_m, "meshed root, nts_stabilised", "C1")):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        z = f["interfaces/root_soil/coordinates"][:, 1]
        frames = sorted(f["frames"].keys(), key=int)
        for frame, style, when in ((frames[1], "-", "after gravity"), (frames[-1], "--", "end of pull")):
            p = f[f"frames/{frame}/interfaces/root_soil/normal_traction"][:, 0]
            keep = [i for i in sorted(range(len(z)), key=lambda i: z[i]) if z[i] < -1e-9]
            ax.plot([p[i] / (K0 * gamma * -z[i]) for i in keep], [-1e3 * z[i] for i in keep], style, color=color,
                    label=f"{label}, {when}")
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    bx.plot([1e3 * float(r["head_uy"]) for r in rows], [float(r["pull_force"]) for r in rows], "o-", ms=3,
            color=color, label=label)
ax.axvline(1.0, color="k", lw=0.8, label="k0 stress")
ax.axvline(lame, color="k", ls=":", lw=0.8, label=f"Lamé closure {lame:.4f}")
ax.set_xlim(0.8, 1.1)
ax.invert_yaxis()
ax.set_xlabel("interface pressure / (K₀ γ z)")
ax.set_ylabel("depth [mm]")
ax.legend(fontsize=7, loc="center left")
ax.set_title("pressure along the root")
bx.axhline(P, color="k", lw=0.8, label="μ K₀ γ π D L² / 2")
bx.set_xlabel("head displacement [mm]")
bx.set_ylabel("pull force [N]")
bx.set_ylim(0, 0.14)
bx.legend(fontsize=8, loc="lower right")
bx.set_title("pull-out")
fig.tight_layout()
fig.savefig(figure, dpi=120)
print(figure)
