#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Writes the perpendicular flap as a C3D8I mesh include file (python3 only, no gmsh).

The flap is x in [-0.05, 0.05] (thickness 0.1 m), y in [0, 1] (length 1 m), clamped at
y = 0, with one element through the depth z in [0, D], D = 1 m as the fluid mesh (so
the fluid's force per metre is the force on this flap). nx elements across the
thickness, ny along the length. Plane strain comes from fixing u_z at every node (set
ALL, dof 3) in the decks; with u_z = 0 and one element through the depth the solution
does not depend on D.

C3D8I (8-node hexahedra with incompatible modes, full integration): bending without
the shear locking of C3D8, and only corner nodes, so every wetted node is a vertex of
the fluid-side interface and a force per node needs no corner / mid-edge weighting as
the faces of 20-node elements would. x = 0 is a node line when nx is even (required).

    python3 make-mesh.py                  # 4 x 26 elements -> flap-mesh.inp
    python3 make-mesh.py --nx 8 --ny 52 --output flap-mesh-8x52.inp

Sets written (names as the decks and the coupling adapter use them):
  NSET ALL       every node
  NSET FIX       the clamped end y = 0
  NSET TIP       the nodes at (0, 1, z): z = 0 first, then z = D
  NSET NSURFACE  every node of the wetted surface x = -0.05, x = 0.05, y = 1 (the
                 CalculiX-adapter convention: `patch: surface` -> N + SURFACE)
  NSET NLEFT     the nodes of x = -0.05 (the upstream side; standalone load checks)
  ELSET EALL     every element
  ELSET ELEFT, ERIGHT, ETIP  the element columns along x = -0.05, x = 0.05 and the row at y = 1
  SURFACE SSURFACE (TYPE=ELEMENT)  ELEFT S6, ERIGHT S4, ETIP S5: the wetted faces
                 (ccx C3D8 faces: S1 1-2-3-4 (z = 0), S2 5-8-7-6 (z = D), S3 1-5-6-2
                 (y min), S4 2-6-7-3 (x max), S5 3-7-8-4 (y max), S6 4-8-5-1 (x min))
"""
import argparse
import os

X0, X1, Y0, Y1 = -0.05, 0.05, 0.0, 1.0


def mesh_lines(nx, ny, depth):
    """The include file's lines for nx x ny x 1 C3D8I elements."""
    def nid(i, j, k):
        return 1 + i + (nx + 1) * (j + (ny + 1) * k)

    def eid(ei, ej):
        return 1 + ei + nx * ej

    def id_lines(ids, per_line=16):
        return [", ".join(map(str, ids[n:n + per_line])) for n in range(0, len(ids), per_line)]

    out = [f"** perpendicular flap, {nx} x {ny} x 1 C3D8I, x in [{X0}, {X1}], y in [{Y0}, {Y1}], "
           f"z in [0, {depth:g}]; written by make-mesh.py --nx {nx} --ny {ny} --depth {depth:g}",
           "*NODE, NSET=ALL"]
    for k in range(2):
        for j in range(ny + 1):
            for i in range(nx + 1):
                x = X0 + (X1 - X0) * i / nx if 2 * i != nx else 0.0   # x = 0 exactly
                out.append(f"{nid(i, j, k)}, {x:.12g}, {Y0 + (Y1 - Y0) * j / ny:.12g}, {depth * k:.12g}")
    # ccx C3D8 order: 1-4 counter-clockwise seen from +z at z = 0, 5-8 above them at z = D
    out.append("*ELEMENT, TYPE=C3D8I, ELSET=EALL")
    for ej in range(ny):
        for ei in range(nx):
            low = [nid(ei, ej, 0), nid(ei + 1, ej, 0), nid(ei + 1, ej + 1, 0), nid(ei, ej + 1, 0)]
            out.append(f"{eid(ei, ej)}, " + ", ".join(map(str, low + [n + (nx + 1) * (ny + 1) for n in low])))
    ks = (0, 1)
    left = [nid(0, j, k) for k in ks for j in range(ny + 1)]
    right = [nid(nx, j, k) for k in ks for j in range(ny + 1)]
    tip = [nid(i, ny, k) for k in ks for i in range(1, nx)]          # corners are in left / right
    out.append("*NSET, NSET=FIX")
    out += id_lines([nid(i, 0, k) for k in ks for i in range(nx + 1)])
    out.append("*NSET, NSET=TIP")
    out += id_lines([nid(nx // 2, ny, 0), nid(nx // 2, ny, 1)])
    out.append("*NSET, NSET=NSURFACE")
    out += id_lines(sorted(left + right + tip))
    out.append("*NSET, NSET=NLEFT")
    out += id_lines(sorted(left))
    out.append("*ELSET, ELSET=ELEFT, GENERATE")
    out.append(f"{eid(0, 0)}, {eid(0, ny - 1)}, {nx}")
    out.append("*ELSET, ELSET=ERIGHT, GENERATE")
    out.append(f"{eid(nx - 1, 0)}, {eid(nx - 1, ny - 1)}, {nx}")
    out.append("*ELSET, ELSET=ETIP, GENERATE")
    out.append(f"{eid(0, ny - 1)}, {eid(nx - 1, ny - 1)}, 1")
    out += ["*SURFACE, NAME=SSURFACE, TYPE=ELEMENT", "ELEFT, S6", "ERIGHT, S4", "ETIP, S5"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=4, help="elements across the thickness 0.1 m, even (default 4)")
    ap.add_argument("--ny", type=int, default=26, help="elements along the length 1 m (default 26)")
    ap.add_argument("--depth", type=float, default=1.0, help="depth D in z (default 1 m, as the fluid mesh)")
    ap.add_argument("--output", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "flap-mesh.inp"),
                    help="file to write (default flap-mesh.inp next to this script)")
    a = ap.parse_args()
    if a.nx < 2 or a.nx % 2 or a.ny < 1 or a.depth <= 0:
        ap.error("needs an even --nx >= 2 (x = 0 a node line), --ny >= 1 and --depth > 0")
    with open(a.output, "w") as f:
        f.write("\n".join(mesh_lines(a.nx, a.ny, a.depth)) + "\n")
    print(f"{a.output}: {a.nx * a.ny} C3D8I elements, {2 * (a.nx + 1) * (a.ny + 1)} nodes, "
          f"{2 * (2 * (a.ny + 1) + a.nx - 1)} wetted nodes")


if __name__ == "__main__":
    main()
