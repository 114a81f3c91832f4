# SPDX-License-Identifier: LGPL-3.0-or-later
"""Reads CalculiX (ccx 2.x) .dat files and couplet-solid's CSV output; analyses traces.

Plain functions, Python 3 standard library only:

    import ccx_dat
    blocks = ccx_dat.read_blocks("csm1.dat")          # every printed block, in file order
    series = ccx_dat.node_series(blocks, "TIP")       # [(time, {node: (ux, uy, uz)}), ...]
    table = ccx_dat.eigenvalues("flap-modes.dat")     # [Eigenvalue(mode, eigenvalue, ..., hz), ...]
    series = ccx_dat.read_couplet_csv("csm1.TIP.csv")  # same shape as node_series
    stats = ccx_dat.last_period(times, values)        # mean, amplitude, frequency

What ccx writes to JOB.dat (*NODE PRINT, *EL PRINT, *FREQUENCY):

     displacements (vx,vy,vz) for set TIP and time  0.1000000E+01
                                                            <- blank line
           405 -7.198403E-03 -6.615216E-02  0.000000E+00     <- node, values
          1863 -7.198403E-03 -6.615216E-02  0.000000E+00

one block per output time (every increment unless FREQUENCY=N); "forces (fx,fy,fz)"
for RF, "stresses (elem, integ.pnt.,sxx,...)" for *EL PRINT (two leading integers). In a
*FREQUENCY step each mode's blocks follow a line "E I G E N V A L U E    N U M B E R  n"
and carry the step time (1.0), not the mode; the eigenvalue table is

     E I G E N V A L U E   O U T P U T
     MODE NO    EIGENVALUE                       FREQUENCY
                                         REAL PART            IMAGINARY PART
                               (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)
          1   0.1812542E+03   0.1346307E+02   0.2142714E+01   0.0000000E+00

Fortran may drop the E of three-digit exponents (1.234567-100); that is handled.
"""
import collections
import csv
import os
import re
import resource
import shutil
import subprocess
import time

Block = collections.namedtuple("Block", "variable components nset time mode rows")
Block.__doc__ = """One printed block: variable ("displacements"), components ("vx,vy,vz"),
nset (set name as printed, upper case), time (float), mode (eigenmode number or None),
rows (list of (id, values); id an int, values a tuple of floats; element blocks keep the
integration point as the first value)."""

Eigenvalue = collections.namedtuple("Eigenvalue", "mode eigenvalue omega frequency_hz imaginary")

_HEADER = re.compile(r"^\s*(?P<var>[A-Za-z][A-Za-z .]*?)\s*\((?P<comp>[^)]*)\)\s*for set\s+(?P<set>\S+)"
                     r"\s+and time\s+(?P<time>\S+)\s*$")
_MODE = re.compile(r"E I G E N V A L U E\s+N U M B E R\s+(\d+)")
_TABLE = re.compile(r"E I G E N V A L U E\s+O U T P U T")


def to_float(text):
    """A Fortran number as ccx prints it, including 1.234567-100 (E dropped)."""
    try:
        return float(text)
    except ValueError:
        fixed = re.sub(r"(?<=[0-9.])([+-]\d+)$", r"E\1", text)
        return float(fixed)


def _numeric_row(line):
    parts = line.split()
    if not parts:
        return None
    try:
        ident = int(parts[0])
        return ident, tuple(to_float(p) for p in parts[1:])
    except ValueError:
        return None


def read_blocks(path):
    """Every "<variable> (<components>) for set <SET> and time <t>" block of a .dat file."""
    blocks = []
    mode = None
    current = None
    with open(path, errors="replace") as f:
        for line in f:
            m = _MODE.search(line)
            if m:
                mode = int(m.group(1))
                current = None
                continue
            if _TABLE.search(line):
                mode = None
                current = None
                continue
            m = _HEADER.match(line)
            if m:
                current = Block(m.group("var").strip(), m.group("comp").strip(), m.group("set").upper(),
                                to_float(m.group("time")), mode, [])
                blocks.append(current)
                continue
            if current is None:
                continue
            row = _numeric_row(line)
            if row is not None:
                current.rows.append(row)
            elif line.strip() and current.rows:
                current = None  # any other text ends the block
    return blocks


def node_series(blocks, nset, variable="displacements"):
    """[(time, {node: values}), ...] in file order for one set and variable (e.g. "forces")."""
    nset = nset.upper()
    return [(b.time, dict(b.rows)) for b in blocks if b.nset == nset and b.variable == variable]


def mode_shapes(blocks, nset, variable="displacements"):
    """{mode: {node: values}} of a *FREQUENCY step."""
    nset = nset.upper()
    return {b.mode: dict(b.rows) for b in blocks if b.nset == nset and b.variable == variable and b.mode}


def eigenvalues(path):
    """The rows of every "E I G E N V A L U E   O U T P U T" table, in file order."""
    table = []
    inside = False
    with open(path, errors="replace") as f:
        for line in f:
            if _TABLE.search(line):
                inside, seen = True, False
                continue
            if not inside:
                continue
            parts = line.split()
            if len(parts) == 5 and parts[0].isdigit():
                values = [to_float(p) for p in parts[1:]]
                table.append(Eigenvalue(int(parts[0]), *values))
                seen = True
            elif seen and parts:
                inside = False  # the next table (participation factors) begins
    return table


def read_couplet_csv(path):
    """couplet-solid's JOB.<NSET>.csv (header time,node,ux,uy,uz; one row per node and
    output time) as [(time, {node: (ux, uy, uz)}), ...] in time order."""
    series = collections.OrderedDict()
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = [h.strip() for h in next(reader)]
        if header[:2] != ["time", "node"]:
            raise ValueError(f"{path}: header {','.join(header)}; expected time,node,ux,uy,uz")
        for row in reader:
            if not row:
                continue
            t = float(row[0])
            series.setdefault(t, {})[int(row[1])] = tuple(float(v) for v in row[2:])
    return list(series.items())


def read_couplet_frequencies(path):
    """couplet-solid's JOB.frequencies.csv (header mode,eigenvalue,frequency_hz)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return [Eigenvalue(int(r["mode"]), float(r["eigenvalue"]), float(r["eigenvalue"]) ** 0.5
                           if float(r["eigenvalue"]) > 0 else 0.0, float(r["frequency_hz"]), 0.0) for r in reader]


def component_trace(series, node, component):
    """(times, values) of one node's component (0 = x) from node_series/read_couplet_csv."""
    times, values = [], []
    for t, rows in series:
        if node in rows:
            times.append(t)
            values.append(rows[node][component])
    return times, values


def _peak(times, values, i):
    """Parabola through samples i-1, i, i+1: (time, value) of its extremum."""
    if i <= 0 or i >= len(values) - 1:
        return times[i], values[i]
    y0, y1, y2 = values[i - 1], values[i], values[i + 1]
    d = y0 - 2 * y1 + y2
    if d == 0:
        return times[i], y1
    s = 0.5 * (y0 - y2) / d  # offset in samples, |s| <= 1/2 at a sampled extremum
    h = 0.5 * (times[i + 1] - times[i - 1])
    return times[i] + s * h, y1 - 0.25 * (y0 - y2) * s


def crossings(times, values, level):
    """[(time, +1 upward / -1 downward)] where values cross level, linearly interpolated."""
    out = []
    for k in range(1, len(values)):
        a, b = values[k - 1] - level, values[k] - level
        if (a < 0 <= b) or (a >= 0 > b):
            t = times[k - 1] + (times[k] - times[k - 1]) * a / (a - b)
            out.append((t, 1 if b >= 0 else -1))
    return out


def last_period(times, values):
    """Mean, amplitude and frequency over the last full period of an oscillating trace.

    The period is the time between the last two crossings in the same direction of the
    trace's mid level (max+min)/2 (crossing times linearly interpolated, so a 1.1 Hz
    trace sampled every 0.005 s gives the period to about 1e-5 s rather than the 0.5 %
    of picking sampled maxima); mean = (max+min)/2 and amplitude = (max-min)/2 of that
    period, the extremes refined by a parabola through the three samples around each.
    Returns a dict with mean, amplitude, frequency, start, end; None if the trace holds
    no full period.
    """
    if len(values) < 3:
        return None
    level = 0.5 * (max(values) + min(values))
    cross = crossings(times, values, level)
    if len(cross) < 3:
        return None
    end, direction = cross[-1]
    start = cross[-3][0]  # crossings alternate in direction
    if cross[-3][1] != direction:
        return None
    inside = [k for k, t in enumerate(times) if start <= t <= end]
    kmax = max(inside, key=lambda k: values[k])
    kmin = min(inside, key=lambda k: values[k])
    vmax = _peak(times, values, kmax)[1]
    vmin = _peak(times, values, kmin)[1]
    return {"mean": 0.5 * (vmax + vmin), "amplitude": 0.5 * (vmax - vmin), "frequency": 1.0 / (end - start),
            "start": start, "end": end}


# --- running the two codes ---------------------------------------------------------------

ONE_CORE = {"OMP_NUM_THREADS": "1", "CCX_NPROC_EQUATION_SOLVER": "1"}


def run_one_core(command, work, log_name=None):
    """Runs command in work on one core (ccx's thread variables set to 1); returns
    (exit code, wall s, CPU s (user + system of the child), combined output). With
    log_name the output is also written to work/log_name."""
    env = dict(os.environ, **ONE_CORE)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        p = subprocess.run(command, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        code, text = p.returncode, p.stdout
    except OSError as e:
        code, text = 127, f"cannot run {command[0]}: {e}\n"
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if log_name:
        with open(os.path.join(work, log_name), "w") as f:
            f.write(text)
    return code, wall, cpu, text


def find_couplet(given):
    """couplet-solid: the given path, else $COUPLET_SOLID, else on PATH, else the build
    directory of this checkout (build/adapters/couplet-solid)."""
    for candidate in (given, os.environ.get("COUPLET_SOLID"), shutil.which("couplet-solid")):
        if candidate:
            return os.path.abspath(candidate) if os.path.exists(candidate) else candidate
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.path.join(repo, "build", "adapters", "couplet-solid")
