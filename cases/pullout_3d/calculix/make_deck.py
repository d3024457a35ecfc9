#!/usr/bin/env python3
"""Writes a CalculiX (ccx 2.20) deck of cases/pullout_3d on the same mesh.

    python3 make_deck.py ../pullout_3d_n4.geo OUT.inp

The mesh is meshed by gmsh from the same .geo as the rhizo case (same nodes,
same hexahedra), read in gmsh's MSH 2.2 format. The deck has what the rhizo
case has: the same materials, the same boundary conditions, the same 4 mm
pull in increments of the same size, and penalty contact with the same
normal and tangential penalties and friction coefficient. CalculiX's
Coulomb friction has no cohesion, so the comparison is run with the rhizo
case's cohesion set to zero (README.md here).

CalculiX side: node-to-surface contact (slave = the root surface, master =
the hole, both as element faces), PRESSURE-OVERCLOSURE=LINEAR with slope =
normal_penalty [Pa/m], *FRICTION mu and stick slope = tangential_penalty
[Pa/m]. Both bodies are *ELASTIC (St Venant-Kirchhoff under NLGEOM): the
strains stay below 1e-2, where it and rhizo's neo_hookean root (nu = 0)
differ by less than the strain itself times the stress.
"""
import subprocess
import sys
import tempfile
from pathlib import Path

# Faces of an 8-node hexahedron in CalculiX's (Abaqus's) numbering, which is
# also gmsh's node order: S1 = 1234, S2 = 5876, S3 = 1562, S4 = 2673,
# S5 = 3784, S6 = 4851 (ccx 2.20 manual, section 6.2.5, C3D8).
HEX_FACES = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)]


def read_msh22(path):
    """Nodes {id: (x, y, z)}, physical names {tag: name}, and elements as
    (type, physical tag, node ids) from a gmsh MSH 2.2 ASCII file."""
    lines = Path(path).read_text().split("\n")
    i = 0
    nodes, names, elements = {}, {}, []
    while i < len(lines):
        key = lines[i].strip()
        if key == "$PhysicalNames":
            n = int(lines[i + 1])
            for line in lines[i + 2 : i + 2 + n]:
                dim, tag, name = line.split(maxsplit=2)
                names[int(tag)] = name.strip('"')
            i += n + 2
        elif key == "$Nodes":
            n = int(lines[i + 1])
            for line in lines[i + 2 : i + 2 + n]:
                f = line.split()
                nodes[int(f[0])] = tuple(float(v) for v in f[1:4])
            i += n + 2
        elif key == "$Elements":
            n = int(lines[i + 1])
            for line in lines[i + 2 : i + 2 + n]:
                f = [int(v) for v in line.split()]
                ntags = f[2]
                elements.append((f[1], f[3], f[3 + ntags :]))
            i += n + 2
        else:
            i += 1
    return nodes, names, elements


def main():
    args = sys.argv[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    geo, out = Path(args[0]), Path(args[1])
    with tempfile.TemporaryDirectory() as tmp:
        msh = Path(tmp) / "mesh.msh"
        subprocess.run(["gmsh", "-3", str(geo), "-format", "msh22", "-o", str(msh)], check=True,
                       stdout=subprocess.DEVNULL)
        nodes, names, elements = read_msh22(msh)
    tag = {name: t for t, name in names.items()}
    hexes = {"soil": [], "root": []}
    quads = {}
    for etype, phys, conn in elements:
        if etype == 5:  # 8-node hexahedron
            hexes[names[phys]].append(conn)
        elif etype == 3:  # 4-node quadrangle of a physical surface
            quads.setdefault(names[phys], []).append(conn)

    eid = {}
    lines = ["*HEADING", f"cases/pullout_3d on {geo.name}, written by make_deck.py", "*NODE"]
    lines += [f"{n}, {x:.12e}, {y:.12e}, {z:.12e}" for n, (x, y, z) in sorted(nodes.items())]
    next_id = 1
    for body in ("soil", "root"):
        lines.append(f"*ELEMENT, TYPE=C3D8, ELSET={body.upper()}")
        for conn in hexes[body]:
            eid[next_id] = conn
            lines.append(f"{next_id}, " + ", ".join(str(n) for n in conn))
            next_id += 1

    def node_set(name, surfaces):
        ids = sorted({n for s in surfaces for q in quads[s] for n in q})
        lines.append(f"*NSET, NSET={name}")
        lines.extend(", ".join(str(n) for n in ids[k : k + 8]) for k in range(0, len(ids), 8))

    node_set("OUTER", ["outer"])
    node_set("SOILBASE", ["soil_base"])
    node_set("SYMX", ["symmetry_x"])
    node_set("SYMY", ["symmetry_y"])
    node_set("ROOTHEAD", ["root_head"])

    # Both surfaces as element faces (each quad's hexahedron and its face
    # number), so that ccx gives every slave node its tributary area.
    by_face = {}
    for e, conn in eid.items():
        for f, face in enumerate(HEX_FACES):
            by_face[frozenset(conn[a] for a in face)] = (e, f + 1)
    for surface, name in (("hole", "HOLE"), ("root_surface", "ROOTSIDE")):
        lines.append(f"*SURFACE, NAME={name}, TYPE=ELEMENT")
        for q in quads[surface]:
            e, f = by_face[frozenset(q)]
            lines.append(f"{e}, S{f}")

    lines += [
        "*MATERIAL, NAME=SOILMAT", "*ELASTIC", "1.0e7, 0.3",
        "*MATERIAL, NAME=ROOTMAT", "*ELASTIC", "5.0e7, 0.0",
        "*SOLID SECTION, ELSET=SOIL, MATERIAL=SOILMAT",
        "*SOLID SECTION, ELSET=ROOT, MATERIAL=ROOTMAT",
        "*SURFACE INTERACTION, NAME=ROOTSOIL",
        "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR",
        "1.0e10",
        "*FRICTION",
        "0.45, 1.0e8",
        "*CONTACT PAIR, INTERACTION=ROOTSOIL, TYPE=NODE TO SURFACE",
        "ROOTSIDE, HOLE",
        "*BOUNDARY", "OUTER, 1, 3", "SOILBASE, 3, 3", "SYMX, 1, 1", "SYMY, 2, 2",
        # rhizo: dt = 0.02, dt_max = 0.1 of end_time 1.
        "*STEP, NLGEOM, INC=1000",
        "*STATIC",
        "0.02, 1.0, 1.0e-6, 0.1",
        "*BOUNDARY", "ROOTHEAD, 3, 3, 4.0e-3",
        "*NODE PRINT, NSET=ROOTHEAD, TOTALS=ONLY", "RF",
        "*END STEP",
    ]
    out.write_text("\n".join(lines) + "\n")
    print(f"{out}: {len(nodes)} nodes, {len(eid)} C3D8, {3 * len(nodes)} DOFs, "
          f"{len(quads['hole'])} master and {len(quads['root_surface'])} slave faces")


if __name__ == "__main__":
    main()
