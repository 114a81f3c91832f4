#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Meshes the Turek-Hron CFD1-3 fluid domain with gmsh (needs the `gmsh` command, 4.x).

The channel [0, 2.5] x [0, 0.41] less the cylinder (centre (0.2, 0.2), radius 0.05) and
the rigid flap (0.35 x 0.02, y in [0.19, 0.21], ending at x = 0.6), as 19 structured
blocks of quadrilaterals (turek-hron-cfd.geo) extruded one hexahedron thick in z.
Patches (Gmsh physical surfaces): inlet, outlet, top, bottom, cylinder, flap, front,
back; the cells are physical volume `fluid`. Writes Gmsh 2.2 ASCII; with --foam also an
OpenFOAM polyMesh (gmshToFoam, then the patch types fixed: top, bottom, cylinder, flap
`wall`, front and back `empty`) and runs checkMesh on it.

    python3 make-mesh.py --level coarse           # -> turek-hron-cfd-coarse.msh (committed)
    python3 make-mesh.py --level medium --foam runs/mesh-medium   # + polyMesh + checkMesh
    python3 make-mesh.py --level fine --output /tmp/fine.msh --depth 1

Levels (cells): coarse 4858 (CI), medium 21512 (the benchmark mesh, as fine as the
preCICE FSI3 tutorial's 20969), fine 65503. gmsh is needed only here; the coarse .msh is
committed so that tests need no gmsh. gmshToFoam and checkMesh (OpenFOAM) only for --foam.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import foam_mesh  # noqa: E402  (run, write_polymesh)
GEO = os.path.join(HERE, "turek-hron-cfd.geo")

# 1. Cell counts per level (names as in turek-hron-cfd.geo). Each level is about 1.75x
#    (coarse -> medium 2x) the previous one in every direction.
LEVELS = {
    "coarse": dict(nx0=10, nc=18, nr=12, nlr=7, nf=3, nflap=36, nout=50, nb=11, nt=11),
    "medium": dict(nx0=20, nc=36, nr=24, nlr=16, nf=6, nflap=72, nout=110, nb=22, nt=24),
    "fine": dict(nx0=35, nc=63, nr=42, nlr=28, nf=10, nflap=126, nout=192, nb=38, nt=42),
}
RADIAL_RATIO = 5.0   # last / first cell from the cylinder to the box (x2 - x1 = 0.16)
FLAP_RATIO = 2.5     # last / first cell from the flap to y1 (y2)
BOX_HALF_WIDTH = 0.08
WAKE_LENGTH = 2.5 - 0.6
FLAP_SIDE = 0.6 - (0.2 + BOX_HALF_WIDTH)   # x in [x2, 0.6] beside the flap

PATCH_TYPES = {"inlet": "patch", "outlet": "patch", "top": "wall", "bottom": "wall",
               "cylinder": "wall", "flap": "wall", "front": "empty", "back": "empty"}


def wake_progression(n, first, length):
    """The ratio r with first * (r^n - 1) / (r - 1) = length (bisection; r >= 1)."""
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


def gmsh_numbers(level, depth):
    """The -setnumber values for turek-hron-cfd.geo."""
    p = dict(LEVELS[level])
    p["depth"] = depth
    p["a"] = BOX_HALF_WIDTH
    p["rr"] = RADIAL_RATIO ** (1.0 / (p["nr"] - 1))
    p["rlr"] = FLAP_RATIO ** (1.0 / (p["nlr"] - 1))
    # the first wake cell as long as the cells beside the flap
    p["rout"] = wake_progression(p["nout"], FLAP_SIDE / p["nflap"], WAKE_LENGTH)
    return p


def msh_summary(path):
    """(number of hexahedra, {physical name: number of quadrilaterals}) of a Gmsh 2.2 file."""
    names, hexes, faces = {}, 0, {}
    with open(path) as f:
        lines = iter(f)
        for line in lines:
            if line.startswith("$PhysicalNames"):
                for _ in range(int(next(lines))):
                    dim, tag, name = next(lines).split(maxsplit=2)
                    names[int(tag)] = name.strip().strip('"')
            elif line.startswith("$Elements"):
                for _ in range(int(next(lines))):
                    fields = next(lines).split()
                    etype, phys = int(fields[1]), int(fields[3])
                    if etype == 5:
                        hexes += 1
                    elif etype == 3:
                        faces[names[phys]] = faces.get(names[phys], 0) + 1
    return hexes, faces


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--level", choices=LEVELS, default="coarse", help="resolution (default coarse)")
    ap.add_argument("--depth", type=float, default=0.01, help="thickness in z, one cell (default 0.01 m)")
    ap.add_argument("--output", help="the .msh to write (default turek-hron-cfd-LEVEL.msh)")
    ap.add_argument("--foam", metavar="CASE", help="also write CASE/constant/polyMesh and run checkMesh")
    a = ap.parse_args()
    if a.depth <= 0:
        ap.error("--depth must be > 0")
    if shutil.which("gmsh") is None:
        sys.exit("make-mesh.py: needs the gmsh command (4.x) on PATH")
    out = a.output or f"turek-hron-cfd-{a.level}.msh"
    if os.path.dirname(out):
        os.makedirs(os.path.dirname(out), exist_ok=True)  # e.g. the fsi3 case's runs/, not in a clone

    # 2. gmsh on the .geo with the level's counts
    cmd = ["gmsh", "-3", "-format", "msh22", "-v", "2", GEO, "-o", out]
    for k, v in gmsh_numbers(a.level, a.depth).items():
        cmd += ["-setnumber", k, repr(v)]
    foam_mesh.run(cmd)
    hexes, faces = msh_summary(out)
    print(f"{out}: {hexes} hexahedra, depth {a.depth:g}; boundary faces "
          + ", ".join(f"{k} {v}" for k, v in faces.items()))
    if sorted(faces) != sorted(PATCH_TYPES):
        sys.exit(f"make-mesh.py: physical surfaces {sorted(faces)}, expected {sorted(PATCH_TYPES)}")

    # 3. OpenFOAM polyMesh and checkMesh
    if a.foam:
        log = foam_mesh.write_polymesh(out, a.foam, PATCH_TYPES)
        ok = "Mesh OK." in log
        stats = {k: re.search(rf"{k}\s*[:=]\s*(\S+)", log) for k in
                 ("Max aspect ratio", "Mesh non-orthogonality Max", "Max skewness")}
        print(f"{a.foam}/constant/polyMesh: checkMesh {'Mesh OK' if ok else 'FAILED'}; "
              + ", ".join(f"{k} {m.group(1)}" for k, m in stats.items() if m))
        if not ok:
            sys.exit(f"make-mesh.py: checkMesh failed, see {a.foam}/checkMesh.log")


if __name__ == "__main__":
    main()
