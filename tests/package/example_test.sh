#!/usr/bin/env bash
# The out-of-tree example (examples/plugin) as a new user builds it: install rtplan into a
# temporary prefix, configure and build the example with find_package(rtplan) only, run its
# tests (the conformance macro for its planner, its generator's checks), then run its
# two-planner suite through the installed `rtplan --plugin` and check that the report shows
# the plugin's planner, its origin and its scene; then time the planner with `rtplan bench`.
#   example_test.sh <cmake> <ctest> <build dir> <source dir> <generator> <c++ compiler>
set -euo pipefail
cmake="$1"
ctest="$2"
build="$3"
source="$4"
generator="$5"
cxx="$6"
example="$source/examples/plugin"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/package_lib.sh"

echo "== install rtplan into a temporary prefix"
prefix="$tmp/prefix"
run_logged "$tmp/install.log" "$cmake" --install "$build" --prefix "$prefix"

echo "== configure, build and test the example against it"
run_logged "$tmp/configure.log" "$cmake" -S "$example" -B "$tmp/example" -G "$generator" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
run_logged "$tmp/build.log" "$cmake" --build "$tmp/example"
run_logged "$tmp/ctest.log" "$ctest" --test-dir "$tmp/example" --output-on-failure
grep -q "100% tests passed" "$tmp/ctest.log" || fail "the example's tests: $(tail -5 "$tmp/ctest.log")"
grep -q "PlannerContract" "$tmp/ctest.log" ||
  grep -q "Example/PlannerContract" <("$ctest" --test-dir "$tmp/example" -N) ||
  fail "the conformance tests are not among the example's tests"

plugin="$tmp/example/librtplan_example_plugin.so"
[[ -f "$plugin" ]] || fail "no $plugin"

echo "== the installed rtplan lists the plugin's planner and scenario"
"$prefix/bin/rtplan" --plugin "$plugin" list >"$tmp/list"
grep -qE '^  plain_rrt +batch +rtplan_example ' "$tmp/list" || fail "plain_rrt is not listed: $(cat "$tmp/list")"
grep -qE '^  slalom +rtplan_example ' "$tmp/list" || fail "slalom is not listed: $(cat "$tmp/list")"

echo "== the example's suite through the installed rtplan, with its report"
run_logged "$tmp/suite.log" "$prefix/bin/rtplan" --plugin "$plugin" experiment \
  "$example/suite.json" --out "$tmp/results" --quiet
grep -q "0 errors" "$tmp/suite.log" || fail "the suite had errors: $(cat "$tmp/suite.log")"
for file in trials.jsonl summary.json report.html; do
  [[ -s "$tmp/results/$file" ]] || fail "the suite wrote no $file"
done
grep -q '"planner_origin":"rtplan_example"' "$tmp/results/trials.jsonl" ||
  fail "the records do not say that plain_rrt came from the plugin"
grep -q "plain_rrt" "$tmp/results/report.html" || fail "the report does not show plain_rrt"
grep -q "rtplan_example" "$tmp/results/report.html" || fail "the report does not show the plugin"
grep -q "slalom" "$tmp/results/report.html" || fail "the report does not show the slalom scene"

echo "== the installed rtplan times the plugin's planner (rtplan bench)"
run_logged "$tmp/bench.log" "$prefix/bin/rtplan" bench --plugin "$plugin" --planner plain_rrt \
  --scenario slalom --samples 3000 --benchmark_min_time=0.01 \
  --benchmark_out="$tmp/bench.json" --benchmark_out_format=json
for case in setup iterate/env=slalom/samples=3000/phase=expansion \
  tick/env=slalom/samples=3000/phase=expansion tick/env=slalom/samples=3000/phase=steady; do
  grep -q "\"name\": \"plain_rrt/${case}" "$tmp/bench.json" ||
    fail "rtplan bench did not time plain_rrt/$case: $(cat "$tmp/bench.log")"
done
if grep -q '"error_occurred": true' "$tmp/bench.json"; then
  fail "a bench case of plain_rrt failed: $(cat "$tmp/bench.log")"
fi

echo "example: passed"
