#!/usr/bin/env python3
"""Snapshots of the plastic zone of cases/passive_wall at the end of the push,
from fields.h5 (the equivalent plastic strain, one value per triangle): the
smooth embedded wall, with Rankine's slip plane from the toe at
45 - phi/2 to the horizontal, and the rough wall, where the zone is wider
(the Prandtl fan of the stress characteristics; its slip line from the toe,
a log spiral about the wall's top and then a straight line, is drawn).

    python3 plot_zone.py FIGURE.png EMBEDDED_OUT ROUGH_OUT
(the output folders of `rhizo run embedded.yaml` and `rhizo run rough.yaml`)
"""
import math, os, sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

figure, embedded, rough = sys.argv[1:4]
fig, axes = plt.subplots(2, 1, figsize=(9, 6.2), sharex=True)
for ax, out, title in ((axes[0], embedded, "smooth wall, soil under its own weight (embedded.yaml)"),
                       (axes[1], rough, "rough wall, weightless soil under a surcharge (rough.yaml)")):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy = f["mesh/coordinates"][:, :2]
        frame = sorted(f["frames"].keys(), key=int)[-1]
        blocks = [k for k in f["mesh"].keys() if k != "coordinates"]
        tris = np.vstack([f[f"mesh/{b}/connectivity"][:] for b in blocks])
        eps = np.concatenate([f[f"frames/{frame}/{b}/equivalent_plastic_strain"][:, 0] for b in blocks])
    keep = tris[:, 0] >= 0
    tri = mtri.Triangulation(xy[:, 0], xy[:, 1], tris[keep])
    im = ax.tripcolor(tri, facecolors=1e3 * eps[keep], cmap="magma_r", vmin=0,
                      vmax=1e3 * np.percentile(eps[keep], 99.5))
    ax.set_aspect("equal")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(-2, 0)
    ax.plot([0, 0], [-1, 0], color="C0", lw=3, label="wall")
    if out == embedded:
        x_end = 1.0 / math.tan(math.radians(30))
        ax.plot([0, x_end], [-1, 0], "c--", lw=1.2, label="Rankine's slip plane, 45° − φ/2")
    else:
        # The slip line from the toe for delta = phi (stress characteristics):
        # a log spiral about the wall's top, r = H exp(a tan phi), turning
        # by the fan angle theta = 45 + phi/2 = 60 deg from straight down,
        # then straight at 45 - phi/2 to the surface (Rankine zone).
        tphi = math.tan(math.radians(30))
        a = np.linspace(0, math.pi / 3, 60)
        r = np.exp(a * tphi)
        xs, ys = r * np.sin(a), -r * np.cos(a)
        xs = np.append(xs, xs[-1] - ys[-1] / tphi)
        ys = np.append(ys, 0.0)
        ax.plot(xs, ys, "c--", lw=1.2, label="slip line of the characteristics: log spiral, then 45° − φ/2")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=10)
    fig.colorbar(im, ax=ax, label="eq. plastic strain [1e-3]", shrink=0.8)
axes[1].set_xlabel("x [m]")
fig.tight_layout()
fig.savefig(figure, dpi=120)
print(figure)
