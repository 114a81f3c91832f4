#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Compares the acceleration methods on Turek-Hron FSI3 (the table of figure 2.5 of the seed
study, extended): the same windows from the start, once per method, on the coarse case
(./run's inputs) or the medium one (--level medium), and prints per method the mean and largest
number of coupling iterations per window (after the first window), the windows that did not
converge within max-iterations, and the wall time.

    ./compare-acceleration.py [--level coarse|medium] [--windows N] [--methods a,b,..] [--build DIR]

Methods (the coupling config's <acceleration:...> replaced, everything else as in the case):
  constant   relaxation 0.02 (FSI3's added mass makes larger factors diverge)
  aitken     initial relaxation 0.05
  IQN-ILS    as the case: residual-sum preconditioner, QR2 filter 1e-3, 50 iterations and
             10 windows reused
  IQN-IMVJ   the same data, preconditioner and filter, no windows reused (the multi-vector
             Jacobian carries the history)
A method name with "+ex1" or "+ex2" appended (e.g. IQN-ILS+ex1) adds <extrapolation-order
value="1"/> or "2" (a Couplet extension): the first guess of each window extrapolated from the
last windows' values instead of repeating the last window's.
The convergence measures are made strict, so a method that fails to converge a window
within max-iterations (50), or diverges (a solver error), ends its run and is reported as
failed, with the window it reached. The configs are written as
couplet-config.accel-<method>.xml next to the case's; results in acceleration-summary.txt.
"""
import argparse
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import couplet_case as cc

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = '<data name="Displacement" mesh="Solid-Mesh" />\n      <data name="Force" mesh="Solid-Mesh" />'
PRECONDITIONER = '<preconditioner type="residual-sum" />'
METHODS = {
    "constant": '<acceleration:constant>\n      <relaxation value="0.02" />\n    </acceleration:constant>',
    "aitken": f'<acceleration:aitken>\n      {DATA}\n      {PRECONDITIONER}\n'
              '      <initial-relaxation value="0.05" />\n    </acceleration:aitken>',
    "IQN-ILS": None,  # the case's own block
    "IQN-IMVJ": f'<acceleration:IQN-IMVJ>\n      {DATA}\n      {PRECONDITIONER}\n'
                '      <initial-relaxation value="0.1" />\n      <max-used-iterations value="50" />\n'
                '      <time-windows-reused value="0" />\n      <filter type="QR2" limit="1e-3" />\n'
                '    </acceleration:IQN-IMVJ>',
}
LEVELS = {"coarse": ("couplet-config.xml", "fluid-coarse.yml", "flap-coarse.inp"),
          "medium": ("couplet-config-medium.xml", "fluid-medium.yml", "flap-medium.inp")}


def split_method(method):
    """'IQN-ILS+ex1' -> ('IQN-ILS', 1); 'aitken' -> ('aitken', 0)."""
    m = re.fullmatch(r"(.+?)(?:\+ex([12]))?", method)
    return m.group(1), int(m.group(2) or 0)


def variant(base, method, max_time):
    text = open(os.path.join(HERE, base)).read()
    block = re.search(r"<acceleration:[\w-]+>.*?</acceleration:[\w-]+>", text, re.S)
    if not block:
        raise SystemExit(f"{base}: no <acceleration:...> block to replace")
    accel, order = split_method(method)
    if "<extrapolation-order" in text:
        raise SystemExit(f"{base} has an <extrapolation-order>; the methods' +exN sets it")
    if METHODS[accel]:
        text = text[:block.start()] + METHODS[accel] + text[block.end():]
        block = re.search(r"<acceleration:[\w-]+>.*?</acceleration:[\w-]+>", text, re.S)
    if order:
        text = text[:block.start()] + f'<extrapolation-order value="{order}" />\n    ' + text[block.start():]
    # Strict measures: a window that does not converge within max-iterations ends the run,
    # so a method that cannot keep up is reported as failing instead of crawling on.
    text = re.sub(r'(<relative-convergence-measure )', r'\g<1>strict="true" ', text)
    text, n = re.subn(r'(<max-time value=")[^"]*(")', rf"\g<1>{max_time!r}\g<2>", text)
    if n != 1:
        raise SystemExit(f"{base}: expected one <max-time value=...>")
    name = f"couplet-config.accel-{method}.xml"
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)
    return name


def run_method(method, level, windows, build):
    config, fluid, solid = LEVELS[level]
    window = cc.read_coupling_config(os.path.join(HERE, config))["window_size"]
    name = variant(config, method, windows * window)
    case = cc.Case(os.path.join(HERE, "run"), config=name)
    case.participant("Fluid", "couplet-fluid", [fluid, "--adapter", "adapter.yml", "--config", cc.CONFIG], cwd="fluid")
    case.participant("Solid", "couplet-solid", [solid, "--adapter", "adapter.yml", "--config", cc.CONFIG], cwd="solid")
    stats = {}

    def report(run):
        w, its, conv = run.column("solid/couplet-Solid-iterations.log", "TimeWindow", "Iterations", "Convergence")
        later = [i for k, i in zip(w, its) if k > 1] or its
        stats.update(windows=len(w), mean=sum(later) / len(later), max=max(later),
                     unconverged=sum(1 for c in conv if c == 0))

    case.report = report
    start = time.monotonic()
    code = case.main(["--build", build] if build else [])
    stats["wall"] = time.monotonic() - start
    stats["ok"] = code == 0 and "windows" in stats
    if not stats["ok"]:  # how far it got
        log = os.path.join(HERE, "solid", "couplet-Solid-iterations.log")
        stats["reached"] = len(cc.read_columns(log, "TimeWindow")) if os.path.isfile(log) else 0
    return stats


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--level", choices=sorted(LEVELS), default="coarse")
    ap.add_argument("--windows", type=int, default=1000, help="time windows from the start (default 1000)")
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated, of " + ", ".join(METHODS))
    ap.add_argument("--build", help="build directory (default <repo>/build)")
    args = ap.parse_args()
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    unknown = [m for m in methods if split_method(m)[0] not in METHODS]
    if unknown:
        ap.error(f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(METHODS)}")
    results = {m: run_method(m, args.level, args.windows, args.build) for m in methods}
    lines = [f"Turek-Hron FSI3 ({args.level}), windows 1-{args.windows} from the start, parallel-implicit, "
             "relative convergence 1e-3 on force and displacement",
             f"{'method':12s} {'windows':>8s} {'mean it.':>9s} {'max it.':>8s} {'not conv.':>10s} {'wall s':>9s}"]
    for m, s in results.items():
        if s["ok"]:
            lines.append(f"{m:12s} {s['windows']:8d} {s['mean']:9.2f} {s['max']:8.0f} {s['unconverged']:10d} "
                         f"{s['wall']:9.1f}")
        else:
            lines.append(f"{m:12s} failed after {s['reached']} windows (not converged within max-iterations, "
                         f"or diverged), {s['wall']:.1f} s")
    print("\n" + "\n".join(lines))
    with open(os.path.join(HERE, "acceleration-summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
