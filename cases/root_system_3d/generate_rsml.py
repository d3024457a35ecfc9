#!/usr/bin/env python3
"""Writes the RSML file of a young white-lupin (Lupinus albus) root system
from published architecture parameters, for cases/root_system_3d.

usage: generate_rsml.py [--age DAYS] [--out FILE]

Parameters: the mean values of the Lupinus albus parameter set of Leitner
et al. (2014) as distributed with CPlantBox
(modelparameter/structural/rootsystem/Lupinus_albus_Leitner_2014.xml):

  taproot        radius a = 0.09 cm, basal zone lb = 0.38 cm, apical zone
                 la = 3.07 cm, inter-lateral distance ln = 0.33 cm,
                 maximal length lmax = 28.53 cm, initial growth rate r = 4.4 cm/day
  long laterals  a = 0.07 cm, lmax = 17.11 cm, r = 0.88 cm/day,
                 insertion angle theta = 1.45 rad

The model is the negative-exponential growth of RootBox (Leitner et al.
2010, "A dynamic root system growth model based on L-Systems", Plant and
Soil 332:177-192, eq. 1): l(t) = lmax (1 - exp(-r t / lmax)). A lateral
emerges once its branching point is la behind the parent's tip, and grows
from then on. Simplified, deliberately: mean values only (no random
deviation), straight roots (no tropism), first-order laterals only, all of
the long type, azimuths by the golden angle. Coordinates in cm, z up, the
seed at the origin; the radius as an RSML function per point.
"""
import argparse, math

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--age", type=float, default=4.0, help="plant age [day] (default 4)")
ap.add_argument("--out", default="lupin.rsml")
args = ap.parse_args()

TAP = dict(a=0.09, lb=0.38, la=3.07, ln=0.33, lmax=28.53, r=4.4)
LAT = dict(a=0.07, lmax=17.11, r=0.88, theta=1.45)
DX = 0.5  # point spacing along a root [cm]


def length(p, t):
    return p["lmax"] * (1.0 - math.exp(-p["r"] * max(t, 0.0) / p["lmax"]))


def emergence_time(p, l):
    """Inverse of length(): when the root reaches length l (inf if never)."""
    if l >= p["lmax"]:
        return math.inf
    return -p["lmax"] / p["r"] * math.log(1.0 - l / p["lmax"])


def points_along(start, direction, total):
    n = max(1, math.ceil(total / DX - 1e-9))
    return [[start[i] + direction[i] * total * k / n for i in range(3)] for k in range(n + 1)]


T = args.age
L_tap = length(TAP, T)
tap = points_along([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], L_tap)
golden = math.pi * (3.0 - math.sqrt(5.0))
laterals = []
k = 0
while True:
    s = TAP["lb"] + k * TAP["ln"]  # branching point along the taproot
    if s > L_tap - TAP["la"]:
        break
    t0 = emergence_time(TAP, s + TAP["la"])
    l = length(LAT, T - t0)
    # The branching point on the taproot's own points (every DX), so that the
    # lateral starts at one of its nodes.
    node = min(range(len(tap)), key=lambda i: abs(-tap[i][2] - s))
    if l > 1e-3 and 0 < node < len(tap) - 1:
        phi = k * golden
        d = [math.sin(LAT["theta"]) * math.cos(phi), math.sin(LAT["theta"]) * math.sin(phi), -math.cos(LAT["theta"])]
        laterals.append(points_along(tap[node], d, l))
    k += 1


def root_xml(rid, pts, radius, indent, children=""):
    pad = " " * indent
    lines = [f'{pad}<root ID="{rid}">', f"{pad}  <geometry><polyline>"]
    lines += [f'{pad}    <point x="{p[0]:.6f}" y="{p[1]:.6f}" z="{p[2]:.6f}"/>' for p in pts]
    lines += [f"{pad}  </polyline></geometry>", f'{pad}  <functions><function name="radius" domain="polyline">']
    lines += [f'{pad}    <sample value="{radius}"/>' for _ in pts]
    lines += [f"{pad}  </function></functions>"]
    if children:
        lines.append(children)
    lines.append(f"{pad}</root>")
    return "\n".join(lines)


lats = "\n".join(root_xml(f"lateral_{i + 1}", pts, LAT["a"], 8) for i, pts in enumerate(laterals))
body = root_xml("taproot", tap, TAP["a"], 6, lats)
total = L_tap + sum(math.dist(p[0], p[-1]) for p in laterals)
with open(args.out, "w") as f:
    f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Lupinus albus, {T:g} days: a taproot of {L_tap:.2f} cm and {len(laterals)} laterals,
     {total:.2f} cm of root in all. Written by cases/root_system_3d/generate_rsml.py
     (rhizo) from the mean parameters of Leitner et al. (2014) as given in
     CPlantBox's Lupinus_albus_Leitner_2014.xml; see the script. -->
<rsml>
  <metadata>
    <version>1</version>
    <unit>cm</unit>
    <resolution>1</resolution>
    <software>rhizo generate_rsml.py</software>
  </metadata>
  <scene>
    <plant>
{body}
    </plant>
  </scene>
</rsml>
""")
print(f"{args.out}: taproot {L_tap:.2f} cm, {len(laterals)} laterals, {total:.2f} cm in all")
