"""The inputs of scripts/report.py: reading and checking DIR/trials.jsonl and DIR/summary.json,
and the Dataset that indexes them by group (scenario, experiment, config, samples).

Bad input raises ReportError, which report.py prints as one line and exit status 2. Nothing
here computes a statistic: every one comes from summary.json (docs/statistics.md).
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from pathlib import Path
from typing import Any, Iterable, Optional

SUMMARY_FORMAT = "rtplan-summary/2"
STATUSES = ("reached_goal", "collision", "planner_failed", "timeout", "error")
SUCCESS_STATUS = "reached_goal"
REQUIRED_TRIAL_FIELDS = ("scenario", "experiment", "samples", "status")


class ReportError(Exception):
    """Bad input: reported as one line on stderr, exit status 2."""


# --------------------------------------------------------------------------------------------
# Reading the inputs
# --------------------------------------------------------------------------------------------


def read_trials(path: Path) -> tuple[list[dict], list[str]]:
    """Reads trials.jsonl. Returns the records and warnings.

    Blank lines are skipped. A malformed last line without a trailing newline is what a killed
    run leaves behind; like the C++ reader it is dropped with a warning. Any other malformed
    line, or a record without the required fields, is a ReportError naming the line.
    """
    if not path.is_file():
        raise ReportError(f"{path}: not found")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ReportError(f"{path}: cannot read: {exc}") from exc
    lines = text.split("\n")
    truncated_ok = not text.endswith("\n")
    records, warnings = [], []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as exc:
            if truncated_ok and number == len(lines):
                warnings.append(f"trials.jsonl line {number} is truncated (a killed run?) "
                                "and was ignored")
                continue
            raise ReportError(f"{path}:{number}: malformed JSON: {exc.msg} "
                              f"(column {exc.colno})") from exc
        records.append(check_trial(record, path, number))
    return records, warnings


def check_trial(record: Any, path: Path, number: int) -> dict:
    """Validates one trial record and fills `config` and `label` when absent."""
    if not isinstance(record, dict):
        raise ReportError(f"{path}:{number}: a trial record must be a JSON object")
    missing = [f for f in REQUIRED_TRIAL_FIELDS if f not in record]
    if "config" not in record and "planner" not in record:
        missing.append("config")
    if missing:
        raise ReportError(f"{path}:{number}: trial record lacks {', '.join(missing)}")
    if not isinstance(record["experiment"], int) or not isinstance(record["samples"], int):
        raise ReportError(f"{path}:{number}: experiment and samples must be integers")
    record.setdefault("config", record.get("planner"))
    record.setdefault("label", record["config"])
    if not all(isinstance(record[f], str) for f in ("scenario", "status", "config")):
        raise ReportError(f"{path}:{number}: scenario, status and config must be strings")
    return record


def read_summary(path: Path) -> dict:
    """Reads summary.json and checks its format tag and top-level types."""
    if not path.is_file():
        raise ReportError(f"{path}: not found")
    try:
        summary = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ReportError(f"{path}:{exc.lineno}: malformed JSON: {exc.msg}") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise ReportError(f"{path}: cannot read: {exc}") from exc
    if not isinstance(summary, dict) or summary.get("format") != SUMMARY_FORMAT:
        found = summary.get("format") if isinstance(summary, dict) else type(summary).__name__
        raise ReportError(f"{path}: format is {found!r}, expected {SUMMARY_FORMAT!r}")
    for key in ("configs", "groups", "comparisons", "claim_sets", "claims"):
        value = summary.setdefault(key, [])
        if value is None:
            summary[key] = []
        elif not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
            raise ReportError(f"{path}: '{key}' must be a list of objects")
    return summary


# --------------------------------------------------------------------------------------------
# The data set
# --------------------------------------------------------------------------------------------


@dataclasses.dataclass
class Dataset:
    """Trials and summary, indexed by group key (scenario, experiment, config, samples)."""

    trials: list[dict]
    groups: dict[tuple, dict]
    comparisons: list[dict]
    claim_sets: list[dict]
    claims: list[dict]
    config_info: list[dict]  # summary.json's configs: planner, origin, version, trials
    labels: dict[str, str]
    configs: list[str]
    scenarios: list[str]
    warnings: list[str]


def group_key(obj: dict) -> tuple:
    return (obj.get("scenario"), obj.get("experiment"), obj.get("config") or obj.get("planner"),
            obj.get("samples"))


def unique(values: Iterable) -> list:
    """The distinct values in order of first appearance."""
    return list(dict.fromkeys(v for v in values if v is not None))


def canonical_order(trials: list[dict]) -> list[dict]:
    """The trials by key (then by content), as the C++ side orders them: the order in which
    trials finished, and so trials.jsonl's order, varies with --jobs, and the figures must
    not."""
    return sorted(trials, key=lambda t: (str(t.get("key") or ""), json.dumps(t, sort_keys=True)))


def build_dataset(trials: list[dict], summary: dict, warnings: list[str]) -> Dataset:
    """Indexes the summary groups, adds groups known only from the trials, checks counts."""
    trials = canonical_order(trials)
    by_key: dict[tuple, list[dict]] = {}
    for trial in trials:
        by_key.setdefault(group_key(trial), []).append(trial)
    groups = {}
    for number, group in enumerate(summary["groups"]):
        key = group_key(group)
        if not valid_key(key):
            warnings.append(f"summary.json group {number} lacks scenario, experiment, config "
                            "or samples (or has the wrong type) and was ignored")
            continue
        groups[key] = dict(group, config=key[2])
        counted = len(by_key.get(key, []))
        if trials and group.get("trials") is not None and group["trials"] != counted:
            warnings.append(f"summary.json counts {group['trials']} trials for "
                            f"{describe_key(key)}, trials.jsonl has {counted}")
    for key, members in by_key.items():
        if key not in groups:
            groups[key] = group_from_trials(key, members)
            warnings.append(f"{describe_key(key)} is not in summary.json: its row has the "
                            "counts of trials.jsonl and no statistics (regenerate summary.json)")
    config_info = [c for c in summary["configs"] if isinstance(c.get("config"), str)]
    everything = config_info + [g for g in summary["groups"] if valid_key(group_key(g))] + trials
    labels = {}
    for obj in everything:
        config = obj.get("config") or obj.get("planner")
        labels.setdefault(config, obj.get("label") or config)
    return Dataset(trials=trials, groups=groups, comparisons=summary["comparisons"],
                   claim_sets=summary["claim_sets"], claims=summary["claims"],
                   config_info=config_info, labels=labels,
                   configs=unique(o.get("config") or o.get("planner") for o in everything),
                   scenarios=unique(o.get("scenario") for o in everything), warnings=warnings)


def valid_key(key: tuple) -> bool:
    scenario, experiment, config, samples = key
    return (isinstance(scenario, str) and isinstance(config, str)
            and isinstance(experiment, int) and isinstance(samples, int))


def describe_key(key: tuple) -> str:
    scenario, experiment, config, samples = key
    return f"{scenario}/{config}/exp{experiment}/n{samples}"


def group_from_trials(key: tuple, members: list[dict]) -> dict:
    """A stand-in for a group missing from summary.json: its counts, no statistics."""
    scenario, experiment, config, samples = key
    counts: dict[str, int] = {}
    for trial in members:
        counts[trial["status"]] = counts.get(trial["status"], 0) + 1
    return {"scenario": scenario, "experiment": experiment, "config": config,
            "label": members[0].get("label"), "samples": samples, "trials": len(members),
            "status_counts": counts, "success": None, "metrics": {}, "ellipse90": None,
            "planning_time_vs_cost": None, "from_trials_only": True}


def group_sort_key(data: Dataset):
    """Orders group keys (scenario, experiment, config, samples) as the report's sections do:
    scenes and configurations in the data's order, experiments and sample counts by number."""
    scenes = {s: i for i, s in enumerate(data.scenarios)}
    configs = {c: i for i, c in enumerate(data.configs)}
    return lambda k: (scenes.get(k[0], len(scenes)), str(k[0]), k[1] or 0,
                      configs.get(k[2], len(configs)), str(k[2]), k[3] or 0)


def groups_of(data: Dataset, scenario: str, experiment: int) -> list[dict]:
    """The groups of one scene and experiment, ordered by config then samples."""
    keys = [k for k in data.groups if k[0] == scenario and k[1] == experiment]
    return [data.groups[k] for k in sorted(keys, key=group_sort_key(data))]


def experiments_of(data: Dataset, scenario: str) -> list[int]:
    return sorted({e for (s, e, _, _) in data.groups if s == scenario})


def metric_stats(group: dict, key: str) -> Optional[dict]:
    """The group's statistics of one metric, or None when absent or empty (n = 0)."""
    metrics = group.get("metrics")
    stats = metrics.get(key) if isinstance(metrics, dict) else None
    if not isinstance(stats, dict) or not stats.get("n") or finite(stats.get("mean")) is None:
        return None
    return stats


def finite(value: Any) -> Optional[float]:
    """The value as a float if it is a finite number, else None (null, NaN, strings)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def interval(value: Any) -> Optional[tuple[float, float]]:
    if isinstance(value, (list, tuple)) and len(value) == 2:
        lo, hi = finite(value[0]), finite(value[1])
        if lo is not None and hi is not None:
            return lo, hi
    return None


def slug(text: str) -> str:
    """The text as a file name or HTML anchor: runs of other characters become "_"."""
    return re.sub(r"[^A-Za-z0-9_-]+", "_", str(text)).strip("_") or "scene"
