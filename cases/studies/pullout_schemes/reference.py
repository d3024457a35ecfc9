#!/usr/bin/env python3
"""Closed forms of the pull-out in solid_root.yaml / embedded_root.yaml, and
the reference curves of the study (run: python3 reference.py):
  closed_form_exit.csv      force against head displacement, 0 .. 15 mm, the
                            root leaving its hole (what happens)
  closed_form_no_exit.csv   the same with the whole length L kept in the hole
                            (what a scheme that never re-pairs models)
  large_slip.csv            closed_form_exit.csv from 1 mm on (full slip): the
                            reference of the large_slip_error metric

Shear lag (Cox 1952, Br. J. Appl. Phys. 3:72; interface-spring form of fibre
pull-out, Gao, Mai & Cotterell 1988, ZAMP 39:550): a bar of axial stiffness
E A on an interface of shear stiffness k per unit area around its perimeter
2 pi r: beta^2 = 2 pi r k / (E A), head stiffness K = E A beta tanh(beta L).
Full slip (every point at tau = c + mu p): P = 2 pi r L tau.
Confining pressure from the interference delta: the normal penalty eps_N in
series with the radial stiffness E / r of a solid cylinder with nu = 0
(Lame): p = eps_N delta / (1 + eps_N r / E).
Progressive slip (Gao, Mai & Cotterell 1988): a slip zone of length a below
the mouth at tau, the rest sticking as a shear-lag bar whose top has reached
the slip threshold s_1 = tau / k:
  P = E A beta tanh(beta (l - a)) s_1 + 2 pi r tau a,
  slip at the mouth s = s_1 + (E A beta tanh(beta (l - a)) s_1 a + pi r tau a^2) / (E A).
The root leaves its hole: the material at the mouth has moved by s, so the
length still in the hole is l = L - s (solved by fixed point), and the head
has moved by s plus the stretch of the free part: u = s (1 + P / (E A)).
Full slip (a = l): P = 2 pi r tau l, u = (L - l) (1 + P / (E A)). Without the
exit, l = L throughout.
"""
import math
import os

r, L, E, k, eps_n, delta, c, mu = 1.001e-3, 0.03, 5.0e7, 1.0e8, 1.0e10, 1.0e-6, 1.0e4, 0.45
A = math.pi * r * r
p = eps_n * delta / (1.0 + eps_n * r / E)
tau = c + mu * p
beta = math.sqrt(2.0 * math.pi * r * k / (E * A))
K = E * A * beta * math.tanh(beta * L)
P = 2.0 * math.pi * r * L * tau

def curve(exit_hole, u_end=0.015, n=400):
    """(u, P) from 0 to u_end: elastic, progressive slip, full slip."""
    pts = [(0.0, 0.0)]
    s1 = tau / k
    EA = E * A
    for i in range(1, 41):  # elastic: slip at the mouth s <= s1, all sticking
        s = s1 * i / 40
        l = L - s if exit_hole else L
        force = EA * beta * math.tanh(beta * l) * s
        pts.append((s * (1 + force / EA), force))
    l = L
    for i in range(1, n + 1):  # progressive slip: a from 0 to l
        a_frac = i / n
        for _ in range(50):
            a = a_frac * l
            fs = EA * beta * math.tanh(beta * (l - a)) * s1
            s = s1 + (fs * a + math.pi * r * tau * a * a) / EA
            l_new = L - s if exit_hole else L
            if abs(l_new - l) < 1e-15:
                break
            l = l_new
        force = fs + 2 * math.pi * r * tau * a
        pts.append((s * (1 + force / EA), force))
    if exit_hole:  # full slip: the root leaves its hole
        l_fs = l
        for i in range(1, n + 1):
            li = l_fs - (l_fs - 0.4 * L) * i / n
            force = 2 * math.pi * r * tau * li
            u = (L - li) * (1 + force / EA)
            if u > u_end:
                break
            pts.append((u, force))
    else:
        pts.append((u_end, pts[-1][1]))
    return pts


def write(name, pts, u_min=0.0):
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
    with open(out, "w") as f:
        f.write("# head_uy [m], pull_force [N] (reference.py)\n")
        for u, force in pts:
            if u >= u_min:
                f.write(f"{u:.8e},{force:.8e}\n")


if __name__ == "__main__":
    print(f"p = {p:.1f} Pa, tau = c + mu p = {tau:.1f} Pa, beta L = {beta * L:.4f}")
    print(f"K = E A beta tanh(beta L) = {K:.2f} N/m")
    print(f"P = 2 pi r L (c + mu p) = {P:.5f} N")
    ex = curve(True)
    i = max(range(len(ex)), key=lambda j: ex[j][1])
    print(f"with the exit: peak {ex[i][1]:.5f} N at u = {ex[i][0] * 1e3:.4f} mm (full slip), "
          f"{ex[-1][1]:.5f} N at u = {ex[-1][0] * 1e3:.3f} mm")
    write("closed_form_exit.csv", ex)
    write("closed_form_no_exit.csv", curve(False))
    write("large_slip.csv", ex, 1.0e-3)
