#!/usr/bin/env python3
"""The flagship, cases/pullout_geostatic/plastic_mcv.yaml (issue 13 item 4):
a straight root (r = 1 mm, L = 0.1 m, line_element on the axis,
axisymmetric) pulled from an mc_dp soil (c = 20 kPa, phi = 25 deg) under its
own weight from a k0 state (K0 = 0.5, gamma = 1800 x 9.81), through a
mohr_coulomb_vilar interface at s = 20 kPa (c' = 1 kPa, phi' = 30 deg,
c_dry = 15 kPa, mu = 0.45, thesis law):
    c(s) = c' + s / (a + b s)  (Vilar 2006),  a = 1/tan(phi'),  b = 1/(c_dry - c')
- after gravity the interface normal force is the k0 pressure's,
  N = K0 gamma pi D L^2 / 2 (measured 2.2e-16, round-off; asserted 1e-13);
- the soil stays elastic: no plastic point in any increment (the body mean
  of the equivalent plastic strain is 0; it is >= 0 at every point);
- at the end every point slips and P = 2 pi r L c(s) + mu N
  (measured 8.1e-10, asserted 1e-8);
- against the k0 closed form 2 pi r L c(s) + mu K0 gamma pi D L^2 / 2 the end
  force is -0.61 %: the pull drags the soil up and lowers the pressure near
  the surface (N falls by 23 %); reported, not asserted;
- it completes with 0 cut-backs.

usage: check_pullout_plastic_mcv.py RHIZO CASE WORK
"""
import json, math, os, shutil, sys

from checks import finish, history, report, run_quiet

rhizo, case, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
run_quiet([rhizo, "run", case, "--out", work])

r, L, mu, K0, gamma = 1.0e-3, 0.1, 0.45, 0.5, 1800 * 9.81
a, b = 1 / math.tan(math.radians(30)), 1 / (1.5e4 - 1.0e3)
c = 1.0e3 + 2.0e4 / (a + b * 2.0e4)
N_k0 = K0 * gamma * math.pi * 2 * r * L**2 / 2
rows = history(work)
cutbacks = json.load(open(os.path.join(work, "summary.json")))["cutbacks"]
report(cutbacks == 0, f"{cutbacks} cut-backs (0)")
err = abs(rows[0]["normal_force"] / N_k0 - 1)
report(err < 1e-13, f"after gravity N = K0 gamma pi D L^2 / 2 = {N_k0:.6f} N: {err:.1e} (1e-13)")
eps = max(row["eps_p"] for row in rows)
report(eps == 0.0, f"the soil stays elastic: largest mean plastic strain {eps:.1e}")
end = rows[-1]
err = abs(end["pull_force"] / (2 * math.pi * r * L * c + mu * end["normal_force"]) - 1)
report(end["n_slip"] == 61 and err < 1e-8,
       f"end: all 61 points slip, P = {end['pull_force']:.6f} N against 2 pi r L c(s) + mu N: {err:.1e} (1e-8)")
closed = 2 * math.pi * r * L * c + mu * N_k0
print(f"     against the k0 closed form {closed:.6f} N: {end['pull_force'] / closed - 1:+.2%}")
finish()
