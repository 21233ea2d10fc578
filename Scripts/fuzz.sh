#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing of vtkFFDControlSurface, vtkFFDBind and vtkFFDDeform (Testing/Fuzz): builds the
# libFuzzer target with clang in build-fuzz/ (our Filters sources instrumented with
# -fsanitize=fuzzer-no-link,address,undefined, linked against ParaView's gcc-built VTK) and runs
# it for FUZZ_SECONDS (default 60) on 2 workers' worth of time, starting from Testing/Fuzz/seeds
# and regressions. Prints the number of executions. A crash input is copied to
# Testing/Fuzz/regressions/ (replayed by ctest as Fuzz.Regressions once fixed) and fails the run.
# Run as root on Debian 12; installs clang-14 and libclang-rt-14-dev when missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
seconds=${FUZZ_SECONDS:-60}
build="$root/build-fuzz"
start=$(date +%s)

packages=(clang-14 libclang-rt-14-dev)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing Debian packages: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

echo "== building the fuzz target in $build"
mkdir -p "$build"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags="$flags -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DBUILD_TESTING=OFF -DSUBDIVFFD_WRAP_PYTHON=OFF -DSUBDIVFFD_BUILD_PLUGIN=OFF \
  -DSUBDIVFFD_BUILD_FUZZER=ON -DPython3_EXECUTABLE=/usr/bin/python3 > "$build/configure.log" \
  || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target ffd_fuzz
echo "== fuzz target built after $(($(date +%s) - start)) s"

# The working corpus starts from the seeds and every regression input; it is kept in the build
# folder between runs, never committed.
corpus="$build/corpus"
artifacts="$build/artifacts"
mkdir -p "$corpus" "$artifacts"
rm -f "$artifacts"/*
# Leaks: LeakSanitizer needs ptrace-free stop-the-world; it is on unless LSan cannot run here
# (Scripts/sanitize.sh finds out the same way).
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=${FUZZ_DETECT_LEAKS:-1}:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
log="$build/fuzz.log"
status=0
"$build/bin/ffd_fuzz" "$corpus" "$root/Testing/Fuzz/seeds" "$root/Testing/Fuzz/regressions" \
  -max_total_time="$seconds" -rss_limit_mb=3072 -malloc_limit_mb=2048 -timeout=20 \
  -max_len=1024 -print_final_stats=1 -artifact_prefix="$artifacts/" > "$log" 2>&1 || status=$?
grep -E "^stat::|Done [0-9]+ runs" "$log" || true
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
echo "== fuzzing: ${runs:-?} executions in $seconds s, $(ls "$corpus" | wc -l) inputs in the corpus"
if [ "$status" -ne 0 ] || ls "$artifacts"/* > /dev/null 2>&1; then
  tail -60 "$log"
  for crash in "$artifacts"/*; do
    [ -e "$crash" ] || continue
    cp "$crash" "$root/Testing/Fuzz/regressions/"
    echo "== crash input kept as Testing/Fuzz/regressions/$(basename "$crash")"
  done
  echo "== fuzzing FAILED (exit $status)"
  exit 1
fi
echo "== fuzzing passed after $(($(date +%s) - start)) s in all"
