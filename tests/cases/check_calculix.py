#!/usr/bin/env python3
"""The CalculiX comparison of cases/pullout_3d (cases/pullout_3d/calculix/
README.md) as a test (issue 14 item 2; label heavy): writes the ccx deck of
the n = 4 mesh with make_deck.py, runs Debian's ccx on it, stores the root
head's pull force at every increment as a CSV, runs rhizo on the same mesh
with the cohesion set to 0 (CalculiX's friction has none) and compares.

A peer code at equal mesh, not a closed form. Measured (README): the force at
4 mm, 0.07668 N (ccx) against 0.07527 N (rhizo), 1.9 % apart at n = 4; the
difference is the interference pressure, which each code spreads over the
slave nodes differently, and falls to 0.3 % at n = 8. Asserted: 3 % at 4 mm;
and the fresh ccx run reproduces the stored CSV (calculix/n4_forces.csv) to
1e-4 at every increment (a different ccx build may differ in round-off).

usage: check_calculix.py RHIZO CCX CASE_DIR WORK [--store]
  --store  writes the fresh ccx forces to CASE_DIR/calculix/n4_forces.csv
"""
import csv, os, re, shutil, subprocess, sys

rhizo, ccx, case_dir, work = sys.argv[1:5]
store = "--store" in sys.argv[5:]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
deck = os.path.join(work, "n4.inp")
subprocess.run([sys.executable, os.path.join(case_dir, "calculix", "make_deck.py"),
                os.path.join(case_dir, "pullout_3d_n4.geo"), deck], check=True)
env = dict(os.environ, OMP_NUM_THREADS="2")
subprocess.run([ccx, "-i", "n4"], cwd=work, env=env, check=True, stdout=subprocess.DEVNULL)

# n4.dat: " total force (fx,fy,fz) for set ROOTHEAD and time  0.2000000E-01" then the totals line.
ccx_rows = []
lines = open(os.path.join(work, "n4.dat")).read().splitlines()
for i, line in enumerate(lines):
    m = re.search(r"force \(fx,fy,fz\) for set ROOTHEAD and time\s+(\S+)", line)
    if not m:
        continue
    for follow in lines[i + 1:i + 4]:
        values = follow.split()
        if len(values) >= 3:
            ccx_rows.append((float(m.group(1)), float(values[-1])))
            break
if not ccx_rows:
    sys.exit("FAIL: no ROOTHEAD forces in n4.dat")

reference = os.path.join(case_dir, "calculix", "n4_forces.csv")
if store:
    with open(reference, "w", newline="") as f:
        f.write("# CalculiX 2.20 (Debian calculix-ccx), cases/pullout_3d n = 4, deck of make_deck.py:\n")
        f.write("# the z reaction at the root head (quarter model) [N] per increment; tests/cases/check_calculix.py --store\n")
        w = csv.writer(f)
        w.writerow(["time", "pull_force"])
        for t, fz in ccx_rows:
            w.writerow([repr(t), repr(fz)])
failed = False
stored = [r for r in csv.reader(open(reference)) if r and not r[0].startswith("#")][1:]
same = len(stored) == len(ccx_rows) and all(
    abs(float(s[0]) - t) < 1e-9 and abs(float(s[1]) - fz) <= 1e-4 * abs(fz) + 1e-12 for s, (t, fz) in zip(stored, ccx_rows))
failed |= not same
print(("ok   " if same else "FAIL ") + f"ccx reproduces {reference} ({len(ccx_rows)} increments)")

out = os.path.join(work, "rhizo")
subprocess.run([rhizo, "run", os.path.join(case_dir, "pullout_3d.yaml"), "--set", "interfaces.root_soil.law.cohesion=0",
                "--out", out], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
f_rhizo = float(rows[-1]["pull_force"])
t_ccx, f_ccx = ccx_rows[-1]
d = abs(f_rhizo) / abs(f_ccx) - 1
ok = abs(t_ccx - 1.0) < 1e-9 and abs(d) <= 0.03
failed |= not ok
print(("ok   " if ok else "FAIL ") + f"force at 4 mm: rhizo {abs(f_rhizo):.5f} N, CalculiX {abs(f_ccx):.5f} N ({100 * d:+.2f} %)")
sys.exit(1 if failed else 0)
