# SPDX-License-Identifier: LGPL-3.0-or-later
"""Turek-Hron FSI3 as a coupled case, shared by ./run (coarse), ./run-medium and ./run-fine.

The report takes u_x(A), u_y(A) from the structure's watch point A (couplet-Solid-watchpoint-A.log)
and drag and lift on cylinder + flap from the fluid's forces-obstacle.csv (N per unit depth), and
states each as Turek-Hron do: mean +- amplitude [frequency] over the last period, against the
Featflow values (Turek, Hron, Razzaq et al., dt 0.00025; ../../../shared/reference/turek-hron.md).
With --quick the run's last values are compared with a stored trace of the same windows instead.
"""
import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import couplet_case as cc

# Featflow FSI3 (mean, amplitude, frequency in Hz); displacements in m.
FEATFLOW = {
    "u_x(A)": (-2.88e-3, 2.72e-3, 10.93),
    "u_y(A)": (1.47e-3, 34.99e-3, 5.46),
    "drag": (460.5, 27.74, 10.93),
    "lift": (2.50, 153.91, 5.46),
}


def make_case(run_file, fluid_case, solid_deck, results, tolerances, quick_trace, config="couplet-config.xml",
              stored=None):
    """tolerances: {(quantity, 'mean'|'amplitude'|'frequency'): relative tolerance} against
    Featflow (the accuracy goals); stored: instead, a CSV of this case's own last-period
    statistics (quantity,what,value,tolerance) that the run must reproduce, for a case too
    coarse for the goals (its errors against Featflow are printed, not judged);
    quick_trace: the stored trace of the --quick run (None: no --quick version)."""
    case = cc.Case(run_file, config=config, quick_max_time=0.1 if quick_trace else None)
    # --config: the case's coupling configuration (or its --quick copy) instead of adapter.yml's.
    # alone_args: `./run --flow-first T` computes the flow with the flap held up to T first.
    case.participant("Fluid", "couplet-fluid", [fluid_case, "--adapter", "adapter.yml", "--config", cc.CONFIG],
                     cwd="fluid", alone_args=[fluid_case])
    case.participant("Solid", "couplet-solid", [solid_deck, "--adapter", "adapter.yml", "--config", cc.CONFIG],
                     cwd="solid")

    def report(run):
        t, ux, uy = run.column("solid/couplet-Solid-watchpoint-A.log", "Time", "Displacement0", "Displacement1")
        tf, drag, lift = run.column(f"fluid/{results}/forces-obstacle.csv", "time", "fx", "fy")
        series = {"u_x(A)": (t, ux), "u_y(A)": (t, uy), "drag": (tf, drag), "lift": (tf, lift)}
        if run.quick:
            quick_report(run, series, quick_trace)
        else:
            full_report(run, series, tolerances, stored)
        plots(run, series)
        run.plot_coupling_logs("Solid")

    case.report = report
    return case


def read_stored(run, path):
    """{(quantity, what): (value, tolerance)} from a CSV quantity,what,value,tolerance."""
    with open(run.path(path)) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {(r["quantity"], r["what"]): (float(r["value"]), float(r["tolerance"])) for r in rows}


def full_report(run, series, tolerances, stored):
    lines = ["Turek-Hron FSI3, last period (mean +- amplitude [frequency]):"]
    own = read_stored(run, stored) if stored else {}
    t, uy = series["u_y(A)"]
    period = run.period(t, uy, last_n=2, method="crossings")
    for name, (t, y) in series.items():
        # Mean and amplitude over the whole last period of the swing, for all four: u_x and drag
        # oscillate twice per period, but the swing is not quite symmetric (u_y's mean is not 0),
        # so their two cycles differ and one of them alone would decide by which comes last
        # (README, "Fine"). Their frequency is that of their own cycles (half the period).
        mean, amplitude, _ = run.last_period(t, y, period)
        _, _, f = run.last_period(t, y, period if name in ("u_y(A)", "lift") else 0.5 * period)
        scale, unit = (1e3, "mm") if name.startswith("u_") else (1.0, "N/m")
        ref = FEATFLOW[name]
        lines.append(f"  {name:7s} {scale * mean:9.4g} +- {scale * amplitude:8.4g} [{f:6.4g} Hz]   Featflow "
                     f"{scale * ref[0]:9.4g} +- {scale * ref[1]:8.4g} [{ref[2]:6.4g} Hz] ({unit})")
        errors = []
        for what, value, reference in (("mean", mean, ref[0]), ("amplitude", amplitude, ref[1]),
                                       ("frequency", f, ref[2])):
            k = 1.0 if what == "frequency" else scale
            u = "Hz" if what == "frequency" else unit
            errors.append(f"{what} {100 * (value - reference) / abs(reference):+.1f} %")
            if (name, what) in tolerances:
                run.compare(f"{name} {what}", k * value, k * reference, unit=u, tolerance=tolerances[(name, what)])
            if (name, what) in own:
                mine, tolerance = own[(name, what)]
                run.compare(f"{name} {what} (stored run)", k * value, k * mine, unit=u, tolerance=tolerance)
        lines.append(f"          against Featflow: {', '.join(errors)}")
    run.note("\n".join(lines))


def quick_report(run, series, trace_file):
    """The last value of each series against the stored trace of the same --quick run."""
    with open(run.path(trace_file)) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    stored = {k: float(rows[-1][k]) for k in rows[-1]}
    # The start: drag grows with the inflow and bends the flap downstream (u_x); lift and u_y
    # are at the level of the solver and coupling tolerances (u_y(A) about 1e-7 m, which
    # the first iterations' path changes by half), so they get absolute bands.
    for name, column, tolerance, relative, unit in (("u_x(A)", "ux", 0.05, True, "m"), ("u_y(A)", "uy", 2e-6, False, "m"),
                                                    ("drag", "drag", 0.05, True, "N/m"),
                                                    ("lift", "lift", 1.0, False, "N/m")):
        t, y = series[name]
        if abs(t[-1] - stored["time"]) > 1e-9:
            raise ValueError(f"the run ended at t = {t[-1]}, the stored trace {trace_file} at {stored['time']}")
        run.compare(f"{name} at t = {t[-1]:g}", y[-1], stored[column], unit=unit, tolerance=tolerance,
                    relative=relative)


def plots(run, series):
    for name, png, scale, unit in (("u_y(A)", "fsi3-uy.png", 1e3, "mm"), ("u_x(A)", "fsi3-ux.png", 1e3, "mm"),
                                   ("drag", "fsi3-drag.png", 1.0, "N/m"), ("lift", "fsi3-lift.png", 1.0, "N/m")):
        t, y = series[name]
        mean, amplitude, _ = FEATFLOW[name]
        ends = [t[0], t[-1]]
        run.plot(png, "t (s)", f"{name} ({unit})",
                 [("couplet", t, [scale * v for v in y]),
                  ("Featflow max", ends, [scale * (mean + amplitude)] * 2),
                  ("Featflow min", ends, [scale * (mean - amplitude)] * 2)],
                 title=f"Turek-Hron FSI3: {name}")


# The goals of the issue for the accurate levels, as relative tolerances against Featflow.
GOALS = {("u_y(A)", "amplitude"): 0.02, ("u_y(A)", "frequency"): 0.01, ("u_x(A)", "frequency"): 0.01,
         ("drag", "mean"): 0.01, ("drag", "amplitude"): 0.10, ("lift", "amplitude"): 0.10}


def run_level(run_file, level):
    """./run-medium, ./run-fine: the case on a CFD mesh level of ../turek-hron-cfd (made with gmsh
    into runs/ when missing), with fluid/fluid-LEVEL.yml, solid/flap-LEVEL.inp and
    couplet-config-LEVEL.xml, judged against Featflow with GOALS. Returns the exit code."""
    here = os.path.dirname(os.path.abspath(run_file))
    mesh = os.path.join(here, "runs", f"turek-hron-cfd-{level}.msh")
    if not os.path.isfile(mesh):
        print(f"{os.path.basename(run_file)}: meshing {mesh} (gmsh)", flush=True)
        subprocess.run([sys.executable, os.path.join(here, "..", "turek-hron-cfd", "make-mesh.py"), "--level", level,
                        "--output", mesh], check=True)
    case = make_case(run_file, f"fluid-{level}.yml", f"flap-{level}.inp", f"results-{level}", GOALS, None,
                     config=f"couplet-config-{level}.xml")
    return case.main()
