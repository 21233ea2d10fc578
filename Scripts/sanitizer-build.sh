#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The one instrumented tree, build-sanitize/, shared by Scripts/sanitize.sh and Scripts/fuzz.sh:
# clang with -fsanitize=fuzzer-no-link,address,undefined over the modules, the C++ tests, the
# fuzz replay and the libFuzzer target (no Python wrapping, no plugin), linked against
# ParaView's gcc-built VTK. The fuzzer's coverage instrumentation costs the tests little, and one
# tree instead of a gcc ASan tree beside a clang fuzzer tree compiles every source once.
#   bash Scripts/sanitizer-build.sh [targets...]   (default: the tests, the replay and the fuzzer)
#   bash Scripts/sanitizer-build.sh --packages     (only install what it needs)
# Run as root on Debian 12, after Scripts/setup.sh; installs clang-14 and libclang-rt-14-dev
# when missing. ccache (Scripts/ccache.sh) keeps its objects between runs.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build="$root/build-sanitize"
start=$(date +%s)

# shellcheck source=Scripts/debian-packages.sh
source "$root/Scripts/debian-packages.sh"
install_debian_packages clang-14 libclang-rt-14-dev
[ "${1:-}" != --packages ] || exit 0

# shellcheck source=Scripts/ccache.sh
source "$root/Scripts/ccache.sh"
# -g1: line tables only, enough for the file and line of every frame of a report, and a quicker
# build than full debug information (CGAL's templates are most of the build).
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags="$flags -fno-omit-frame-pointer -g1 -O1"
echo "== configuring the sanitizer tree $build (clang, $flags)"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DBUILD_TESTING=ON -DSUBDIVFFD_ENABLE_CGAL=ON \
  -DSUBDIVFFD_WRAP_PYTHON=OFF -DSUBDIVFFD_BUILD_PLUGIN=OFF \
  -DSUBDIVFFD_BUILD_BENCHMARK=OFF -DSUBDIVFFD_BUILD_FUZZER=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 > "$build/configure.log" \
  || { cat "$build/configure.log"; exit 1; }
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(SubdivisionFFDCxxTests ffd_fuzz_replay ffd_fuzz)
cmake --build "$build" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-2}" --target "${targets[@]}"
echo "== sanitizer tree built after $(($(date +%s) - start)) s"
