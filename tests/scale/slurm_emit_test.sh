#!/usr/bin/env bash
# `rtplan experiment --emit slurm` in a folder whose name holds a single quote, $(...) and
# backquotes: the emitted scripts, run by bash as Slurm runs them (SLURM_ARRAY_TASK_ID per
# task, then the merge job), execute nothing from the path and give the unsharded records;
# submit.sh passes sbatch the right arguments (a stand-in sbatch records them).
# usage: slurm_emit_test.sh RTPLAN CANONICAL_TRIALS SUITE
source "$(dirname "$0")/common.sh"
run_single
work="$tmp/work"
mkdir -p "$work"
weird="$work/it's \$(touch PWNED) \`touch PWNED2\` dir"
mkdir -p "$weird"
cp "$suite" "$weird/suite.json"
cd "$work"
"$rtplan" experiment "$weird/suite.json" --emit slurm --out "$weird/out" --shards 3 --jobs 2 \
  >"$tmp/emit.txt"
grep -q "16 trials in 3 shards" "$tmp/emit.txt" || fail "emit output: $(cat "$tmp/emit.txt")"
array="$weird/out/rtplan-array.sbatch"
grep -qx '#SBATCH --array=0-2' "$array" || fail "no --array=0-2 directive"
grep -qx '#SBATCH --cpus-per-task=2' "$array" || fail "no --cpus-per-task=2 directive"
bash -n "$array" && bash -n "$weird/out/rtplan-merge.sbatch" && bash -n "$weird/out/submit.sh"
for task in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$task SLURM_CPUS_PER_TASK=1 bash "$array" >/dev/null
done
bash "$weird/out/rtplan-merge.sbatch" >/dev/null 2>&1
[[ ! -e PWNED && ! -e PWNED2 && ! -e "$weird/PWNED" ]] || fail "a command in the path was run"
same_as_single "$weird/out/merged"
# Outside an array task the script refuses to run.
if bash "$array" 2>"$tmp/err.txt"; then fail "the array script ran without SLURM_ARRAY_TASK_ID"; fi
grep -q "run this script as a Slurm job array" "$tmp/err.txt" || fail "$(cat "$tmp/err.txt")"

# Misuse is a one-line error with exit code 2.
expect_error() {
  local expected=$1
  shift
  local code=0
  "$rtplan" "$@" >/dev/null 2>"$tmp/err.txt" || code=$?
  [[ $code -eq 2 ]] || fail "rtplan $*: exit code $code, expected 2"
  grep -q -- "$expected" "$tmp/err.txt" || fail "rtplan $*: said $(cat "$tmp/err.txt")"
}
expect_error "17 shards for 16 trials" experiment "$suite" --emit slurm --out "$tmp/e" --shards 17
expect_error "drop --shard" experiment "$suite" --emit slurm --out "$tmp/e" --shard 1/2
expect_error "--shards goes with --emit" experiment "$suite" --out "$tmp/e" --shards 2
expect_error "--emit: pbs not in {slurm}" experiment "$suite" --emit pbs --out "$tmp/e"

# submit.sh with a stand-in sbatch that records its arguments one per line.
mkdir -p "$tmp/bin"
cat >"$tmp/bin/sbatch" <<'STUB'
#!/usr/bin/env bash
n=$(($(cat "$SBATCH_LOG.count" 2>/dev/null || echo 0) + 1))
echo "$n" >"$SBATCH_LOG.count"
printf '%s\n' "--call $n" "$@" >>"$SBATCH_LOG"
echo "$((100 + n));cluster"
STUB
chmod +x "$tmp/bin/sbatch"
PATH="$tmp/bin:$PATH" SBATCH_LOG="$tmp/sbatch.log" bash "$weird/out/submit.sh" >"$tmp/submit.txt"
expected="--call 1
--parsable
--chdir=$weird/out
--output=logs/%x-%A_%a.out
$weird/out/rtplan-array.sbatch
--call 2
--parsable
--chdir=$weird/out
--output=logs/%x-%j.out
--dependency=afterok:101
$weird/out/rtplan-merge.sbatch"
[[ $(cat "$tmp/sbatch.log") == "$expected" ]] || fail "sbatch got: $(cat "$tmp/sbatch.log")"
grep -q "submitted job array 101 (3 tasks) and merge job 102" "$tmp/submit.txt" ||
  fail "submit.sh said: $(cat "$tmp/submit.txt")"
[[ -d "$weird/out/logs" ]] || fail "submit.sh made no logs folder"
echo "PASS: emitted scripts quote a hostile path, run every shard and merge to the unsharded records"
