#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# xvfb-run -a for the tests that render: `ffd-xvfb-run.sh [-s SERVER-ARGS] COMMAND...`.
#
# - The server runs with -noreset. By default an X server resets when its last client
#   disconnects, and a connection opened during the reset fails: a pvbatch or pvpython that
#   closes its first display and opens another (ParaView's rendering-capability probe, then the
#   view) then dies with "bad X server connection" and SIGABRT, the more often the busier the
#   machine (ParaView.ExampleState three times running on a loaded one).
# - The search for a free display starts at a random number from 1000 to 8999 instead of at 99,
#   so that two builds on one machine, or a test and the server its predecessor is still
#   stopping, do not meet on one display.
# - Should the server still go away, the run is repeated on another display, up to three times
#   in all, and says so with what the server printed; any other failure fails the test.
set -o pipefail
server_args="-noreset"
if [ "${1:-}" = "-s" ]; then
  server_args="$2 -noreset"
  shift 2
fi
log=$(mktemp)
server_log=$(mktemp)
trap 'rm -f "$log" "$server_log"' EXIT
attempts=3
for attempt in $(seq 1 "$attempts"); do
  start=$((RANDOM % 8000 + 1000))
  : > "$server_log"
  xvfb-run -a -n "$start" -e "$server_log" -s "$server_args" "$@" 2>&1 | tee "$log"
  status=$?
  if [ "$status" -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    exit "$status"
  fi
  echo "== ffd-xvfb-run.sh: the X server went away (bad X server connection), attempt" \
    "$attempt of $attempts; it printed:"
  sed 's/^/==   /' "$server_log"
done
exit "$status"
