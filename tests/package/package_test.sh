#!/usr/bin/env bash
# The consumer test (as fmt's): install the build into a temporary prefix, move the prefix (it
# must be relocatable), build tests/package/consumer against it with find_package(rtplan), run
# the consumer, and run the installed rtplan, with the consumer's plugin; then build the
# consumer against the build tree (rtplan_DIR=<build>, export()).
#   package_test.sh <cmake> <build dir> <source dir> <generator> <c++ compiler>
set -euo pipefail
cmake="$1"
build="$2"
source="$3"
generator="$4"
cxx="$5"
consumer="$source/tests/package/consumer"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/package_lib.sh"
# Every librtplan_* the program loads comes from under <dir>.
libraries_from() {  # libraries_from <dir> <program>
  local dir="$1" program="$2" line
  local count=0
  while read -r line; do
    [[ "$line" == *"=> $dir/"* ]] || fail "$program loads $line, not from $dir"
    count=$((count + 1))
  done < <(ldd "$program" | grep 'librtplan_')
  [[ $count -gt 0 ]] || fail "$program loads no librtplan_* library"
}

echo "== install into a temporary prefix, then move it"
run_logged "$tmp/install.log" "$cmake" --install "$build" --prefix "$tmp/staging"
mv "$tmp/staging" "$tmp/prefix"
prefix="$tmp/prefix"
config=$(find "$prefix" -name rtplanConfig.cmake)
[[ -n "$config" ]] || fail "no rtplanConfig.cmake under the prefix"
config_dir=$(dirname "$config")
for file in bin/rtplan include/rtplan/framework/plugin.hpp include/rtplan/framework/version.hpp \
  include/rtplan/framework/registry.hpp include/rtplan/builtin.hpp \
  share/rtplan/scripts/report.py share/rtplan/scripts/report_blocks.py share/rtplan/scripts/report_data.py \
  share/rtplan/scripts/report_document.py share/rtplan/scripts/report_figures.py \
  share/rtplan/scripts/report_render.py share/rtplan/scenarios/maze.json \
  share/rtplan/suites/quick.json share/rtplan/suites/paper.json; do
  [[ -e "$prefix/$file" ]] || fail "not installed: $file"
done
for file in rtplanConfigVersion.cmake rtplanTargets.cmake; do
  [[ -e "$config_dir/$file" ]] || fail "not installed: $config_dir/$file"
done
# Neither the prefix it was installed to nor the source or build tree is written anywhere
# (the binaries' debug information names the sources, so only text files are checked for them).
if grep -rlF "$tmp/staging" "$prefix"; then fail "files name the original prefix"; fi
if grep -rlIF -e "$source" -e "$build" "$prefix"; then fail "text files name the source or build tree"; fi

echo "== the installed rtplan"
"$prefix/bin/rtplan" --version | grep -qF "data $prefix/share/rtplan)" ||
  fail "rtplan --version: $("$prefix/bin/rtplan" --version)"
# The whole list, not a pipe into grep -q (which stops reading at its first match: with
# pipefail the rest of a long list would fail to write).
grep -qE '^  fmt_star +batch +builtin' <<<"$("$prefix/bin/rtplan" list)" || fail "rtplan list"
libraries_from "$prefix" "$prefix/bin/rtplan"
# The default plugin folder of the moved prefix: the OMPL bridge (when OMPL was found) loads
# without --plugin and finds rtplan's libraries in the prefix (docs/packaging.md).
ompl_plugin=$(find "$prefix" -path '*/rtplan/plugins/librtplan_ompl.so' | head -n 1)
if [[ -n "$ompl_plugin" ]]; then
  libraries_from "$prefix" "$ompl_plugin"
  grep -q '"planner_origin":"ompl"' <<<"$("$prefix/bin/rtplan" run --scenario wall \
    --planner ompl.RRTConnect --samples 300 --json)" ||
    fail "ompl.RRTConnect from the default plugin folder"
fi

echo "== the consumer against the installed prefix"
run_logged "$tmp/configure.log" "$cmake" -S "$consumer" -B "$tmp/installed" -G "$generator" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
grep -qF "rtplan_DIR:PATH=$config_dir" "$tmp/installed/CMakeCache.txt" ||
  fail "find_package(rtplan) did not find the prefix: $(grep rtplan_DIR "$tmp/installed/CMakeCache.txt")"
run_logged "$tmp/build.log" "$cmake" --build "$tmp/installed"
"$tmp/installed/consumer" | grep -q "^consumer: rtplan .*, range 3.5$" || fail "the consumer"
libraries_from "$prefix" "$tmp/installed/consumer"
plugin="$tmp/installed/libconsumer_plugin.so"
grep -qE '^  consumer_field +consumer_plugin ' <<<"$("$prefix/bin/rtplan" --plugin "$plugin" list)" ||
  fail "the consumer's plugin is not listed"
"$prefix/bin/rtplan" --plugin "$plugin" run --scenario consumer_field --planner fmt_star \
  --samples 200 --experiment 2 --json | grep -q '"status":"reached_goal"' ||
  fail "fmt_star on the consumer's scenario"

echo "== the consumer against the build tree (rtplan_DIR)"
run_logged "$tmp/configure-build.log" "$cmake" -S "$consumer" -B "$tmp/build-tree" \
  -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -Drtplan_DIR="$build"
run_logged "$tmp/build-build.log" "$cmake" --build "$tmp/build-tree" --target consumer
"$tmp/build-tree/consumer" | grep -q "^consumer: rtplan " || fail "the consumer (build tree)"
libraries_from "$build" "$tmp/build-tree/consumer"

echo "package: passed"
