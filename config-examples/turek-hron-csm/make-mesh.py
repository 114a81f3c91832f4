#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Writes the elastic flap of the Turek-Hron benchmark as a C3D20R mesh include file.

The flap is x in [X0, 0.6], y in [0.19, 0.21] (0.35 x 0.02 m less the bit inside the
cylinder), with one element through the depth z in [0, D]. The clamped end is the
straight edge x = X0 = 0.2 + sqrt(0.05^2 - 0.01^2) = 0.248990, where the flap's
corners meet the cylinder; the true interface is the arc of the cylinder between them
(up to 1 mm further right: x = 0.25 at y = 0.2), which the straight edge approximates
(the flap is that much longer in its middle fibres and about 0.45 % softer in u_x(A),
README.md). --arc puts the clamped nodes on the arc instead. Plane strain comes from
fixing u_z at every node (set ALL, dof 3) in the decks; with u_z = 0 and one element
through the depth the solution does not depend on D.

    python3 make-mesh.py                     # 40 x 4 elements -> flap-mesh.inp
    python3 make-mesh.py --nx 20 --ny 2 --output flap-mesh-20x2.inp
    python3 make-mesh.py --nx 80 --ny 8 --arc --output flap-mesh-arc.inp

Sets written (names as the decks use them):
  NSET ALL    every node
  NSET FIX    the clamped end x = X0
  NSET TIP    the nodes at point A = (0.6, 0.2, z): z = 0 first, then z = D
              (y = 0.2 is a corner node line for even --ny, a mid-edge node line for odd)
  ELSET EALL  every element
  ELSET EBOTTOM, ETOP, ETIPEND  the element rows along y = 0.19, y = 0.21 and x = 0.6
  SURFACE SWET (TYPE=ELEMENT)  bottom (S3), top (S5) and tip (S4) faces: the flap's
              wetted surface for fluid coupling (ccx C3D20 faces: S1 1-2-3-4 (z = 0),
              S2 5-8-7-6 (z = D), S3 1-5-6-2 (y min), S4 2-6-7-3 (x max),
              S5 3-7-8-4 (y max), S6 4-8-5-1 (x min) for the node order below)
"""
import argparse
import math

X0 = 0.2 + math.sqrt(0.05**2 - 0.01**2)  # 0.2489898
X1, Y0, Y1 = 0.6, 0.19, 0.21


def mesh_lines(nx, ny, depth, arc=False):
    """The include file's lines for nx x ny x 1 C3D20R elements; arc: clamped end on the
    cylinder (x = 0.2 + sqrt(0.05^2 - (y - 0.2)^2) at each clamped node) instead of x = X0."""
    I, J, K = 2 * nx, 2 * ny, 2  # lattice of corner and mid-edge node positions

    def nid(i, j, k):
        return 1 + i + (I + 1) * (j + (J + 1) * k)

    def is_node(i, j, k):
        return (i % 2) + (j % 2) + (k % 2) <= 1  # no face or body centres

    out = [f"** Turek-Hron flap, {nx} x {ny} x 1 C3D20R, x in [{X0:.6f}, {X1}], y in [{Y0}, {Y1}], "
           f"z in [0, {depth:g}]; written by make-mesh.py --nx {nx} --ny {ny} --depth {depth:g}"
           + (" --arc" if arc else ""),
           "*NODE, NSET=ALL"]
    for k in range(K + 1):
        for j in range(J + 1):
            for i in range(I + 1):
                if is_node(i, j, k):
                    y = Y0 + (Y1 - Y0) * j / J if j < J else Y1
                    xc = 0.2 + math.sqrt(0.05**2 - (y - 0.2)**2) if arc else X0
                    x = xc + (X1 - xc) * i / I if i < I else X1
                    out.append(f"{nid(i, j, k)}, {x:.12g}, {y:.12g}, {depth * k / K:.12g}")
    # ccx C3D20 order: 8 corners (1-4 counter-clockwise seen from +z at z = 0, 5-8 above
    # them at z = D, so the Jacobian is positive), then mid-edges 1-2, 2-3, 3-4, 4-1,
    # 5-6, 6-7, 7-8, 8-5, 1-5, 2-6, 3-7, 4-8.
    c = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (2, 2, 2), (0, 2, 2)]
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
    local = c + [tuple((c[a][d] + c[b][d]) // 2 for d in range(3)) for a, b in edges]
    out.append("*ELEMENT, TYPE=C3D20R, ELSET=EALL")

    def eid(ei, ej):
        return 1 + ei + nx * ej

    for ej in range(ny):
        for ei in range(nx):
            ids = [nid(2 * ei + a, 2 * ej + b, g) for a, b, g in local]
            out.append(f"{eid(ei, ej)}, " + ", ".join(map(str, ids[:15])) + ",")
            out.append(", ".join(map(str, ids[15:])))

    def id_lines(ids, per_line=16):
        return [", ".join(map(str, ids[n:n + per_line])) for n in range(0, len(ids), per_line)]

    out.append("*NSET, NSET=FIX")
    out += id_lines([nid(0, j, k) for k in range(K + 1) for j in range(J + 1) if is_node(0, j, k)])
    out.append("*NSET, NSET=TIP")
    out += id_lines([nid(I, ny, 0), nid(I, ny, K)])
    out.append("*ELSET, ELSET=EBOTTOM, GENERATE")
    out.append(f"{eid(0, 0)}, {eid(nx - 1, 0)}, 1")
    out.append("*ELSET, ELSET=ETOP, GENERATE")
    out.append(f"{eid(0, ny - 1)}, {eid(nx - 1, ny - 1)}, 1")
    out.append("*ELSET, ELSET=ETIPEND, GENERATE")
    out.append(f"{eid(nx - 1, 0)}, {eid(nx - 1, ny - 1)}, {nx}")
    out += ["*SURFACE, NAME=SWET, TYPE=ELEMENT", "EBOTTOM, S3", "ETOP, S5", "ETIPEND, S4"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=40, help="elements along the flap (default 40)")
    ap.add_argument("--ny", type=int, default=4, help="elements through the thickness 0.02 m (default 4)")
    ap.add_argument("--depth", type=float, default=0.02, help="depth D in z (default 0.02 m, = the thickness)")
    ap.add_argument("--arc", action="store_true",
                    help="clamped end on the cylinder's arc (x up to 0.25 at y = 0.2) instead of straight at x = X0")
    ap.add_argument("--output", default="flap-mesh.inp", help="file to write (default flap-mesh.inp)")
    a = ap.parse_args()
    if a.nx < 1 or a.ny < 1 or a.depth <= 0:
        ap.error("needs --nx >= 1, --ny >= 1 and --depth > 0")
    with open(a.output, "w") as f:
        f.write("\n".join(mesh_lines(a.nx, a.ny, a.depth, a.arc)) + "\n")
    nodes = (2 * a.nx + 1) * (2 * a.ny + 1) * 2 - 2 * a.nx * a.ny + (a.nx + 1) * (a.ny + 1)
    print(f"{a.output}: {a.nx * a.ny} C3D20R elements, {nodes} nodes")


if __name__ == "__main__":
    main()
