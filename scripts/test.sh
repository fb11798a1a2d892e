#!/usr/bin/env bash
# Installs the dependencies, then builds and runs the whole test suite: the ci preset
# (warnings as errors, assertions on), then unless RTPLAN_SKIP_ASAN=1 the sanitizer preset
# (clang 14, ASan + UBSan, which also builds the fuzz targets) and, unless RTPLAN_SKIP_FUZZ=1,
# a short run of every fuzz target from that build (scripts/fuzz.sh, RTPLAN_FUZZ_RUNS
# executions each, default 200000; with RTPLAN_SKIP_ASAN=1 it builds the fuzz preset).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase prints its wall time at the end (CI's budget is about 15 minutes in all).
phases=()
phase() {  # phase NAME COMMAND...
  local name=$1 start=$SECONDS
  shift
  "$@"
  phases+=("$name $((SECONDS - start)) s")
}
phase install-deps scripts/install-deps.sh
jobs=$(nproc)
phase ci-configure cmake --preset ci
phase ci-build cmake --build --preset ci -j "$jobs"
phase ci-test ctest --preset ci -j "$jobs"
phase format scripts/format-check.sh
fuzz_preset=fuzz
if [[ "${RTPLAN_SKIP_ASAN:-0}" != 1 ]]; then
  phase asan-configure cmake --preset asan
  phase asan-build cmake --build --preset asan -j "$jobs"
  # The package tests build and install whole consumer projects: they check the CMake
  # package, not memory safety, and the ci preset runs them already. The safe preset's
  # every-tick invariant check of a 4500-sample trial took 43 s under the sanitizers; the ci
  # preset runs it, and the other RT-FMT invariant tests run here. The pinned records run here
  # too (29 s under the sanitizers): the same seed must give the same trial with clang as with
  # GCC, the compiler that wrote them.
  phase asan-test ctest --preset asan -j "$jobs" \
    -LE 'bench|package|rtplan_rt_fmt_paper_test|rtplan_rt_rrt_star_test' \
    -E 'RtFmtSafePreset.KeepsThePlannerInvariantsOverAMazeExperiment3Trial'
  fuzz_preset=asan
fi
if [[ "${RTPLAN_SKIP_FUZZ:-0}" != 1 ]]; then
  phase fuzz env RTPLAN_FUZZ_PRESET="$fuzz_preset" scripts/fuzz.sh "${RTPLAN_FUZZ_RUNS:-200000}"
fi
echo "test.sh: all passed in $SECONDS s: ${phases[*]/%/;}"
