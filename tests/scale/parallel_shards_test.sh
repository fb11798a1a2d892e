#!/usr/bin/env bash
# A suite sharded into 4 through GNU parallel, merged with `rtplan merge`: the merged records
# equal a single unsharded run's (docs/cluster.md).
# usage: parallel_shards_test.sh RTPLAN CANONICAL_TRIALS SUITE
source "$(dirname "$0")/common.sh"
command -v parallel >/dev/null || fail "GNU parallel is not installed (scripts/install-deps.sh)"
run_single
shards=4
# -q: parallel quotes each word of the command, so paths reach rtplan as they are.
parallel -q -j 2 --halt now,fail=1 "$rtplan" experiment "$suite" --shard "{}/$shards" \
  --out "$tmp/shard-{}" --jobs 1 --quiet ::: $(seq 0 $((shards - 1))) >/dev/null
dirs=()
for ((k = 0; k < shards; k++)); do
  n=$(wc -l <"$tmp/shard-$k/trials.jsonl")
  [[ $n -eq 4 ]] || fail "shard $k ran $n trials, expected 4 (16 trials / 4 shards)"
  dirs+=("$tmp/shard-$k")
done
"$rtplan" merge --out "$tmp/merged" "${dirs[@]}" >/dev/null 2>&1
same_as_single "$tmp/merged"
echo "PASS: 4 shards through GNU parallel, merged, equal to the unsharded run"
