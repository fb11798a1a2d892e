# Shared by the scale tests: arguments, a scratch folder, and the canonical comparison.
# usage (sourced): common.sh RTPLAN CANONICAL_TRIALS SUITE
set -euo pipefail
rtplan=$1
canonical=$2
suite=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# No report.html (no renderer in this data folder): the tests compare the data files.
export RTPLAN_DATA_DIR="$tmp/no-data"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The reference: the whole suite in one unsharded run, in $tmp/single.
run_single() {
  "$rtplan" experiment "$suite" --out "$tmp/single" --jobs 2 --quiet >/dev/null
  "$canonical" "$tmp/single/trials.jsonl" >"$tmp/single.canonical"
  [[ $(wc -l <"$tmp/single.canonical") -eq 16 ]] || fail "the single run has not 16 trials"
}

# same_as_single DIR: DIR/trials.jsonl holds the single run's records, byte for byte once
# sorted by key and without the CPU fields.
same_as_single() {
  "$canonical" "$1/trials.jsonl" >"$tmp/compared.canonical"
  if ! cmp "$tmp/single.canonical" "$tmp/compared.canonical"; then
    diff "$tmp/single.canonical" "$tmp/compared.canonical" | head -c 2000 >&2
    fail "$1 differs from the unsharded run"
  fi
  [[ -s "$1/summary.json" ]] || fail "$1 has no summary.json"
}
