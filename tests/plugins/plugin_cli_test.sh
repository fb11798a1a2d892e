#!/usr/bin/env bash
# The rtplan command line with runtime plugins: --plugin (before and after the subcommand),
# RTPLAN_PLUGIN_PATH, a suite that names its plugins relative to itself, the records' origin
# fields; and every refusal (missing file, not a plugin, another ABI, a taken name) as one
# line on stderr naming the library, exit code 2.
#   plugin_cli_test.sh <rtplan> <test plugin> <wrong-ABI plugin> <clashing plugin> <a non-plugin .so>
set -uo pipefail
rtplan="$1"
plugin="$2"
wrong_abi="$3"
clashing="$4"
not_plugin="$5"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# check, expect_error, finish
source "$(dirname "$0")/../cli/check_lib.sh"

version=$("$rtplan" --version | sed -E 's/^rtplan ([^ ]+) .*/\1/')
abi=$("$rtplan" --version | sed -E 's/.*plugin ABI version ([0-9]+).*/\1/')

# list and describe show the plugin's entries with their origin; --plugin works on either
# side of the subcommand.
"$rtplan" --plugin "$plugin" list >"$tmp/list1"
"$rtplan" list --plugin "$plugin" >"$tmp/list2"
check "list shows the plugin's planner with its origin" \
  grep -qE '^  straight_line +batch +test_plugin +drives straight' "$tmp/list1"
check "list shows the plugin's scenario with its origin" \
  grep -qE '^  open_field +test_plugin ' "$tmp/list1"
check "list shows the built-ins as builtin" grep -qE '^  fmt_star +batch +builtin ' "$tmp/list1"
check "list shows the loaded plugin" \
  grep -qE "^  test_plugin +1\.2\.3 +/.*\(built against rtplan $version\)" "$tmp/list1"
check "--plugin after the subcommand" cmp -s "$tmp/list1" "$tmp/list2"
check "list without plugins has no plugin section" \
  bash -c "! RTPLAN_DEFAULT_PLUGIN_DIR= '$rtplan' list | grep -qE 'straight_line|^plugins:'"
# The default plugin folder (docs/packaging.md): every *.so there loads without --plugin.
mkdir -p "$tmp/defaults"
cp "$plugin" "$tmp/defaults/"
check "a plugin in the default folder loads without --plugin" \
  bash -c "RTPLAN_DEFAULT_PLUGIN_DIR='$tmp/defaults' '$rtplan' list | grep -qE '^  straight_line +batch +test_plugin '"
check "--version names the default plugin folder" \
  bash -c "RTPLAN_DEFAULT_PLUGIN_DIR='$tmp/defaults' '$rtplan' --version | grep -qF 'default plugins $tmp/defaults;'"
check "an empty RTPLAN_DEFAULT_PLUGIN_DIR turns the default folder off" \
  bash -c "RTPLAN_DEFAULT_PLUGIN_DIR= '$rtplan' --version | grep -qF 'default plugins off;'"
check "describe names the plugin" \
  bash -c "'$rtplan' describe straight_line --plugin '$plugin' | grep -q '^planner straight_line (batch, plugin test_plugin 1.2.3, /'"

# A trial of the plugin's planner on the plugin's scenario, through the CLI.
"$rtplan" run --plugin "$plugin" --planner straight_line --scenario open_field --experiment 2 \
  --json >"$tmp/run.json"
check "the plugin's planner reaches the goal" grep -q '"status":"reached_goal"' "$tmp/run.json"
check "the record names the plugin" grep -q '"planner_origin":"test_plugin"' "$tmp/run.json"
check "the record has the plugin's version" grep -q '"planner_version":"1.2.3"' "$tmp/run.json"
"$rtplan" run --planner fmt_star --scenario wall --samples 300 --json >"$tmp/builtin.json"
check "a built-in's record says builtin" grep -q '"planner_origin":"builtin"' "$tmp/builtin.json"
check "a built-in's record has the rtplan version" \
  grep -q "\"planner_version\":\"$version\"" "$tmp/builtin.json"

# RTPLAN_PLUGIN_PATH: a directory (its *.so files) or a file, colon-separated.
mkdir -p "$tmp/path"
cp "$plugin" "$tmp/path/libtest.so"
check "RTPLAN_PLUGIN_PATH directory" \
  bash -c "RTPLAN_PLUGIN_PATH='$tmp/path' '$rtplan' list | grep -q '^  straight_line'"
check "RTPLAN_PLUGIN_PATH file with empty entries" \
  bash -c "RTPLAN_PLUGIN_PATH=':$plugin:' '$rtplan' list | grep -q '^  straight_line'"
check "the same file from RTPLAN_PLUGIN_PATH and --plugin loads once" \
  bash -c "RTPLAN_PLUGIN_PATH='$plugin' '$rtplan' --plugin '$plugin' list | grep -q '^  straight_line'"

# A suite that names its plugin relative to itself, run from another working directory.
mkdir -p "$tmp/suite/lib" "$tmp/elsewhere"
cp "$plugin" "$tmp/suite/lib/libtest.so"
cat >"$tmp/suite/plugin_suite.json" <<'EOF'
{
  "format": "rtplan-suite/1",
  "name": "plugin_suite",
  "plugins": ["lib/libtest.so"],
  "scenarios": ["open_field"],
  "experiments": [2],
  "samples": [100],
  "repetitions": 2,
  "planners": [{"planner": "straight_line"}, {"planner": "fmt_star"}]
}
EOF
(cd "$tmp/elsewhere" && "$rtplan" experiment ../suite/plugin_suite.json --out "$tmp/results" \
  --quiet --jobs 1 >/dev/null 2>"$tmp/experiment.err")
check "the suite with a plugin runs ($(cat "$tmp/experiment.err"))" test -s "$tmp/results/trials.jsonl"
check "the suite's records name the plugin" \
  test "$(grep -c '"planner_origin":"test_plugin"' "$tmp/results/trials.jsonl")" -eq 2
check "the suite's built-in records say builtin" \
  test "$(grep -c '"planner_origin":"builtin"' "$tmp/results/trials.jsonl")" -eq 2
check "the suite's plugin trials reached the goal" \
  test "$(grep '"planner":"straight_line"' "$tmp/results/trials.jsonl" | grep -c '"status":"reached_goal"')" -eq 2

# Refusals: one line, exit code 2, naming the library and the problem.
expect_error "plugin '$tmp/none.so': no such file" --plugin "$tmp/none.so" list
expect_error "plugin '$not_plugin': not an rtplan plugin: it does not define the symbol 'rtplan_plugin_info'" \
  --plugin "$not_plugin" list
printf 'not a library\n' >"$tmp/libtext.so"
expect_error "plugin '$tmp/libtext.so': cannot load the library: " --plugin "$tmp/libtext.so" list
expect_error "plugin '$wrong_abi': plugin ABI version 1, but rtplan $version loads ABI version $abi only" \
  list --plugin "$wrong_abi"
expect_error "plugin '$clashing': clashing_plugin 0.1.0: planner 'fmt_star' is already registered by builtin" \
  --plugin "$clashing" list
expect_error "plugin '$tmp/path/libtest.so': a plugin named 'test_plugin' is already loaded" \
  --plugin "$plugin" --plugin "$tmp/path/libtest.so" list
RTPLAN_PLUGIN_PATH="$tmp/nothing" expect_error "RTPLAN_PLUGIN_PATH: plugin '$tmp/nothing': no such file" list
# The plugin's factory rejects a parameter: its ConfigError crosses into the host.
expect_error "max_length (1) is shorter than the start-goal distance" \
  run --plugin "$plugin" --planner straight_line --scenario open_field --set max_length=1
expect_error "unknown planner 'straight_line'" run --planner straight_line --scenario wall
sed 's#lib/libtest.so#lib/libmissing.so#' "$tmp/suite/plugin_suite.json" >"$tmp/suite/missing.json"
expect_error "$tmp/suite/missing.json: /plugins: plugin '$tmp/suite/lib/libmissing.so': no such file" \
  experiment "$tmp/suite/missing.json" --out "$tmp/r2"
sed 's#\["lib/libtest.so"\]#"lib/libtest.so"#' "$tmp/suite/plugin_suite.json" >"$tmp/suite/scalar.json"
expect_error "scalar.json: /plugins: expected an array" experiment "$tmp/suite/scalar.json" --out "$tmp/r3"
sed 's#"plugins": \["lib/libtest.so"\],##' "$tmp/suite/plugin_suite.json" >"$tmp/suite/none.json"
expect_error "/scenarios/0: 'open_field' is neither a registered scenario" experiment "$tmp/suite/none.json" --out "$tmp/r4"

finish "cli.plugins"
