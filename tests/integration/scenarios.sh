#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# scenarios.sh SCENARIO DUMMY CONFIG WORKDIR
#   killed: SolverTwo is SIGKILLed mid-run; SolverOne must report it and exit non-zero fast.
#   lonely: SolverOne alone (m2n timeout 2 s) must give up with a clear error.
#   hash:   SolverTwo reads a different configuration file; both must refuse.
#   stale:  a rendezvous file left by a dead earlier run must not block a new run.
#   nonconverged: max-iterations without convergence is reported, not fatal.
#   outputs: watch-point log and VTU export files are written and well-formed.
#   extrapolation: CONFIG has <extrapolation-order>; with it, the known solution takes fewer
#            iterations than with the line removed.
#   restart: a run restarted at t = 0.5 (setStartTime) converges to the known solution,
#            continues the earlier run's logs, and refuses mismatched start times.
set -uo pipefail
scenario=$1 dummy=$2 config=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cp "$config" "$work/couplet-config.xml"
cd "$work"
fail() { echo "FAILED: $*"; tail -n 5 ./*.log; exit 1; }
case "$scenario" in
  killed)
    timeout 60 "$dummy" couplet-config.xml SolverOne --sleep-ms 20 > SolverOne.log 2>&1 &
    one=$!
    "$dummy" couplet-config.xml SolverTwo --sleep-ms 20 > SolverTwo.log 2>&1 &
    two=$!
    sleep 2
    kill -9 $two
    SECONDS=0
    wait $one; rc=$?
    echo "SolverOne exited $rc ${SECONDS} s after SolverTwo was killed"
    [ $rc -ne 0 ] && [ $rc -ne 124 ] || fail "SolverOne should fail, not hang or succeed (exit $rc)"
    [ $SECONDS -le 5 ] || fail "SolverOne took ${SECONDS} s to notice"
    grep -q "lost the connection to participant 'SolverTwo'" SolverOne.log || fail "no clear message"
    ;;
  lonely)
    SECONDS=0
    timeout 30 "$dummy" couplet-config.xml SolverOne > SolverOne.log 2>&1; rc=$?
    echo "SolverOne exited $rc after ${SECONDS} s"
    [ $rc -ne 0 ] && [ $rc -ne 124 ] || fail "expected a clear failure (exit $rc)"
    grep -q "did not connect within" SolverOne.log || fail "no clear message"
    grep -q "for participant 'SolverTwo'.*couplet-run/SolverOne-SolverTwo.address" SolverOne.log \
      || fail "no message saying whom it waits for and where"
    ;;
  hash)
    sed 's/<precice-configuration>/<precice-configuration>\n  <!-- edited copy -->/' couplet-config.xml > other.xml
    timeout 30 "$dummy" couplet-config.xml SolverOne > SolverOne.log 2>&1 &
    one=$!
    timeout 30 "$dummy" other.xml SolverTwo > SolverTwo.log 2>&1; rc_two=$?
    wait $one; rc_one=$?
    echo "exit codes: SolverOne $rc_one, SolverTwo $rc_two"
    [ $rc_one -ne 0 ] && [ $rc_one -ne 124 ] && [ $rc_two -ne 0 ] && [ $rc_two -ne 124 ] || fail "both must fail"
    grep -qi "same configuration" SolverOne.log || fail "SolverOne: no clear message"
    grep -qi "same configuration" SolverTwo.log || fail "SolverTwo: no clear message"
    ;;
  stale)
    # An earlier run killed before it could clean up leaves its rendezvous file behind.
    "$dummy" couplet-config.xml SolverOne > old.log 2>&1 &
    old=$!
    for _ in $(seq 50); do [ -f couplet-run/SolverOne-SolverTwo.address ] && break; sleep 0.1; done
    kill -9 $old; wait $old 2>/dev/null
    [ -f couplet-run/SolverOne-SolverTwo.address ] || fail "the killed run left no rendezvous file to test with"
    # The connector starts first and sees only the stale file.
    timeout 30 "$dummy" couplet-config.xml SolverTwo --check implicit > SolverTwo.log 2>&1 &
    two=$!
    sleep 1
    timeout 30 "$dummy" couplet-config.xml SolverOne --check implicit > SolverOne.log 2>&1; rc_one=$?
    wait $two; rc_two=$?
    echo "exit codes: SolverOne $rc_one, SolverTwo $rc_two"
    [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "the new run must succeed despite the stale file"
    ;;
  nonconverged)
    # max-iterations reached without convergence, measure not strict: a warning per
    # window, a count at the end, Convergence 0 in both iterations logs; both succeed.
    sed -i 's/strict="true"/strict="false"/' couplet-config.xml
    timeout 30 "$dummy" couplet-config.xml SolverOne > SolverOne.log 2>&1 &
    one=$!
    timeout 30 "$dummy" couplet-config.xml SolverTwo > SolverTwo.log 2>&1; rc_two=$?
    wait $one; rc_one=$?
    [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "both must finish (exit $rc_one, $rc_two)"
    [ "$(grep -c "did not converge in 3 iterations; moving on" SolverTwo.log)" -eq 10 ] || fail "one warning per window"
    grep -q "10 time window(s) reached max-iterations without converging" SolverTwo.log || fail "no count at the end"
    for p in SolverOne SolverTwo; do
      awk 'NR > 1 && $4 != 0 { bad = 1 } END { exit bad }' couplet-$p-iterations.log \
        || fail "couplet-$p-iterations.log must show Convergence 0 in every window"
    done
    ;;
  outputs)
    timeout 30 "$dummy" couplet-config.xml SolverOne --check implicit > SolverOne.log 2>&1 &
    one=$!
    timeout 30 "$dummy" couplet-config.xml SolverTwo --check implicit > SolverTwo.log 2>&1; rc_two=$?
    wait $one; rc_one=$?
    [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "both must finish (exit $rc_one, $rc_two)"
    log=couplet-SolverTwo-watchpoint-Tip.log
    [ -f $log ] || fail "no $log"
    head -n 1 $log | grep -q "Time  Coordinate0  Coordinate1  Coordinate2  Data-One0" || fail "watch-point header"
    [ "$(wc -l < $log)" -eq 12 ] || fail "$log must have a header, t = 0 and 10 windows"
    awk 'NR == 12 { exit !($1 > 0.999 && $1 < 1.001 && $2 == 9) }' $log || fail "last row: t = 1 at x = 9"
    for f in init dt1 dt10; do
      for m in SolverOne-Mesh SolverTwo-Mesh; do
        file=exports/$m-SolverTwo.$f.vtu
        python3 -c "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); \
p = r.find('UnstructuredGrid/Piece'); assert p.get('NumberOfPoints') == '10', p.attrib; \
names = [a.get('Name') for a in p.find('PointData')]; assert 'Data-One' in names and 'Data-Two' in names, names" \
          "$file" || fail "$file is not a well-formed VTU with both data"
      done
    done
    python3 -c "import json, sys; d = json.load(open(sys.argv[1])); assert len(d['files']) == 11, len(d['files'])" \
      exports/SolverTwo-Mesh-SolverTwo.vtu.series || fail "the .vtu.series must list init + 10 windows"
    ;;
  restart)
    pair() {  # pair ONE-ARGS -- TWO-ARGS: both dummies; sets rc_one, rc_two
      local one_args=() two_args=()
      while [ "$1" != "--" ]; do one_args+=("$1"); shift; done; shift
      two_args=("$@")
      timeout 30 "$dummy" couplet-config.xml SolverOne "${one_args[@]}" > SolverOne.log 2>&1 &
      local one=$!
      timeout 30 "$dummy" couplet-config.xml SolverTwo "${two_args[@]}" > SolverTwo.log 2>&1; rc_two=$?
      wait $one; rc_one=$?
    }
    pair --check implicit -- --check implicit
    [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "the full run must finish (exit $rc_one, $rc_two)"
    cp couplet-SolverTwo-watchpoint-Tip.log full-watchpoint.log
    cp couplet-SolverTwo-iterations.log full-iterations.log
    # The restart finds the logs of an earlier run that went past t = 0.5 (to t = 1 here).
    pair --check implicit --start-time 0.5 -- --check implicit --start-time 0.5
    [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "the restarted run must finish (exit $rc_one, $rc_two)"
    grep -q "check passed" SolverOne.log && grep -q "check passed" SolverTwo.log || fail "restarted run: wrong values"
    grep -q "5 time windows, t = 1" SolverTwo.log || fail "the restarted run must do windows 6-10 only"
    grep -q "SolverOne: initial data written at t = 0.5" SolverOne.log && grep -q "SolverTwo: initial data written at t = 0.5" SolverTwo.log \
      || fail "a restart exchanges all data at initialize(): both must write their restart values first"
    python3 - <<'PY' || fail "the logs of the restarted run do not continue the earlier run's"
import math
def rows(path):
    with open(path) as f:
        return [line.split() for line in f][1:]
full, restarted = rows("full-watchpoint.log"), rows("couplet-SolverTwo-watchpoint-Tip.log")
assert len(restarted) == len(full) == 11, (len(full), len(restarted))
for a, b in zip(full, restarted):
    assert abs(float(a[0]) - float(b[0])) < 1e-12, (a, b)  # the same times, none twice
    for x, y in zip(a[1:], b[1:]):
        assert math.isclose(float(x), float(y), rel_tol=1e-6, abs_tol=1e-9), (a, b)
full, restarted = rows("full-iterations.log"), rows("couplet-SolverTwo-iterations.log")
assert [r[0] for r in restarted] == [str(w) for w in range(1, 11)], [r[0] for r in restarted]
assert restarted[:5] == full[:5], "windows 1-5 must be the earlier run's rows"
totals = [int(r[1]) for r in restarted]
assert totals == sorted(totals) and totals[5] > totals[4], totals  # the total iterations go on
PY
    pair --start-time 0.5 -- --check implicit
    [ $rc_one -ne 0 ] && [ $rc_one -ne 124 ] && [ $rc_two -ne 0 ] && [ $rc_two -ne 124 ] \
      || fail "a restart of one participant only must fail on both sides (exit $rc_one, $rc_two)"
    grep -q "starts at t = 0.5 (a restart) but 'SolverTwo' at t = 0 (from the beginning); restart both" SolverOne.log \
      || fail "SolverOne: no clear message on the start times"
    pair --start-time 0.55 -- --start-time 0.55
    [ $rc_one -ne 0 ] && [ $rc_one -ne 124 ] || fail "a restart between window ends must fail (exit $rc_one)"
    grep -q "restarts at t = 0.55, which is not the end of a time window of 0.1 s" SolverOne.log \
      || fail "no clear message on a restart time between window ends"
    ;;
  extrapolation)
    grep -q "<extrapolation-order" couplet-config.xml || fail "$config has no <extrapolation-order>"
    total() {  # total CONFIG: runs both dummies, prints SolverTwo's total iterations
      timeout 30 "$dummy" "$1" SolverOne --check implicit --vertices 20 > SolverOne.log 2>&1 &
      local one=$!
      timeout 30 "$dummy" "$1" SolverTwo --check implicit --vertices 20 > SolverTwo.log 2>&1; local rc_two=$?
      wait $one; local rc_one=$?
      [ $rc_one -eq 0 ] && [ $rc_two -eq 0 ] || fail "$1: both must finish (exit $rc_one, $rc_two)"
      grep -q "check passed" SolverOne.log && grep -q "check passed" SolverTwo.log || fail "$1: wrong values"
      awk 'END { print $2 }' couplet-SolverTwo-iterations.log
    }
    grep -v "<extrapolation-order" couplet-config.xml > plain.xml
    plain=$(total plain.xml) || exit 1
    extrapolated=$(total couplet-config.xml) || exit 1
    echo "total iterations: $plain without extrapolation, $extrapolated with"
    [ "$extrapolated" -lt "$plain" ] || fail "extrapolation must save iterations ($extrapolated vs $plain)"
    ;;
  *) echo "unknown scenario $scenario"; exit 2 ;;
esac
echo "scenario $scenario passed"
