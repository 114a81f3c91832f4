#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# Runs couplet-solid on one deck in a fresh work directory and checks the outcome.
#   run-solid.sh cantilever SOLID DECK WORK EXPECTED_UY TOLERANCE
#     exit 0; JOB.TIP.csv with header time,node,ux,uy,uz and one row whose uy is within
#     the relative TOLERANCE of EXPECTED_UY; JOB.ROOT.rf.csv, JOB.1.vtu, JOB.pvd written;
#     JOB.dat in ccx's layout (data/cantilever.ccx.dat, written by CalculiX 2.20).
#   run-solid.sh cantilever-stress SOLID DECK WORK
#     the cantilever with "*EL FILE / S, E" added: S, Mises and E in JOB.1.vtu, nodal S
#     and E within 5e-4 of ccx's (data/cantilever-elfile.ccx-nodal.csv), and the bending
#     stress at mid-span (x = 5 m) on the top and bottom fibres (nodes 305 and 221) within
#     0.5 % of beam theory, sigma_xx = +-P (L - x) (h/2) / I = +-3e6 Pa.
#   run-solid.sh elfile SOLID DECK WORK
#     *EL FILE S, E on two distorted C3D8: the VTU arrays, nodal S and E against ccx's
#     (data/elfile.ccx-nodal.csv), JOB.dat against ccx's (data/elfile.ccx.dat).
#   run-solid.sh case SOLID DECK WORK
#     a shipped case: the deck and the files it includes (*INCLUDE, INPUT=) are copied,
#     couplet-solid must exit 0, then the command in $CHECK runs in the work directory
#     (python3 check-csm.py ...) and decides.
#   run-solid.sh unsupported SOLID DECK WORK MESSAGE_REGEX
#     exit code 1 and "couplet-solid: error: JOB.inp:LINE: MESSAGE" on stderr.
set -u
mode=$1 solid=$2 deck=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
check="python3 $here/check-output.py"
data=$here/data
job=$(basename "$deck" .inp)
[ "$mode" = cantilever-stress ] && job=cantilever-elfile
rm -rf "$work" && mkdir -p "$work" || exit 2
if [ "$mode" = cantilever-stress ]; then
  sed 's/^\*END STEP/*EL FILE\nS, E\n*END STEP/' "$deck" >"$work/$job.inp" || exit 2
else
  cp "$deck" "$work/$job.inp" || exit 2
fi
if [ "$mode" = case ]; then
  for inc in $(sed -n 's/^\*INCLUDE, *INPUT=\([^ ,]*\).*/\1/Ip' "$deck"); do
    cp "$(dirname "$deck")/$inc" "$work/" || exit 2
  done
fi
cd "$work" || exit 2
fail() { echo "FAIL: $*"; exit 1; }

"$solid" "$job" >stdout.txt 2>stderr.txt
rc=$?
cat stdout.txt stderr.txt

if [ "$mode" = unsupported ]; then
  [ $rc -eq 1 ] || fail "expected exit code 1, got $rc"
  message=$5
  grep -Eq "^couplet-solid: error: $job\.inp:[0-9]+: $message" stderr.txt ||
    fail "stderr lacks the message /$message/ with file:line"
  echo "PASS"
  exit 0
fi
[ $rc -eq 0 ] || fail "couplet-solid exited with $rc"

case $mode in
case)
  python3 $CHECK || exit 1
  exit 0
  ;;
cantilever-stress)
  $check arrays "$job.1.vtu" U:3 RF:3 S:6 Mises:1 E:6 || exit 1
  $check nodal "$job.1.vtu" "$data/cantilever-elfile.ccx-nodal.csv" 5e-4 || exit 1
  $check value "$job.1.vtu" S 0 305 3e6 0.005 || exit 1
  $check value "$job.1.vtu" S 0 221 -3e6 0.005 || exit 1
  echo "PASS"
  exit 0
  ;;
elfile)
  $check arrays "$job.1.vtu" U:3 S:6 Mises:1 E:6 || exit 1
  $check nodal "$job.1.vtu" "$data/elfile.ccx-nodal.csv" 5e-4 || exit 1
  $check dat "$job.dat" "$data/elfile.ccx.dat" 1e-5 || exit 1
  grep -q '<Collection>' "$job.pvd" || fail "$job.pvd is not a collection"
  echo "PASS"
  exit 0
  ;;
esac

expected=$5 tolerance=$6
for f in "$job.TIP.csv" "$job.ROOT.rf.csv" "$job.1.vtu" "$job.pvd" "$job.dat"; do
  [ -s "$f" ] || fail "$f was not written"
done
[ "$(head -n 1 "$job.TIP.csv")" = "time,node,ux,uy,uz" ] || fail "bad header in $job.TIP.csv"
[ "$(head -n 1 "$job.ROOT.rf.csv")" = "time,node,rfx,rfy,rfz" ] || fail "bad header in $job.ROOT.rf.csv"
[ "$(wc -l < "$job.TIP.csv")" -eq 2 ] || fail "expected one row (one tip node, one output time)"
awk -F, -v ex="$expected" -v tol="$tolerance" 'NR == 2 {
  e = $4 / ex - 1; if (e < 0) e = -e
  printf "tip uy %.6g, Timoshenko %.6g, relative error %.3e (tolerance %g)\n", $4, ex, e, tol
  exit !(e < tol) }' "$job.TIP.csv" || fail "tip deflection outside the tolerance"
awk -F, 'NR > 1 { s += $4 } END { printf "sum of root reactions rfy %.9g\n", s; exit !(s > 99999.99 && s < 100000.01) }' \
  "$job.ROOT.rf.csv" || fail "root reactions do not balance the tip load 1e5 N"
$check arrays "$job.1.vtu" U:3 RF:3 || exit 1
$check dat "$job.dat" "$data/cantilever.ccx.dat" 1e-5 || exit 1
echo "PASS"
