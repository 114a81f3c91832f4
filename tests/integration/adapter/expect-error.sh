#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# expect-error.sh WORKDIR REGEX PROGRAM ARGS...
#   Runs PROGRAM ARGS... in WORKDIR (made afresh); it must end with exit code 1 and a message
#   on stderr that matches the extended regular expression REGEX.
set -uo pipefail
work=$1 expect=$2
shift 2
rm -rf "$work"
mkdir -p "$work"
cd "$work"
"$@" > out 2> err
code=$?
cat err
if [ "$code" -ne 1 ]; then
  echo "expect-error: exit code $code, expected 1: $*"; exit 1
fi
grep -Eq "$expect" err || { echo "expect-error: stderr does not match: $expect"; exit 1; }
