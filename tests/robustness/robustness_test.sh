#!/usr/bin/env bash
# Replays the hostile and careless inputs of issue 9 (each kept as a file in inputs/) and
# asserts either the one-line error with exit code 2 or the correct recovery
# (docs/experiment-suites.md, "Trustworthy sweeps").
set -uo pipefail
rtplan="$1"
inputs="$(cd "$(dirname "$0")" && pwd)/inputs"
tmp=$(mktemp -d)
cleanup() {
  mountpoint -q "$tmp/small" 2>/dev/null && umount "$tmp/small"
  rm -rf "$tmp"
}
trap cleanup EXIT
# check, expect_error (exit code 2, exactly one stderr line, naming the problem) and finish.
source "$(dirname "$0")/../cli/check_lib.sh"

pass() { passed=$((passed + 1)); }
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# wait_for_first_record <trials.jsonl> <pid>: until the sweep has written a record (it has read
# its scenario files by then) or has ended; a fixed sleep raced with a slow start on a loaded
# machine, and an edit before the read changed what the sweep ran.
wait_for_first_record() {
  local i
  for ((i = 0; i < 600; i++)); do
    if [[ -s $1 ]] || ! kill -0 "$2" 2>/dev/null; then
      return 0
    fi
    sleep 0.05
  done
}


# The records of trials.jsonl without the CPU-time fields, sorted: what must not change.
stable_records() {
  sed -E 's/"[a-z_0-9]*_cpu_[a-z_0-9]*":[^,}]*,?//g' "$1" | sort
}

suite="$inputs/tiny_suite.json"

# --- 1. No shell: a quote and $(...) in --out are just characters of a directory name.
mkdir -p "$tmp/inject"
evil="$tmp/inject/o'\$(touch $tmp/inject/PWNED)'\`touch $tmp/inject/PWNED2\`"
if "$rtplan" experiment "$suite" --out "$evil" --quiet --jobs 2 >/dev/null 2>&1 &&
  [[ ! -e "$tmp/inject/PWNED" && ! -e "$tmp/inject/PWNED2" && -s "$evil/trials.jsonl" ]]; then
  pass
else
  fail "a quote in --out ran a command or the run failed"
fi
if "$rtplan" merge --out "$evil-merged" "$evil" >/dev/null 2>&1 && [[ ! -e "$tmp/inject/PWNED" ]]; then
  pass
else
  fail "a quote in merge --out ran a command or the merge failed"
fi

# Everything below: no report.html (no Python), so that the whole label stays quick.
export RTPLAN_DATA_DIR="$tmp/no-data"
strip_cpu_json() { python3 "$(dirname "$0")/strip_cpu.py" "$1"; }
records_parse() {  # every line of a trials.jsonl is a whole JSON record
  python3 -c 'import json, sys
for line in open(sys.argv[1], encoding="utf-8"): json.loads(line)' "$1" 2>/dev/null
}
no_duplicate_keys() {
  [[ -z $(grep -o '"key":"[^"]*"' "$1" | sort | uniq -d) ]]
}
lines() { wc -l <"$1" | tr -d ' '; }

# A reference run of the tiny suite (12 trials) and of the jobs suite (120 trials, --jobs 1).
"$rtplan" experiment "$suite" --out "$tmp/ref" --quiet --jobs 2 >/dev/null 2>&1 || fail "reference run"
"$rtplan" experiment "$inputs/jobs_suite.json" --out "$tmp/jobs1" --quiet --jobs 1 >/dev/null 2>&1 ||
  fail "jobs 1 run"

# --- 4. --jobs changes no output byte but the CPU fields.
"$rtplan" experiment "$inputs/jobs_suite.json" --out "$tmp/jobs2" --quiet --jobs 2 >/dev/null 2>&1
if cmp -s <(strip_cpu_json "$tmp/jobs1/summary.json") <(strip_cpu_json "$tmp/jobs2/summary.json") &&
  cmp -s <(stable_records "$tmp/jobs1/trials.jsonl") <(stable_records "$tmp/jobs2/trials.jsonl") &&
  cmp -s <(sed -E 's/[0-9.e-]+//g' "$tmp/jobs1/trials.csv") <(sed -E 's/[0-9.e-]+//g' "$tmp/jobs2/trials.csv"); then
  pass
else
  fail "--jobs 1 and --jobs 2 give different summary.json or records (CPU fields aside)"
fi

# --- 4. Double counting: duplicates are load-time errors.
expect_error "/experiments/1: 2 is listed twice" experiment "$inputs/dup_experiments.json" --out "$tmp/d"
expect_error "/samples/2: 200 is listed twice" experiment "$inputs/dup_samples.json" --out "$tmp/d"
expect_error "wall.json' gives the trial keys of /scenarios/0 ('wall') again" \
  experiment "$inputs/dup_scenario_file.json" --out "$tmp/d"
expect_error "/scenarios/1: scenario name 'maze' is also the name of /scenarios/0" \
  experiment "$inputs/dup_scenario_name.json" --out "$tmp/d"
expect_error "dup_json_key.json: /name: duplicate key 'name'" experiment "$inputs/dup_json_key.json" --out "$tmp/d"

# --- 5. Limits and strict numbers.
expect_error "overflow_number.json: /trial/dt: non-finite number at line 1" \
  experiment "$inputs/overflow_number.json" --out "$tmp/d"
expect_error "huge_seed.json: /seed: must be in [0, 9223372036854775807]" \
  experiment "$inputs/huge_seed.json" --out "$tmp/d"
expect_error "/repetitions: the matrix has 4000000 trials" experiment "$inputs/matrix_too_big.json" --out "$tmp/d"
expect_error "/trial/time_limit_s: time_limit_s / dt = 10000000000 ticks" \
  experiment "$inputs/too_many_ticks.json" --out "$tmp/d"
expect_error "world_1e308.json: /bounds/x/0: must be within +-1e+09" \
  run --scenario "$inputs/world_1e308.json" --planner fmt_star
expect_error "huge_box_grid.json: /obstacles/box_grids/0: more than 100000 static obstacles" \
  run --scenario "$inputs/huge_box_grid.json" --planner fmt_star
expect_error "unrepresentable_box.json: /obstacles/boxes/5/size: a box of size" \
  run --scenario "$inputs/unrepresentable_box.json" --planner fmt_star
expect_error "invalid_utf8.json: /name: malformed JSON" run --scenario "$inputs/invalid_utf8.json" --planner fmt_star
expect_error "raw_newline.json: /name: malformed JSON" run --scenario "$inputs/raw_newline.json" --planner fmt_star
expect_error "/dev/zero: cannot read the scenario file: not a regular file" run --scenario /dev/zero --planner fmt_star
mkfifo "$tmp/fifo.json"
expect_error "fifo.json: cannot read the scenario file: not a regular file (a FIFO)" \
  run --scenario "$tmp/fifo.json" --planner fmt_star
expect_error "fifo.json: cannot read the suite file: not a regular file (a FIFO)" \
  experiment "$tmp/fifo.json" --out "$tmp/d"
expect_error "cannot read the suite file: not a regular file (a directory)" experiment "$tmp" --out "$tmp/d"
truncate -s 70M "$tmp/huge.json"
expect_error "huge.json: cannot read the scenario file: 73400320 bytes, more than the limit" \
  run --scenario "$tmp/huge.json" --planner fmt_star
for bad in -1 18446744073709551616 0x10 1e3 ""; do
  expect_error "--seed: expected an integer in [0, 18446744073709551615], got '$bad'" \
    run --scenario wall --planner fmt_star --seed "$bad"
done
expect_error "--tick-budget-us: expected a finite number, got 'nan'" \
  run --scenario wall --planner fmt_star --tick-budget-us nan
expect_error "--dt: expected a finite number, got 'inf'" run --scenario wall --planner fmt_star --dt inf
expect_error "--time-limit: expected a finite number, got '1e999'" \
  run --scenario wall --planner fmt_star --time-limit 1e999
for bad in 0/-1 0/0 -1/2 1/18446744073709551617 2/2 0/2x; do
  expect_error "--shard: expected I/N with 0 <= I < N, got '$bad'" \
    experiment "$suite" --out "$tmp/d" --shard "$bad"
done
# The per-trial wall-clock cap ends a runaway trial as timeout.
"$rtplan" experiment "$inputs/wall_clock_cap.json" --out "$tmp/cap" --quiet >/dev/null 2>&1
if grep -q '"status":"timeout"' "$tmp/cap/trials.jsonl" &&
  grep -q '"failure_reason":"wall-clock cap of 0.2 s reached"' "$tmp/cap/trials.jsonl"; then
  pass
else
  fail "the wall-clock cap did not end the trial as timeout"
fi

# --- 2. Durability: a failed write is an error (exit 2), never "0 errors".
expect_error "--svg: /dev/full: cannot write: No space left on device" \
  run --scenario wall --planner fmt_star --samples 200 --svg /dev/full
"$rtplan" run --scenario wall --planner fmt_star --samples 200 --json >/dev/full 2>"$tmp/err"
if [[ $? -eq 2 ]] && grep -q "cannot write the standard output" "$tmp/err"; then pass; else fail "--json >/dev/full"; fi
# A full disk mid-sweep: exit 2, the records written stay whole, and the rerun (with room again)
# completes the sweep with exactly the records of an undisturbed run.
mkdir -p "$tmp/small"
if mount -t tmpfs -o size=200k tmpfs "$tmp/small" 2>/dev/null; then
  avail=$(df -k --output=avail "$tmp/small" | tail -1)
  dd if=/dev/zero of="$tmp/small/filler" bs=1k count=$((avail - 8)) 2>/dev/null
  expect_error "trials.jsonl: cannot write: No space left on device" \
    experiment "$suite" --out "$tmp/small/out" --quiet --jobs 2
  written=$(lines "$tmp/small/out/trials.jsonl")
  if records_parse "$tmp/small/out/trials.jsonl" && ((written > 0 && written < 12)); then
    pass
  else
    fail "full disk: $written records, or a torn one"
  fi
  rm "$tmp/small/filler"
  "$rtplan" experiment "$suite" --out "$tmp/small/out" --quiet --jobs 2 >"$tmp/out" 2>&1
  if grep -q "12 trials in this shard, $written already done" "$tmp/out" &&
    cmp -s <(stable_records "$tmp/small/out/trials.jsonl") <(stable_records "$tmp/ref/trials.jsonl"); then
    pass
  else
    fail "full disk: the rerun did not complete the sweep identically: $(cat "$tmp/out")"
  fi
  umount "$tmp/small"
else
  echo "SKIPPED (full disk): mount -t tmpfs is not permitted here"
fi

# --- 2. Torn tails are cut, whatever they look like; never a rewrite.
for tail_kind in unterminated terminated; do
  dir="$tmp/torn-$tail_kind"
  mkdir -p "$dir"
  head -n 5 "$tmp/ref/trials.jsonl" >"$dir/trials.jsonl"
  if [[ $tail_kind == unterminated ]]; then
    sed -n 6p "$tmp/ref/trials.jsonl" | head -c 300 >>"$dir/trials.jsonl"
  else
    printf '{"key": "wall/fmt_star/exp2/n200/re\n' >>"$dir/trials.jsonl"
  fi
  "$rtplan" experiment "$suite" --out "$dir" --quiet >"$tmp/out" 2>&1
  if grep -q "5 already done, 7 run now" "$tmp/out" &&
    cmp -s <(stable_records "$dir/trials.jsonl") <(stable_records "$tmp/ref/trials.jsonl") &&
    "$rtplan" merge --out "$dir-merged" "$dir" >/dev/null 2>&1; then
    pass
  else
    fail "torn $tail_kind tail: $(cat "$tmp/out")"
  fi
done

# --- 2. kill -9 at random moments, then once during the repair of a torn tail: no finished
# record is lost or duplicated, and the final run gives the records of an undisturbed run.
dir="$tmp/killed"
mkdir -p "$dir"
previous=0
for delay in 0.3 torn0.01 torn0.04 0.2 0.25; do
  if [[ $delay == torn* ]]; then  # a torn tail to repair, and a kill while it is repaired
    printf '{"key": "torn' >>"$dir/trials.jsonl"
    delay=${delay#torn}
  fi
  "$rtplan" experiment "$inputs/jobs_suite.json" --out "$dir" --quiet --jobs 2 >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  complete=$(grep -c '}$' "$dir/trials.jsonl" 2>/dev/null || echo 0)
  if ((complete < previous)); then
    fail "kill -9 after ${delay}s: $complete complete records, $previous before"
  fi
  previous=$complete
done
"$rtplan" experiment "$inputs/jobs_suite.json" --out "$dir" --quiet --jobs 2 >"$tmp/out" 2>&1
if records_parse "$dir/trials.jsonl" && no_duplicate_keys "$dir/trials.jsonl" &&
  [[ $(lines "$dir/trials.jsonl") -eq 120 ]] &&
  cmp -s <(stable_records "$dir/trials.jsonl") <(stable_records "$tmp/jobs1/trials.jsonl"); then
  pass
else
  fail "after kill -9: $(lines "$dir/trials.jsonl") records; $(cat "$tmp/out")"
fi

# --- 3. One writer per folder: a held lock is a clear error.
# The holder waits for the lock (a probe below may hold it for an instant) and keeps it itself
# (-o: not its sleep), so killing it frees the lock.
flock -o "$tmp/ref/.rtplan.lock" sleep 10 >/dev/null 2>&1 </dev/null &
holder=$!
for ((i = 0; i < 600; i++)); do  # until the holder has the lock (no fixed sleep: load)
  flock -n "$tmp/ref/.rtplan.lock" true 2>/dev/null || break
  sleep 0.05
done
expect_error "--out: '$tmp/ref' is in use by another rtplan process" experiment "$suite" --out "$tmp/ref"
expect_error "merge --out: '$tmp/ref' is in use by another rtplan process" merge --out "$tmp/ref" "$tmp/jobs1"
kill "$holder" 2>/dev/null
wait "$holder" 2>/dev/null

# --- 3. Fingerprints: resume and merge refuse results of other settings, saying what changed.
cp -r "$tmp/ref" "$tmp/fp"
expect_error "was run with other settings: dt was 0.05, now 0.04" experiment "$inputs/changed_dt.json" --out "$tmp/fp"
expect_error "was run with other settings: seed was" experiment "$inputs/changed_seed.json" --out "$tmp/fp"
expect_error "was run with other settings: params/gamma_s was 1.1, now 2.0" \
  experiment "$inputs/changed_params.json" --out "$tmp/fp"
"$rtplan" experiment "$inputs/changed_dt.json" --out "$tmp/fp-other" --shard 1/2 --quiet >/dev/null 2>&1
"$rtplan" experiment "$suite" --out "$tmp/fp-shard0" --shard 0/2 --quiet >/dev/null 2>&1
expect_error "disagree on dt for every trial (0.05 vs 0.04): they are not shards of one sweep" \
  merge --out "$tmp/fp-merged" "$tmp/fp-shard0" "$tmp/fp-other"
# A scenario file is read once: editing it mid-sweep changes no trial of that sweep, and the
# next resume sees the change.
mkdir -p "$tmp/edit"
cp "$inputs/edited_scenario_suite.json" "$inputs/editable.json" "$tmp/edit/"
"$rtplan" experiment "$tmp/edit/edited_scenario_suite.json" --out "$tmp/edit/out" --quiet --jobs 1 >/dev/null 2>&1 &
pid=$!
wait_for_first_record "$tmp/edit/out/trials.jsonl" "$pid"
sed -i 's/"speed": \([0-9.]*\)/"speed": 0.5/' "$tmp/edit/editable.json"
wait "$pid"
if [[ $(grep -o '"scenario":"fnv1a64:[0-9a-f]*"' "$tmp/edit/out/trials.jsonl" | sort -u | wc -l) -eq 1 &&
  $(lines "$tmp/edit/out/trials.jsonl") -eq 12 ]]; then
  pass
else
  fail "a scenario edited mid-sweep gave trials of two contents"
fi
expect_error "was run with other settings: scenario was \"fnv1a64:" \
  experiment "$tmp/edit/edited_scenario_suite.json" --out "$tmp/edit/out"

# A scenario overwritten mid-sweep with bytes that are not UTF-8 (the sweep used to abort with
# SIGABRT writing an error record): the sweep runs the content it read at load, to the end.
mkdir -p "$tmp/edit8"
cp "$inputs/edited_utf8_suite.json" "$inputs/editable.json" "$tmp/edit8/"
"$rtplan" experiment "$tmp/edit8/edited_utf8_suite.json" --out "$tmp/edit8/out" --quiet --jobs 2 >/dev/null 2>&1 &
pid=$!
wait_for_first_record "$tmp/edit8/out/trials.jsonl" "$pid"
printf '{"format": "rtplan-scenario/1", "name": "a\xff"}' >"$tmp/edit8/editable.json"
wait "$pid"
code=$?
if [[ $code -eq 0 && $(lines "$tmp/edit8/out/trials.jsonl") -eq 80 ]] && records_parse "$tmp/edit8/out/trials.jsonl"; then
  pass
else
  fail "a scenario overwritten with non-UTF-8 bytes mid-sweep: exit $code"
fi
# A scenario whose name (from its file name) is not UTF-8: the record is still valid JSON.
python3 -c 'import json, sys
scene = json.load(open(sys.argv[1]))
del scene["name"]
json.dump(scene, open(sys.argv[2], "w"))' "$inputs/wall.json" "$tmp/"$'\xff'"x.json"
if "$rtplan" run --scenario "$tmp/"$'\xff'"x.json" --planner fmt_star --samples 200 --json >"$tmp/out" &&
  python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$tmp/out"; then
  pass
else
  fail "a scenario file name that is not UTF-8 broke the record"
fi

# merge only reads its inputs: a shard's torn last record is skipped, and said so.
mkdir -p "$tmp/torn-shard"
head -n 3 "$tmp/ref/trials.jsonl" >"$tmp/torn-shard/trials.jsonl"
printf '{"key":' >>"$tmp/torn-shard/trials.jsonl"
if "$rtplan" merge --out "$tmp/torn-shard-merged" "$tmp/torn-shard" >"$tmp/out" 2>"$tmp/err" &&
  grep -q "merged 3 trials" "$tmp/out" && grep -q "skipped a torn last record" "$tmp/err"; then
  pass
else
  fail "merge of a shard with a torn tail: $(cat "$tmp/out" "$tmp/err")"
fi

# --- end
finish robustness
