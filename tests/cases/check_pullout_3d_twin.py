#!/usr/bin/env python3
"""The 3-D pull-out (cases/pullout_3d, n = 4, a quarter of the column by
symmetry) against its axisymmetric twin (axisymmetric_same_data.yaml: the
same root, soil, interface and pull), on 1 and 2 ranks (issue 14). A
cross-model check, not a closed form: the two discretise one axisymmetric
scene, so the 3-D peak force and initial stiffness, times 4, must be the
axisymmetric ones up to the two meshes' discretisation errors. Measured
(cases/pullout_3d/README.md): peak +0.07 %, stiffness +0.05 %; serial
against 2 ranks 6e-13. Asserted at about ten times that: peak 0.7 %,
stiffness 0.5 %, serial against 2 ranks 1e-11.

usage: check_pullout_3d_twin.py RHIZO CASE_3D CASE_AXI WORK [MPIEXEC]
"""
import csv, os, shutil, subprocess, sys

rhizo, case3d, case_axi, work = sys.argv[1:5]
mpiexec = sys.argv[5] if len(sys.argv) > 5 else None
shutil.rmtree(work, ignore_errors=True)


def run(case, name, ranks=1):
    out = os.path.join(work, name)
    cmd = [rhizo, "run", case, "--out", out]
    if ranks > 1:
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "-x", "OPENBLAS_NUM_THREADS=1"] + cmd
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    force = [float(r["pull_force"]) for r in rows]
    head = [float(r.get("head_uz", r.get("head_uy"))) for r in rows]
    return max(force), force[0] / head[0]


axi_peak, axi_k = run(case_axi, "axisymmetric")
results = [("serial", run(case3d, "solid_np1"))]
if mpiexec:
    results.append(("2 ranks", run(case3d, "solid_np2", 2)))
failed = False
for label, (peak, k) in results:
    dp, dk = 4 * peak / axi_peak - 1, 4 * k / axi_k - 1
    ok = abs(dp) <= 0.007 and abs(dk) <= 0.005
    failed |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} {label}: peak 4 x {peak:.6g} N against {axi_peak:.6g} N ({100 * dp:+.2f} %), "
          f"stiffness 4 x {k:.6g} N/m against {axi_k:.6g} N/m ({100 * dk:+.2f} %)")
if len(results) == 2:
    (_, (p1, k1)), (_, (p2, k2)) = results
    ok = abs(p2 / p1 - 1) <= 1e-11 and abs(k2 / k1 - 1) <= 1e-11
    failed |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} serial against 2 ranks: peak {abs(p2 / p1 - 1):.2e}, stiffness {abs(k2 / k1 - 1):.2e}")
sys.exit(1 if failed else 0)
