#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# run-restart.sh FLUID CASE_DIR WORKDIR
#   The restart check through the program: copies CASE_DIR (which has make-mesh.py and
#   restart.yml, output directory results-full, end 0.4 s, restart-interval 0.1 s) to
#   WORKDIR and runs restart.yml once to its end; then split.yml, the same case in
#   results-split to 0.2 s, and again with --restart to 0.4 s. The force histories and the
#   last VTU frame of both must be the same bytes. Then --restart once more, at the end
#   time, must fail and say so; so must a restart file given for another mesh. The same
#   stop from the command line (--end-time 0.2, then --restart) gives the same bytes too.
set -euo pipefail
fluid=$1 root=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cp -r "$root"/. "$work"
cd "$work"
python3 make-mesh.py > mesh.log
sed 's/results-full/results-split/; s/^time: {end: 0.4,/time: {end: 0.2,/' restart.yml > split.yml
grep -q 'end: 0.2' split.yml || { echo "run-restart: could not shorten the case"; exit 1; }
fail() { echo "run-restart: $*"; exit 1; }
"$fluid" restart.yml > full.log 2>&1 || { tail -20 full.log; fail "the run to 0.4 s failed"; }
"$fluid" split.yml > split-1.log 2>&1 || { tail -20 split-1.log; fail "the run to 0.2 s failed"; }
grep -q "restart: results-split/split.restart (t = 0.2" split-1.log || { tail -5 split-1.log; fail "no restart file at 0.2 s reported"; }
sed -i 's/^time: {end: 0.2,/time: {end: 0.4,/' split.yml
"$fluid" split.yml --restart > split-2.log 2>&1 || { tail -20 split-2.log; fail "the restarted run failed"; }
grep -q "restart from results-split/split.restart at t = 0.2 (step 20)" split-2.log || { head -8 split-2.log; fail "the restart is not reported"; }
tail -3 split-2.log
for group in bottom top; do
  rows() { grep -v '^#' "$1"; }
  n=$(rows results-full/forces-$group.csv | wc -l)
  [ "$n" -eq 42 ] || fail "results-full/forces-$group.csv has $n lines, not the header and 41 rows"
  if ! diff <(rows results-full/forces-$group.csv) <(rows results-split/forces-$group.csv) > diff-$group.txt; then
    head -6 diff-$group.txt; fail "forces-$group.csv of the restarted run differs from the run without a stop"
  fi
done
python3 - <<'PY' || fail "a force history is zero: the check would not see a difference"
import csv, sys
rows = list(csv.DictReader(l for l in open("results-full/forces-bottom.csv") if not l.startswith("#")))
sys.exit(0 if max(abs(float(r["fy"])) for r in rows) > 1e-3 else 1)
PY
cmp results-full/restart_4.vtu results-split/split_4.vtu || fail "the VTU frames at 0.4 s differ"
[ "$(grep -c '<DataSet' results-split/split.pvd)" -eq 5 ] || fail "split.pvd does not hold the 5 frames 0, 0.1, ..., 0.4 s"
if "$fluid" split.yml --restart > again.log 2> again.err; then fail "a restart at the end time ran"; fi
grep -q "is at t = 0.4, not before the end time 0.4; raise time.end to go on" again.err || { cat again.err; fail "wrong message at the end time"; }
# --end-time: restart.yml itself stopped at 0.2 s from the command line, then continued.
sed 's/results-full/results-end/' restart.yml > endtime.yml
"$fluid" endtime.yml --end-time 0.2 > end-1.log 2>&1 || { tail -20 end-1.log; fail "the run with --end-time 0.2 failed"; }
grep -q "20 steps to t = 0.2 " end-1.log || { tail -5 end-1.log; fail "--end-time 0.2 did not stop after 20 steps at 0.2 s"; }
grep -q "restart: results-end/endtime.restart (t = 0.2; go on with --restart)" end-1.log || { tail -5 end-1.log; fail "no restart file at --end-time reported"; }
"$fluid" endtime.yml --restart > end-2.log 2>&1 || { tail -20 end-2.log; fail "the run restarted after --end-time failed"; }
for group in bottom top; do
  cmp <(grep -v '^#' results-full/forces-$group.csv) <(grep -v '^#' results-end/forces-$group.csv) \
    || fail "forces-$group.csv after --end-time 0.2 and --restart differs from the run without a stop"
done
if "$fluid" endtime.yml --end-time 0.5 > late.log 2> late.err; then fail "--end-time after time.end ran"; fi
grep -q "end-time 0.5 is not after the start (t = 0) and at most time.end = 0.4" late.err || { cat late.err; fail "wrong message for --end-time after time.end"; }
if "$fluid" endtime.yml --end-time soon > bad.log 2> bad.err; then fail "--end-time soon ran"; fi
grep -q "usage: couplet-fluid CASE.yml \[--restart \[FILE\]\] \[--end-time T\]" bad.err || { cat bad.err; fail "no usage for a bad --end-time"; }
python3 make-mesh.py --nx 21 --output other.msh > /dev/null 2>&1 || fail "make-mesh.py --nx 21 failed"
sed 's/file: channel.msh/file: other.msh/; s/results-full/results-other/' restart.yml > other.yml
if "$fluid" other.yml --restart results-full/restart.restart > other.log 2> other.err; then fail "a restart on another mesh ran"; fi
grep -q "the restart file belongs to another mesh" other.err || { cat other.err; fail "wrong message for another mesh"; }
echo "run-restart: the run restarted at 0.2 s gives the same forces (2 x 41 rows) and last frame as the run without a stop"
