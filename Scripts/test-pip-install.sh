#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `pip install .` as Documentation/install.md tells a user, into a fresh venv, in the build CI
# also uses to test the project without CGAL: one build does both.
#   bash Scripts/test-pip-install.sh [ctest arguments]
# 1. a fresh venv build-pip-venv/ (Scripts/make-venv.sh: Debian's Python, ParaView's VTK,
#    pyvista without PyPI's vtk, pytest);
# 2. `pip install .` into it: scikit-build-core configures and builds CMakeLists.txt in
#    build-pip/ (kept between runs) with SUBDIVFFD_ENABLE_CGAL=OFF and the tests on, and installs
#    the wheel; the tests' Python is that venv's, so they import the installed package;
# 3. CTest in build-pip/ over the tests whose code differs there (label PipBuild, below): every
#    one that does not need CGAL passes, the ones that do are reported skipped.
# Needs the Debian packages of Scripts/setup.sh (run it first). build-pip/ sits beside build/
# so that ccache (Scripts/ccache.sh) gives both the same relative paths and compiles shared
# objects once.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
venv="$root/build-pip-venv"
build="$root/build-pip"

rm -rf "$venv"
bash "$root/Scripts/make-venv.sh" "$venv" --without-app

# shellcheck source=Scripts/ccache.sh
source "$root/Scripts/ccache.sh"
# The compilers CMake picks for build/: scikit-build-core would otherwise set CC and CXX from
# Python's sysconfig (x86_64-linux-gnu-gcc, -g++), another compiler name for ccache, and no
# object of build/ would be reused.
export CC=${CC:-cc} CXX=${CXX:-c++}
echo "== pip install . into $venv (build in $build, CGAL off, tests on)"
# pip 23.0 (Debian 12) spells the scikit-build-core settings --config-settings (no -C).
"$venv/bin/pip" install --no-warn-conflicts "$root" \
  --config-settings=build-dir="$build" \
  --config-settings=cmake.define.SUBDIVFFD_ENABLE_CGAL=OFF \
  --config-settings=cmake.define.BUILD_TESTING=ON \
  --config-settings=cmake.define.SUBDIVFFD_BUILD_BENCHMARK=OFF \
  --config-settings=cmake.define.SUBDIVFFD_VENV_PYTHON="$venv/bin/python"

# Only the tests whose code or set-up differs in this build (label PipBuild, Testing/CMakeLists.txt):
# the Python tests (they import the installed package), the plugin's pipeline and tool tests
# (the plugin without its CGAL proxies), the C++ tests that check against CGAL where it is
# there, and the placeholders of the CGAL tests, reported skipped. Every other test runs the
# same code as in build/, where Scripts/run-tests.sh ran it. Two at a time, as run-tests.sh.
echo "== running the tests in $build"
ctest --test-dir "$build" --output-on-failure --no-tests=error -L PipBuild -LE long \
  --timeout 600 --parallel 2 "$@"
