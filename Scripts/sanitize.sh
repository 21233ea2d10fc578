#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Memory and undefined-behaviour checks of the filters, after Scripts/run-tests.sh has built
# build/:
# 1. AddressSanitizer + UndefinedBehaviorSanitizer: the instrumented tree build-sanitize/ of
#    Scripts/sanitizer-build.sh (clang; the same tree gives Scripts/fuzz.sh its fuzzer), then
#    every C++ ctest test there (the rendering ones included) with any report fatal.
#    LeakSanitizer is on when it works on this machine (it does not under ptrace); the script
#    checks first.
# 2. Valgrind memcheck where ASan is blind: inside the libraries built without it (OpenSubdiv,
#    Embree, VTK). `ctest -T memcheck -L memcheck` over the normal build/ runs the tests labelled
#    memcheck (Testing/Cxx/CMakeLists.txt, Testing/Fuzz/CMakeLists.txt): the fuzz replay, the
#    bad-input tests, identity, save/load and the small cases of the local updates, which
#    between them call every entry point of those libraries that the filters use, for every
#    binding kind. The CGAL tools are not among them: CGAL's interval arithmetic switches the
#    FPU's rounding mode, which valgrind does not emulate (ASan covers them).
# SANITIZE_SKIP_ASAN=1 runs the valgrind part alone.
# Run as root on Debian 12; installs valgrind when missing. Exits non-zero on any report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
start=$(date +%s)
build="$root/build-sanitize"
jobs=${CMAKE_BUILD_PARALLEL_LEVEL:-2}

# shellcheck source=Scripts/debian-packages.sh
source "$root/Scripts/debian-packages.sh"
install_debian_packages valgrind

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
bash "$root/Scripts/sanitizer-build.sh" SubdivisionFFDCxxTests ffd_fuzz_replay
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
# The installed example is a separate non-instrumented build of its own, and
# Cxx.TestFFDLocalUpdates.Small (valgrind's share) a subset of Cxx.TestFFDLocalUpdates: both
# left out (the subset took 151 s here). Two tests at a time, as valgrind below.
ctest --test-dir "$build" --output-on-failure --no-tests=error -LE long \
  -E '^Cxx\.(InstalledExample|TestFFDLocalUpdates\.Small)$' --timeout 900 --parallel "$jobs"
echo "== ASan + UBSan: all passed after $(($(date +%s) - start)) s"
fi

# --- Valgrind over the normal build ---------------------------------------------------------
# Two tests at a time; valgrind's report fails a test through its exit code.
logs="$root/build/Testing/Temporary"
echo "== valgrind memcheck over the tests labelled memcheck in $root/build"
if ! ctest --test-dir "$root/build" -T memcheck -L memcheck --no-tests=error --output-on-failure \
  --timeout 1800 --parallel "$jobs" \
  --overwrite MemoryCheckCommand="$(command -v valgrind)" \
  --overwrite MemoryCheckCommandOptions="--error-exitcode=99 --leak-check=no --track-origins=no"; then
  for log in "$logs"/MemoryChecker.*.log; do
    [ -s "$log" ] && { echo "--- $log"; tail -40 "$log"; }
  done
  echo "== valgrind FAILED"
  exit 1
fi
echo "== valgrind: clean; sanitize.sh done after $(($(date +%s) - start)) s"
