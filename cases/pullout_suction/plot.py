#!/usr/bin/env python3
"""Charts of cases/pullout_suction (mohr_coulomb_vilar, line_element root):
(a) the peak pull force against suction from the study, with the closed form
2 pi r L (c(s) + mu p0); (b) the wet-dry pull: force and suction in time, with
the slip limit 2 pi r L c(s) + mu N; (c) the water-table scene: the interface
shear stress along the root at the end of the pull against c(s(y)) + mu p_N,
and the suction profile.

    python3 plot.py STUDY_OUT WET_DRY_OUT WATER_TABLE_OUT FIGURE.png
(the output folders of `rhizo study ../studies/pullout_suction.yaml`,
`rhizo run wet_dry.yaml` and `rhizo run water_table.yaml`)
"""
import csv, math, os, sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

study, wet_dry, water_table, figure = sys.argv[1:5]
r, L, mu, p0 = 1.0e-3, 0.1, 0.45, 1.0e4
c_sat, a, b = 1.0e3, 1 / math.tan(math.radians(30)), 1 / (1.5e4 - 1.0e3)
area = 2 * math.pi * r * L


def c(s):
    s = max(s, 0.0)
    return c_sat + s / (a + b * s)


def history(out):
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(open(os.path.join(out, "history.csv")))]


fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(15, 4.4))

# (a) peak against suction
s_line = [2e3 * i for i in range(101)]
ax.plot([s / 1e3 for s in s_line], [area * (c(s) + mu * p0) for s in s_line], "k-", lw=1,
        label="2πrL (c(s) + μ p₀), Vilar (2006)")
suction = {"s0": 0, "s25k": 25, "s50k": 50, "s100k": 100, "s150k": 150, "s200k": 200}
for pressure, marker, color, label in (("constant", "o", "C0", "pressure held at p₀"),
                                       ("soil", "s", "C1", "pressure from the soil")):
    rows = [row for row in csv.DictReader(open(os.path.join(study, "study.csv")))
            if row["pressure"].strip('"') == pressure]
    ax.plot([suction[row["suction"].strip('"')] for row in rows], [float(row["peak_force"]) for row in rows],
            marker, color=color, mfc="none" if pressure == "soil" else color, ms=7, label=f"rhizo, {label}")
ax.set_xlabel("suction s [kPa]")
ax.set_ylabel("peak pull force [N]")
ax.set_ylim(0, 12.5)
ax.legend(fontsize=8, loc="lower right")
ax.set_title("suction-controlled pull-out")

# (b) wet-dry history
rows = history(wet_dry)
times, values = [1, 2, 3, 4, 5], [50, 50, 200, 0, 50]


def s_of(t):
    for i in range(1, len(times)):
        if t <= times[i]:
            return values[i - 1] + (values[i] - values[i - 1]) * (t - times[i - 1]) / (times[i] - times[i - 1])
    return values[-1]


rows = [row for row in rows if row["time"] >= 1]
t = [row["time"] for row in rows]
bx.plot(t, [row["pull_force"] for row in rows], "o-", ms=3, color="C0", label="pull force")
bx.plot(t, [area * c(1e3 * s_of(row["time"])) + mu * row["normal_force"] for row in rows], "k--", lw=1,
        label="slip limit 2πrL c(s) + μN")
for x0, name in ((1, "pull"), (2, "dry, held"), (3, "wet, held"), (4, "repull")):
    bx.axvline(x0, color="0.8", lw=0.8)
    bx.text(x0 + 0.5, 0.5, name, ha="center", fontsize=8)
bx.set_xlabel("time [-]")
bx.set_ylabel("pull force [N]")
bx.set_ylim(0, 12.5)
sx = bx.twinx()
sx.plot(t, [s_of(x) for x in t], color="C2", lw=1)
sx.set_ylabel("suction [kPa]", color="C2")
bx.legend(fontsize=8, loc="upper left")
bx.set_title("wet-dry during one pull")

# (c) water table: shear stress along the root
with h5py.File(os.path.join(water_table, "fields.h5"), "r") as f:
    y = f["interfaces/root_soil/coordinates"][:, 1]
    frame = sorted(f["frames"].keys(), key=int)[-1]
    tau = f[f"frames/{frame}/interfaces/root_soil/tangential_traction"][:, 0]
    p = f[f"frames/{frame}/interfaces/root_soil/normal_traction"][:, 0]
order = sorted(range(len(y)), key=lambda i: y[i])
cx.plot([abs(tau[i]) / 1e3 for i in order], [-1e2 * y[i] for i in order], "o", ms=3, color="C0",
        label="rhizo, |t_T| at the end of the pull")
cx.plot([(c(9810 * (y[i] + 0.3)) + mu * p[i]) / 1e3 for i in order], [-1e2 * y[i] for i in order], "k-", lw=1,
        label="c(s(y)) + μ p_N")
cx.plot([c(9810 * (y[i] + 0.3)) / 1e3 for i in order], [-1e2 * y[i] for i in order], "k:", lw=1, label="c(s(y))")
cx.axhline(30, color="C2", ls="--", lw=0.8, label="water table")
cx.invert_yaxis()
cx.set_xlabel("interface shear stress [kPa]")
cx.set_ylabel("depth [cm]")
cx.set_xlim(0, 14)
cx.legend(fontsize=8, loc="center right")
cx.set_title("suction from a water table")

fig.tight_layout()
fig.savefig(figure, dpi=120)
print(figure)
