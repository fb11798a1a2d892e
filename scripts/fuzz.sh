#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang 14, ASan + UBSan) and runs each one for
# a fixed number of executions over its seed corpus (fuzz/corpus/<target>) and its saved
# regressions (fuzz/regressions/<target>), with its dictionary (fuzz/dict/<target>.dict).
#   scripts/fuzz.sh [runs]      runs per target, default 200000 (docs/fuzzing.md)
# The seed (-seed=1) is fixed, so a run is repeatable; new inputs go to a scratch corpus under
# <build>/corpus/, never into the tree (<build> = build/fuzz, or build/asan with
# RTPLAN_FUZZ_PRESET=asan). A crash leaves <build>/artifacts/<target>/crash-*
# and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-200000}
if ! [[ $runs =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh [runs]" >&2
  exit 2
fi
targets=(scenario suite record map_image)
# RTPLAN_FUZZ_PRESET=asan reuses the sanitizer preset's build (clang 14, the same
# instrumentation plus the tests; scripts/test.sh builds it once for both); default: fuzz.
preset=${RTPLAN_FUZZ_PRESET:-fuzz}
if [[ $preset != fuzz && $preset != asan ]]; then
  echo "scripts/fuzz.sh: RTPLAN_FUZZ_PRESET must be fuzz or asan, not '$preset'" >&2
  exit 2
fi
build=build/$preset
cmake --preset "$preset" >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/rtplan_fuzz_}"
for target in "${targets[@]}"; do
  work=$build/corpus/$target
  artifacts=$build/artifacts/$target
  rm -rf "$work" "$artifacts"
  mkdir -p "$work" "$artifacts"
  corpora=("fuzz/corpus/$target")
  if [[ -d fuzz/regressions/$target ]]; then corpora+=("fuzz/regressions/$target"); fi
  start=$SECONDS
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: a blow-up is a failure.
  "$build"/fuzz/rtplan_fuzz_"$target" -runs="$runs" -seed=1 -timeout=10 -rss_limit_mb=2048 \
    -dict="fuzz/dict/$target.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
    "$work" "${corpora[@]}" >"$build/$target.log" 2>&1 || {
    tail -n 40 "$build/$target.log" >&2
    echo "fuzz: $target FAILED; the input is in $artifacts/ (log: $build/$target.log)" >&2
    exit 1
  }
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/$target.log")
  echo "fuzz: $target: ${executed:-?} executions in $((SECONDS - start)) s, no crash"
done
