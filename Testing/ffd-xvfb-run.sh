#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# xvfb-run -a for the tests that render, with its search for a free display starting at a
# random number from 1000 to 8999 instead of at 99, so that two builds on one machine, or a test
# and the server its predecessor is still stopping, do not meet on one display. Arguments go to
# xvfb-run.
#
# About one pvpython or pvbatch run in sixty lost its X server a few seconds in ("bad X server
# connection", then SIGABRT), on a quiet machine too and with either way of choosing the
# display; the cause is not known. Such a run is repeated once, on another display, and says
# so; any other failure, and a second loss of the server, fail the test.
set -o pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2; do
  start=$((RANDOM % 8000 + 1000))
  xvfb-run -a -n "$start" "$@" 2>&1 | tee "$log"
  status=$?
  if [ "$status" -eq 0 ] || [ "$attempt" -eq 2 ] || ! grep -q "bad X server connection" "$log"; then
    exit "$status"
  fi
  echo "== ffd-xvfb-run.sh: the X server went away (bad X server connection): running once more"
done
