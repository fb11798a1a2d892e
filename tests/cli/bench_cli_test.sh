#!/usr/bin/env bash
# `rtplan bench` end to end: a plugin's planner and a built-in one timed side by side, the
# JSON that Google Benchmark writes (names, phases, counters), the family and filter choices,
# a case that fails (exit 1), and bad input (one line on stderr, exit 2).
#   bench_cli_test.sh <rtplan> <test plugin>
set -uo pipefail
rtplan="$1"
plugin="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# check, expect_error, finish
source "$(dirname "$0")/check_lib.sh"
# --benchmark_out goes through a temporary file; none may be left behind.
export TMPDIR="$tmp/tmpdir"
mkdir -p "$TMPDIR"

# The plugin's batch planner and RT-FMT's safe preset on the plugin's scene, all families
# (the settled tick case only for the real-time planner).
"$rtplan" bench --plugin "$plugin" --planner straight_line --planner rt_fmt:preset=safe \
  --scenario open_field --samples 300 --benchmark_min_time=0.01 \
  --benchmark_out="$tmp/bench.json" --benchmark_out_format=json >"$tmp/console" 2>"$tmp/err"
code=$?  # before the description, whose $(...) would reset $?
check "rtplan bench exits 0 ($(cat "$tmp/err"))" test "$code" -eq 0
check "the JSON holds every case with sane counters" python3 - "$tmp/bench.json" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
base = "env=open_field/samples=300"
want = [f"straight_line/setup/{base}", f"straight_line/iterate/{base}/phase=expansion",
        f"straight_line/tick/{base}/phase=expansion/manual_time",
        f"straight_line/tick/{base}/phase=steady/manual_time",
        f"rt_fmt:preset=safe/setup/{base}",
        f"rt_fmt:preset=safe/iterate/{base}/phase=expansion",
        f"rt_fmt:preset=safe/iterate/{base}/phase=steady",
        f"rt_fmt:preset=safe/tick/{base}/phase=expansion/manual_time",
        f"rt_fmt:preset=safe/tick/{base}/phase=steady/manual_time",
        f"rt_fmt:preset=safe/tick/{base}/phase=settled/manual_time"]
if sorted(runs) != sorted(want):
    sys.exit(f"names {sorted(runs)}, wanted {sorted(want)}")
for name, run in runs.items():
    if run.get("error_occurred") or run["iterations"] < 1 or run["cpu_time"] <= 0:
        sys.exit(f"{name}: {run}")
for name in want:
    run = runs[name]
    if "/tick/" in name:
        if not 0 < run["tick_p50_us"] <= run["tick_p99_us"] <= run["tick_max_us"]:
            sys.exit(f"{name}: tick percentiles out of order: {run}")
        if run["trials"] < 1 or run["tree_nodes"] < 1 or "iterations_us" not in run:
            sys.exit(f"{name}: counters: {run}")
        # The planner's counts per measured tick: N_e = 32 iterations at most (RT-FMT is never
        # idle; the batch planner is once its path is done), and the mean node updates no more
        # than the largest.
        busy = name.startswith("rt_fmt")
        if not ((0 < run["iterations_per_tick"] if busy else 0 <= run["iterations_per_tick"])
                and run["iterations_per_tick"] <= 32 and run["collision_checks_per_tick"] >= 0
                and run["neighbor_queries_per_tick"] >= 0
                and 0 <= run["node_updates_per_tick"] <= run["node_updates_per_tick_max"]):
            sys.exit(f"{name}: counts per tick: {run}")
        added = run["tree_nodes_added_per_tick_max"]
        if ("phase=settled" in name and added != 0) or ("phase=expansion" in name and added < 1):
            sys.exit(f"{name}: tree nodes added in a measured tick: {added}")
    if "/iterate/" in name and not ("collision_checks" in run and run["planners"] >= 1):
        sys.exit(f"{name}: counters: {run}")
PY

# --benchmarks picks the families; Google Benchmark's filter and listing pass through.
"$rtplan" bench --planner rt_rrt_star --scenario maze --samples 500 --samples 1000 \
  --benchmarks tick --benchmark_list_tests >"$tmp/list" 2>"$tmp/err"
check "--benchmarks tick lists the six tick cases: $(cat "$tmp/list" "$tmp/err")" \
  test "$(grep -c '^rt_rrt_star/tick/env=maze/samples=[0-9]*/phase=' "$tmp/list")" -eq 6 -a \
  "$(grep -c '/phase=settled/' "$tmp/list")" -eq 2 -a "$(wc -l <"$tmp/list")" -eq 6
"$rtplan" bench --planner fmt_star --scenario wall --samples 200 \
  --benchmark_filter='iterate' --benchmark_min_time=0.01 >"$tmp/filtered" 2>"$tmp/err"
check "--benchmark_filter runs only the iterate case: $(cat "$tmp/filtered")" \
  test "$(grep -c '^fmt_star/' "$tmp/filtered")" -eq 1 -a \
  "$(grep -c '^fmt_star/iterate/env=wall/samples=200/phase=expansion ' "$tmp/filtered")" -eq 1

# A settled case whose planner's tree grows in every steady tick says so, and is no failure.
"$rtplan" bench --plugin "$plugin" --planner growing_line --scenario open_field --benchmarks tick \
  --benchmark_filter=settled --benchmark_min_time=0.01 >"$tmp/out" 2>"$tmp/err"
code=$?
check "a settled case without a settled tick exits 0 (exit $code: $(cat "$tmp/err"))" \
  test $code -eq 0 -a "$(grep -c 'ERROR OCCURRED.*the tree grew in every steady tick' "$tmp/out")" -eq 1

# Two sample budgets: after its table, the console shows each case's growth from the smaller
# budget to the larger, computed from the same runs as the JSON (the median tick for a tick
# case, the time per iteration for the others). One budget, or JSON on stdout: no growth lines.
"$rtplan" bench --planner rt_fmt --scenario wall --samples 200 --samples 400 \
  --benchmarks setup,tick --benchmark_filter='setup|settled' --benchmark_min_time=0.01 \
  --benchmark_out="$tmp/growth.json" --benchmark_out_format=json >"$tmp/growth" 2>"$tmp/err"
code=$?
check "rtplan bench with two budgets exits 0 ($(cat "$tmp/err"))" test "$code" -eq 0
check "the growth lines match the JSON: $(cat "$tmp/growth")" python3 - "$tmp/growth" \
  "$tmp/growth.json" <<'PY'
import json, re, sys
lines = open(sys.argv[1]).read().splitlines()
head = [i for i, line in enumerate(lines) if line.startswith("Growth from the smallest")]
if len(head) != 1:
    sys.exit("no growth header, or more than one")
rows, work = {}, {}
for line in lines[head[0] + 1:]:
    m = re.fullmatch(r"  (\S+) +200 -> 400 +(\S+) -> (\S+) us +(\S+)x"
                     r"(?:  node updates/tick (\S+) -> (\S+)  (\S+)x)?", line)
    if not m:
        sys.exit(f"not a growth line: {line!r}")
    rows[m.group(1)] = tuple(float(g) for g in m.group(2, 3, 4))
    if m.group(5):
        work[m.group(1)] = tuple(float(g) for g in m.group(5, 6, 7))
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
runs = {b["name"]: b for b in json.load(open(sys.argv[2]))["benchmarks"]}
want = {"rt_fmt/setup/env=wall/samples=*": "rt_fmt/setup/env=wall/samples={}",
        "rt_fmt/tick/env=wall/samples=*/phase=settled/manual_time":
            "rt_fmt/tick/env=wall/samples={}/phase=settled/manual_time"}
if sorted(rows) != sorted(want):
    sys.exit(f"groups {sorted(rows)}, wanted {sorted(want)}")
for group, pattern in want.items():
    a, b = (runs[pattern.format(n)] for n in (200, 400))
    value = (lambda r: r["tick_p50_us"]) if "/tick/" in group else \
        (lambda r: r["real_time"] * scale[r["time_unit"]])
    frm, to, ratio = rows[group]
    for shown, exact in ((frm, value(a)), (to, value(b))):
        if abs(shown - exact) > 5e-4 * exact:
            sys.exit(f"{group}: shows {shown}, the JSON says {exact}")
    if abs(ratio - value(b) / value(a)) > 0.006:
        sys.exit(f"{group}: ratio {ratio}, the JSON gives {value(b) / value(a)}")
    # A tick case's line ends with its node updates per tick, from the same runs.
    if ("/tick/" in group) != (group in work):
        sys.exit(f"{group}: node updates shown only for tick cases: {work}")
    if group in work:
        frm, to, ratio = work[group]
        exact = (a["node_updates_per_tick"], b["node_updates_per_tick"])
        for shown, want_value in zip((frm, to), exact):
            if abs(shown - want_value) > 5e-4 * max(want_value, 1.0):
                sys.exit(f"{group}: node updates {shown}, the JSON says {want_value}")
        if exact[0] > 0 and abs(ratio - exact[1] / exact[0]) > 0.006:
            sys.exit(f"{group}: node updates ratio {ratio}, the JSON gives {exact[1] / exact[0]}")
PY
# With repetitions, a growth line compares the medians of each budget's repetitions.
"$rtplan" bench --planner rt_fmt --scenario wall --samples 200 --samples 400 --benchmarks tick \
  --benchmark_filter=settled --benchmark_min_time=0.01 --benchmark_repetitions=3 \
  --benchmark_out="$tmp/reps.json" --benchmark_out_format=json >"$tmp/reps" 2>"$tmp/err"
check "the growth of repeated cases is that of their medians: $(cat "$tmp/reps" "$tmp/err")" \
  python3 - "$tmp/reps" "$tmp/reps.json" <<'PY'
import json, re, statistics, sys
line = [l for l in open(sys.argv[1]).read().splitlines() if "/samples=*/" in l]
m = re.fullmatch(r"  \S+ +200 -> 400 +(\S+) -> (\S+) us +\S+x  node updates/tick (\S+) -> (\S+)  \S+x",
                 line[0] if len(line) == 1 else "")
if not m:
    sys.exit(f"not one growth line: {line}")
runs = [b for b in json.load(open(sys.argv[2]))["benchmarks"] if b["run_type"] == "iteration"]
for n, (tick, work) in ((200, m.group(1, 3)), (400, m.group(2, 4))):
    mine = [r for r in runs if f"/samples={n}/" in r["name"]]
    if len(mine) != 3:
        sys.exit(f"{n}: {len(mine)} repetitions in the JSON")
    for shown, key in ((float(tick), "tick_p50_us"), (float(work), "node_updates_per_tick")):
        want = statistics.median(r[key] for r in mine)
        if abs(shown - want) > 5e-4 * max(want, 1.0):
            sys.exit(f"{n} {key}: shows {shown}, the median of the JSON's is {want}")
PY
"$rtplan" bench --planner fmt_star --scenario wall --samples 200 --benchmarks setup \
  --benchmark_min_time=0.01 >"$tmp/one" 2>"$tmp/err"
check "one budget: no growth lines: $(cat "$tmp/one")" test "$(grep -c '^Growth' "$tmp/one")" -eq 0
"$rtplan" bench --planner fmt_star --scenario wall --samples 200 --samples 400 --benchmarks setup \
  --benchmark_min_time=0.01 --benchmark_format=json >"$tmp/stdout.json" 2>"$tmp/err"
check "--benchmark_format=json: stdout is the JSON alone" python3 -c \
  "import json, sys; assert len(json.load(open(sys.argv[1]))['benchmarks']) == 2" "$tmp/stdout.json"

# A case that cannot run (two samples: no path) ends with an error, exit 1.
"$rtplan" bench --planner rt_fmt --scenario maze --samples 2 --benchmarks iterate \
  --benchmark_min_time=0.01 >"$tmp/out" 2>"$tmp/err"
code=$?
check "a failing case exits 1 and says so (exit $code: $(cat "$tmp/err"))" \
  test $code -eq 1 -a "$(grep -c 'ERROR OCCURRED' "$tmp/out")" -eq 1
check "the failure is named on stderr" grep -q "^rtplan: error: 1 benchmark case(s) ended" "$tmp/err"

expect_error "unknown planner 'nope'" bench --planner nope --scenario maze
expect_error "unknown scenario 'nowhere'" bench --planner rt_fmt --scenario nowhere
expect_error "parameter 'preset': expected one of" bench --planner rt_fmt:preset=x --scenario maze
expect_error "expected key=value" bench --planner rt_fmt:gamma_s --scenario maze
expect_error "no parameters after ':'" bench --planner rt_fmt: --scenario maze
expect_error "parameter 'preset' is set twice" bench --planner rt_fmt:preset=paper --scenario maze \
  --set preset=safe
expect_error "unknown family 'foo'" bench --planner rt_fmt --scenario maze --benchmarks tick,foo
expect_error "unknown option '--frobnicate'" bench --planner rt_fmt --scenario maze --frobnicate
expect_error "does not know '--benchmark_frob=1'" bench --planner rt_fmt --scenario maze \
  --benchmark_frob=1
expect_error "--samples" bench --planner rt_fmt --scenario maze --samples 0
expect_error "--benchmark_format: 'xml' is not one of console, json, csv" bench \
  --planner rt_fmt --scenario maze --benchmark_format=xml
expect_error "--benchmark_out_format: 'yaml' is not one of console, json, csv" bench \
  --planner rt_fmt --scenario maze --benchmark_out_format=yaml
expect_error "--benchmark_time_unit: 'min' is not one of ns, us, ms, s" bench \
  --planner rt_fmt --scenario maze --benchmark_time_unit=min
expect_error "max_length" bench --plugin "$plugin" --planner straight_line:max_length=1 \
  --scenario open_field --benchmarks setup
expect_error "no-such.so" bench --plugin "$tmp/no-such.so" --planner rt_fmt --scenario maze
expect_error "--benchmark_out: $tmp/none/b.json: no such folder" bench --planner fmt_star \
  --scenario wall --samples 200 --benchmarks setup --benchmark_out="$tmp/none/b.json"
expect_error "--benchmark_out is given twice" bench --planner fmt_star --scenario wall \
  --benchmark_out="$tmp/a.json" --benchmark_out="$tmp/b.json"
# A write that fails after the run (Google Benchmark's context lines precede the error).
"$rtplan" bench --planner fmt_star --scenario wall --samples 200 --benchmarks setup \
  --benchmark_min_time=0.01 --benchmark_out=/dev/full >"$tmp/out" 2>"$tmp/err"
code=$?
check "--benchmark_out=/dev/full is exit 2 with the error last (exit $code: $(cat "$tmp/err"))" \
  test $code -eq 2 -a "$(tail -1 "$tmp/err")" = \
  "rtplan: error: /dev/full: cannot write: No space left on device"
# Google Benchmark does not check its writes: a file cut short (here by a file-size limit of
# 1 KiB, with SIGXFSZ ignored so that the write fails with EFBIG, as on a full disk) must be
# refused, not copied. stdout and stderr go through pipes, which the limit does not cover.
( trap '' XFSZ; ulimit -f 1; exec "$rtplan" bench --planner fmt_star --scenario wall \
  --samples 200 --benchmark_min_time=0.01 --benchmark_out="$tmp/cut.json" ) 2>&1 >/dev/null \
  | cat >"$tmp/err"
code=${PIPESTATUS[0]}
check "a truncated --benchmark_out is exit 2 (exit $code: $(cat "$tmp/err"))" \
  test "$code" -eq 2 -a "$(tail -1 "$tmp/err")" = \
  "rtplan: error: --benchmark_out: $tmp/cut.json: Google Benchmark's output is incomplete (a full disk in $TMPDIR?)"
check "nothing is written to a truncated --benchmark_out's file" test ! -e "$tmp/cut.json"
expect_error "--planner is required" bench --scenario maze
expect_error "'rt_fmt:preset=safe' is given twice" bench --planner rt_fmt:preset=safe \
  --planner rt_fmt:preset=safe --scenario maze
expect_error "'maze' is given twice" bench --planner rt_fmt --scenario maze --scenario maze
expect_error "a sample budget is given twice" bench --planner rt_fmt --scenario maze \
  --samples 500 --samples 500

check "no temporary file is left in TMPDIR: $(ls "$TMPDIR")" test -z "$(ls -A "$TMPDIR")"

finish "cli.bench"
