#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks couplet-solid's Turek-Hron flap results (config-examples/turek-hron-csm).

  check-csm.py static JOB.TIP.csv UX UY TOL
      the last output time of the set's first node: u_x, u_y within the relative TOL of
      the reference values (m)
  check-csm.py trace JOB.TIP.csv TRACE.csv TOL
      u_x(A), u_y(A) at every time of TRACE.csv (time,ux,uy): the largest difference
      within TOL of max |u_y| of the trace; mean, amplitude and frequency over the last
      full period of both printed side by side
  check-csm.py periodic JOB.TIP.csv MEAN_X AMP_X FREQ_X MEAN_Y AMP_Y FREQ_Y TOL
      mean, amplitude and frequency of u_x(A), u_y(A) over the last full period within the
      relative TOL of the given values (m, Hz): the full CSM3 validation
  check-csm.py frequencies JOB.frequencies.csv REF.csv TOL
      every mode of REF.csv (mode,frequency_hz) within the relative TOL
"""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "config-examples", "turek-hron-csm"))
import ccx_dat  # noqa: E402  (the case's parser: couplet CSV, last-period statistics)


def first_node_trace(path):
    """{time: (ux, uy)} of the first node listed in a couplet-solid JOB.<NSET>.csv."""
    rows = list(csv.DictReader(open(path)))
    if not rows:
        sys.exit(f"FAIL: {path} has no rows")
    node = rows[0]["node"]
    return {float(r["time"]): (float(r["ux"]), float(r["uy"])) for r in rows if r["node"] == node}


def static(path, ux, uy, tol):
    trace = first_node_trace(path)
    last = trace[max(trace)]
    ok = True
    for name, got, want in (("u_x", last[0], ux), ("u_y", last[1], uy)):
        err = (got - want) / want
        print(f"{name}(A) = {got * 1e3:.5f} mm, reference {want * 1e3:.5f} mm, {err * 100:+.3f} %")
        ok = ok and abs(err) <= tol
    return ok


def trace(path, reference, tol):
    ours = first_node_trace(path)
    ref = [(float(r["time"]), float(r["ux"]), float(r["uy"])) for r in csv.DictReader(open(reference))]
    missing = [t for t, _, _ in ref if not any(abs(t - s) < 1e-9 for s in ours)]
    if missing:
        print(f"FAIL: no output at {len(missing)} trace times, e.g. t = {missing[0]}")
        return False
    times = sorted(ours)

    def at(t):
        return ours[min(times, key=lambda s: abs(s - t))]

    scale = max(abs(y) for _, _, y in ref)
    worst = max(max(abs(at(t)[0] - x), abs(at(t)[1] - y)) for t, x, y in ref)
    print(f"largest difference from the stored trace: {worst:.3e} m = {worst / scale * 100:.4f} % "
          f"of max |u_y| {scale:.4f} m (tolerance {tol * 100:g} %)")
    for c, name in ((1, "u_x"), (2, "u_y")):
        rt = [r[0] for r in ref]
        stats = [ccx_dat.last_period(rt, v) for v in ([at(t)[c - 1] for t in rt], [r[c] for r in ref])]
        if None in stats:
            print(f"{name}(A): the trace holds no full period")
            continue
        print(f"{name}(A), last full period: couplet " +
              ", trace ".join(f"{p['mean'] * 1e3:.3f} +- {p['amplitude'] * 1e3:.3f} mm "
                              f"[{p['frequency']:.4f} Hz]" for p in stats))
    return worst <= tol * scale


def periodic(path, want, tol):
    ours = first_node_trace(path)
    times = sorted(ours)
    ok = True
    for c, name in ((0, "u_x"), (1, "u_y")):
        p = ccx_dat.last_period(times, [ours[t][c] for t in times])
        if p is None:
            print(f"FAIL: {name}(A) holds no full period")
            return False
        got = (p["mean"], p["amplitude"], p["frequency"])
        ref = want[3 * c:3 * c + 3]
        errors = [(g - r) / r for g, r in zip(got, ref)]
        print(f"{name}(A): {got[0] * 1e3:.3f} +- {got[1] * 1e3:.3f} mm [{got[2]:.4f} Hz], reference "
              f"{ref[0] * 1e3:.3f} +- {ref[1] * 1e3:.3f} mm [{ref[2]:.4f} Hz]: "
              + ", ".join(f"{e * 100:+.2f} %" for e in errors))
        ok = ok and all(abs(e) <= tol for e in errors)
    return ok


def frequencies(path, reference, tol):
    ours = {int(r["mode"]): float(r["frequency_hz"]) for r in csv.DictReader(open(path))}
    ok = True
    for r in csv.DictReader(open(reference)):
        mode, want = int(r["mode"]), float(r["frequency_hz"])
        if mode not in ours:
            print(f"FAIL: mode {mode} missing from {path}")
            return False
        err = (ours[mode] - want) / want
        print(f"mode {mode}: {ours[mode]:.5f} Hz, reference {want:.5f} Hz, {err * 100:+.4f} %")
        ok = ok and abs(err) <= tol
    return ok


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    mode = argv[1]
    if mode == "static" and len(argv) == 6:
        ok = static(argv[2], float(argv[3]), float(argv[4]), float(argv[5]))
    elif mode == "trace" and len(argv) == 5:
        ok = trace(argv[2], argv[3], float(argv[4]))
    elif mode == "periodic" and len(argv) == 10:
        ok = periodic(argv[2], [float(a) for a in argv[3:9]], float(argv[9]))
    elif mode == "frequencies" and len(argv) == 5:
        ok = frequencies(argv[2], argv[3], float(argv[4]))
    else:
        sys.exit(__doc__)
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
