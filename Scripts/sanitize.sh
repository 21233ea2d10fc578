#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Memory and undefined-behaviour checks of the three filters (issue 10), after
# Scripts/run-tests.sh has built build/:
# 1. AddressSanitizer + UndefinedBehaviorSanitizer: the module and its C++ tests configured in
#    build-asan/ with -fsanitize=address,undefined (no Python wrapping, no plugin), then every
#    C++ ctest test (the rendering one included) with any report fatal. LeakSanitizer is on
#    when it works on this machine (it does not under ptrace); the script checks first.
# 2. Valgrind memcheck over the non-rendering C++ tests of the normal build/, which also sees
#    reads inside libraries built without ASan (OpenSubdiv, Embree, VTK). Left out: the
#    rendering tests, the 5M-point scale test and the determinism test (60 runs of the same
#    code paths, 40 times slower under valgrind), and the two CGAL tools' tests: CGAL's
#    interval arithmetic switches the FPU's rounding mode, which valgrind does not emulate, so
#    its filtered predicates give wrong answers there (the alpha wrap then divides by zero in
#    GMP, SIGFPE). ASan covers those.
# SANITIZE_SKIP_ASAN=1 runs the valgrind part alone.
# Run as root on Debian 12; installs valgrind when missing. Exits non-zero on any report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
start=$(date +%s)
build="$root/build-asan"
jobs=${CMAKE_BUILD_PARALLEL_LEVEL:-2}

if ! dpkg-query -W -f='${Status}' valgrind 2>/dev/null | grep -q "install ok installed"; then
  echo "== installing Debian packages: valgrind"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends valgrind
fi

if [ "${SANITIZE_SKIP_ASAN:-0}" != 1 ]; then
# --- LeakSanitizer: does it work here? ---------------------------------------------------------
probe=$(mktemp -d)
printf '#include <stdlib.h>\nint main(void) { void* volatile p = malloc(77); p = 0; return 0; }\n' \
  > "$probe/leak.c"
gcc -fsanitize=address -o "$probe/leak" "$probe/leak.c"
probe_output=$(ASAN_OPTIONS=detect_leaks=1 "$probe/leak" 2>&1 || true)
if grep -q "detected memory leaks" <<< "$probe_output"; then
  leaks=1
  echo "== LeakSanitizer works here: leak detection on"
else
  leaks=0
  echo "== LeakSanitizer does not work here (ptrace or sandbox): leak detection off, the rest on"
fi
rm -rf "$probe"

# --- ASan + UBSan build and tests -----------------------------------------------------------
echo "== building the module and C++ tests with -fsanitize=address,undefined in $build"
mkdir -p "$build"
# -g1: line tables only, enough for the file and line of every frame of a report, and a
# quicker build than full debug information (CGAL's templates are most of the build).
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1 -O1"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DBUILD_TESTING=ON -DSUBDIVFFD_WRAP_PYTHON=OFF -DSUBDIVFFD_BUILD_PLUGIN=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 > "$build/configure.log" \
  || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --parallel "$jobs" --target SubdivisionFFDCxxTests ffd_fuzz_replay
echo "== sanitizer build done after $(($(date +%s) - start)) s"

# Leaks of the GL stack (Mesa, X) are not ours: suppressed for the rendering test only.
cat > "$build/lsan.supp" <<'SUPP'
leak:libGLX_mesa
leak:libgallium
leak:swrast_dri
leak:libX11
leak:libEGL_mesa
leak:libLLVM
SUPP
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=$leaks:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$build/lsan.supp:print_suppressions=0"
# The installed example is a separate non-instrumented build of its own: left out. Two tests at
# a time, as valgrind below.
ctest --test-dir "$build" --output-on-failure --no-tests=error -LE long \
  -E 'Cxx.InstalledExample' --timeout 900 --parallel "$jobs"
echo "== ASan + UBSan: all passed after $(($(date +%s) - start)) s"
fi

# --- Valgrind over the normal build ---------------------------------------------------------
# To keep CI within its time, the slowest tests, whose time goes on data size rather than on
# other code (each about 45 times slower under valgrind, over 15 minutes of CI on two workers
# together), run without their large cases or not at all: TestFFDLocalUpdates with --small
# (without its 500,000- and 100,000-point threaded cases), and neither TestFFDAdaptiveRefine
# (most of its time in VTK's cell locator over a 92k-point reference sphere) nor
# TestFFDBlendedBinding and TestFFDBlendedLimit (stretch measurements on three refinements of
# spot, and 16,000-sample segments), whose binding, surface and placement code the other tests
# run (the blended limit binding: TestFFDLocalUpdates --small, TestFFDBadInputLimit,
# TestFFDSaveLoad and the fuzz seeds); ASan + UBSan above run all of them in full.
tests=$(sed -n '/^set(cxx_tests/,/)/p' "$root/Testing/Cxx/CMakeLists.txt" \
  | grep -o 'TestFFD[A-Za-z0-9]*' \
  | grep -vE '^TestFFD([A-Za-z]*Render|Determinism|Scale|AutoControlMesh|BooleanUnion|AdaptiveRefine|BlendedBinding|BlendedLimit)$')
# The slowest first, so that the two workers finish together.
slow="TestFFDMultiresolution TestFFDLimit TestFFDIdentity"
tests="$(for t in $slow; do grep -qx "$t" <<< "$tests" && echo "$t"; done) $(grep -vxF -f <(tr ' ' '\n' <<< "$slow") <<< "$tests")"
logs="$root/build/valgrind"
mkdir -p "$logs"
run_valgrind() {
  local name=$1
  shift
  if valgrind --error-exitcode=99 --leak-check=no --track-origins=no --quiet \
    --suppressions=/dev/null "$@" > "$logs/$name.log" 2>&1; then
    echo "valgrind clean: $name"
  else
    echo "valgrind FAILED: $name (see $logs/$name.log)"
    tail -40 "$logs/$name.log"
    return 1
  fi
}
export -f run_valgrind
export logs root
status=0
{
  for test in $tests; do
    # No trailing blank: xargs -L would join the next line to this one.
    small=$([ "$test" = TestFFDLocalUpdates ] && echo " --small" || true)
    echo "$test $root/build/bin/SubdivisionFFDCxxTests $test$small"
  done
  echo "FuzzRegressions $root/build/bin/ffd_fuzz_replay $root/Testing/Fuzz/regressions $root/Testing/Fuzz/seeds"
} | xargs -P "$jobs" -L 1 bash -c 'run_valgrind "$@"' _ || status=1
if [ "$status" -ne 0 ]; then
  echo "== valgrind FAILED"
  exit 1
fi
echo "== valgrind: clean; sanitize.sh done after $(($(date +%s) - start)) s"
