#!/usr/bin/env bash
# `rtplan diff` end to end: records that differ only in CPU time are the same trials (exit 0);
# a changed result, or a trial in one file only, is named with the field and both values
# (exit 1); --ignore leaves a field out; suite records match by their key; bad input is one
# line on stderr and exit 2.
#   diff_test.sh <rtplan>
set -uo pipefail
rtplan="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# check, expect_error, finish
source "$(dirname "$0")/check_lib.sh"

# Two runs of the same two trials: their CPU-time fields differ, nothing else.
for i in 1 2; do
  : >"$tmp/run$i.jsonl"
  for preset in reference_code safe; do
    "$rtplan" run --scenario maze --planner rt_fmt --samples 400 --seed 5 --experiment 3 \
      --time-limit 4 --set preset=$preset --json >>"$tmp/run$i.jsonl" ||
      echo "FAIL: rtplan run ($preset) exited non-zero"
  done
done
check "the two runs measured different CPU times" python3 - "$tmp/run1.jsonl" "$tmp/run2.jsonl" <<'PY'
import json, sys
a, b = ([json.loads(l) for l in open(p)] for p in sys.argv[1:])
sys.exit(0 if any(x["total_cpu_s"] != y["total_cpu_s"] for x, y in zip(a, b)) else 1)
PY
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/run2.jsonl" >"$tmp/same.txt"
code=$?  # before the description, whose $(...) would reset $?
check "the same trials: exit 0 ($(cat "$tmp/same.txt"))" test "$code" -eq 0
check "2 trials identical" grep -q '^2 trials identical, 0 differ, 0 only in the first file, 0 only in the second' "$tmp/same.txt"

# A changed result, a changed nested CPU field (ignored), and a trial only in one file.
python3 - "$tmp/run2.jsonl" "$tmp/changed.jsonl" "$tmp/one.jsonl" "$tmp/cpu.jsonl" <<'PY'
import json, sys
src, changed, one, cpu = sys.argv[1:]
records = [json.loads(l) for l in open(src)]
c = json.loads(json.dumps(records))
c[1]["executed_cost"] += 0.25
c[1]["ticks"] += 1
open(changed, "w").write("".join(json.dumps(r) + "\n" for r in c))
open(one, "w").write(json.dumps(records[0]) + "\n")
m = json.loads(json.dumps(records))
m[0]["tick_cpu_max_us"] = 1e9
m[0]["legs"][0]["planning_cpu_s"] = 123.0
open(cpu, "w").write("".join(json.dumps(r) + "\n" for r in m))
PY
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/cpu.jsonl" >"$tmp/cpu.txt"
code=$?  # before the description, whose $(...) would reset $?
check "CPU-time fields at any depth are left out: exit 0 ($(cat "$tmp/cpu.txt"))" test "$code" -eq 0
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/changed.jsonl" >"$tmp/changed.txt"
check "a changed result: exit 1" test $? -eq 1
check "the changed trial is named, with the field and both values" python3 - "$tmp/changed.txt" "$tmp/run1.jsonl" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
before = [json.loads(l) for l in open(sys.argv[2])][1]
want = ["1 trials identical, 1 differ", "differs: maze/rt_fmt/exp3/n400/seed5 (line 2) (2 fields)",
        f"  /executed_cost: {json.dumps(before['executed_cost'])} -> "]
sys.exit(0 if all(w in text for w in want) and "/ticks: " in text else 1)
PY
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/changed.jsonl" --ignore executed_cost --ignore ticks \
  >"$tmp/ignored.txt"
code=$?  # before the description, whose $(...) would reset $?
check "--ignore leaves those fields out: exit 0 ($(cat "$tmp/ignored.txt"))" test "$code" -eq 0
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/one.jsonl" >"$tmp/one.txt"
check "a trial in the first file only: exit 1" test $? -eq 1
check "it is listed" grep -q 'only in .*run1.jsonl: maze/rt_fmt/exp3/n400/seed5 (line 2)' "$tmp/one.txt"

# Suite records match by their key, whatever their order.
printf '{"format": "rtplan-suite/1", "name": "d", "scenarios": ["wall"], "experiments": [2],
  "samples": [300], "repetitions": 2, "planners": [{"planner": "fmt_star"}]}' >"$tmp/suite.json"
mkdir -p "$tmp/data/scripts"  # a stand-in report script: the test needs only the trials
printf 'import pathlib, sys\npathlib.Path(sys.argv[1], "report.html").write_text("stand-in")\n' \
  >"$tmp/data/scripts/report.py"
RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/suite.json" --out "$tmp/suite_out" \
  --jobs 2 --quiet --no-replays >/dev/null 2>"$tmp/suite.err"
check "the suite ran ($(tail -c 300 "$tmp/suite.err"))" test -s "$tmp/suite_out/trials.jsonl"
tac "$tmp/suite_out/trials.jsonl" >"$tmp/reversed.jsonl"
"$rtplan" diff "$tmp/suite_out/trials.jsonl" "$tmp/reversed.jsonl" >"$tmp/suite.txt"
code=$?  # before the description, whose $(...) would reset $?
check "suite records in another order: exit 0 ($(cat "$tmp/suite.txt"))" test "$code" -eq 0

# Bad input.
expect_error "nothing.jsonl: cannot open the file" diff "$tmp/nothing.jsonl" "$tmp/run1.jsonl"
printf '{"planner": "rt_fmt"\n' >"$tmp/cut.jsonl"
expect_error "cut.jsonl:1: not a JSON object" diff "$tmp/run1.jsonl" "$tmp/cut.jsonl"
printf '{"planner": "rt_fmt"}\n' >"$tmp/partial.jsonl"
expect_error "partial.jsonl:1: /scenario: missing" diff "$tmp/partial.jsonl" "$tmp/run1.jsonl"
cat "$tmp/run1.jsonl" "$tmp/run1.jsonl" >"$tmp/twice.jsonl"
expect_error "twice.jsonl:3: the trial of line 1 again" diff "$tmp/run1.jsonl" "$tmp/twice.jsonl"
expect_error "after is required" diff "$tmp/run1.jsonl"
expect_error "a directory, not a file of trial records" diff "$tmp" "$tmp/run1.jsonl"
expect_error "/dev/zero: not a regular file or a pipe" diff "$tmp/run1.jsonl" /dev/zero
"$rtplan" diff "$tmp/run1.jsonl" "$tmp/changed.jsonl" >/dev/full 2>"$tmp/full.err"
code=$?  # a report that cannot be written is an error, even when the files differ
check "a full disk: exit 2 ($(cat "$tmp/full.err"))" test "$code" -eq 2
check "a full disk: the message says so" grep -q 'cannot write the standard output' "$tmp/full.err"
"$rtplan" diff <(cat "$tmp/run1.jsonl") "$tmp/run2.jsonl" >"$tmp/pipe.txt"
check "a pipe is read: exit 0" test $? -eq 0

finish cli.diff
