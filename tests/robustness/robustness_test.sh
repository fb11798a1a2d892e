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
failures=0
passed=0

pass() { passed=$((passed + 1)); }
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect_error <substring> <args...>: exit code 2, exactly one stderr line, naming the problem.
expect_error() {
  local want="$1"
  shift
  timeout 20 "$rtplan" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local code=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [[ $code -ne 2 || $lines -ne 1 ]] || ! grep -qF -- "$want" "$tmp/err" ||
    ! grep -q "^rtplan: error: " "$tmp/err"; then
    fail "rtplan $* -> exit $code, $lines stderr lines: $(head -c 400 "$tmp/err")"
  else
    pass
  fi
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

# --- end
echo "robustness: $passed passed, $failures failed"
[[ $failures -eq 0 ]]
