#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The main demo: builds Couplet and couples two solver dummies over loopback sockets
# (serial-implicit scheme with IQN-ILS, non-matching meshes mapped nearest-neighbor).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh" "$root/build"
"$root/config-examples/solverdummy/run" --build "$root/build"
