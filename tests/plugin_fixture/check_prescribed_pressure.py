#!/usr/bin/env python3
"""The scheme-law contract with a law whose normal response is not linear
(issue 15 item 4; rhizo/sdk/InterfaceLaw.h). An embedded truss root
(cases/studies/pullout_schemes/embedded_root.yaml: r = 1.001 mm, L = 30 mm,
line_element with pressure: constant, p0 = 8331.9 Pa, a rigid soil) is
pulled 1 mm through the test law fixture_quadratic_normal (p_N = eps_N g^2 /
1 um from a gap; friction mu = 0.45, no cohesion). With every point slipping
the pull force must be the law's limit at the prescribed pressure,
    P = 2 pi r L mu p0 = 0.707444 N,
and the interface normal force 2 pi r L p0. The faked gap -p0/eps_N of SDK 5
would have given the law p0^2 / (eps_N 1 um) = 0.833 p0 instead (P 17 %
low). Measured: 1.4e-8 of P; asserted 1e-7.

usage: check_prescribed_pressure.py RHIZO CASE PLUGIN_DIR WORK
"""
import csv, math, os, shutil, subprocess, sys

rhizo, case, plugin_dir, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
cmd = [rhizo, "run", case, "--out", work, "--set", f"plugin_path={plugin_dir}",
       "--set", "interfaces.root_soil.law={model: fixture_quadratic_normal, friction_coefficient: 0.45}",
       "--set", "steps=[{name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}]"]
done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
if done.returncode != 0:
    sys.exit(f"FAIL {' '.join(cmd)}: exit status {done.returncode}\n{done.stderr[-3000:]}")
r, L, mu, p0 = 1.001e-3, 0.03, 0.45, 8331.9
area = 2 * math.pi * r * L
end = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(open(os.path.join(work, "history.csv")))][-1]
failed = False
e = abs(end["pull_force"] / (area * mu * p0) - 1)
ok = end["n_slip"] == end["n_contact"] and e < 1e-7
failed |= not ok
print(("ok   " if ok else "FAIL ") + f"P = {end['pull_force']:.6f} N against 2 pi r L mu p0 = {area * mu * p0:.6f} N: "
      f"{e:.1e} (1e-7), {end['n_slip']:.0f} of {end['n_contact']:.0f} points slipping")
e = abs(end["normal_force"] / (area * p0) - 1)
ok = e < 1e-13  # measured 2.2e-16 (round-off)
failed |= not ok
print(("ok   " if ok else "FAIL ") + f"N = {end['normal_force']:.6f} N against 2 pi r L p0: {e:.1e} (1e-13)")
sys.exit(1 if failed else 0)
