#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# xvfb-run -a for the tests that render: `ffd-xvfb-run.sh [-s SERVER-ARGS] COMMAND...`.
#
# - The server runs with -noreset. By default an X server resets when its last client
#   disconnects, and a connection opened during the reset fails: a pvbatch or pvpython that
#   closes its first display and opens another (ParaView's rendering-capability probe, then the
#   view) then dies with "bad X server connection" and SIGABRT, the more often the busier the
#   machine (ParaView.ExampleState three times running on a loaded one; 19 of 300 connections
#   in a row failed without -noreset, none with it).
# - The search for a free display starts at a random number from 1000 to 8999 instead of at 99,
#   so that two builds on one machine, or a test and the server its predecessor is still
#   stopping, do not meet on one display.
server_args="-noreset"
if [ "${1:-}" = "-s" ]; then
  server_args="$2 -noreset"
  shift 2
fi
exec xvfb-run -a -n "$((RANDOM % 8000 + 1000))" -s "$server_args" "$@"
