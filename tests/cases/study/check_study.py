#!/usr/bin/env python3
"""Requirement: `rhizo study` runs every variant of a study in one process,
writes one study.csv row per variant with its status and metrics, and reports a
variant that fails to converge as a row (status not_converged, its message),
not as a crash (issue 5, item 4).

Runs pullout_schemes_reduced.yaml (ntn, nts_stabilised and line_element on the
coarse pull-out, and one variant forced to fail) and checks the errors against
the shear-lag closed forms (Cox 1952; cases/studies/pullout_schemes/reference.py:
K = E A beta tanh(beta L) = 9511.0 N/m, P = 2 pi r L (c + mu p) = 2.5943 N):
  ntn, line_element   stiffness within 1 %, peak within 0.1 % (measured 0.35 %
                      and 0.37 %; 4e-5 and 6e-6)
  nts_stabilised      stiffness within 12 %, peak within 6 % (measured 9.6 %,
                      5.3 %: the slave node at the hole's mouth leaves the hole
                      in the first increment, taking its half cell, 1/20 of
                      the length on this mesh; the error falls as the cell size,
                      see cases/studies/pullout_schemes.md)
Usage: check_study.py RHIZO STUDY.yaml OUT_DIR
"""
import csv
import os
import subprocess
import sys

rhizo, study, out = sys.argv[1:4]
run = subprocess.run([rhizo, "study", study, "--out", out], capture_output=True, text=True)
failures = []
if run.returncode != 0:
    failures.append(f"rhizo study exited with {run.returncode}:\n{run.stderr[-2000:]}")
path = os.path.join(out, "study.csv")
rows = {}
if os.path.exists(path):
    with open(path, newline="") as f:
        rows = {r["scheme"]: r for r in csv.DictReader(f)}
else:
    failures.append("no study.csv")

bounds = {"ntn": (0.01, 1e-3), "line_element": (0.01, 1e-3), "nts_stabilised": (0.12, 0.06)}
for scheme, (k_bound, p_bound) in bounds.items():
    r = rows.get(scheme)
    if r is None:
        failures.append(f"no row for {scheme}")
        continue
    if r["status"] != "completed":
        failures.append(f"{scheme}: status {r['status']} ({r['message']})")
        continue
    k, p = float(r["stiffness_error"]), float(r["peak_error"])
    if not k < k_bound:
        failures.append(f"{scheme}: stiffness_error {k:.4g} not below {k_bound}")
    if not p < p_bound:
        failures.append(f"{scheme}: peak_error {p:.4g} not below {p_bound}")
    print(f"{scheme}: stiffness_error {k:.4g} (< {k_bound}), peak_error {p:.4g} (< {p_bound})")

failed = rows.get("nts_stabilised_forced_failure")
if failed is None:
    failures.append("the forced failure has no row")
elif failed["status"] != "not_converged" or "did not converge" not in failed["message"]:
    failures.append(f"the forced failure: status {failed['status']}, message '{failed['message']}'")
else:
    print(f"forced failure: {failed['status']}: {failed['message']}")
if len(rows) != 4:
    failures.append(f"{len(rows)} rows, expected 4")
try:
    import matplotlib  # noqa: F401
    for chart in ("accuracy_vs_cost.png", "accuracy_vs_cost.svg", "curves.png", "curves.svg"):
        if not os.path.exists(os.path.join(out, chart)):
            failures.append(f"no {chart}")
except ImportError:
    print("matplotlib missing: charts not checked")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
