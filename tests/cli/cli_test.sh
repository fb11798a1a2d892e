#!/usr/bin/env bash
# End-to-end checks of the rtplan command line: bad input gives one line on stderr and exit
# code 2, never a crash; good input gives a record; the same seed gives the same record.
set -uo pipefail
rtplan="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check_lib.sh"

expect_error "unknown scenario 'nowhere'" run --scenario nowhere --planner fmt_star
expect_error "unknown planner 'fmt'" run --scenario maze --planner fmt
expect_error "unknown parameter 'gama_s'" run --scenario maze --planner fmt_star --set gama_s=1
expect_error "expected key=value" run --scenario maze --planner fmt_star --set gamma_s
expect_error "--planner 'fmt_star:gamma_s=1.2': parameter 'gamma_s' is set twice" run \
  --scenario maze --planner fmt_star:gamma_s=1.2 --set gamma_s=1.3
expect_error "no parameters after ':'" run --scenario maze --planner fmt_star:
expect_error "parameter 'gamma_s': expected a number" run --scenario maze --planner fmt_star:gamma_s=x
expect_error "must be in" run --scenario maze --planner fmt_star --set gamma_s=-3
expect_error "experiment" run --scenario maze --planner fmt_star --experiment 4
expect_error "samples" run --scenario maze --planner fmt_star --samples 0
expect_error "samples" run --scenario maze --planner fmt_star --samples abc
expect_error "" run --planner fmt_star
expect_error "" frobnicate
expect_error "unknown planner or scenario" describe nothing
printf '{"format": "rtplan-scenario/1", "name": ' >"$tmp/broken.json"
expect_error "broken.json" run --scenario "$tmp/broken.json" --planner fmt_star
expect_error "cannot read the suite file" experiment "$tmp/none.json" --out "$tmp/out"
expect_error "expected I/N" experiment bench/suites/quick.json --out "$tmp/out" --shard 5/2
printf '{"format": "rtplan-suite/1", "name": "x"}' >"$tmp/suite.json"
expect_error "suite.json: /scenarios: missing" experiment "$tmp/suite.json" --out "$tmp/out"
printf '{"format": "rtplan-suite/1", "name": "x", "scenarios": [{"scenario": "wall", "configs": ["rrt"]}],
  "experiments": [1], "samples": [300], "repetitions": 1, "planners": [{"planner": "fmt_star"}]}' >"$tmp/cells.json"
expect_error "cells.json: /scenarios/0/configs/0: unknown configuration 'rrt'" experiment "$tmp/cells.json" --out "$tmp/out"
expect_error "merge: " merge --out "$tmp/merged" "$tmp/nothing-here"
expect_error "cannot write" run --scenario wall --planner fmt_star --samples 200 --svg /nonexistent/dir/x.svg

# A good run prints one JSON record; two runs agree but for the CPU-time fields.
strip_cpu() { sed -E 's/"[a-z_0-9]*_cpu_[a-z_0-9]*":[^,}]*,?//g'; }
for i in 1 2; do
  "$rtplan" run --scenario wall --planner fmt_star --samples 500 --seed 7 --experiment 2 --json \
    --svg "$tmp/wall.svg" | strip_cpu >"$tmp/run$i.json" || { echo "FAIL: good run exited non-zero"; failures=$((failures + 1)); }
done
if cmp -s "$tmp/run1.json" "$tmp/run2.json" && grep -q '"status":"reached_goal"' "$tmp/run1.json" &&
  grep -q '<svg' "$tmp/wall.svg"; then
  passed=$((passed + 1))
else
  echo "FAIL: repeated runs differ or did not reach the goal"
  failures=$((failures + 1))
fi
# A planner spec with parameters is the same trial as --set with them, and not the default's.
"$rtplan" run --scenario wall --planner fmt_star:gamma_s=1.3 --samples 500 --seed 7 \
  --experiment 2 --json | strip_cpu >"$tmp/run_spec.json"
"$rtplan" run --scenario wall --planner fmt_star --set gamma_s=1.3 --samples 500 --seed 7 \
  --experiment 2 --json | strip_cpu >"$tmp/run_set.json"
spec_is_set() {
  cmp -s "$tmp/run_spec.json" "$tmp/run_set.json" && grep -q '"gamma_s":1.3' "$tmp/run_spec.json" &&
    ! cmp -s "$tmp/run_spec.json" "$tmp/run1.json"
}
check "run --planner NAME:key=value is the trial of --set key=value" spec_is_set
expect_error "--replay: /nonexistent/dir/x.html: cannot write" run --scenario wall --planner fmt_star \
  --samples 200 --replay /nonexistent/dir/x.html
# --replay leaves the record as it is (CPU times aside) and writes one page with no network use.
"$rtplan" run --scenario wall --planner fmt_star --samples 500 --seed 7 --experiment 2 --json \
  --replay "$tmp/wall.html" | strip_cpu >"$tmp/run_replay.json"
if cmp -s "$tmp/run1.json" "$tmp/run_replay.json" && grep -q 'id="replay-data"' "$tmp/wall.html" &&
  ! grep -qE 'https?://|<script src|<link ' "$tmp/wall.html"; then
  passed=$((passed + 1))
else
  echo "FAIL: --replay changed the record or wrote no self-contained page"
  failures=$((failures + 1))
fi
expect_error "--tick-trace: /nonexistent/dir/t.csv: cannot write" run --scenario wall \
  --planner rt_fmt --samples 300 --tick-trace /nonexistent/dir/t.csv
# --tick-trace writes one row per tick, whose maximum is the record's tick_cpu_max_us.
"$rtplan" run --scenario maze --planner rt_fmt --samples 500 --seed 3 --experiment 3 --json \
  --time-limit 5 --tick-trace "$tmp/ticks.csv" >"$tmp/traced.json"
if python3 - "$tmp/traced.json" "$tmp/ticks.csv" <<'PY'
import csv, json, sys
record = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert rows and list(rows[0]) == ["tick", "time_s", "cpu_us"], rows[:1]
assert [int(r["tick"]) for r in rows] == list(range(1, record["ticks"] + 1))
assert abs(float(rows[-1]["time_s"]) - record["ticks"] * record["dt"]) < 1e-9
assert abs(max(float(r["cpu_us"]) for r in rows) - record["tick_cpu_max_us"]) < 1e-3
PY
then
  passed=$((passed + 1))
else
  echo "FAIL: --tick-trace wrote no row per tick, or rows that disagree with the record"
  failures=$((failures + 1))
fi
# --cpu-runs 3 runs the trial three times: the same record but for the CPU-time fields, which
# say so, and a tick trace of each tick's least time, whose maximum is the record's.
"$rtplan" run --scenario maze --planner rt_fmt --samples 500 --seed 3 --experiment 3 --json \
  --time-limit 5 --cpu-runs 3 --tick-trace "$tmp/ticks3.csv" >"$tmp/runs3.json"
if python3 - "$tmp/traced.json" "$tmp/runs3.json" "$tmp/ticks3.csv" <<'PY'
import csv, json, sys
one, three = (json.load(open(p)) for p in sys.argv[1:3])
rows = list(csv.DictReader(open(sys.argv[3])))
def strip(r):  # as rtplan::withoutCpuFields: every "_cpu_" key, nested ones (legs) too
    if isinstance(r, dict):
        return {k: strip(v) for k, v in r.items() if "_cpu_" not in k}
    return [strip(v) for v in r] if isinstance(r, list) else r
assert strip(one) == strip(three)
assert one["min_cpu_of_runs"] == 1 and three["min_cpu_of_runs"] == 3, three["min_cpu_of_runs"]
assert len(rows) == three["ticks"]
assert abs(max(float(r["cpu_us"]) for r in rows) - three["tick_cpu_max_us"]) < 1e-3
PY
then
  passed=$((passed + 1))
else
  echo "FAIL: --cpu-runs 3 changed the record beyond its CPU times, or did not say it ran 3 times"
  failures=$((failures + 1))
fi
expect_error "cpu_runs: more than one run needs the iterations budget" run --scenario wall \
  --planner rt_fmt --samples 300 --cpu-runs 2 --tick-budget-us 200
expect_error "--cpu-runs: Value 0 not in range" run --scenario wall --planner rt_fmt --cpu-runs 0
# Whole outputs, not pipes into grep -q: grep stops reading at the first match, and with
# pipefail rtplan's failed write to the closed pipe (a long list) would fail the check.
if grep -q "fmt_star" <<<"$("$rtplan" list)" && grep -q "gamma_s" <<<"$("$rtplan" describe fmt_star)"; then
  passed=$((passed + 1))
else
  echo "FAIL: list/describe"
  failures=$((failures + 1))
fi

# The data folder: share/rtplan beside bin/ (the build tree is laid out like an install
# prefix), unless RTPLAN_DATA_DIR says otherwise.
data="$(cd "$(dirname "$rtplan")/.." && pwd -P)/share/rtplan"
if "$rtplan" --version | grep -qF "data $data)" && [[ -f "$data/scripts/report.py" &&
  -f "$data/scenarios/maze.json" && -f "$data/suites/quick.json" ]]; then
  passed=$((passed + 1))
else
  echo "FAIL: the data folder: $("$rtplan" --version), expected $data"
  failures=$((failures + 1))
fi
if [[ -x /usr/bin/python3 ]]; then  # the runner needs it to run any report script
  mkdir -p "$tmp/data/scripts"
  printf 'import pathlib, sys\npathlib.Path(sys.argv[1], "report.html").write_text("from RTPLAN_DATA_DIR")\n' \
    >"$tmp/data/scripts/report.py"
  printf '{"format": "rtplan-suite/1", "name": "tiny", "scenarios": ["wall"], "experiments": [1],
    "samples": [200], "repetitions": 1, "planners": [{"planner": "fmt_star"}]}' >"$tmp/tiny.json"
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny" --quiet \
    --jobs 1 >/dev/null
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny_bare" \
    --quiet --jobs 1 --no-replays >/dev/null
  # --tick-clock overrides the suite's clock, and a resume with the other clock is refused.
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny_mono" \
    --quiet --jobs 1 --no-replays --tick-clock monotonic >/dev/null
  check "experiment --tick-clock monotonic: the record says so" \
    grep -q '"tick_clock":"monotonic"' "$tmp/tiny_mono/trials.jsonl"
  expect_error "tick_clock was \"monotonic\"" experiment "$tmp/tiny.json" --out "$tmp/tiny_mono" \
    --quiet --jobs 1 --no-replays
  expect_error "tsc not in" experiment "$tmp/tiny.json" --out "$tmp/tiny_x" --tick-clock tsc
  expect_error "does not reach the shards" experiment "$tmp/tiny.json" --out "$tmp/tiny_x" \
    --emit slurm --tick-clock monotonic
  # --cpu-runs overrides the suite's trial.cpu_runs the same way.
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny_runs" \
    --quiet --jobs 1 --no-replays --cpu-runs 2 >/dev/null
  check "experiment --cpu-runs 2: the record says so" \
    grep -q '"min_cpu_of_runs":2' "$tmp/tiny_runs/trials.jsonl"
  expect_error "min_cpu_of_runs was 2, now 1" experiment "$tmp/tiny.json" --out "$tmp/tiny_runs" \
    --quiet --jobs 1 --no-replays
  printf '{"format": "rtplan-suite/1", "name": "tinyw", "scenarios": ["wall"], "experiments": [2],
    "samples": [200], "repetitions": 1, "planners": [{"planner": "rt_fmt"}],
    "trial": {"tick_budget_us": 300}}' >"$tmp/tinyw.json"
  expect_error "tinyw.json: more than one run needs the iterations budget" \
    experiment "$tmp/tinyw.json" --out "$tmp/tiny_w" --cpu-runs 3
  expect_error "--cpu-runs does not reach the shards" experiment "$tmp/tiny.json" \
    --out "$tmp/tiny_x" --emit slurm --cpu-runs 2
  # --repetitions grows a finished sweep: the first repetition is not run again, and the
  # three records are those of a fresh run of three; fewer than the folder holds is refused.
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny_bare" \
    --quiet --jobs 1 --no-replays --repetitions 3 >"$tmp/grow.txt"
  check "experiment --repetitions 3 on a finished 1: two more run" \
    grep -qF "3 trials in this shard, 1 already done, 2 run now" "$tmp/grow.txt"
  RTPLAN_DATA_DIR="$tmp/data" "$rtplan" experiment "$tmp/tiny.json" --out "$tmp/tiny_three" \
    --quiet --jobs 2 --no-replays --repetitions 3 >/dev/null
  check "experiment --repetitions: grown and fresh sweeps hold the same trials" \
    "$rtplan" diff "$tmp/tiny_bare/trials.jsonl" "$tmp/tiny_three/trials.jsonl"
  expect_error "is not in the suite's matrix any more" experiment "$tmp/tiny.json" \
    --out "$tmp/tiny_three" --quiet --jobs 1 --no-replays --repetitions 2
  expect_error "--repetitions: bench/suites/paper.json: the matrix has 106000000 trials" experiment \
    bench/suites/paper.json --out "$tmp/tiny_x" --repetitions 1000000
  expect_error "--repetitions does not reach the shards" experiment "$tmp/tiny.json" \
    --out "$tmp/tiny_x" --emit slurm --repetitions 2
  # The one trial reached the goal: its group's success example is replayed, unless --no-replays.
  if RTPLAN_DATA_DIR="$tmp/data" "$rtplan" --version | grep -qF "data $tmp/data)" &&
    grep -qx "from RTPLAN_DATA_DIR" "$tmp/tiny/report.html" &&
    grep -q '"reason": "success example"' "$tmp/tiny/replays/index.json" &&
    [[ -f "$tmp/tiny/replays/wall_fmt_star_exp1_n200_rep0.html" && ! -e "$tmp/tiny_bare/replays" ]]; then
    passed=$((passed + 1))
  else
    echo "FAIL: RTPLAN_DATA_DIR: the experiment did not run its scripts/report.py"
    failures=$((failures + 1))
  fi
fi

# ROS maps (docs/ros-maps.md): a bad map names the scenario, the map file and its field.
mkdir -p "$tmp/map"
cp scenarios/maps/office.pgm scenarios/maps/office.json "$tmp/map/"
sed 's/free_thresh: 0.196/free_thresh: 0.9/' scenarios/maps/office.yaml >"$tmp/map/office.yaml"
expect_error "office.json: /map/yaml: $tmp/map/office.yaml: free_thresh: must be below occupied_thresh" \
  run --scenario "$tmp/map/office.json" --planner rt_fmt
expect_error "office.yaml: free_thresh" describe "$tmp/map/office.yaml"
sed 's/image: office.pgm/image: gone.pgm/' scenarios/maps/office.yaml >"$tmp/map/office.yaml"
expect_error "gone.pgm" run --scenario "$tmp/map/office.json" --planner rt_fmt
cp scenarios/maps/office.yaml "$tmp/map/office.yaml"
head -c 100 scenarios/maps/office.pgm >"$tmp/map/office.pgm"
expect_error "office.pgm: truncated PGM" run --scenario "$tmp/map/office.json" --planner rt_fmt
expect_error "cannot write" run --scenario wall --planner fmt_star --samples 200 --png /nonexistent/dir/x.png
printf 'image: /dev/zero\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n' >"$tmp/map/zero.yaml"
expect_error "/dev/zero" describe "$tmp/map/zero.yaml"
mkdir -p "$tmp/map/dir.yaml"
expect_error "dir.yaml" describe "$tmp/map/dir.yaml"

# A map scenario runs and draws to SVG and PNG; describe's template on a map runs too.
if "$rtplan" run --scenario scenarios/maps/office.json --planner rt_fmt --samples 1000 \
  --experiment 3 --svg "$tmp/office.svg" --png "$tmp/office.png" | grep -q "reached_goal" &&
  grep -q '<svg' "$tmp/office.svg" && [[ "$(head -c 8 "$tmp/office.png" | od -An -tx1 | tr -d ' ')" == 89504e470d0a1a0a ]]; then
  passed=$((passed + 1))
else
  echo "FAIL: the office map scenario did not run, or its SVG/PNG is missing"
  failures=$((failures + 1))
fi
cp scenarios/maps/office.pgm scenarios/maps/office.yaml "$tmp/map/"
"$rtplan" describe "$tmp/map/office.yaml" | sed -n '/^{/,$p' >"$tmp/map/template.json"
if "$rtplan" run --scenario "$tmp/map/template.json" --planner rt_fmt --samples 1000 |
  grep -q "reached_goal"; then
  passed=$((passed + 1))
else
  echo "FAIL: the scenario template of 'rtplan describe map.yaml' does not run to the goal"
  failures=$((failures + 1))
fi

# compare: one row per scene and planner spec, in the given order; a spec's parameters reach
# its trials (the safe preset drives the narrow passage that the authors' RT-FMT does not);
# --planner and --scenario add to --planners and --scenarios.
"$rtplan" compare --planner rt_fmt --planner rt_fmt:preset=safe,gamma_s=1.3 \
  --scenario narrow_passage --experiment 3 --samples 1500 --seeds 2 >"$tmp/compare" 2>"$tmp/err"
code=$?
check "compare with planner specs exits 0 ($(cat "$tmp/err"))" test "$code" -eq 0
rows=$(grep '^| narrow_passage ' "$tmp/compare" | awk -F'|' '{gsub(/ /, "", $3); print $3 ":" $4}' |
  tr -d ' ' | paste -sd' ')
check "compare prints one row per spec, its label and its successes: $rows" \
  test "$rows" = "rt_fmt:0/2 rt_fmt:gamma_s=1.3,preset=safe:2/2"
"$rtplan" compare --planners fmt_star --planner rrt_star --scenarios wall --scenario maze \
  --samples 500 --seeds 1 >"$tmp/compare2" 2>"$tmp/err"
rows=$(grep -E '^\| (wall|maze) ' "$tmp/compare2" | awk -F'|' '{print $2 $3}' | tr -s ' ' |
  paste -sd',')
check "--planner and --scenario come after --planners and --scenarios: $rows" \
  test "$rows" = " wall fmt_star , wall rrt_star , maze fmt_star , maze rrt_star "
expect_error "parameter 'preset': expected one of" compare --planner rt_fmt:preset=nope \
  --scenario maze
expect_error "'rt_fmt' is given twice" compare --planner rt_fmt --planner rt_fmt --scenario maze
expect_error "--scenario: 'maze' is given twice" compare --planner rt_fmt --scenarios maze \
  --scenario maze
expect_error "unknown scenario 'nowhere'" compare --planner rt_fmt --scenario nowhere
# compare --cpu-runs: the same rows but for the CPU columns, and the footnote says so.
"$rtplan" compare --planners fmt_star --scenarios wall --samples 500 --seeds 1 --cpu-runs 2 \
  >"$tmp/compare3" 2>"$tmp/err"
row_runs=$(grep -E '^\| wall +\| fmt_star ' "$tmp/compare3" | cut -d'|' -f2-6)
row_one=$(grep -E '^\| wall +\| fmt_star ' "$tmp/compare2" | cut -d'|' -f2-6)
check "compare --cpu-runs 2 has the rows of one run ($row_runs; $row_one) and says it took the least of 2" \
  test -n "$row_runs" -a "$row_runs" = "$row_one" -a \
  -n "$(grep -F "(each tick's least over 2 runs)" "$tmp/compare3")"
expect_error "--cpu-runs: Value 0 not in range" compare --planners fmt_star --cpu-runs 0

finish cli
