#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Runs one .inp deck through CalculiX (ccx) and couplet-solid and prints the results side by side.

    compare-with-ccx.py JOB.inp [--nset TIP] [--couplet PATH_TO_couplet-solid] [--keep DIR]

1. The deck and the files it *INCLUDEs (recursively) are copied into two fresh temporary
   directories, one per solver; both run there with OMP_NUM_THREADS=1 and
   CCX_NPROC_EQUATION_SOLVER=1 (one core each, run one after the other) and are timed.
2. ccx results come from JOB.dat (*NODE PRINT blocks, eigenvalue table), couplet-solid's
   from JOB.<NSET>.csv (header time,node,ux,uy,uz; one row per node and output time) and,
   for *FREQUENCY, JOB.frequencies.csv (header mode,eigenvalue,frequency_hz).
3. What is printed depends on the deck's procedures:
   - *FREQUENCY: the frequency table (ccx Hz, couplet Hz, difference %);
   - *DYNAMIC: mean, amplitude and frequency over the last full period of each component
     at the set's first node, and the largest difference of the traces at common times;
   - otherwise (*STATIC): the final displacement of every node in the set, both codes,
     and the difference relative to the node's ccx displacement magnitude.
Exit code 0 when both codes ran and their results were compared, 1 when either failed
(its error is printed with whatever the other side produced), 2 on a usage error.

couplet-solid is taken from --couplet, else $COUPLET_SOLID, else `couplet-solid` on PATH,
else build/adapters/couplet-solid under the repository root.
"""
import argparse
import math
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ccx_dat  # noqa: E402

_INCLUDE = re.compile(r"^\s*\*INCLUDE\s*,(.*)$", re.IGNORECASE)


def included_files(deck):
    """Paths (relative to the deck's folder) of every file the deck *INCLUDEs, recursively."""
    root = os.path.dirname(os.path.abspath(deck))
    found, todo = [], [os.path.abspath(deck)]
    while todo:
        path = todo.pop()
        with open(path, errors="replace") as f:
            for line in f:
                m = _INCLUDE.match(line)
                if not m:
                    continue
                for part in m.group(1).split(","):
                    key, _, value = part.partition("=")
                    if key.strip().upper() == "INPUT":
                        inc = os.path.normpath(os.path.join(os.path.dirname(path), value.strip()))
                        rel = os.path.relpath(inc, root)
                        if rel not in found:
                            found.append(rel)
                            todo.append(inc)
    return found


def procedures(deck):
    """Upper-case procedure keywords (STATIC, DYNAMIC, FREQUENCY) in the deck and its includes."""
    root = os.path.dirname(os.path.abspath(deck))
    names = []
    for path in [os.path.abspath(deck)] + [os.path.join(root, p) for p in included_files(deck)]:
        with open(path, errors="replace") as f:
            for line in f:
                m = re.match(r"^\s*\*(STATIC|DYNAMIC|FREQUENCY)\b", line, re.IGNORECASE)
                if m:
                    names.append(m.group(1).upper())
    return names


def stage(deck, work):
    """Copies the deck as work/JOB.inp plus its includes (same relative paths); returns JOB."""
    job = os.path.splitext(os.path.basename(deck))[0]
    root = os.path.dirname(os.path.abspath(deck))
    os.makedirs(work, exist_ok=True)
    shutil.copy(deck, os.path.join(work, job + ".inp"))
    for rel in included_files(deck):
        target = os.path.join(work, rel)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy(os.path.join(root, rel), target)
    return job


def ccx_failed(code, text, dat):
    # ccx 2.20 exits 0 after many input errors; it reports them as *ERROR and writes no result.
    return code != 0 or "*ERROR" in text or not os.path.exists(dat)


def tail(text, lines=15):
    return "\n".join(text.rstrip().splitlines()[-lines:])


def fmt(v):
    return f"{v:+.6e}" if v is not None else "-"


def rel(a, b, scale):
    return (b - a) / scale if scale > 0 else float("nan")


def compare_static(ccx_series, cpl_series):
    tc, xs = ccx_series[-1]
    tp, ps = cpl_series[-1] if cpl_series else (None, {})
    when = f"couplet time {tp:g}" if cpl_series else "no couplet result"
    print(f"final displacement, ccx time {tc:g}, {when}; rel.diff = (couplet - ccx) / |u_ccx|")
    print(f"{'node':>7} {'comp':>4} {'ccx':>14} {'couplet':>14} {'rel.diff':>10}")
    worst = 0.0
    for node, u in xs.items():
        scale = math.sqrt(sum(c * c for c in u[:3]))
        p = ps.get(node)
        for k, name in enumerate("xyz"):
            r = rel(u[k], p[k], scale) if p else None
            if r is not None and r == r:
                worst = max(worst, abs(r))
            print(f"{node:>7} {'u' + name:>4} {fmt(u[k]):>14} {fmt(p[k] if p else None):>14} "
                  f"{(f'{r:+.2e}' if r is not None else 'missing'):>10}")
    if ps:
        print(f"largest |rel.diff| {worst:.2e}")


def stats_text(s):
    if s is None:
        return "no full period"
    return f"{s['mean']:+.6e} +- {s['amplitude']:.6e} [{s['frequency']:.5f} Hz]"


def compare_dynamic(ccx_series, cpl_series):
    node = next(iter(ccx_series[0][1]))
    print(f"node {node} (first of the set): mean +- amplitude [frequency] over the last full period")
    for k, name in enumerate("xyz"):
        tc, vc = ccx_dat.component_trace(ccx_series, node, k)
        tp, vp = ccx_dat.component_trace(cpl_series, node, k) if cpl_series else ([], [])
        if not any(vc):
            peak = max((abs(v) for v in vp), default=0.0)
            print(f"  u{name} identically 0 in ccx" + (f"; couplet max |u{name}| {peak:.3e}" if cpl_series else ""))
            continue
        print(f"  u{name} ccx     {stats_text(ccx_dat.last_period(tc, vc))}")
        if cpl_series:
            print(f"  u{name} couplet {stats_text(ccx_dat.last_period(tp, vp))}")
            common = {round(t, 9): v for t, v in zip(tp, vp)}
            diffs = [abs(common[round(t, 9)] - v) for t, v in zip(tc, vc) if round(t, 9) in common]
            peak = max((abs(v) for v in vc), default=0.0)
            if diffs:
                print(f"  u{name} max |couplet - ccx| at {len(diffs)} common times: {max(diffs):.3e} "
                      f"(max |u{name}| ccx {peak:.3e})")
            else:
                print(f"  u{name}: no common output times")


def compare_frequency(ccx_table, cpl_table):
    print(f"{'mode':>4} {'ccx Hz':>14} {'couplet Hz':>14} {'diff %':>9}")
    cpl = {e.mode: e for e in cpl_table}
    for e in ccx_table:
        p = cpl.get(e.mode)
        d = f"{100 * (p.frequency_hz / e.frequency_hz - 1):+.4f}" if p and e.frequency_hz else "-"
        print(f"{e.mode:>4} {e.frequency_hz:>14.6f} {(f'{p.frequency_hz:.6f}' if p else '-'):>14} {d:>9}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("deck", help="JOB.inp")
    ap.add_argument("--nset", default="TIP", help="node set of a *NODE PRINT request (default TIP)")
    ap.add_argument("--couplet", help="couplet-solid executable")
    ap.add_argument("--ccx", default="ccx", help="CalculiX executable (default ccx)")
    ap.add_argument("--keep", help="run in DIR/ccx and DIR/couplet and keep them (default: temporary)")
    a = ap.parse_args()
    if not os.path.isfile(a.deck):
        ap.error(f"{a.deck} does not exist")
    nset = a.nset.upper()
    kinds = procedures(a.deck)
    kind = "FREQUENCY" if "FREQUENCY" in kinds else "DYNAMIC" if "DYNAMIC" in kinds else "STATIC"
    couplet = ccx_dat.find_couplet(a.couplet)

    base = a.keep or tempfile.mkdtemp(prefix="compare-with-ccx-")
    ccx_dir, cpl_dir = os.path.join(base, "ccx"), os.path.join(base, "couplet")
    for d in (ccx_dir, cpl_dir):
        shutil.rmtree(d, ignore_errors=True)
    job = stage(a.deck, ccx_dir)
    stage(a.deck, cpl_dir)
    print(f"{job}: {', '.join(kinds) or 'no procedure'}; set {nset}; runs in {base}")

    ccx_code, ccx_wall, ccx_cpu, ccx_log = ccx_dat.run_one_core([a.ccx, job], ccx_dir, "ccx.log")
    cpl_code, cpl_wall, cpl_cpu, cpl_log = ccx_dat.run_one_core([couplet, job], cpl_dir, "couplet.log")
    print(f"ccx      {a.ccx}: exit {ccx_code}, {ccx_wall:.2f} s wall, {ccx_cpu:.2f} s CPU")
    print(f"couplet  {couplet}: exit {cpl_code}, {cpl_wall:.2f} s wall, {cpl_cpu:.2f} s CPU")

    failed = False
    dat = os.path.join(ccx_dir, job + ".dat")
    if ccx_failed(ccx_code, ccx_log, dat):
        print(f"ccx failed; end of its output:\n{tail(ccx_log)}")
        failed = True
    if cpl_code != 0:
        print(f"couplet-solid failed; end of its output:\n{tail(cpl_log)}")
        failed = True

    ccx_series = ccx_table = None
    if not ccx_failed(ccx_code, ccx_log, dat):
        if kind == "FREQUENCY":
            ccx_table = ccx_dat.eigenvalues(dat)
        else:
            ccx_series = ccx_dat.node_series(ccx_dat.read_blocks(dat), nset)
            if not ccx_series:
                print(f"ccx wrote no displacements for set {nset} (is there *NODE PRINT, NSET={nset} with U?)")
                failed = True
            else:
                print(f"ccx: {len(ccx_series)} output times (with *NODE PRINT every increment: increments), "
                      f"{ccx_wall / len(ccx_series):.4f} s wall, {ccx_cpu / len(ccx_series):.4f} s CPU per output time")

    cpl_series = cpl_table = None
    if cpl_code == 0:
        if kind == "FREQUENCY":
            path = os.path.join(cpl_dir, job + ".frequencies.csv")
            if os.path.exists(path):
                cpl_table = ccx_dat.read_couplet_frequencies(path)
            else:
                print(f"couplet-solid wrote no {job}.frequencies.csv (mode,eigenvalue,frequency_hz)")
                failed = True
        else:
            path = os.path.join(cpl_dir, f"{job}.{nset}.csv")
            if not os.path.exists(path) and os.path.exists(os.path.join(cpl_dir, f"{job}.{a.nset}.csv")):
                path = os.path.join(cpl_dir, f"{job}.{a.nset}.csv")
            if os.path.exists(path):
                cpl_series = ccx_dat.read_couplet_csv(path)
                print(f"couplet: {len(cpl_series)} output times, {cpl_wall / len(cpl_series):.4f} s wall, "
                      f"{cpl_cpu / len(cpl_series):.4f} s CPU per output time")
            else:
                print(f"couplet-solid wrote no {job}.{nset}.csv (time,node,ux,uy,uz)")
                failed = True

    print()
    if kind == "FREQUENCY" and ccx_table:
        compare_frequency(ccx_table, cpl_table or [])
    elif kind == "DYNAMIC" and ccx_series:
        compare_dynamic(ccx_series, cpl_series)
    elif ccx_series:
        compare_static(ccx_series, cpl_series)
    if failed:
        print("\nnot compared in full: see the failures above")
    if not a.keep:
        shutil.rmtree(base, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
