#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing of the filters (Testing/Fuzz): the libFuzzer target ffd_fuzz of the instrumented tree
# build-sanitize/ (Scripts/sanitizer-build.sh: clang, -fsanitize=fuzzer-no-link,address,undefined,
# linked against ParaView's gcc-built VTK), run for FUZZ_SECONDS (default 60) from
# Testing/Fuzz/seeds and regressions. Prints the number of executions and how many inputs
# reached each path (surface, bind per binding kind, deform, local updates, refinement, ...),
# so a path that no input reaches any more shows. A crash input is copied to
# Testing/Fuzz/regressions/ (replayed by ctest as Fuzz.Regressions once fixed) and fails the run.
# Run as root on Debian 12.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
seconds=${FUZZ_SECONDS:-60}
build="$root/build-sanitize"
start=$(date +%s)

bash "$root/Scripts/sanitizer-build.sh" ffd_fuzz
echo "== fuzz target built after $(($(date +%s) - start)) s"

# The working corpus starts from the seeds and every regression input; it is kept in the build
# folder between runs, never committed.
corpus="$build/corpus"
artifacts="$build/artifacts"
mkdir -p "$corpus" "$artifacts"
rm -f "$artifacts"/*
# Leaks: LeakSanitizer needs ptrace-free stop-the-world; it is on unless LSan cannot run here
# (Scripts/sanitize.sh finds out the same way).
# No stack is recorded at each allocation (malloc_context_size=0, about 15 % of the time of a
# cheap input): a report then lacks the allocation's stack, which the crash input's replay
# (Fuzz.Regressions under Scripts/sanitize.sh) gives in full.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=${FUZZ_DETECT_LEAKS:-1}:allocator_may_return_null=1:malloc_context_size=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# One fuzzing process a core (libFuzzer's -jobs/-workers), sharing the corpus folder; each
# writes its log, fuzz-N.log, into $logs.
jobs=$(nproc)
logs="$build/fuzz-logs"
rm -rf "$logs"
mkdir -p "$logs"
status=0
(cd "$logs" && "$build/bin/ffd_fuzz" "$corpus" "$root/Testing/Fuzz/seeds" \
  "$root/Testing/Fuzz/regressions" -jobs="$jobs" -workers="$jobs" \
  -max_total_time="$seconds" -rss_limit_mb=3072 -malloc_limit_mb=2048 -timeout=20 \
  -max_len=1024 -print_final_stats=1 -artifact_prefix="$artifacts/" > fuzz.log 2>&1) \
  || status=$?
for log in "$logs"/fuzz-*.log; do
  grep -E "^stat::number_of_executed_units|Done [0-9]+ runs|^FFD fuzz paths:" "$log" || true
done
runs=$(cat "$logs"/fuzz-*.log | sed -n 's/^stat::number_of_executed_units: *//p' |
  awk '{ total += $1 } END { print total }')
echo "== fuzzing: ${runs:-?} executions in $seconds s on $jobs processes," \
  "$(ls "$corpus" | wc -l) inputs in the corpus"
if [ "$status" -ne 0 ] || ls "$artifacts"/* > /dev/null 2>&1; then
  tail -60 "$logs"/fuzz*.log
  for crash in "$artifacts"/*; do
    [ -e "$crash" ] || continue
    cp "$crash" "$root/Testing/Fuzz/regressions/"
    echo "== crash input kept as Testing/Fuzz/regressions/$(basename "$crash")"
  done
  echo "== fuzzing FAILED (exit $status)"
  exit 1
fi
echo "== fuzzing passed after $(($(date +%s) - start)) s in all"
