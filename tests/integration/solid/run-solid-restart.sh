#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet-solid --restart as a program (restart.inp: *STATIC, then a *DYNAMIC step with
# *RESTART, WRITE, FREQUENCY=3 and 8 increments, then a *DYNAMIC step):
#   run-solid-restart.sh SOLID DECK WORK
# 1. WORK/through: couplet-solid JOB, the run through.
# 2. WORK/split: the deck with the *DYNAMIC step cut to half its period (4 of its 8
#    increments; the last step then runs from there, writing rows the restart must drop),
#    then the whole deck with `couplet-solid JOB --restart`: it must say where it restarts
#    (step 2, increment 4), and JOB.dat, the CSV files, JOB.pvd, the VTU frames and the
#    last JOB.restart must equal those of the run through, byte for byte.
# 3. --restart of the run through (its restart file is at the end of its last *RESTART
#    step, and step 3 follows, so it runs step 3 again and must reproduce it); a restart
#    file at the end of the last step, and a missing one, are refused with exit code 1.
set -u
solid=$1 deck=$2 work=$3
job=$(basename "$deck" .inp)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/through" "$work/split" || exit 2

cp "$deck" "$work/through/$job.inp" || exit 2
(cd "$work/through" && "$solid" "$job" >stdout.txt 2>stderr.txt) || fail "the run through failed: $(cat "$work/through/stderr.txt")"
grep -q "restart file: .*$job.restart (t = 1.0625, step 2, increment 8)" "$work/through/stdout.txt" ||
  fail "the run through does not tell where its restart file is: $(tail -3 "$work/through/stdout.txt")"

sed 's/^0.0078125, 0.0625$/0.0078125, 0.03125/' "$deck" >"$work/split/$job.inp" || exit 2
cmp -s "$deck" "$work/split/$job.inp" && fail "the *DYNAMIC data line of $deck was not found"
(cd "$work/split" && "$solid" "$job.inp" >stdout1.txt 2>stderr1.txt) || fail "the first half failed"
cp "$deck" "$work/split/$job.inp" || exit 2
(cd "$work/split" && "$solid" "$job.inp" --restart >stdout2.txt 2>stderr2.txt) ||
  fail "the restart failed: $(cat "$work/split/stderr2.txt")"
cat "$work/split/stdout2.txt"
grep -q "^  restart from $job.restart at t = 1.03125 (step 2, increment 4)$" "$work/split/stdout2.txt" ||
  fail "no line 'restart from $job.restart at t = 1.03125 (step 2, increment 4)'"
for f in "$job.dat" "$job.TIP.csv" "$job.TIP.v.csv" "$job.ROOT.rf.csv" "$job.pvd" "$job.restart" \
         $(cd "$work/through" && ls ./*.vtu); do
  cmp "$work/through/$f" "$work/split/$f" || fail "$f of the restarted run differs from the run through"
done
[ -e "$work/split/$job.restart.tmp" ] && fail "$job.restart.tmp left behind"

# The restart file of the run through is at the end of step 2: step 3 again, same files.
cp "$work/through/$job.dat" "$work/through/$job.dat.first" || exit 2
(cd "$work/through" && "$solid" "$job" --restart "$job.restart" >stdout3.txt 2>stderr3.txt) ||
  fail "the restart at the end of step 2 failed: $(cat "$work/through/stderr3.txt")"
cmp "$work/through/$job.dat" "$work/through/$job.dat.first" || fail "$job.dat changed on a restart that reran step 3"

# Errors: the end of the last step, a missing file.
sed '$s/^\*END STEP$/*RESTART, WRITE\n*END STEP/' "$deck" >"$work/through/last.inp" || exit 2
(cd "$work/through" && "$solid" last >/dev/null 2>&1) || fail "last.inp failed"
(cd "$work/through" && "$solid" last --restart >/dev/null 2>stderr4.txt) && fail "a restart at the end of the job succeeded"
grep -q "^couplet-solid: error: last.restart: the restart file is at t = 1.0859375, the end of step 3, the last step of last.inp: nothing is left to run; add a \*STEP after it to go on from there$" \
  "$work/through/stderr4.txt" || fail "unexpected message: $(cat "$work/through/stderr4.txt")"
(cd "$work/through" && "$solid" "$job" --restart missing.restart >/dev/null 2>stderr5.txt) && fail "a missing restart file was accepted"
grep -q "^couplet-solid: error: cannot read the restart file 'missing.restart': check the path" "$work/through/stderr5.txt" ||
  fail "unexpected message: $(cat "$work/through/stderr5.txt")"
echo "PASS"
