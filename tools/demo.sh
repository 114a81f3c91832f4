#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The main demo: builds Couplet and runs the perpendicular flap (the preCICE FSI tutorial
# geometry): couplet-fluid and couplet-solid as two processes over loopback sockets,
# parallel-implicit with IQN-ILS, 500 windows; prints the tip displacement against the
# published curves and writes PNG plots into config-examples/perpendicular-flap/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh" "$root/build"
"$root/config-examples/perpendicular-flap/run" --build "$root/build"
