#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The tests: set everything up (Scripts/setup.sh), then run CTest in build/ (C++, pytest and
# pvpython/pvbatch tests; those that render start their own xvfb-run). Tests labelled `long`
# (benchmarks, big meshes) are left out; run them with
#   ctest --test-dir build -L long --output-on-failure
# Further arguments go to ctest, e.g. `bash Scripts/run-tests.sh -R Bind`.
# Exits non-zero if any test fails or if no test is found.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

bash "$root/Scripts/setup.sh"

# Two tests at a time: most of them wait on a ParaView or Python start-up, or on Xvfb, and the
# tests that start X take one lock (Testing/CMakeLists.txt), so those run one at a time.
echo "== running the tests in $root/build"
ctest --test-dir "$root/build" --output-on-failure --no-tests=error \
  -LE long --timeout 600 --parallel 2 "$@"
