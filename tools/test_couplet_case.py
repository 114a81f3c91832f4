# SPDX-License-Identifier: LGPL-3.0-or-later
"""Unit tests of the pure-python parts of the case runner (couplet_case.py, couplet_post.py).

    python3 -m unittest tools/test_couplet_case.py      # from the repository root
"""
import math
import os
import random
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import couplet_case as cc  # noqa: E402
import couplet_post as cp  # noqa: E402

DATA = os.path.join(HERE, "testdata")
EXAMPLE = os.path.join(HERE, "..", "config-examples", "solverdummy", "couplet-config.xml")


def sine(mean=0.3, amplitude=2.0, f=1.7, phase=0.4, dt=0.01, end=5.0, jitter=0.0):
    """Samples of mean + amplitude sin(2 pi f t + phase); with jitter, at non-uniform times."""
    rng = random.Random(1)
    t = [i * dt + (rng.uniform(-jitter, jitter) * dt if i else 0.0) for i in range(int(end / dt) + 1)]
    return t, [mean + amplitude * math.sin(2 * math.pi * f * x + phase) for x in t]


class SignalTest(unittest.TestCase):
    f, phase = 1.7, 0.4

    def t_max(self, k):
        """Time of the k-th maximum (k = 0, 1, ...) of sine()."""
        return ((0.25 - self.phase / (2 * math.pi)) % 1.0 + k) / self.f

    def test_extrema_of_a_sine_are_refined_between_the_samples(self):
        t, y = sine()
        maxima, minima = cp.extrema(t, y)
        self.assertEqual(len(maxima), 9)  # 5 s at 1.7 Hz
        self.assertIn(len(minima), (8, 9))
        for k, (tm, ym) in enumerate(maxima):
            self.assertAlmostEqual(tm, self.t_max(k), delta=2e-5)
            self.assertAlmostEqual(ym, 2.3, delta=1e-4)
        for tm, ym in minima:
            self.assertAlmostEqual(ym, -1.7, delta=1e-4)
        raw = max(y[:40])  # the best sample is off by far more than the refined value
        self.assertGreater(abs(raw - 2.3), 10 * abs(maxima[0][1] - 2.3))

    def test_extrema_with_non_uniform_sampling(self):
        t, y = sine(jitter=0.3)
        maxima, _ = cp.extrema(t, y)
        self.assertEqual(len(maxima), 9)
        for k, (tm, ym) in enumerate(maxima):
            self.assertAlmostEqual(tm, self.t_max(k), delta=1e-4)
            self.assertAlmostEqual(ym, 2.3, delta=5e-4)

    def test_extrema_after_t_from(self):
        t, y = sine()
        maxima, _ = cp.extrema(t, y, t_from=2.0)
        self.assertTrue(all(tm >= 2.0 for tm, _ in maxima))
        self.assertEqual(len(maxima), 5)  # maxima 4 to 8
        self.assertAlmostEqual(maxima[0][0], self.t_max(4), delta=2e-5)

    def test_first_max(self):
        t, y = sine()
        tm, ym = cp.first_max(t, y)
        self.assertAlmostEqual(tm, self.t_max(0), delta=2e-5)
        self.assertAlmostEqual(ym, 2.3, delta=1e-4)
        with self.assertRaisesRegex(ValueError, "no local maximum"):
            cp.first_max([0, 1, 2, 3], [0, 1, 2, 3])

    def test_period_and_frequency_from_maxima_and_crossings(self):
        t, y = sine()
        for method in ("maxima", "crossings"):
            self.assertAlmostEqual(cp.period(t, y, method=method), 1 / self.f, delta=1e-5)
            self.assertAlmostEqual(cp.period(t, y, last_n=5, method=method), 1 / self.f, delta=1e-5)
            self.assertAlmostEqual(cp.frequency(t, y, method=method), self.f, delta=1e-4)
        with self.assertRaisesRegex(ValueError, "need last_n"):
            cp.period(t[:100], y[:100], last_n=2)

    def test_mean_amplitude_of_the_last_period(self):
        t, y = sine()
        mean, amplitude = cp.mean_amplitude(t, y, t_from=1.0)
        self.assertAlmostEqual(mean, 0.3, delta=1e-4)
        self.assertAlmostEqual(amplitude, 2.0, delta=1e-4)
        # amplitude 5 up to t = 3, then 2 around mean -1: the last period counts
        y2 = [v if x < 3.0 else -1.0 + (v - 0.3) * 0.4 for x, v in zip(t, y)]
        mean, amplitude = cp.mean_amplitude(t, y2)
        self.assertAlmostEqual(mean, -1.0, delta=1e-4)
        self.assertAlmostEqual(amplitude, 0.8, delta=1e-4)
        with self.assertRaisesRegex(ValueError, "need one of each"):
            cp.mean_amplitude(t, y, t_from=100.0)

    def test_run_offers_the_helpers(self):
        t, y = sine()
        self.assertEqual(cc.Run.period(t, y), cp.period(t, y))
        self.assertEqual(cc.Run.mean_amplitude(t, y), cp.mean_amplitude(t, y))


    def test_last_period_ignores_high_frequency_wiggles(self):
        # A force history: mean 460, amplitude 28 at 10.9 Hz, plus small 300 Hz wiggles that
        # make local extrema useless.
        t = [i * 0.0005 for i in range(8001)]
        y = [460 + 28 * math.sin(2 * math.pi * 10.9 * s) + 0.3 * math.sin(2 * math.pi * 300 * s) for s in t]
        mean, amplitude, f = cp.last_period(t, y, 1 / 10.9)
        self.assertAlmostEqual(mean, 460, delta=0.35)
        self.assertAlmostEqual(amplitude, 28, delta=0.35)
        self.assertAlmostEqual(f, 10.9, delta=0.01)

    def test_last_period_needs_samples(self):
        with self.assertRaises(ValueError):
            cp.last_period([0.0, 1.0], [0.0, 1.0], 0.5)


class ColumnTest(unittest.TestCase):
    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False)
        f.write(text)
        f.close()
        self.addCleanup(os.remove, f.name)
        return f.name

    def test_real_iterations_log(self):
        path = os.path.join(DATA, "couplet-SolverTwo-iterations.log")
        window, total, its = cp.read_columns(path, "TimeWindow", "TotalIterations", "Iterations")
        self.assertEqual(window, [float(w) for w in range(1, 11)])
        self.assertEqual(its, [4, 4, 3, 3, 3, 3, 3, 3, 3, 3])
        self.assertEqual(total[-1], sum(its))
        self.assertEqual(cp.read_columns(path, "Convergence"), [1.0] * 10)  # one name: the column

    def test_real_convergence_log(self):
        path = os.path.join(DATA, "couplet-SolverTwo-convergence.log")
        window, res = cp.read_columns(path, "TimeWindow", "ResRel(SolverOne-Mesh:Data-Two)")
        self.assertEqual(len(window), 32)
        self.assertEqual(res[0], 1.0)

    def test_csv_with_comments_and_header(self):
        path = self.write("# forces on the cylinder\n# written by couplet-fluid\ntime,fx,fy\n0,1.5,2\n0.1, 1.25e-1 ,-3\n")
        self.assertEqual(cp.read_columns(path, "time", "fy"), ([0.0, 0.1], [2.0, -3.0]))
        self.assertEqual(cp.read_columns(path, 1), [1.5, 0.125])

    def test_csv_with_the_header_in_a_comment(self):
        path = self.write("# reference of Turek and Hron\n# t, ux\n0, 0\n1, 0.5\n")
        self.assertEqual(cp.read_columns(path, "ux"), [0.0, 0.5])

    def test_a_line_being_written_is_ignored(self):
        path = self.write("Time  Data0\n0 1\n1 2\n2 3.")
        self.assertEqual(cp.read_columns(path, "Data0"), [1.0, 2.0])

    def test_errors_name_the_file_and_the_columns(self):
        path = self.write("Time  Data0\n0 1\n1 x\n")
        with self.assertRaisesRegex(ValueError, "no column 'Dat'; the columns are: Time Data0"):
            cp.read_columns(path, "Dat")
        with self.assertRaisesRegex(ValueError, r":3: cannot read"):
            cp.read_columns(path, "Data0")


class ConfigTest(unittest.TestCase):
    def quick(self, text, max_time):
        with tempfile.TemporaryDirectory() as tmp:
            src, out = os.path.join(tmp, "c.xml"), os.path.join(tmp, "c.quick.xml")
            with open(src, "w") as f:
                f.write(text)
            old = cp.write_quick_config(src, out, max_time)
            with open(out) as f:
                return old, f.read(), cp.read_coupling_config(out)

    def test_read_the_example(self):
        info = cp.read_coupling_config(EXAMPLE)
        self.assertEqual((info["scheme"], info["implicit"], info["first"], info["second"]),
                         ("serial-implicit", True, "SolverOne", "SolverTwo"))
        self.assertEqual((info["max_time"], info["window_size"], info["windows"]), (1.0, 0.1, 10))
        self.assertEqual(info["exchange_directories"], ["."])

    def test_quick_copy_changes_only_the_max_time_value(self):
        with open(EXAMPLE) as f:
            text = f.read()
        old, new, info = self.quick(text, 0.3)
        self.assertEqual(old, "1.0")
        self.assertEqual(new, text.replace('<max-time value="1.0" />', '<max-time value="0.3" />'))
        self.assertEqual((info["max_time"], info["windows"]), (0.3, 3))

    def test_quick_copy_skips_comments_and_keeps_quotes(self):
        text = ("<?xml version='1.0'?>\n<c>\n  <!-- was <max-time value=\"9\"/> -->\n"
                "  <coupling-scheme:parallel-explicit>\n    <max-time\n      value='2.5'/>\n"
                "    <time-window-size value=\"0.5\" />\n  </coupling-scheme:parallel-explicit>\n</c>\n")
        old, new, info = self.quick(text, 1.0)
        self.assertEqual(old, "2.5")
        self.assertEqual(new, text.replace("value='2.5'", "value='1.0'"))
        self.assertEqual((info["scheme"], info["implicit"], info["windows"]), ("parallel-explicit", False, 2))

    def test_quick_copy_needs_one_max_time(self):
        with self.assertRaisesRegex(ValueError, "expected one <max-time"):
            self.quick("<c><coupling-scheme:serial-explicit><max-time-windows value='3'/>"
                       "</coupling-scheme:serial-explicit></c>", 1.0)


def run_object(quick=False):
    """A Run of the test data's case folder, with the solver dummies' coupling config."""
    case = cc.Case(os.path.join(DATA, "run"))
    return cc.Run(case, quick, EXAMPLE, cp.read_coupling_config(EXAMPLE), 1.0)


class RunTest(unittest.TestCase):
    def run_object(self, quick=False):
        return run_object(quick)

    def test_compare_relative_absolute_and_when(self):
        run = self.run_object(quick=True)
        self.assertTrue(run.compare("a", 1.01, 1.0, tolerance=0.02)["ok"])
        self.assertFalse(run.compare("b", -1.05, -1.0, unit="m", tolerance=0.02)["ok"])
        self.assertTrue(run.compare("c", 1e-9, 0.0, tolerance=1e-6, relative=False)["ok"])
        self.assertFalse(run.compare("d", float("nan"), 1.0)["ok"])
        self.assertIsNone(run.compare("e", 1.0, 1.0, when="full"))
        self.assertTrue(run.compare("f", 1.0, 1.0, when="quick")["ok"])
        self.assertEqual((len(run.rows), run.skipped), (5, 1))
        table = run.table()
        self.assertIn("quantity", table[0])
        self.assertRegex(table[2], r"^b\s+-1\.05 m\s+-1 m\s+-5 %\s+2 %\s+FAIL$")
        with self.assertRaisesRegex(ValueError, "relative=False"):
            run.compare("g", 1.0, 0.0)

    def test_progress_from_the_real_logs(self):
        case = cc.Case(os.path.join(DATA, "run"))
        case.participant("SolverTwo", "couplet-solverdummy")
        info = dict(cp.read_coupling_config(EXAMPLE))
        progress = cc._Progress(info, case.participants[0], tty=False)
        progress.poll(now=3.0)
        self.assertEqual((progress.done, progress.iterations), (10, 3))
        self.assertAlmostEqual(progress.t, 1.0)
        self.assertEqual(progress.residual, 1.36477860e-17)  # the last iteration of window 10
        self.assertRegex(progress.line(4.0), r"^window 10/10  t 1  iterations 3  residual 1\.4e-17  ")

    def test_timings_leave_out_the_first_window_of_the_coupling(self):
        # A coupling that starts at window 4001 (after the flow alone to t = 2 s at dt
        # 0.0005): the mean and max are of the windows after 4001, which had no history.
        with tempfile.TemporaryDirectory() as d:
            case = cc.Case(os.path.join(d, "run"))
            case.participant("SolverTwo", "couplet-solverdummy")
            with open(os.path.join(d, "couplet-SolverTwo-iterations.log"), "w") as f:
                f.write("  TimeWindow  TotalIterations  Iterations  Convergence\n")
                for w, i in ((4001, 50), (4002, 8), (4003, 4), (4004, 6)):
                    f.write(f"  {w}  0  {i}  1\n")
            info = dict(cp.read_coupling_config(EXAMPLE), implicit=True, second="SolverTwo")
            run = cc.Run(case, False, EXAMPLE, info, 12.0)
            text = case._timings(run, cc._Progress(info, case.participants[0], tty=False))
        self.assertIn("4 windows, iterations per window mean 6 max 8 (after the first window)", text)

    def test_a_part_shows_the_comparison_so_far_without_judging_it(self):
        # run --max-time T below the config's end: the report runs, its table is printed as
        # "so far", a failing row or a report that cannot be made yet does not fail the part.
        for fails in (False, True):
            with tempfile.TemporaryDirectory() as d:
                case = cc.Case(os.path.join(d, "run"))
                case.participant("SolverTwo", "couplet-solverdummy")

                def report(run, fails=fails):
                    if fails:
                        raise ValueError("fewer than two periods")
                    run.compare("amplitude", 1.5, 1.0, tolerance=0.1)

                case.report, case.summary = report, ["case run (full run)"]
                info = dict(cp.read_coupling_config(EXAMPLE), implicit=False)
                run = cc.Run(case, False, EXAMPLE, info, 12.0)
                progress = cc._Progress(info, case.participants[0], tty=False)
                code = case._report(run, progress, part=("t = 0.4 s of 1 s", 1.0))
                with open(os.path.join(d, "run-summary.txt")) as f:
                    summary = f.read()
                # the same report at the end of the run
                judged = None if fails else case._report(cc.Run(case, False, EXAMPLE, info, 12.0), progress)
            self.assertEqual(code, 0)
            self.assertIn("run: part done, t = 0.4 s of 1 s; continue with --restart", summary)
            if fails:
                self.assertIn("(no comparison at t = 0.4 s of 1 s yet: ValueError: fewer than two periods)", summary)
            else:
                self.assertIn("comparison so far (t = 0.4 s of 1 s; judged at the end):", summary)
                self.assertRegex(summary, r"amplitude\s+1\.5\s+1\s+\+50 %\s+10 %\s+FAIL")
                self.assertEqual(judged, 1)  # there the failing row fails the run

    def test_explicit_progress_from_the_console_log(self):
        line = ("(couplet Solid:0) INFO [coupling::CouplingScheme] time window 12 of 500 done, "
                "t = 0.12, 0.5 s, about 244 s left")
        m = cc._WINDOW_DONE.search(line)
        self.assertEqual(m.groups(), ("12", "500", "0.12"))


class Fsi3ReportTest(unittest.TestCase):
    """turek-hron-fsi3's last-period statistics (config-examples/turek-hron-fsi3/fsi3_case.py)."""

    def test_two_unequal_drag_cycles_are_measured_over_the_whole_period(self):
        # An asymmetric swing: the drag's two cycles per period differ, 25 cos 2wt + 3 cos wt:
        # over a whole period max 28 and min -25.045, so the amplitude 26.52 wherever the
        # history ends; the last cycle alone gives 26.52 or 23.52 by which comes last.
        sys.path.insert(0, os.path.join(HERE, "..", "config-examples", "turek-hron-fsi3"))
        import fsi3_case  # noqa: E402
        f, w = 5.5, 2 * math.pi * 5.5
        for end in (3.0 - 0.25 / f, 3.0 + 0.25 / f):  # the last cycle: the larger, the smaller
            t = [i * 1e-4 for i in range(int(end / 1e-4) + 1)]
            series = {"u_y(A)": (t, [1.5e-3 + 0.035 * math.sin(w * x) for x in t]),
                      "u_x(A)": (t, [-2.9e-3 + 2.7e-3 * math.cos(2 * w * x) for x in t]),
                      "drag": (t, [460.0 + 25.0 * math.cos(2 * w * x) + 3.0 * math.cos(w * x) for x in t]),
                      "lift": (t, [2.5 + 154.0 * math.sin(w * x) for x in t])}
            run = run_object()
            tolerances = {("drag", "amplitude"): 1.0, ("u_y(A)", "frequency"): 1.0}
            fsi3_case.full_report(run, series, tolerances, None)
            rows = {r["name"]: r["value"] for r in run.rows}
            self.assertAlmostEqual(rows["drag amplitude"], 26.52, delta=0.02, msg=f"end {end}")
            self.assertAlmostEqual(rows["u_y(A) frequency"], f, delta=0.005 * f, msg=f"end {end}")


if __name__ == "__main__":
    unittest.main()
