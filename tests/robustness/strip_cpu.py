"""Prints a JSON document without its CPU-time values, in a canonical layout: what two runs of
one sweep must agree on byte for byte. CPU-time values are those under a key with "cpu" in it,
at any depth, and the objects (paired comparisons) whose "metric" is a CPU-time metric."""
import json
import sys


def is_cpu_comparison(value):
    return isinstance(value, dict) and "cpu" in str(value.get("metric", ""))


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if "cpu" not in k}
    if isinstance(value, list):
        return [strip(v) for v in value if not is_cpu_comparison(v)]
    return value


with open(sys.argv[1], encoding="utf-8") as f:
    print(json.dumps(strip(json.load(f)), indent=1, sort_keys=False))
