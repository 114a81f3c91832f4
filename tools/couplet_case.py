# SPDX-License-Identifier: LGPL-3.0-or-later
"""The generic runner of a coupled case: what every case folder's `./run` uses.

A case's run script declares the participants and a report, then calls main():

    import couplet_case as cc
    case = cc.Case(__file__, config="couplet-config.xml", quick_max_time=0.05)
    case.participant("Fluid", "couplet-fluid", ["fluid.yml", "--adapter", "adapter.yml"], cwd="fluid")
    case.participant("Solid", "couplet-solid", ["flap.inp", "--adapter", "adapter.yml"], cwd="solid")
    def report(run):
        t, ux = run.column("solid/couplet-Solid-watchpoint-Tip.log", "Time", "Displacement0")
        run.compare("first max u_x(tip)", run.first_max(t, ux)[1], reference=0.198, unit="m", tolerance=0.02)
    case.report = report
    sys.exit(case.main())

`./run [--quick] [--build DIR] [--verbose] [--keep] [--timeout S] [--max-time T] [--restart]
[--flow-first T]` finds the executables
under the build directory, removes the previous run's coupling logs and rendezvous files,
starts every participant in its own process group (console output to <cwd>/<Name>.log),
shows the progress per time window, stops all if one fails, then calls the report and
prints the comparison table and timings (also written to run-summary.txt). Standard library
only; plots need the gnuplot command. The helpers are in couplet_post.py.
"""
import argparse
import datetime
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

from couplet_post import (Run, extrema, first_max, frequency, last_period, mean_amplitude, period, plot,
                          read_columns, read_coupling_config, write_quick_config)

__all__ = ["Case", "Run", "CONFIG", "extrema", "first_max", "period", "frequency", "last_period",
           "mean_amplitude", "read_columns", "plot"]


class _Config(str):
    """Type of CONFIG; the repr is what a reader of the command line wants to see."""
    def __repr__(self):
        return "CONFIG"


#: In a participant's arguments: replaced by the coupling config (the quick copy with
#: --quick). A participant without it gets `--config FILE` appended with --quick.
CONFIG = _Config("<coupling config>")


class CaseError(Exception):
    """A mistake in the case or the build: printed as `run: message`, exit 1."""


def _same_time(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def _hms(seconds):
    return str(datetime.timedelta(seconds=int(round(seconds))))


class _Participant:
    def __init__(self, name, executable, args, cwd, quick_args, env, alone_args=None):
        self.name, self.executable, self.cwd, self.env = name, executable, cwd, env
        self.args, self.quick_args = list(args), None if quick_args is None else list(quick_args)
        self.alone_args = None if alone_args is None else list(alone_args)
        self.log = os.path.join(cwd, name + ".log")
        self.command, self.process, self.thread, self.ended = None, None, None, None
        self.append_log = False  # the log continues (the coupling after the flow alone)


class _Tail:
    """The complete lines appended to a file since the last call (the file may not exist yet)."""
    def __init__(self, path):
        self.path, self.offset, self.rest = path, 0, b""

    def lines(self):
        try:
            with open(self.path, "rb") as f:
                f.seek(self.offset)
                data = f.read()
                self.offset = f.tell()
        except OSError:
            return []
        *complete, self.rest = (self.rest + data).split(b"\n")
        return [c.decode("utf-8", "replace") for c in complete]


_WINDOW_DONE = re.compile(r"time window (\d+)(?: of (\d+))? done, t = ([-+0-9.eEinfa]+)")


class _Progress:
    """Windows done, read from the second participant's iterations and convergence logs
    (implicit schemes) or from the "time window N done" lines of its console log."""
    def __init__(self, info, participant, tty):
        self.info, self.tty, self.total = info, tty, info["windows"]
        self.done, self.t, self.iterations, self.residual = 0, None, None, None
        self.first_done_at = self.last_done_at = None
        self.last_print, self.printed_done, self.pending = time.monotonic(), -1, False
        self.columns = {}
        self.residuals = {}
        self.last_line = None
        if participant is None:
            self.sources = []
        elif info["scheme"] == "standalone":
            self.sources = [("last", _Tail(participant.log))]
        elif info["implicit"]:
            base = os.path.join(participant.cwd, f"couplet-{participant.name}-")
            self.sources = [("iterations", _Tail(base + "iterations.log")),
                            ("convergence", _Tail(base + "convergence.log"))]
        else:
            self.sources = [("console", _Tail(participant.log))]

    def poll(self, now):
        done = self.done
        for kind, tail in self.sources:
            for line in tail.lines():
                if kind == "last":
                    self.last_line = line.strip() or self.last_line
                    continue
                self._parse(kind, line.split())
                if kind == "console":
                    m = _WINDOW_DONE.search(line)
                    if m:
                        self.done, self.t = int(m.group(1)), float(m.group(3))
                        self.total = self.total or (int(m.group(2)) if m.group(2) else None)
        if self.done != done:
            if self.first_done_at is None:
                self.first_done_at, self.first_done = now, self.done
            self.last_done_at = now
            self.residual = self.residuals.get(self.done)
            self.residuals = {w: r for w, r in self.residuals.items() if w > self.done}

    def _parse(self, kind, fields):
        if kind == "console" or not fields:
            return
        if fields[0] == "TimeWindow":
            self.columns[kind] = fields
            return
        try:
            row = dict(zip(self.columns.get(kind, []), (float(f) for f in fields)))
        except ValueError:
            return
        if kind == "iterations" and "Iterations" in row:
            self.done, self.iterations = int(row["TimeWindow"]), int(row["Iterations"])
            if self.info["window_size"]:
                self.t = self.done * self.info["window_size"]
        elif kind == "convergence" and "TimeWindow" in row:
            measures = [v for k, v in row.items() if k not in ("TimeWindow", "Iteration")]
            self.residuals[int(row["TimeWindow"])] = max(measures, default=None)

    def line(self, elapsed):
        if self.info["scheme"] == "standalone":
            return f"elapsed {_hms(elapsed)}" + (f"  {self.last_line}" if self.last_line else "")
        if self.done == 0:
            return f"waiting for the first time window  elapsed {_hms(elapsed)}"
        parts = [f"window {self.done}" + (f"/{self.total}" if self.total else "")]
        if self.t is not None:
            parts.append(f"t {self.t:.6g}")
        if self.iterations is not None:
            parts.append(f"iterations {self.iterations}")
        if self.residual is not None:
            parts.append(f"residual {self.residual:.1e}")
        rate = elapsed / self.done
        if self.done > self.first_done:  # from the first window seen on: without the start-up
            rate = (self.last_done_at - self.first_done_at) / (self.done - self.first_done)
        parts.append(f"{rate:.3g} s/window")
        if self.total:
            parts.append(f"left {_hms(rate * max(self.total - self.done, 0))}")
        else:
            parts.append(f"elapsed {_hms(elapsed)}")
        return "  ".join(parts)

    def show(self, now, elapsed, final=False):
        """Prints the progress line if due: every 2 s on a terminal (rewriting one line),
        otherwise at every 10 % of the windows (or every 30 s if the total is unknown, and at
        least every 5 minutes)."""
        if self.tty:
            if final or now - self.last_print >= 2.0:
                sys.stdout.write("\r" + self.line(elapsed) + "\033[K" + ("\n" if final else ""))
                sys.stdout.flush()
                self.last_print, self.pending = now, not final
            return
        if final:
            due = self.done not in (0, self.printed_done)
        elif self.total:
            step = max(self.total / 10.0, 1.0)
            due = int(self.done / step) > int(max(self.printed_done, 0) / step) or self.printed_done < 0 < self.done
        elif self.info["scheme"] == "standalone":
            due = now - self.last_print >= 30.0
        else:
            due = self.done != self.printed_done and now - self.last_print >= 30.0
        if due or now - self.last_print >= 300.0:
            print(self.line(elapsed), flush=True)
            self.last_print, self.printed_done = now, self.done

    def clear(self):
        """Ends a pending terminal progress line before other output."""
        if self.pending:
            sys.stdout.write("\n")
            self.pending = False


def _tail(path, n=20):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read().splitlines()[-n:]
    except OSError as e:
        return [f"(cannot read {path}: {e.strerror})"]


def _time_breakdown(path):
    """The last block of the log starting with a line `time breakdown`, up to a blank line."""
    lines = _tail(path, n=100000)
    starts = [i for i, l in enumerate(lines) if re.match(r"\s*(\S+:\s*)?time breakdown", l)]
    if not starts:
        return []
    block = []
    for l in lines[starts[-1]:starts[-1] + 60]:
        if block and not l.strip():
            break
        block.append(l)
    return block


class Case:
    """A coupled case: its folder (of the run script), coupling config and participants.
    config=None: a single-solver case (one participant run standalone, no coupling); its
    --quick version is the participant's quick_args."""

    def __init__(self, run_file, config="couplet-config.xml", quick_max_time=None):
        self.dir = os.path.dirname(os.path.abspath(run_file))
        self.name = os.path.basename(self.dir)
        self.config = os.path.join(self.dir, config) if config is not None else None
        self.quick_max_time = quick_max_time
        self.participants = []
        self.report = None  #: function(run) called after all participants succeeded

    def participant(self, name, executable, args=(), cwd=".", quick_args=None, env=None, alone_args=None):
        """Adds a participant: `executable` (a name searched under the build directory, or a
        path with a '/', relative to the case folder) with `args`, started in `cwd` (relative to
        the case folder). quick_args: the arguments instead of args with --quick. env: extra
        environment variables. CONFIG in the arguments stands for the coupling config.
        alone_args: the arguments that run this participant alone, for --flow-first (the flow
        computed with the others held, up to `--end-time T`, then restarted from there)."""
        if any(p.name == name for p in self.participants):
            raise CaseError(f"participant '{name}' declared twice")
        self.participants.append(_Participant(name, executable, args, os.path.normpath(os.path.join(self.dir, cwd)),
                                              quick_args, env, alone_args))

    def _get(self, name):
        for p in self.participants:
            if p.name == name:
                return p
        raise CaseError(f"no participant '{name}'; the participants are "
                        + ", ".join(p.name for p in self.participants))

    # ------------------------------------------------------------------------ main
    def main(self, argv=None):
        """Runs the case from the command line; returns the exit code."""
        parser = argparse.ArgumentParser(prog="run", description=f"Runs the coupled case {self.name}.")
        parser.add_argument("--quick", action="store_true", help="the few-window CI version of the case")
        parser.add_argument("--build", metavar="DIR", help="build directory (default <repo>/build)")
        parser.add_argument("--verbose", action="store_true", help="echo the participants' output")
        parser.add_argument("--keep", action="store_true",
                            help="keep couplet-config.quick.xml after a --quick run")
        parser.add_argument("--timeout", type=float, metavar="SECONDS", help="stop all and fail after this")
        parser.add_argument("--max-time", type=float, metavar="T",
                            help="end the coupling at T instead of the config's <max-time> (a part of a long run)")
        parser.add_argument("--restart", action="store_true",
                            help="continue the last run from the participants' restart files (each gets --restart); "
                                 "logs and histories continue")
        parser.add_argument("--flow-first", type=float, metavar="T",
                            help="compute the flow alone up to T (the structure held), then couple from T: the flow "
                                 "restarts from its restart file there, the others start at T from their initial "
                                 "conditions (--start-time T); with --max-time T only the flow alone, continued by "
                                 "--restart")
        parser.add_argument("build_dir", nargs="?", help=argparse.SUPPRESS)  # the old `run BUILD_DIR`
        args = parser.parse_args(argv)
        self.summary = [f"case {self.name} ({'quick' if args.quick else 'full'} run), "
                        f"{datetime.datetime.now():%Y-%m-%d %H:%M:%S}"]
        try:
            return self._main(args)
        except CaseError as e:
            return self._finish(1, f"run: {e}")

    def _finish(self, code, message):
        print(message, flush=True)
        self.summary.append(message)
        with open(os.path.join(self.dir, "run-summary.txt"), "w") as f:
            f.write("\n".join(self.summary) + "\n")
        return code

    def _find_root(self):
        d = self.dir
        while not (os.path.isfile(os.path.join(d, "CMakeLists.txt")) and os.path.isdir(os.path.join(d, "coupling-library"))):
            if os.path.dirname(d) == d:
                raise CaseError(f"no Couplet source tree (CMakeLists.txt and coupling-library/) above {self.dir}")
            d = os.path.dirname(d)
        return d

    def _find_executables(self, build):
        wanted = {p.executable for p in self.participants if "/" not in p.executable}
        candidates = {}
        for d, dirs, files in os.walk(build):
            dirs[:] = [x for x in dirs if x != "CMakeFiles" and not x.startswith(".")]
            for f in wanted & set(files):
                if os.access(os.path.join(d, f), os.X_OK):
                    candidates.setdefault(f, []).append(os.path.join(d, f))
        found = {f: min(paths, key=lambda p: (p.count(os.sep), p)) for f, paths in candidates.items()}
        missing = sorted(wanted - set(found))
        if missing:
            raise CaseError(f"{', '.join(missing)} not found under {build}; build first: tools/build.sh")
        for p in self.participants:
            exe = found.get(p.executable) or os.path.normpath(os.path.join(self.dir, p.executable))
            if not os.access(exe, os.X_OK):
                raise CaseError(f"{exe} is not an executable file")
            p.resolved = exe

    def _main(self, args):
        if not self.participants:
            raise CaseError("the case declares no participants")
        build = args.build or args.build_dir or os.path.join(self._find_root(), "build")
        build = os.path.abspath(build)
        if not os.path.isdir(build):
            raise CaseError(f"build directory {build} not found; build first: tools/build.sh")
        self._find_executables(build)
        if self.config is None:
            return self._standalone(args)
        if not os.path.isfile(self.config):
            raise CaseError(f"coupling config {self.config} not found")
        config = self.config
        if args.quick and self.quick_max_time is None:
            raise CaseError("this case has no --quick version (Case(..., quick_max_time=...))")
        if args.max_time is not None and args.max_time <= 0:
            raise CaseError(f"--max-time {args.max_time:g}: give a time > 0")
        if args.flow_first is not None and args.max_time is not None and _same_time(args.flow_first, args.max_time):
            return self._flow_alone_part(args)
        max_time = args.max_time if args.max_time is not None else self.quick_max_time if args.quick else None
        if max_time is not None:
            config = os.path.splitext(self.config)[0] + (".quick.xml" if args.quick and args.max_time is None
                                                         else ".part.xml")
            try:
                write_quick_config(self.config, config, max_time)
            except ValueError as e:
                raise CaseError(str(e)) from None
        try:
            info = read_coupling_config(config)
        except ValueError as e:
            raise CaseError(str(e)) from None
        flow = self._flow_first(args, info) if args.flow_first is not None else None
        start_time = args.flow_first
        if args.restart and flow is None:
            start_time = self._after_flow_alone()
            if start_time is not None:  # the run so far: its flow alone only (--flow-first T --max-time T)
                flow = self._flow_participant()
                flow.append_log = True
        self._clean(info, args.restart)
        for p in self.participants:
            a = p.quick_args if args.quick and p.quick_args is not None else p.args
            uses_config = any(x is CONFIG for x in a)
            a = [os.path.relpath(config, p.cwd) if x is CONFIG else str(x) for x in a]
            if config != self.config and not uses_config:
                a += ["--config", config]
            if (args.restart and start_time is None) or p is flow:
                a += ["--restart"]
            elif flow is not None:
                a += ["--start-time", repr(start_time)]
            p.command = [p.resolved] + a
        windows = f"{info['windows']} windows" if info["windows"] else "windows"
        print(f"case {self.name}: {info['scheme']} coupling of {', '.join(p.name for p in self.participants)}, "
              f"{windows}" + (f" of {info['window_size']:g} s" if info["window_size"] else "")
              + (f" up to t = {info['max_time']:g} s" if info["max_time"] else "")
              + (" (--quick)" if args.quick else "") + (", restarted" if args.restart else "")
              + (f", from t = {start_time:g} s after the flow alone" if flow is not None else ""))
        self.summary[0] += f", {info['scheme']}, {windows}"
        for p in self.participants:
            print(f"  {p.name}: {' '.join(p.command)}  > {os.path.relpath(p.log, self.dir)}")
        start = time.monotonic()
        code, progress = self._run(args, info)
        wall = time.monotonic() - start
        if code == 0:
            wall = self._record_part(args, info, wall)
        full_end = self.quick_max_time if args.quick else read_coupling_config(self.config)["max_time"]
        if code == 0 and args.max_time is not None and full_end is not None and args.max_time < full_end * (1 - 1e-9):
            # A part of a long run: the comparison so far is shown, and judged once the run has
            # reached its end.
            code = self._report(Run(self, args.quick, config, info, wall), progress,
                                part=(f"t = {args.max_time:g} s of {full_end:g} s", full_end))
        elif code == 0:
            code = self._report(Run(self, args.quick, config, info, wall), progress)
        if config != self.config and not args.keep and code == 0:
            os.remove(config)
        return code

    def _flow_first(self, args, info):
        """--flow-first T: runs the participant declared with alone_args by itself up to T
        (`--end-time T`, its restart file there) as part 1 of the run; returns it, to be
        restarted from T while the others start at T."""
        t = args.flow_first
        if args.restart:
            raise CaseError("--flow-first starts a run; --restart continues one: give one of them")
        flow = self._flow_participant()
        window = info["window_size"]
        if not t > 0 or (info["max_time"] is not None and t >= info["max_time"] * (1 - 1e-9)):
            raise CaseError(f"--flow-first {t:g}: give a time after 0 and before the coupling's end"
                            + (f" (t = {info['max_time']:g} s)" if info["max_time"] is not None else ""))
        if window and abs(t / window - round(t / window)) > 1e-6 * max(1.0, t / window):
            raise CaseError(f"--flow-first {t:g} is not the end of a time window of {window:g} s; give a multiple of it")
        flow.command = [flow.resolved] + [str(x) for x in flow.alone_args] + ["--end-time", repr(t)]
        print(f"case {self.name}: {flow.name} alone up to t = {t:g} s (the others held)")
        print(f"  {flow.name}: {' '.join(flow.command)}  > {os.path.relpath(flow.log, self.dir)}", flush=True)
        start = time.monotonic()
        self._start(flow, args.verbose, threading.Lock())
        last_shown, shown = "", 0.0
        while not flow.ended:
            now = time.monotonic()
            if args.timeout and now - start > args.timeout:
                self._stop()
                raise CaseError(f"timeout: stopped {flow.name} alone after {args.timeout:g} s")
            if not args.verbose and now - shown >= (1.0 if sys.stdout.isatty() else 30.0):
                line = (_tail(flow.log, 1) or [""])[-1].strip()
                if line and line != last_shown:
                    print(("\r" if sys.stdout.isatty() else "") + f"  {flow.name} alone: {line[:150]}",
                          end="" if sys.stdout.isatty() else "\n", flush=True)
                    last_shown = line
                shown = now
            time.sleep(0.2)
        if flow.thread:
            flow.thread.join(timeout=5.0)
        if sys.stdout.isatty() and not args.verbose:
            print()
        wall = time.monotonic() - start
        if flow.process.returncode != 0:
            for line in _tail(flow.log):
                print(f"[{flow.name}] {line}")
            raise CaseError(f"{flow.name} alone failed (exit code {flow.process.returncode}); see {flow.log}")
        with open(os.path.join(self.dir, "run-parts.txt"), "w") as f:
            f.write(f"part 1: {datetime.datetime.now():%Y-%m-%d %H:%M}, {flow.name} alone to t = {t:g} s, "
                    f"wall {wall:.1f} s\n")
        then = "" if args.max_time is not None and _same_time(t, args.max_time) else "; coupling from there"
        print(f"run: {flow.name} alone to t = {t:g} s in {_hms(wall)}{then}", flush=True)
        flow.append_log = True
        flow.process, flow.thread, flow.ended = None, None, None  # started again for the coupling
        return flow

    def _flow_participant(self):
        flows = [p for p in self.participants if p.alone_args is not None]
        if len(flows) != 1:
            raise CaseError("--flow-first needs one participant that can run alone (participant(..., alone_args=...)); "
                            + ("this case declares none" if not flows else
                               "this case declares " + ", ".join(p.name for p in flows)))
        return flows[0]

    def _flow_alone_part(self, args):
        """--flow-first T --max-time T: only part 1, the flow alone up to T; --restart couples
        from there."""
        if self.config is None:
            raise CaseError("--flow-first needs a coupled case")
        try:
            info = read_coupling_config(self.config)
        except ValueError as e:
            raise CaseError(str(e)) from None
        self._clean(info)
        self._flow_first(args, info)
        return self._finish(0, f"run: part done, the flow alone to t = {args.flow_first:g} s; continue with --restart "
                               "[--max-time T]: the coupling starts there")

    def _after_flow_alone(self):
        """T when run-parts.txt holds only part 1, the flow alone up to T (the coupling has not
        started, so the others start at T); None otherwise."""
        path = os.path.join(self.dir, "run-parts.txt")
        if not os.path.isfile(path):
            return None
        with open(path) as f:
            parts = [line for line in f if line.startswith("part ")]
        match = re.search(r" alone to t = (\S+) s,", parts[0]) if len(parts) == 1 else None
        return float(match.group(1)) if match else None

    def _record_part(self, args, info, wall):
        """Appends this run's wall time to run-parts.txt (started afresh by a run that is not a
        restart); returns the wall time of all parts since the first, what the run cost."""
        path = os.path.join(self.dir, "run-parts.txt")
        parts = []
        continued = args.restart or args.flow_first is not None
        if continued and os.path.isfile(path):
            with open(path) as f:
                parts = [float(line.split()[-2]) for line in f if line.startswith("part ")]
        with open(path, "a" if continued else "w") as f:
            end = args.max_time if args.max_time is not None else info["max_time"]
            to = f"to t = {end:g} s, " if end is not None else ""
            f.write(f"part {len(parts) + 1}: {datetime.datetime.now():%Y-%m-%d %H:%M}, {to}wall {wall:.1f} s\n")
        if parts:
            print(f"run: wall time of the {len(parts) + 1} parts (run-parts.txt): {_hms(sum(parts) + wall)}")
        return sum(parts) + wall

    def _standalone(self, args):
        """A single-solver case: its one participant, no coupling config."""
        if len(self.participants) != 1:
            raise CaseError("a case without coupling config runs exactly one participant")
        p = self.participants[0]
        if args.quick and p.quick_args is None:
            raise CaseError("this case has no --quick version (participant(..., quick_args=...))")
        if args.max_time is not None:
            raise CaseError("--max-time sets the coupling's end; a single-solver case ends at its input's end time")
        p.command = [p.resolved] + [str(x) for x in (p.quick_args if args.quick else p.args)]
        if args.restart:
            p.command += ["--restart"]
        info = {"scheme": "standalone", "implicit": False, "first": None, "second": p.name, "max_time": None,
                "window_size": None, "windows": None, "max_windows": None, "exchange_directories": []}
        print(f"case {self.name}: {p.name} standalone" + (" (--quick)" if args.quick else ""))
        print(f"  {p.name}: {' '.join(p.command)}  > {os.path.relpath(p.log, self.dir)}")
        self.summary[0] += ", standalone"
        start = time.monotonic()
        code, progress = self._run(args, info)
        if code != 0:
            return code
        return self._report(Run(self, args.quick, None, info, time.monotonic() - start), progress)

    def _clean(self, info, restart=False):
        """Removes the previous run's coupling logs (kept for a restart: the library continues
        them) and rendezvous directories."""
        for p in self.participants:
            for f in [] if restart else glob.glob(os.path.join(p.cwd, "couplet-*.log")):
                os.remove(f)
            for d in info["exchange_directories"]:
                for sub in ("couplet-run", "precice-run"):
                    path = os.path.normpath(os.path.join(p.cwd, d, sub))
                    if os.path.isdir(path):
                        shutil.rmtree(path)

    # ----------------------------------------------------------------- processes
    def _start(self, p, verbose, lock, restart=False):
        restart = restart or p.append_log
        out = open(p.log, "ab" if restart else "wb")
        if restart:
            out.write(f"\n==== restarted {datetime.datetime.now():%Y-%m-%d %H:%M:%S}: {' '.join(p.command)}\n"
                      .encode("utf-8"))
            out.flush()
        env = dict(os.environ, **(p.env or {}))
        try:
            p.process = subprocess.Popen(p.command, cwd=p.cwd, env=env, stdin=subprocess.DEVNULL,
                                         stdout=subprocess.PIPE if verbose else out,
                                         stderr=subprocess.STDOUT, start_new_session=True)
        except OSError as e:
            out.close()
            raise CaseError(f"cannot start {p.name} ({p.command[0]}): {e.strerror}") from None
        def wait():  # the exit time, to name the participant that failed first
            p.process.wait()
            p.ended = time.monotonic()
        threading.Thread(target=wait, daemon=True).start()
        if not verbose:
            out.close()
            return

        def echo():
            with out:
                for line in p.process.stdout:
                    out.write(line)
                    out.flush()
                    with lock:
                        try:
                            sys.stdout.write(f"[{p.name}] " + line.decode("utf-8", "replace"))
                            sys.stdout.flush()
                        except (OSError, ValueError):  # console gone: the log still gets all
                            pass
        p.thread = threading.Thread(target=echo, daemon=True)
        p.thread.start()

    def _stop(self, grace=0.0):
        """Waits `grace` s for the running participants to exit by themselves, then SIGTERM to
        their process groups, SIGKILL after 5 s. Returns those that had failed by themselves
        (non-zero exit before any signal), the first to end first."""
        running = lambda: [p for p in self.participants if p.process and not p.ended]
        deadline = time.monotonic() + grace
        while running() and time.monotonic() < deadline:
            time.sleep(0.1)
        failed = sorted((p for p in self.participants if p.ended and p.process.returncode != 0),
                        key=lambda p: p.ended)
        for sig in (signal.SIGTERM, signal.SIGKILL):
            for p in running():
                try:
                    os.killpg(p.process.pid, sig)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + 5.0
            while running() and time.monotonic() < deadline:
                time.sleep(0.1)
        return failed

    def _run(self, args, info):
        second = next((p for p in self.participants if p.name == info["second"]), self.participants[-1])
        progress = _Progress(info, None if args.verbose else second, sys.stdout.isatty())
        lock = threading.Lock()
        previous = signal.signal(signal.SIGTERM, signal.default_int_handler)
        start = time.monotonic()
        failure = None
        try:
            for p in self.participants:
                self._start(p, args.verbose, lock, args.restart)
            last_poll = 0.0
            while True:
                codes = [p.process.returncode if p.ended else None for p in self.participants]
                now = time.monotonic()
                if any(c not in (None, 0) for c in codes):
                    failure = "participant"
                    break
                if all(c == 0 for c in codes):
                    break
                if args.timeout and now - start > args.timeout:
                    failure = f"timeout: stopped all participants after {args.timeout:g} s"
                    break
                if not args.verbose and now - last_poll >= 1.0:
                    progress.poll(now)
                    progress.show(now, now - start)
                    last_poll = now
                time.sleep(0.2)
        except KeyboardInterrupt:
            progress.clear()
            print("run: interrupted; stopping all participants", flush=True)
            self._stop()
            return self._finish(130, "run: interrupted, all participants stopped"), progress
        except CaseError:
            self._stop()
            raise
        finally:
            signal.signal(signal.SIGTERM, previous)
        if failure is None:
            for p in self.participants:
                if p.thread:
                    p.thread.join(timeout=5.0)
            if not args.verbose:
                now = time.monotonic()
                progress.poll(now)
                progress.show(now, now - start, final=True)
            return 0, progress
        progress.clear()
        failed = self._stop(grace=2.0 if failure == "participant" else 0.0)
        for p in self.participants:
            if p.thread:
                p.thread.join(timeout=5.0)
            for line in _tail(p.log):
                print(f"[{p.name}] {line}")
        if failure != "participant":
            return self._finish(1, f"run: {failure}"), progress
        def how(p):
            code = p.process.returncode
            return f"killed by {signal.Signals(-code).name}" if code < 0 else f"exit code {code}"
        def follower(p):  # "participant 'X' failed: ..." is the library passing on X's error
            tail = "\n".join(_tail(p.log))
            return any(f"participant '{q.name}' failed" in tail for q in failed if q is not p)
        failed.sort(key=follower)
        text = "; ".join(f"participant '{p.name}' failed ({how(p)}); see {p.log}" for p in failed)
        return self._finish(1, f"run: {text}"), progress

    # -------------------------------------------------------------------- report
    def _report(self, run, progress, part=None):
        """The report, the comparison table and the timings. part: (where, end) for a part of
        a long run, whose comparison so far is shown but not judged (exit code 0; a report that
        cannot be made yet, e.g. before the first period, is a note)."""
        lines = []
        code, message = 0, None
        if self.report:
            try:
                self.report(run)
            except Exception as e:  # the report's own mistake or missing output: still a result
                if part:
                    lines += ["", f"(no comparison at {part[0]} yet: {type(e).__name__}: {e})"]
                else:
                    import traceback
                    sys.stdout.flush()
                    traceback.print_exc()
                    sys.stderr.flush()
                    code, message = 1, f"run: the report failed: {type(e).__name__}: {e}"
        if run.rows:
            title = f"comparison so far ({part[0]}; judged at the end):" if part else "comparison:"
            lines += ["", title] + ["  " + l for l in run.table()]
        if run.skipped:
            lines.append(f"  ({run.skipped} comparison{'s' if run.skipped > 1 else ''} for the {'full' if run.quick else 'quick'} run only, skipped)")
        lines += ["", self._timings(run, progress)]
        for p in self.participants:
            block = _time_breakdown(p.log)
            if block:
                lines += [f"{p.name} ({os.path.relpath(p.log, self.dir)}):"] + block
        print("\n".join(lines))
        self.summary += run.notes + lines
        if part:
            return self._finish(0, f"run: part done, {part[0]}; continue with --restart [--max-time T] "
                                   f"(the comparison is judged at t = {part[1]:g} s)")
        failed = [r["name"] for r in run.rows if not r["ok"]]
        if message is None and failed:
            code, message = 1, (f"run: FAILED: {len(failed)} of {len(run.rows)} comparisons out of "
                                f"tolerance: {', '.join(failed)}")
        if message is None:
            message = f"run: PASS ({len(run.rows)} comparisons within tolerance)"
        return self._finish(code, message)

    def _timings(self, run, progress):
        text = f"time: wall {_hms(run.wall_time)} ({run.wall_time:.3g} s)"
        p = next((p for p in self.participants if p.name == run.info["second"]), None)
        log = p and os.path.join(p.cwd, f"couplet-{p.name}-iterations.log")
        if run.info["implicit"] and log and os.path.isfile(log):
            window, its = read_columns(log, "TimeWindow", "Iterations")
            # The first window of the coupling (1, or T / dt + 1 after a flow alone to T) starts
            # without history: left out of the mean.
            later = [i for w, i in zip(window, its) if window and w > window[0]] or its
            if its:
                text += (f", {len(its)} windows, iterations per window mean {sum(later) / len(later):.3g} "
                         f"max {max(later):.0f}" + (" (after the first window)" if len(its) > 1 else ""))
        elif progress.done:
            text += f", {progress.done} windows"
        return text
