#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# The full Turek-Hron CSM3 validation (10 s, dt 0.005, 2000 increments; about 1-2 min on
# one core, not part of CI, whose csm3-short covers the first 1.5 s): runs couplet-solid
# on csm3.inp in a fresh directory and checks mean, amplitude and frequency of u_x(A) and
# u_y(A) over the last full period against the benchmark (within 1 %).
#   validate-csm3.sh [COUPLET_SOLID] [WORK_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
solid=${1:-${COUPLET_SOLID:-$here/../../build/adapters/couplet-solid}}
work=${2:-$(mktemp -d /tmp/csm3-XXXXXX)}
mkdir -p "$work"
cp "$here/csm3.inp" "$here/flap-mesh.inp" "$work/"
# Field output of every increment is not needed for the check: keep the trace only.
sed -i 's/^\*NODE FILE$/*NODE FILE, FREQUENCY=100/' "$work/csm3.inp"
cd "$work"
echo "couplet-solid csm3 in $work"
"$solid" csm3 > csm3.log
tail -2 csm3.log
# Reference (../shared/reference/turek-hron.md), m and Hz: u_x -14.305 +- 14.305 [1.0995],
# u_y -63.607 +- 65.160 [1.0995] mm.
python3 "$here/../../tests/integration/solid/check-csm.py" periodic csm3.TIP.csv \
  -14.305e-3 14.305e-3 1.0995 -63.607e-3 65.160e-3 1.0995 0.01
