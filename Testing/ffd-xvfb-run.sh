#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# xvfb-run -a for the tests that render, with its search for a free display starting at a
# random number from 1000 to 8999 instead of at 99. The X tests run one at a time (RESOURCE_LOCK
# ffd_x_display), but xvfb-run stops its Xvfb without waiting for it to end: the next test, which
# starts at once and takes the same first free number, can lose its server to the one still
# shutting down ("bad X server connection"). A random start gives it another number; it also keeps
# apart the tests of two builds on one machine. Arguments go to xvfb-run.
start=$(( $(od -An -N2 -tu2 /dev/urandom) % 8000 + 1000 ))
exec xvfb-run -a -n "$start" "$@"
