#!/usr/bin/env python3
"""Passive earth pressure on a rigid wall translated into a c-phi soil under
its own weight (cases/passive_wall; the verification scene of the lodging
case, issue 13 item 2). Plane strain, mc_dp with the Mohr-Coulomb potential
and psi = phi (associated), k0 initial stress, E / c = 2e6.

1. smooth.yaml, a smooth wall over the full depth H of a block on a smooth
   base. Rankine's passive state is exact there (statically and
   kinematically admissible, the two bounds meet):
       P_p = K_p gamma H^2 / 2 + 2 c sqrt(K_p) H,  K_p = tan^2(45 + phi/2)
   (Rankine 1857; Bell 1915). The reaction on the wall grows on the plateau
   only by the finite-strain thickening of the dilating block (about 45 N/mm
   against 46.7 kN), so the plateau is fitted by a line over the second half
   of the push and its value at zero push is compared with P_p:
       phi = 30 deg: measured -7e-6;  phi = 20 deg: measured -3e-6;
   asserted 1e-4. The rise itself is checked to be positive and small (a
   sanity bound on the finite-strain drift, not a closed form: measured
   9.6e-4 of P_p over the push, bound 2e-3). After the gravity step the wall carries the k0 thrust
   K0 gamma H^2 / 2: measured 8e-12, asserted 1e-10.
2. embedded.yaml, the same wall H deep in a 2H-deep soil, the soil below the
   toe held at the wall's plane (u_x = 0): Rankine's field is still exact in
   the limit, but the toe, where the displacement jumps from the wall's to
   zero, costs an O(h) excess at a finite mesh. At the documented mesh
   (graded towards the toe) the plateau is within 5 % of P_p (issue 13's
   bar; measured +4.14 %, the README's refinement table), and flat over the
   last quarter of the push (measured spread 1.2e-4 of P_p, asserted 1.5e-3).
3. rough.yaml, a perfectly rough wall (u_y = 0 on the wall: delta = phi,
   adhesion c) H deep in a 2H soil, weightless under a surcharge q = 10 kPa.
   Reference: the closed-form passive coefficient behind a vertical wall
   with friction delta, weightless soil (stress characteristics, Sokolovskii
   1965; Lancellotta 2002, Geotechnique 52(8):617-619)
       K_pq = cos d [cos d + sqrt(sin^2 phi - sin^2 d)] / (1 - sin phi) exp(2 theta tan phi),
       2 theta = asin(sin d / sin phi) + d,
   with cohesion by corresponding states: P_n = H [K_pq (q + c cot phi) - c cot phi]
   = 85 130 N/m at phi = d = 30 deg (K_pq = 5.026). At the documented mesh the
   normal thrust is within 5 % (issue 13's bar; measured +3.60 % at 15 934
   DOFs; +6.86, +4.92, +3.60 % at 4k, 8k, 16k DOFs, O(h), extrapolating to
   +0.4 %: the README's refinement table). The shear on the wall,
   H K_pq (q + c cot phi) tan d, is reported (+3.9 %), not asserted.

usage: check_passive_wall.py RHIZO CASE_DIR WORK
"""
import math, os, shutil, sys

from checks import finish, history, report, run_quiet

rhizo, case_dir, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)

gamma, H, c, K0 = 2000 * 9.81, 1.0, 5.0e3, 0.5
def rankine(phi_deg):
    Kp = math.tan(math.radians(45 + phi_deg / 2)) ** 2
    return Kp * gamma * H**2 / 2 + 2 * c * math.sqrt(Kp) * H


def run(case, name, phi):
    out = os.path.join(work, name)
    cmd = [rhizo, "run", os.path.join(case_dir, case), "--out", out,
           "--set", f"bodies.soil.material.friction_angle={phi}",
           "--set", f"bodies.soil.material.dilatancy_angle={phi}"]
    run_quiet(cmd)
    rows = history(out)
    return [float(r["wall_ux"]) for r in rows], [float(r["force"]) for r in rows]


def run_rough():
    out = os.path.join(work, "rough")
    run_quiet([rhizo, "run", os.path.join(case_dir, "rough.yaml"), "--out", out])
    return out


def line_fit(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
    return slope, my - slope * mx


for phi in (30, 20):
    d, f = run("smooth.yaml", f"smooth_{phi}", phi)
    thrust = K0 * gamma * H**2 / 2
    e = f[0] / thrust - 1
    report(abs(e) < 1e-10, f"smooth, phi = {phi}: k0 thrust after gravity {f[0]:.6f} N/m against {thrust:.6f} ({e:.2e})")
    last = max(d)
    plateau = [(a, b) for a, b in zip(d, f) if a >= last / 2]
    slope, at0 = line_fit([a for a, _ in plateau], [b for _, b in plateau])
    P = rankine(phi)
    e = at0 / P - 1
    report(abs(e) < 1e-4, f"smooth, phi = {phi}: plateau at zero push {at0:.3f} N/m against Rankine {P:.3f} ({e:.2e}); "
           f"finite-strain slope {slope / 1e3:.2f} N/mm")
    report(0 < slope * last < 2e-3 * P, f"smooth, phi = {phi}: the plateau rises by {slope * last / P:.2e} of P_p over the push (< 2e-3)")

d, f = run("embedded.yaml", "embedded_30", 30)
P = rankine(30)
tail = f[len(f) * 3 // 4:]
e = tail[-1] / P - 1
report(0 < e < 0.05, f"embedded, phi = 30: plateau {tail[-1]:.1f} N/m against Rankine {P:.1f} ({e:+.2%}, bar 5 %)")
flat = (max(tail) - min(tail)) / P
report(flat < 1.5e-3, f"embedded, phi = 30: the last quarter of the push is a plateau (spread {flat:.1e} of P_p, < 1.5e-3)")
q = 1.0e4
rows = history(run_rough())
phi = d_wall = math.radians(30)
theta2 = math.asin(math.sin(d_wall) / math.sin(phi)) + d_wall
K_pq = (math.cos(d_wall) * (math.cos(d_wall) + math.sqrt(max(0.0, math.sin(phi) ** 2 - math.sin(d_wall) ** 2)))
        / (1 - math.sin(phi)) * math.exp(theta2 * math.tan(phi)))
shift = c / math.tan(phi)
P_n, T = H * (K_pq * (q + shift) - shift), H * K_pq * (q + shift) * math.tan(d_wall)
e = float(rows[-1]["force"]) / P_n - 1
report(0 < e < 0.05, f"rough, phi = delta = 30: normal thrust {float(rows[-1]['force']):.1f} N/m against "
       f"{P_n:.1f} (K_pq = {K_pq:.4f}; {e:+.2%}, bar 5 %)")
print(f"     rough: shear on the wall {-float(rows[-1]['shear']):.1f} N/m against {T:.1f} "
      f"({-float(rows[-1]['shear']) / T - 1:+.2%}, reported)")
finish()
