"""Prints a JSON document without its CPU-time values (any key with "cpu" in it, at any depth),
in a canonical layout: what two runs of one sweep must agree on byte for byte."""
import json
import sys


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if "cpu" not in k}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


with open(sys.argv[1], encoding="utf-8") as f:
    print(json.dumps(strip(json.load(f)), indent=1, sort_keys=False))
