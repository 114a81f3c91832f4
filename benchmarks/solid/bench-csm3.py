#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""CSM3 (Turek-Hron flap under gravity, NLGEOM, HHT dynamics): ccx against couplet-solid.

    benchmarks/solid/bench-csm3.py [--meshes 40x4,80x8] [--increments 100] [--dt 0.005]
                                   [--alpha 0] [--couplet PATH] [--ccx ccx] [--keep DIR]

For each mesh (NXxNY C3D20R elements, config-examples/turek-hron-csm/make-mesh.py):
1. write one deck: the csm3.inp material, clamp, plane strain and gravity, *DYNAMIC,
   DIRECT, ALPHA=<alpha> with a fixed increment dt for <increments> increments, output
   only *NODE PRINT, NSET=TIP (U) every increment (no *NODE FILE: no field I/O timed);
2. run ccx and couplet-solid on it, one after the other in the same run, each on one
   core (OMP_NUM_THREADS=1, CCX_NPROC_EQUATION_SOLVER=1), timing the wall clock of the
   whole process (set-up included; it is small against 100 increments);
3. print mesh, elements, free dofs, s/increment of both (wall, CPU), the ratios
   ccx/couplet (> 1: couplet-solid is faster) and u_y(A) at the end from both (equal-accuracy check:
   both solve the same discrete problem, so u_y(A) should agree to the Newton tolerance).
couplet-solid results come from JOB.TIP.csv (header time,node,ux,uy,uz). If it fails,
its message is printed, its columns show "-" and the exit code is 1.
"""
import argparse
import importlib.util
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CASE = os.path.join(REPO, "config-examples", "turek-hron-csm")
sys.path.insert(0, CASE)
import ccx_dat  # noqa: E402


def load_mesher():
    spec = importlib.util.spec_from_file_location("make_mesh", os.path.join(CASE, "make-mesh.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


DECK = """*HEADING
Turek-Hron CSM3 benchmark deck, {nx} x {ny} C3D20R, {n} increments of {dt} s, ALPHA={alpha}
*INCLUDE, INPUT=flap-mesh.inp
*MATERIAL, NAME=FLAP
*ELASTIC
1.4E6, 0.4
*DENSITY
1000.
*SOLID SECTION, ELSET=EALL, MATERIAL=FLAP
*BOUNDARY
FIX, 1, 3
ALL, 3, 3
*STEP, NLGEOM, INC={inc}
*DYNAMIC, DIRECT, ALPHA={alpha}
{dt}, {period}
*DLOAD
EALL, GRAV, 2., 0., -1., 0.
*NODE PRINT, NSET=TIP
U
*END STEP
"""


def block(lines, keyword_line):
    """The data lines after keyword_line up to the next keyword."""
    start = lines.index(keyword_line) + 1
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("*")), len(lines))
    return lines[start:end]


def last_lines(text, n=8):
    return "\n".join("    " + line for line in text.rstrip().splitlines()[-n:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--meshes", default="40x4,80x8", help="comma-separated NXxNY (default 40x4,80x8)")
    ap.add_argument("--increments", type=int, default=100, help="number of increments (default 100 = 0.5 s)")
    ap.add_argument("--dt", type=float, default=0.005, help="increment in s (default 0.005)")
    ap.add_argument("--alpha", default="0.", help="HHT alpha (default 0.: trapezoidal rule, as csm3.inp)")
    ap.add_argument("--couplet", help="couplet-solid executable (default $COUPLET_SOLID, PATH, build/)")
    ap.add_argument("--ccx", default="ccx", help="CalculiX executable (default ccx)")
    ap.add_argument("--keep", help="run in DIR/<mesh>/{ccx,couplet} and keep the files")
    a = ap.parse_args()
    meshes = []
    for m in a.meshes.split(","):
        nx, _, ny = m.strip().lower().partition("x")
        if not (nx.isdigit() and ny.isdigit()):
            ap.error(f"--meshes: '{m}' is not NXxNY, e.g. 40x4")
        meshes.append((int(nx), int(ny)))
    if a.increments < 1 or a.dt <= 0:
        ap.error("needs --increments >= 1 and --dt > 0")
    mesher = load_mesher()
    couplet = ccx_dat.find_couplet(a.couplet)
    period = a.increments * a.dt
    base = a.keep or tempfile.mkdtemp(prefix="bench-csm3-")
    print(f"CSM3, {a.increments} increments of {a.dt} s (to t = {period:g} s), ALPHA={a.alpha}, one core each")
    print(f"ccx: {shutil.which(a.ccx) or a.ccx}; couplet-solid: {couplet}; runs in {base}\n")

    rows, failures = [], []
    for nx, ny in meshes:
        lines = mesher.mesh_lines(nx, ny, 0.02)
        nodes = len(block(lines, "*NODE, NSET=ALL"))
        fixed = sum(len(line.split(",")) for line in block(lines, "*NSET, NSET=FIX"))
        dofs = 2 * (nodes - fixed)  # u_z fixed everywhere, u_x, u_y at the clamp
        deck = DECK.format(nx=nx, ny=ny, n=a.increments, dt=a.dt, alpha=a.alpha, inc=a.increments + 10,
                           period=f"{period:.10g}")
        results = {}
        for solver, command in (("ccx", [a.ccx, "csm3"]), ("couplet", [couplet, "csm3"])):
            work = os.path.join(base, f"{nx}x{ny}", solver)
            shutil.rmtree(work, ignore_errors=True)
            os.makedirs(work)
            with open(os.path.join(work, "flap-mesh.inp"), "w") as f:
                f.write("\n".join(lines) + "\n")
            with open(os.path.join(work, "csm3.inp"), "w") as f:
                f.write(deck)
            code, wall, cpu, text = ccx_dat.run_one_core(command, work)
            if solver == "ccx":
                dat = os.path.join(work, "csm3.dat")
                ok = code == 0 and "*ERROR" not in text and os.path.exists(dat)
                series = ccx_dat.node_series(ccx_dat.read_blocks(dat), "TIP") if ok else []
            else:
                csv = os.path.join(work, "csm3.TIP.csv")
                ok = code == 0 and os.path.exists(csv)
                series = ccx_dat.read_couplet_csv(csv) if ok else []
            if ok and series:
                node = min(series[-1][1])
                results[solver] = {"wall": wall / a.increments, "cpu": cpu / a.increments,
                                   "uy": series[-1][1][node][1], "end": series[-1][0]}
            else:
                failures.append(f"{solver} on {nx}x{ny} failed (exit {code}); end of its output:\n"
                                f"{last_lines(text)}")
                results[solver] = None
        rows.append((f"{nx}x{ny}", nx * ny, dofs, results))

    print("s/inc: wall clock per increment (CPU = user + system in brackets); ccx/couplet: ratio of the wall\n"
          "(CPU) times, > 1 when couplet-solid is faster")
    print(f"{'mesh':>6} {'elements':>8} {'dofs':>6} {'ccx s/inc':>16} {'couplet s/inc':>16} {'ccx/couplet':>12} "
          f"{'u_y(A) ccx [m]':>15} {'u_y(A) couplet [m]':>18} {'rel.diff':>9}")

    def per_inc(v):
        return f"{v['wall']:.4f} ({v['cpu']:.4f})" if v else "-"

    for mesh, elements, dofs, r in rows:
        c, p = r.get("ccx"), r.get("couplet")
        ratio = f"{c['wall'] / p['wall']:.2f} ({c['cpu'] / p['cpu']:.2f})" if c and p else "-"
        diff = f"{p['uy'] / c['uy'] - 1:+.1e}" if c and p and c["uy"] else "-"
        cy = f"{c['uy']:+.6e}" if c else "-"
        py = f"{p['uy']:+.6e}" if p else "-"
        print(f"{mesh:>6} {elements:>8} {dofs:>6} {per_inc(c):>16} {per_inc(p):>16} {ratio:>12} {cy:>15} {py:>18} "
              f"{diff:>9}")
    for mesh, _, _, r in rows:
        for solver, v in r.items():
            if v and abs(v["end"] - period) > 1e-6 * period:
                print(f"note: {solver} on {mesh} ended at t = {v['end']:g}, not {period:g}")
    for f in failures:
        print("\n" + f)
    if not a.keep:
        shutil.rmtree(base, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
