#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# xvfb-run -a for the tests that render, with its search for a free display starting at a
# random number from 1000 to 8999 instead of at 99, so that two builds on one machine, or a test
# and the server its predecessor is still stopping, do not meet on one display. Arguments go to
# xvfb-run.
#
# About one pvpython or pvbatch run in sixty loses its X server a few seconds in ("bad X server
# connection", then SIGABRT), on a quiet machine too and with either way of choosing the
# display; the cause is not known, and one CI run met it twice in a row in one test. Such a run
# is repeated, on another display, up to three times in all, and says so with what the X server
# printed; any other failure, and a third loss of the server, fail the test.
set -o pipefail
log=$(mktemp)
server_log=$(mktemp)
trap 'rm -f "$log" "$server_log"' EXIT
attempts=3
for attempt in $(seq 1 "$attempts"); do
  start=$((RANDOM % 8000 + 1000))
  : > "$server_log"
  xvfb-run -a -n "$start" -e "$server_log" "$@" 2>&1 | tee "$log"
  status=$?
  if [ "$status" -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    exit "$status"
  fi
  echo "== ffd-xvfb-run.sh: the X server went away (bad X server connection), attempt" \
    "$attempt of $attempts; it printed:"
  sed 's/^/==   /' "$server_log"
done
exit "$status"
