#!/usr/bin/env python3
"""Chart of cases/passive_wall: the wall's reaction against its displacement,
over its closed form: Rankine's P_p = K_p gamma H^2 / 2 + 2 c sqrt(K_p) H for
the smooth block (phi = 30 and 20 deg) and the embedded wall; for the rough
wall (PHI given as `rough`) the normal thrust H [K_pq (q + c cot phi) - c cot phi]
with the closed-form K_pq at phi = delta = 30 deg (Lancellotta 2002).

    python3 plot.py FIGURE.png LABEL:PHI=OUT_DIR [...]
(the output folders of `rhizo run smooth.yaml` / `embedded.yaml` / `rough.yaml`;
the test tests/cases/check_passive_wall.py leaves them in its work folder)
"""
import csv, math, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

gamma, H, c = 2000 * 9.81, 1.0, 5.0e3
figure = sys.argv[1]
fig, ax = plt.subplots(figsize=(6.4, 4.4))
drawn = set()
for arg, color in zip(sys.argv[2:], ("C0", "C1", "C2", "C3")):
    head, out = arg.rsplit("=", 1)
    label, phi = head.rsplit(":", 1)
    if phi == "rough":  # weightless, q = 10 kPa, delta = phi = 30 deg
        f, q = math.radians(30), 1.0e4
        K = math.cos(f) ** 2 / (1 - math.sin(f)) * math.exp((math.pi / 2 + f) * math.tan(f))
        P = H * (K * (q + c / math.tan(f)) - c / math.tan(f))
    else:
        Kp = math.tan(math.radians(45 + float(phi) / 2)) ** 2
        P = Kp * gamma * H**2 / 2 + 2 * c * math.sqrt(Kp) * H
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    ax.plot([1e3 * float(r["wall_ux"]) for r in rows], [float(r["force"]) / P for r in rows], "o-", ms=3,
            color=color, label=label)
ax.axhline(1.0, color="k", lw=0.8, label="closed form (Rankine; rough: $K_{pq}$)")
ax.set_xlabel("wall displacement [mm]")
ax.set_ylabel("wall force / its closed form")
ax.set_ylim(0, 1.15)
ax.legend(fontsize=8, loc="lower right")
ax.set_title("passive wall, c–φ soil")
fig.tight_layout()
fig.savefig(figure, dpi=120)
print(figure)
