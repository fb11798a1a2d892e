#!/usr/bin/env bash
# Installs the dependencies, then builds and runs the whole test suite: the ci preset
# (warnings as errors, assertions on), unless RTPLAN_SKIP_FUZZ=1 a short run of every fuzz
# target (scripts/fuzz.sh, RTPLAN_FUZZ_RUNS executions each, default 200000), and unless
# RTPLAN_SKIP_ASAN=1 the sanitizer preset.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
cmake --preset ci
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"
scripts/format-check.sh
if [[ "${RTPLAN_SKIP_FUZZ:-0}" != 1 ]]; then
  scripts/fuzz.sh "${RTPLAN_FUZZ_RUNS:-200000}"
fi
if [[ "${RTPLAN_SKIP_ASAN:-0}" != 1 ]]; then
  cmake --preset asan
  cmake --build --preset asan -j "$jobs"
  # The package tests build and install whole consumer projects: they check the CMake
  # package, not memory safety, and the ci preset runs them already.
  ctest --preset asan -j "$jobs" -LE 'bench|package|rtplan_rt_fmt_paper_test|rtplan_rt_rrt_star_test|rtplan_pinned_records_test'
fi
