# SPDX-License-Identifier: LGPL-3.0-or-later
"""Post-processing of the case runner (tools/couplet_case.py), standard library only.

- Run: what a case's report gets (files, compare(), plot(), the signal helpers);
- read_columns(path, *names): columns of a whitespace- or comma-separated table with a header;
- extrema, first_max, period, frequency, mean_amplitude: signal analysis of sampled data;
- plot(png, xlabel, ylabel, series): a PNG through the gnuplot command;
- read_coupling_config(path), write_quick_config(path, out, max_time): the coupling XML.

All of them raise ValueError (or OSError for files) with a message saying what is wrong.
"""
import math
import os
import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import xml.parsers.expat

__all__ = ["Run", "read_columns", "extrema", "first_max", "period", "frequency", "mean_amplitude",
           "plot", "gnuplot_available", "read_coupling_config", "write_quick_config"]


# --------------------------------------------------------------------------------- tables
def _split(line, comma):
    return [f.strip() for f in line.split(",")] if comma else line.split()


def _number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_columns(path, *names):
    """Columns `names` of the table in `path` as lists of floats.

    The table is whitespace separated (the coupling logs) or comma separated (CSV); leading
    lines starting with '#' are comments. The header is the first other line; if that line
    is all numbers, the header is the last comment line (CSVs written as "# t, ux") and all
    non-comment lines are data. A name may also be a 0-based column index. With one name the
    column itself is returned, with several a tuple of columns. A trailing line without a
    newline is ignored (a log being written).
    """
    if not names:
        raise ValueError(f"read_columns({path!r}): name at least one column")
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    lines = text.split("\n")
    if lines and lines[-1] != "":
        lines = lines[:-1]  # incomplete last line of a file being written
    header, comment, rows, start = None, None, [], 0
    for start, line in enumerate(lines):
        s = line.strip()
        if s.startswith("#"):
            comment = s.lstrip("#").strip()
        elif s:
            break
    else:
        raise ValueError(f"{path}: no header line (the file is empty or all comments)")
    first = lines[start].strip()
    comma = "," in first
    fields = _split(first, comma)
    if all(_number(x) for x in fields):
        header = _split(comment, comma) if comment else []
        data_from = start
    else:
        header, data_from = fields, start + 1
    index = []
    for n in names:
        if isinstance(n, int):
            index.append(n)
        elif n in header:
            index.append(header.index(n))
        else:
            raise ValueError(f"{path}: no column '{n}'; the columns are: {' '.join(header) or '(no header)'}")
    for number, line in enumerate(lines[data_from:], data_from + 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        values = _split(s, comma)
        try:
            rows.append([float(values[i]) for i in index])
        except (ValueError, IndexError):
            raise ValueError(f"{path}:{number}: cannot read columns {list(names)} from: {s[:120]}") from None
    columns = [list(c) for c in zip(*rows)] if rows else [[] for _ in names]
    return columns[0] if len(names) == 1 else tuple(columns)


# -------------------------------------------------------------------------------- signals
def _check(t, y):
    if len(t) != len(y):
        raise ValueError(f"t and y differ in length ({len(t)} and {len(y)})")


def _vertex(t0, t1, t2, y0, y1, y2):
    """Vertex of the parabola through three points (spacing need not be uniform)."""
    a, b = t0 - t1, t2 - t1
    d0, d2 = y0 - y1, y2 - y1
    det = a * b * (b - a)
    c2 = (d2 * a - d0 * b) / det if det else 0.0
    if c2 == 0.0:
        return t1, y1
    c1 = (d0 * b * b - d2 * a * a) / det
    s = min(max(-c1 / (2.0 * c2), a), b)
    return t1 + s, y1 + c1 * s + c2 * s * s


def extrema(t, y, t_from=None):
    """Local maxima and minima of y(t) as two lists of (t, y), refined by a parabola
    through each extreme sample and its neighbours. Samples before t_from are ignored;
    the first and last sample are never extrema; a plateau counts once (its first sample)."""
    _check(t, y)
    maxima, minima = [], []
    i0 = 0 if t_from is None else next((i for i, ti in enumerate(t) if ti >= t_from), len(t))
    for i in range(i0 + 1, len(y) - 1):
        if y[i] > y[i - 1] and y[i] >= y[i + 1]:
            maxima.append(_vertex(t[i - 1], t[i], t[i + 1], y[i - 1], y[i], y[i + 1]))
        elif y[i] < y[i - 1] and y[i] <= y[i + 1]:
            minima.append(_vertex(t[i - 1], t[i], t[i + 1], y[i - 1], y[i], y[i + 1]))
    return maxima, minima


def first_max(t, y, t_from=None):
    """The first local maximum (t, y) of y(t), refined as in extrema()."""
    maxima, _ = extrema(t, y, t_from)
    if not maxima:
        raise ValueError(f"first_max: y has no local maximum ({len(y)} samples)")
    return maxima[0]


def _up_crossings(t, y, t_from=None):
    """Times where y - mean(y) crosses zero upwards, interpolated linearly."""
    pairs = [(a, b) for a, b in zip(t, y) if t_from is None or a >= t_from]
    if len(pairs) < 2:
        return []
    mean = sum(b for _, b in pairs) / len(pairs)
    out = []
    for (ta, ya), (tb, yb) in zip(pairs, pairs[1:]):
        ya, yb = ya - mean, yb - mean
        if ya < 0.0 <= yb:
            out.append(ta + (tb - ta) * (-ya) / (yb - ya))
    return out


def period(t, y, last_n=2, t_from=None, method="maxima"):
    """Mean period of the last `last_n` oscillations of y(t): from successive maxima
    (method="maxima") or upward zero crossings of y - mean(y) (method="crossings")."""
    if method == "maxima":
        times = [tm for tm, _ in extrema(t, y, t_from)[0]]
    elif method == "crossings":
        times = _up_crossings(t, y, t_from)
    else:
        raise ValueError(f"period: method must be 'maxima' or 'crossings', not {method!r}")
    if last_n < 1 or len(times) < last_n + 1:
        raise ValueError(f"period: {len(times)} {method} found, need last_n + 1 = {last_n + 1}; "
                         "run longer or lower last_n")
    return (times[-1] - times[-1 - last_n]) / last_n


def frequency(t, y, last_n=2, t_from=None, method="maxima"):
    """1 / period(t, y, ...)."""
    return 1.0 / period(t, y, last_n, t_from, method)


def mean_amplitude(t, y, t_from=None):
    """(mean, amplitude) as the Turek-Hron benchmark reports them: mean = (max + min) / 2 and
    amplitude = (max - min) / 2 of the last period, i.e. the last local maximum and minimum
    (refined) of y(t) for t >= t_from."""
    maxima, minima = extrema(t, y, t_from)
    if not maxima or not minima:
        raise ValueError(f"mean_amplitude: found {len(maxima)} maxima and {len(minima)} minima "
                         f"after t = {t_from}; need one of each")
    hi, lo = maxima[-1][1], minima[-1][1]
    return 0.5 * (hi + lo), 0.5 * (hi - lo)


# ------------------------------------------------------------------------------- plotting
_terminal = None


def last_period(t, y, period, t_end=None):
    """Mean and amplitude as the Turek-Hron benchmark states them, (max + min) / 2 and
    (max - min) / 2, over the last `period` before t_end (default: the end of the series),
    and the frequency from the up-crossings of that mean over the last 4 periods, each
    counted once per period (force histories carry small high-frequency wiggles that local
    extrema would pick). Returns (mean, amplitude, frequency)."""
    _check(t, y)
    end = t[-1] if t_end is None else t_end
    window = [v for s, v in zip(t, y) if end - period <= s <= end]
    if len(window) < 3:
        raise ValueError(f"last_period: fewer than 3 samples in the last period ({period:g}) before t = {end:g}")
    hi, lo = max(window), min(window)
    mean = 0.5 * (hi + lo)
    crossings = []
    for (t0, y0), (t1, y1) in zip(zip(t, y), zip(t[1:], y[1:])):
        if end - 4 * period <= t0 and t1 <= end and y0 < mean <= y1:
            tc = t0 + (mean - y0) / (y1 - y0) * (t1 - t0)
            if not crossings or tc - crossings[-1] > 0.5 * period:
                crossings.append(tc)
    f = (len(crossings) - 1) / (crossings[-1] - crossings[0]) if len(crossings) > 1 else float("nan")
    return mean, 0.5 * (hi - lo), f


def gnuplot_available():
    """True if the gnuplot command is on PATH."""
    return shutil.which("gnuplot") is not None


def _png_terminal():
    """pngcairo if this gnuplot has it (Debian's gnuplot-nox does), else the libgd png."""
    global _terminal
    if _terminal is None:
        r = subprocess.run(["gnuplot", "-e", "set terminal pngcairo"], capture_output=True, text=True)
        _terminal = "pngcairo" if r.returncode == 0 and not r.stderr.strip() else "png"
    return _terminal


def _quote(text):
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def plot(png, xlabel, ylabel, series, title=None, logy=False, size=(900, 600)):
    """Writes `png` with gnuplot: one curve per entry (label, xs, ys) or (label, xs, ys,
    style) of `series`, style one of "lines" (default), "points" (reference values as
    markers), "linespoints". Returns False (after a one-line note) if gnuplot is absent."""
    if not gnuplot_available():
        print(f"plot: gnuplot not found, {os.path.basename(png)} skipped (apt-get install gnuplot-nox)")
        return False
    with tempfile.TemporaryDirectory(prefix="couplet-plot-") as tmp:
        plots = []
        for k, s in enumerate(series):
            label, xs, ys = s[:3]
            style = s[3] if len(s) > 3 else "lines"
            if style not in ("lines", "points", "linespoints"):
                raise ValueError(f"plot: style of '{label}' must be lines, points or linespoints")
            _check(xs, ys)
            data = os.path.join(tmp, f"series{k}.dat")
            with open(data, "w") as f:
                f.writelines(f"{x!r} {v!r}\n" for x, v in zip(xs, ys))
            extra = " pointtype 7 pointsize 1.2" if style == "points" else " linewidth 2"
            plots.append(f"{_quote(data)} using 1:2 with {style}{extra} title {_quote(label)}")
        script = [f"set terminal {_png_terminal()} size {size[0]},{size[1]}",
                  "set termoption noenhanced", f"set output {_quote(os.path.abspath(png))}",
                  f"set xlabel {_quote(xlabel)}", f"set ylabel {_quote(ylabel)}", "set grid",
                  "set key below"]
        if title:
            script.append(f"set title {_quote(title)}")
        if logy:
            script.append("set logscale y")
        script.append("plot " + ", ".join(plots) if plots else "plot 0 notitle")
        r = subprocess.run(["gnuplot"], input="\n".join(script) + "\n", capture_output=True, text=True)
    if r.returncode != 0:
        raise ValueError(f"plot: gnuplot failed for {png}: {r.stderr.strip()}")
    return True


# ------------------------------------------------------------------------ coupling config
def _parse_xml(path):
    """ElementTree of the coupling config: expat without namespace processing, since the
    preCICE dialect uses undeclared prefixes (data:vector, coupling-scheme:...)."""
    builder = ET.TreeBuilder()
    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = builder.start
    parser.EndElementHandler = builder.end
    with open(path, "rb") as f:
        try:
            parser.ParseFile(f)
        except xml.parsers.expat.ExpatError as e:
            raise ValueError(f"{path}: not well-formed XML: {e}") from None
    return builder.close()


def _value(element, tag):
    child = element.find(tag)
    if child is None or child.get("value") is None:
        return None
    return float(child.get("value"))


def read_coupling_config(path):
    """What the runner needs from the coupling config, as a dict: scheme (e.g.
    "serial-implicit"), implicit, first, second, max_time, max_windows, window_size (None if
    absent, e.g. method="first-participant"), windows (total, or None) and
    exchange_directories (of every m2n:sockets, default ".")."""
    root = _parse_xml(path)
    schemes = [e for e in root if e.tag.startswith("coupling-scheme:")]
    if len(schemes) != 1:
        raise ValueError(f"{path}: expected one coupling-scheme:..., found {len(schemes)}")
    s = schemes[0]
    p = s.find("participants")
    info = {"scheme": s.tag.split(":", 1)[1], "first": p.get("first") if p is not None else None,
            "second": p.get("second") if p is not None else None,
            "max_time": _value(s, "max-time"), "window_size": _value(s, "time-window-size")}
    info["implicit"] = info["scheme"].endswith("implicit")
    mw = _value(s, "max-time-windows")
    info["max_windows"] = int(mw) if mw is not None else None
    windows = info["max_windows"]
    if info["max_time"] is not None and info["window_size"]:
        by_time = int(math.ceil(info["max_time"] / info["window_size"] - 1e-9))
        windows = by_time if windows is None else min(windows, by_time)
    info["windows"] = windows
    info["exchange_directories"] = [m.get("exchange-directory", ".") for m in root
                                    if m.tag.startswith("m2n:")]
    return info


_MAX_TIME = re.compile(r"(<max-time\s(?:[^>]*?\s)?value\s*=\s*)([\"'])(.*?)\2", re.S)
_COMMENT = re.compile(r"<!--.*?-->", re.S)


def write_quick_config(path, out, max_time):
    """Writes a copy of the coupling config `path` to `out` with the value of <max-time>
    replaced by `max_time`; every other byte is kept. Returns the old value (a string)."""
    with open(path, "rb") as f:
        text = f.read().decode("utf-8")
    comments = [m.span() for m in _COMMENT.finditer(text)]
    hits = [m for m in _MAX_TIME.finditer(text)
            if not any(a <= m.start() < b for a, b in comments)]
    if len(hits) != 1:
        raise ValueError(f"{path}: expected one <max-time value=...> outside comments, found {len(hits)}")
    m = hits[0]
    new = text[:m.start(3)] + repr(float(max_time)) + text[m.end(3):]
    with open(out, "wb") as f:
        f.write(new.encode("utf-8"))
    return m.group(3)


# ------------------------------------------------------------------- what the report gets
class Run:
    """What the report gets: the finished run's files, comparisons and plots.

    Attributes: quick (bool), dir (the case folder), config (the coupling config used),
    info (read_coupling_config of it), wall_time (s). Paths are relative to the case folder.
    The signal helpers extrema, first_max, period, frequency, mean_amplitude are methods too.
    """
    extrema, first_max, period = staticmethod(extrema), staticmethod(first_max), staticmethod(period)
    frequency, mean_amplitude = staticmethod(frequency), staticmethod(mean_amplitude)
    last_period = staticmethod(last_period)

    def __init__(self, case, quick, config, info, wall_time):
        self.case, self.quick, self.dir = case, quick, case.dir
        self.config, self.info, self.wall_time = config, info, wall_time
        self.rows, self.skipped, self.notes = [], 0, []

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def column(self, path, *names):
        """Columns of a table file (see couplet_post.read_columns): one list of floats per name."""
        return read_columns(self.path(path), *names)

    def log(self, participant):
        """The console output (<cwd>/<Name>.log) of a participant, as text."""
        with open(self.case._get(participant).log, encoding="utf-8", errors="replace") as f:
            return f.read()

    def note(self, text):
        """Prints text and puts it into run-summary.txt."""
        print(text)
        self.notes.append(text)

    def compare(self, name, value, reference, unit="", tolerance=0.01, relative=True, when="always"):
        """A row of the comparison table. The error is (value - reference) / |reference| with
        relative=True, else value - reference (in unit); it passes if |error| <= tolerance.
        when: "always", "full" (skipped with --quick) or "quick" (only with --quick)."""
        if when not in ("always", "full", "quick"):
            raise ValueError(f"compare({name!r}): when must be always, full or quick, not {when!r}")
        if when == ("quick" if not self.quick else "full"):
            self.skipped += 1
            return None
        if relative and reference == 0:
            raise ValueError(f"compare({name!r}): reference 0 needs relative=False")
        try:
            error = (value - reference) / abs(reference) if relative else value - reference
            ok = abs(error) <= tolerance
        except TypeError:
            error, ok = None, False
        row = dict(name=name, value=value, reference=reference, unit=unit, tolerance=tolerance,
                   relative=relative, error=error, ok=bool(ok))
        self.rows.append(row)
        return row

    def plot(self, png, xlabel, ylabel, series, **options):
        """A PNG in the case folder from series of (label, xs, ys[, "lines"|"points"|"linespoints"]);
        options: title, logy, size. See couplet_post.plot."""
        return plot(self.path(png), xlabel, ylabel, series, **options)

    def plot_coupling_logs(self, participant=None):
        """couplet-<P>-convergence.png of the second participant (or the one named) with
        tools/plot-coupling-logs.sh: residuals per iteration and iterations per window."""
        p = self.case._get(participant or self.info["second"])
        if shutil.which("gnuplot") is None:
            print("plot: gnuplot not found, coupling-log plot skipped (apt-get install gnuplot-nox)")
            return False
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot-coupling-logs.sh")
        return subprocess.run([script, p.cwd, p.name]).returncode == 0

    def table(self):
        """The comparison table as lines of text."""
        def number(v, unit=""):
            return (f"{v:.6g}" if isinstance(v, (int, float)) else str(v)) + (f" {unit}" if unit else "")
        body = [("quantity", "couplet", "reference", "error", "tolerance", "result")]
        for r in self.rows:
            if r["relative"]:
                err = "-" if r["error"] is None else f"{100 * r['error']:+.3g} %"
                tol = f"{100 * r['tolerance']:.3g} %"
            else:
                err = "-" if r["error"] is None else number(r["error"], r["unit"])
                tol = number(r["tolerance"], r["unit"])
            body.append((r["name"], number(r["value"], r["unit"]), number(r["reference"], r["unit"]),
                         err, tol, "PASS" if r["ok"] else "FAIL"))
        widths = [max(len(row[i]) for row in body) for i in range(6)]
        return ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths)))
                for row in body]
