#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Meshes the fluid domain of the perpendicular-flap case with gmsh (needs the `gmsh` command, 4.x).

The channel [-3, 3] x [0, 4] less the flap [-0.05, 0.05] x [0, 1], as five structured
blocks of quadrilaterals (the block layout of the preCICE tutorial's blockMeshDict)
extruded one hexahedron thick in z in [0, DEPTH], DEPTH = 1 m by default (the solid mesh
has the same z-range, so a force per metre of depth is the force on the solid):

    y = 4  +--------------+---+--------------+
           |  upper left  | A |  upper right |    A: above the flap, nf cells across
    y = 1  +--------------+---+--------------+
           |  lower left  |###|  lower right |    ###: the flap (not meshed); nl cells
    y = 0  +--------------+###+--------------+         along it
        x = -3        -0.05   0.05           3

Cells are graded towards the flap: in x from a first cell hx0 beside the flap to the inlet
and the outlet, in y from a first cell hy0 above the tip to the top wall (geometric
progressions computed here); along the flap and across it they are uniform. Every cell
is a rectangle (non-orthogonality 0); the mesh motion of the coupled run shears them.
Patches (Gmsh physical surfaces): inlet (x = -3), outlet (x = 3), top (y = 4), bottom
(y = 0), flap (its three wetted sides x = -0.05, x = 0.05, y = 1), front (z = 0), back
(z = DEPTH); the cells are physical volume `fluid`. Writes Gmsh 2.2 ASCII and prints the
cell count and the in-plane quality (largest aspect ratio, non-orthogonality, skewness
as OpenFOAM's checkMesh defines them; --foam also runs checkMesh itself).

    python3 make-mesh.py                          # coarse -> fluid/flap-channel.msh (committed)
    python3 make-mesh.py --level medium           # -> fluid/flap-channel-medium.msh (fluid-medium.yml)
    python3 make-mesh.py --foam runs/foam-coarse  # + OpenFOAM polyMesh and checkMesh
    python3 make-mesh.py --quality fluid/results/fluid_20.vtu   # quality of a moved mesh

Levels (cells): coarse 3776, medium 15104, fine 33984 (sizes divided by 1, 2, 3).
--quality reads a VTU couplet-fluid wrote (the mesh at its moved points) and prints the
same quality figures and the largest point displacement; it needs no gmsh.
gmsh is needed only here; gmshToFoam and checkMesh (OpenFOAM) only for --foam.
"""
import argparse
import base64
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import foam_mesh  # noqa: E402  (run, write_polymesh)
DEFAULT_OUTPUT = os.path.join(HERE, "fluid", "flap-channel.msh")

# 1. Geometry (m)
X_IN, X_OUT, H = -3.0, 3.0, 4.0     # channel
HALF_T, L_FLAP = 0.05, 1.0          # flap: x in [-HALF_T, HALF_T], y in [0, L_FLAP]

# 2. Resolution of the coarse level; the other levels divide every size by their factor.
#    nf cells across the flap (0.025 m), nl along it (0.04 m), nx from the flap to the
#    inlet and to the outlet (first cell hx0 = 0.025 m, last 0.225 m), nu from the tip
#    to the top wall (first hy0 = 0.025 m, last 0.231 m).
COARSE = dict(nf=4, nl=25, nx=32, nu=32, hx0=0.025, hy0=0.025)
LEVELS = {"coarse": 1, "medium": 2, "fine": 3}

PATCH_TYPES = {"inlet": "patch", "outlet": "patch", "top": "wall", "bottom": "wall",
               "flap": "wall", "front": "empty", "back": "empty"}


def progression(n, first, length):
    """The ratio r >= 1 with first * (r^n - 1) / (r - 1) = length (bisection)."""
    if first * n >= length:
        return 1.0
    lo, hi = 1.0 + 1e-12, 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if first * (mid**n - 1) / (mid - 1) > length:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def level_counts(level):
    f = LEVELS[level]
    p = {k: (v * f if k.startswith("n") else v / f) for k, v in COARSE.items()}
    p["rx"] = progression(p["nx"], p["hx0"], X_OUT - HALF_T)
    p["ry"] = progression(p["nu"], p["hy0"], H - L_FLAP)
    return p


def geo_text(p, depth):
    """The gmsh .geo of the five blocks. Graded curves start at the flap, so that
    `Using Progression r` (r > 1) makes their first cell the small one."""
    t, l = HALF_T, L_FLAP
    return f"""// perpendicular-flap fluid domain, written by make-mesh.py
Point(1) = {{{X_IN}, 0, 0}};  Point(2) = {{{-t}, 0, 0}};  Point(3) = {{{t}, 0, 0}};  Point(4) = {{{X_OUT}, 0, 0}};
Point(5) = {{{X_IN}, {l}, 0}};  Point(6) = {{{-t}, {l}, 0}};  Point(7) = {{{t}, {l}, 0}};  Point(8) = {{{X_OUT}, {l}, 0}};
Point(9) = {{{X_IN}, {H}, 0}};  Point(10) = {{{-t}, {H}, 0}}; Point(11) = {{{t}, {H}, 0}}; Point(12) = {{{X_OUT}, {H}, 0}};
// horizontal curves, away from the flap (x lines 1-3, 5, 6, 8) or left to right (4, 7)
Line(1) = {{2, 1}};  Line(2) = {{3, 4}};  Line(3) = {{6, 5}};  Line(4) = {{6, 7}};
Line(5) = {{7, 8}};  Line(6) = {{10, 9}}; Line(7) = {{10, 11}}; Line(8) = {{11, 12}};
// vertical curves, upwards
Line(9) = {{1, 5}};  Line(10) = {{2, 6}}; Line(11) = {{3, 7}}; Line(12) = {{4, 8}};
Line(13) = {{5, 9}}; Line(14) = {{6, 10}}; Line(15) = {{7, 11}}; Line(16) = {{8, 12}};
Curve Loop(1) = {{-1, 10, 3, -9}};   Plane Surface(1) = {{1}};   // lower left
Curve Loop(2) = {{2, 12, -5, -11}};  Plane Surface(2) = {{2}};   // lower right
Curve Loop(3) = {{-3, 14, 6, -13}};  Plane Surface(3) = {{3}};   // upper left
Curve Loop(4) = {{4, 15, -7, -14}};  Plane Surface(4) = {{4}};   // above the flap
Curve Loop(5) = {{5, 16, -8, -15}};  Plane Surface(5) = {{5}};   // upper right
Transfinite Curve{{1, 2, 3, 5, 6, 8}} = {p['nx'] + 1} Using Progression {p['rx']!r};
Transfinite Curve{{4, 7}} = {p['nf'] + 1};
Transfinite Curve{{9, 10, 11, 12}} = {p['nl'] + 1};
Transfinite Curve{{13, 14, 15, 16}} = {p['nu'] + 1} Using Progression {p['ry']!r};
Transfinite Surface{{1:5}};
Recombine Surface{{1:5}};
Extrude {{0, 0, {depth!r}}} {{ Surface{{1:5}}; Layers{{1}}; Recombine; }}
e = 1e-6;
Physical Surface("inlet") = Surface In BoundingBox{{{X_IN} - e, -e, -e, {X_IN} + e, {H} + e, {depth!r} + e}};
Physical Surface("outlet") = Surface In BoundingBox{{{X_OUT} - e, -e, -e, {X_OUT} + e, {H} + e, {depth!r} + e}};
Physical Surface("top") = Surface In BoundingBox{{{X_IN} - e, {H} - e, -e, {X_OUT} + e, {H} + e, {depth!r} + e}};
Physical Surface("bottom") = Surface In BoundingBox{{{X_IN} - e, -e, -e, {X_OUT} + e, e, {depth!r} + e}};
Physical Surface("flap") = Surface In BoundingBox{{{-t} - e, -e, -e, {t} + e, {l} + e, {depth!r} + e}};
Physical Surface("front") = Surface In BoundingBox{{{X_IN} - e, -e, -e, {X_OUT} + e, {H} + e, e}};
Physical Surface("back") = Surface In BoundingBox{{{X_IN} - e, -e, {depth!r} - e, {X_OUT} + e, {H} + e, {depth!r} + e}};
Physical Volume("fluid") = Volume{{:}};
"""


def read_msh(path):
    """(points {tag: (x, y, z)}, hexahedra [node tags], {physical name: quad count}) of a
    Gmsh 2.2 ASCII file."""
    names, points, hexes, faces = {}, {}, [], {}
    with open(path) as f:
        lines = iter(f)
        for line in lines:
            if line.startswith("$PhysicalNames"):
                for _ in range(int(next(lines))):
                    dim, tag, name = next(lines).split(maxsplit=2)
                    names[int(tag)] = name.strip().strip('"')
            elif line.startswith("$Nodes"):
                for _ in range(int(next(lines))):
                    tag, x, y, z = next(lines).split()
                    points[int(tag)] = (float(x), float(y), float(z))
            elif line.startswith("$Elements"):
                for _ in range(int(next(lines))):
                    fields = [int(v) for v in next(lines).split()]
                    etype, ntags = fields[1], fields[2]
                    if etype == 5:
                        hexes.append(fields[3 + ntags:])
                    elif etype == 3:
                        name = names[fields[3]]
                        faces[name] = faces.get(name, 0) + 1
    return points, hexes, faces


def read_vtu(path):
    """(points {tag: (x, y, z)}, hexahedra [node tags], largest |pointDisplacement|) of a
    VTU that couplet-fluid wrote (appended base64, UInt32 block headers, every cell a
    hexahedron for these meshes)."""
    text = open(path).read()
    arrays = re.findall(r'<DataArray type="(\w+)"(?: Name="(\w+)")?(?: NumberOfComponents="(\d+)")?'
                        r' format="appended" offset="(\d+)"/>', text)
    data = text[text.index("<AppendedData"):]
    data = data[data.index("_") + 1:]
    data = data[:data.index("<")].strip()
    codes = {"Float64": "d", "Int32": "i", "Int64": "q", "UInt8": "B"}
    got = {}
    for kind, name, comps, offset in arrays:
        off = int(offset)
        size = struct.unpack("<I", base64.b64decode(data[off:off + 8])[:4])[0]
        raw = base64.b64decode(data[off:off + 4 * math.ceil((4 + size) / 3)])[4:4 + size]
        values = struct.unpack(f"<{size // struct.calcsize(codes[kind])}{codes[kind]}", raw)
        n = int(comps or 1)
        got[name or "Points"] = [values[k:k + n] for k in range(0, len(values), n)] if n > 1 else values
    points = {i + 1: tuple(p) for i, p in enumerate(got["Points"])}
    hexes, start = [], 0
    for end in got["offsets"]:
        if end - start != 8:
            sys.exit(f"make-mesh.py: {path}: a cell that is no hexahedron")
        hexes.append([n + 1 for n in got["connectivity"][start:end]])
        start = end
    dmax = max(math.sqrt(sum(c * c for c in d)) for d in got["pointDisplacement"])
    return points, hexes, dmax


def quad_quality(points, hexes):
    """In-plane quality of a one-cell-thick hexahedral mesh from its z = min faces: largest
    aspect ratio (longest / shortest edge), largest non-orthogonality (deg, angle between
    an internal edge's normal and the line joining the two cell centres) and skewness
    (distance of the edge midpoint from that line's crossing, over the centre distance;
    checkMesh's definition in 2D). Cells are taken as their four lower corners."""
    zmin = min(p[2] for p in points.values())
    quads = []
    for h in hexes:
        low = [n for n in h if abs(points[n][2] - zmin) < 1e-9]
        if len(low) != 4:
            sys.exit("make-mesh.py: a hexahedron without four nodes at z = min")
        # order the four corners counter-clockwise around their centre
        cx = sum(points[n][0] for n in low) / 4
        cy = sum(points[n][1] for n in low) / 4
        low.sort(key=lambda n: math.atan2(points[n][1] - cy, points[n][0] - cx))
        quads.append(low)
    centres, edges, aspect = [], {}, 1.0
    for c, q in enumerate(quads):
        xy = [points[n][:2] for n in q]
        # area-weighted centre (two triangles), as the cell centre in 2D
        ax = ay = area = 0.0
        for a, b in ((1, 2), (2, 3)):
            ar = 0.5 * ((xy[a][0] - xy[0][0]) * (xy[b][1] - xy[0][1]) - (xy[b][0] - xy[0][0]) * (xy[a][1] - xy[0][1]))
            ax += ar * (xy[0][0] + xy[a][0] + xy[b][0]) / 3
            ay += ar * (xy[0][1] + xy[a][1] + xy[b][1]) / 3
            area += ar
        centres.append((ax / area, ay / area))
        lengths = [math.dist(xy[i], xy[(i + 1) % 4]) for i in range(4)]
        aspect = max(aspect, max(lengths) / min(lengths))
        for i in range(4):
            key = tuple(sorted((q[i], q[(i + 1) % 4])))
            edges.setdefault(key, []).append(c)
    non_orth = skew = 0.0
    for (a, b), cells in edges.items():
        if len(cells) != 2:
            continue
        pa, pb = points[a][:2], points[b][:2]
        ca, cb = centres[cells[0]], centres[cells[1]]
        tx, ty = pb[0] - pa[0], pb[1] - pa[1]
        nx, ny = ty, -tx                     # edge normal (either sense)
        dx, dy = cb[0] - ca[0], cb[1] - ca[1]
        cosang = abs(nx * dx + ny * dy) / (math.hypot(nx, ny) * math.hypot(dx, dy))
        non_orth = max(non_orth, math.degrees(math.acos(min(1.0, cosang))))
        # crossing of the centre line with the edge line, distance to the edge midpoint
        den = dx * ty - dy * tx
        s = ((pa[0] - ca[0]) * ty - (pa[1] - ca[1]) * tx) / den
        ix, iy = ca[0] + s * dx, ca[1] + s * dy
        mx, my = 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])
        skew = max(skew, math.hypot(ix - mx, iy - my) / math.hypot(dx, dy))
    return aspect, non_orth, skew


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--level", choices=LEVELS, default="coarse", help="resolution (default coarse)")
    ap.add_argument("--depth", type=float, default=1.0, help="thickness in z, one cell (default 1 m)")
    ap.add_argument("--output", help="the .msh to write (default fluid/flap-channel.msh for coarse, "
                                     "fluid/flap-channel-LEVEL.msh otherwise)")
    ap.add_argument("--foam", metavar="CASE", help="also write CASE/constant/polyMesh and run checkMesh")
    ap.add_argument("--quality", metavar="VTU", help="only print the quality of the mesh in a couplet-fluid VTU")
    a = ap.parse_args()
    if a.quality:
        points, hexes, dmax = read_vtu(a.quality)
        aspect, non_orth, skew = quad_quality(points, hexes)
        print(f"{a.quality}: {len(hexes)} cells, largest point displacement {dmax:.4g} m; max aspect "
              f"ratio {aspect:.2f}, max non-orthogonality {non_orth:.2f} deg, max skewness {skew:.3f}")
        return
    if a.depth <= 0:
        ap.error("--depth must be > 0")
    if shutil.which("gmsh") is None:
        sys.exit("make-mesh.py: needs the gmsh command (4.x) on PATH")
    out = a.output or (DEFAULT_OUTPUT if a.level == "coarse"
                       else os.path.join(HERE, "fluid", f"flap-channel-{a.level}.msh"))
    p = level_counts(a.level)

    with tempfile.TemporaryDirectory() as tmp:
        geo = os.path.join(tmp, "flap-channel.geo")
        with open(geo, "w") as f:
            f.write(geo_text(p, a.depth))
        foam_mesh.run(["gmsh", "-3", "-format", "msh22", "-v", "2", geo, "-o", out])
    points, hexes, faces = read_msh(out)
    print(f"{out}: {len(hexes)} hexahedra, depth {a.depth:g} m; boundary faces "
          + ", ".join(f"{k} {v}" for k, v in faces.items()))
    print(f"  nf {p['nf']}, nl {p['nl']}, nx {p['nx']} (progression {p['rx']:.4f}, cells "
          f"{p['hx0']:.4g} .. {p['hx0'] * p['rx']**(p['nx'] - 1):.4g} m), nu {p['nu']} "
          f"(progression {p['ry']:.4f}, {p['hy0']:.4g} .. {p['hy0'] * p['ry']**(p['nu'] - 1):.4g} m)")
    if sorted(faces) != sorted(PATCH_TYPES):
        sys.exit(f"make-mesh.py: physical surfaces {sorted(faces)}, expected {sorted(PATCH_TYPES)}")
    aspect, non_orth, skew = quad_quality(points, hexes)
    print(f"  in-plane quality: max aspect ratio {aspect:.2f}, max non-orthogonality "
          f"{non_orth:.2f} deg, max skewness {skew:.3f}")

    if a.foam:
        log = foam_mesh.write_polymesh(out, a.foam, PATCH_TYPES)
        stats = {k: re.search(rf"{k}\s*[:=]\s*(\S+)", log) for k in
                 ("Max aspect ratio", "Mesh non-orthogonality Max", "Max skewness")}
        ok = "Mesh OK." in log
        print(f"  {a.foam}/constant/polyMesh: checkMesh {'Mesh OK' if ok else 'FAILED'}; "
              + ", ".join(f"{k} {m.group(1)}" for k, m in stats.items() if m))
        if not ok:
            sys.exit(f"make-mesh.py: checkMesh failed, see {a.foam}/checkMesh.log")


if __name__ == "__main__":
    main()
