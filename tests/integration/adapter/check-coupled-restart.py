#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""check-coupled-restart.py BUILD_DIR: the perpendicular flap's --quick run (20 windows), once
through and once in two parts (`run --max-time 0.1`, then `run --restart`): couplet-fluid and
couplet-solid continue from their restart files and the library from t = 0.1
(Participant::setStartTime). With the coupling converged tightly (1e-7, initial data on), the
two runs agree at every window to round-off and solver tolerance (1e-6 of the largest tip
displacement); the watch-point and iteration logs continue, and run-parts.txt has both parts.
Then `run --flow-first 0.1`: the flow alone to t = 0.1 (couplet-fluid --end-time), coupled from
there (couplet-fluid --restart, couplet-solid --start-time 0.1): the logs start at t = 0.1 with
the flap at rest, the forces before it are the held flap's. The same with the flow alone as a part
of its own (`run --flow-first 0.1 --max-time 0.1`, then `run --restart`). Last, once through
and in two parts again, serial-implicit with the quadratic guess (<extrapolation-order
value="2"/>): the history then also holds the window ends the guess is extrapolated from.
It runs in the case folder (the runner writes there), with a coupling config of its own."""
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
FLAP = os.path.join(ROOT, "config-examples", "perpendicular-flap")
sys.path.insert(0, os.path.join(ROOT, "tools"))
import couplet_case as cc  # noqa: E402

CONFIG = "couplet-config.restart-test.part.xml"  # git-ignored, skipped by the `couplet check` tests
TIP = os.path.join(FLAP, "solid", "couplet-Solid-watchpoint-Flap-Tip.log")
ITERATIONS = os.path.join(FLAP, "solid", "couplet-Solid-iterations.log")


def fail(message):
    print(f"FAILED: {message}")
    sys.exit(1)


def rows(path):
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in list(f)[1:]]


def run(build, *args):
    case = cc.Case(os.path.join(FLAP, "run"), config=CONFIG, quick_max_time=0.2)
    case.participant("Fluid", "couplet-fluid", ["fluid.yml", "--adapter", "adapter.yml"], cwd="fluid",
                     alone_args=["fluid.yml"])
    case.participant("Solid", "couplet-solid", ["flap.inp", "--adapter", "adapter.yml"], cwd="solid")
    print(f"run --quick {' '.join(args)}", flush=True)
    code = case.main(["--quick", "--build", build, "--timeout", "240", *args])
    if code != 0:
        fail(f"run --quick {' '.join(args)} exited {code}")


def expect_in(log, texts):
    with open(os.path.join(FLAP, log)) as f:
        text = f.read()
    for t in texts:
        if t not in text:
            fail(f"{log} does not say '{t}'")


def check_restart_logs():
    expect_in("fluid/Fluid.log", ["restart from results/fluid.restart at t = 0.1"])
    expect_in("solid/Solid.log", ["restart from flap.restart at t = 0.1"])


def check_flow_first():
    expect_in("fluid/Fluid.log", ["10 steps to t = 0.1 ", "restart from results/fluid.restart at t = 0.1",
                                  "adapter: the coupling continues at t = 0.1 (restart)"])
    expect_in("solid/Solid.log", ["starting at t = 0.1 from the initial conditions",
                                  "adapter: the coupling starts at t = 0.1 (from the initial conditions, --start-time)"])
    tip, iterations = rows(TIP), rows(ITERATIONS)
    if [int(r[0]) for r in iterations] != list(range(11, 21)):
        fail(f"after the flow alone to t = 0.1 the coupling must run windows 11-20, not {[int(r[0]) for r in iterations]}")
    if abs(tip[0][0] - 0.1) > 1e-12 or len(tip) != 11 or any(abs(x) > 1e-15 for x in tip[0][3:5]):
        fail(f"the watch-point log must start at t = 0.1 with the flap at rest (11 rows), got {tip[:2]}")
    if not abs(tip[-1][3]) > 1e-4:
        fail("the flap did not move after its release at t = 0.1")
    with open(os.path.join(FLAP, "run-parts.txt")) as f:
        parts = [line for line in f if line.startswith("part ")]
    if len(parts) != 2 or "Fluid alone to t = 0.1 s" not in parts[0]:
        fail(f"run-parts.txt must list the flow alone and the coupled part: {parts}")
    print("flow first, then coupled from t = 0.1: PASS")


def main():
    build = os.path.abspath(sys.argv[1])
    with open(os.path.join(FLAP, "couplet-config.xml")) as f:
        text = f.read()
    text, n = re.subn(r'(<relative-convergence-measure [^>]*limit=)"[^"]*"', r'\1"1e-7"', text)
    text = re.sub(r'<max-iterations value="[^"]*"', '<max-iterations value="200"', text)
    text = re.sub(r'(<exchange [^>]*?)\s*/>', r'\1 initialize="true" />', text)
    if n != 2:
        fail(f"expected two convergence measures in the flap's couplet-config.xml, found {n}")
    with open(os.path.join(FLAP, CONFIG), "w") as f:
        f.write(text)
    try:
        run(build)
        whole = rows(TIP)
        whole_iterations = rows(ITERATIONS)
        run(build, "--max-time", "0.1")
        run(build, "--restart")
        parts = rows(TIP)
        iterations = rows(ITERATIONS)
        check_restart_logs()
        expect_in("solid/Solid.log", ["adapter: the coupling history continues from flap.restart.coupling"])
        expect_in("fluid/Fluid.log", ["adapter: the coupling history continues from results/fluid.restart.coupling"])
        run(build, "--flow-first", "0.1")
        check_flow_first()
        released = rows(TIP)
        run(build, "--flow-first", "0.1", "--max-time", "0.1")  # the flow alone as a part of its own
        with open(os.path.join(FLAP, "run-parts.txt")) as f:
            if sum(line.startswith("part ") for line in f) != 1:
                fail("--flow-first 0.1 --max-time 0.1 must run the flow alone only (one part)")
        run(build, "--restart")
        check_flow_first()
        if rows(TIP) != released:
            fail("the flow alone as a part, then --restart, must give the run of --flow-first 0.1")
    finally:
        os.remove(os.path.join(FLAP, CONFIG))
    if len(whole) != 21 or len(parts) != 21:
        fail(f"expected t = 0 and 20 windows in both watch-point logs, got {len(whole)} and {len(parts)} rows")
    scale = max(abs(r[3]) for r in whole)
    worst = max(abs(a[3] - b[3]) for a, b in zip(whole, parts)) / scale
    print(f"largest difference of the tip x-displacement, restarted vs. through: {worst:.2e} of {scale:.4g} m")
    if any(abs(a[0] - b[0]) > 1e-12 for a, b in zip(whole, parts)):
        fail("the restarted run's watch-point times differ from the run through")
    if worst > 1e-6:
        fail("the restarted run does not continue the run through")
    if [int(r[0]) for r in iterations] != list(range(1, 21)):
        fail("the iterations log must list windows 1-20 once each across the restart")
    # With the coupling history (extrapolation, quasi-Newton columns) carried over, the
    # windows after the restart iterate as in the run through.
    through, restarted = [int(r[2]) for r in whole_iterations], [int(r[2]) for r in iterations]
    print(f"iterations per window, through: {through}\n                    in two parts: {restarted}")
    if restarted != through:
        fail("the restarted run must iterate as the run through (the coupling history continues)")
    with open(os.path.join(FLAP, "run-parts.txt")) as f:
        if len([line for line in f if line.startswith("part ")]) != 2:
            fail("run-parts.txt must list the two parts")
    print("coupled restart: PASS")
    check_serial_with_guess(build, text)


def check_serial_with_guess(build, text):
    """Through and in two parts with serial-implicit, the displacement accelerated and the
    quadratic guess: the same iterations in every window and the same tip to 1e-6."""
    serial = text.replace("coupling-scheme:parallel-implicit", "coupling-scheme:serial-implicit")
    serial = serial.replace('      <data name="Force" mesh="Solid-Mesh" />\n', "")
    serial = serial.replace('<max-iterations value="200" />', '<max-iterations value="200" />\n    '
                            '<extrapolation-order value="2" />')
    if "serial-implicit" not in serial or "extrapolation-order" not in serial or serial.count("<data name") != 1:
        fail("could not make the serial-implicit variant of the flap's config")
    with open(os.path.join(FLAP, CONFIG), "w") as f:
        f.write(serial)
    try:
        run(build)
        whole, whole_iterations = rows(TIP), rows(ITERATIONS)
        run(build, "--max-time", "0.1")
        run(build, "--restart")
        parts, iterations = rows(TIP), rows(ITERATIONS)
        expect_in("fluid/Fluid.log", ["adapter: the coupling history continues from results/fluid.restart.coupling"])
    finally:
        os.remove(os.path.join(FLAP, CONFIG))
    through, restarted = [int(r[2]) for r in whole_iterations], [int(r[2]) for r in iterations]
    scale = max(abs(r[3]) for r in whole)
    worst = max(abs(a[3] - b[3]) for a, b in zip(whole, parts)) / scale
    print(f"serial-implicit, quadratic guess: iterations through {through}\n"
          f"                                  in two parts {restarted}; tip difference {worst:.2e}")
    if len(whole) != 21 or len(parts) != 21 or worst > 1e-6 or restarted != through:
        fail("serial-implicit with the quadratic guess: the restarted run must iterate as the run through")
    print("serial-implicit restart with the guess's history: PASS")


if __name__ == "__main__":
    main()
