#!/usr/bin/python3
"""Render the report of an rtplan experiment sweep.

Usage:  /usr/bin/python3 scripts/report.py DIR

Reads   DIR/trials.jsonl   one JSON trial record per line (docs/trial-record.md plus the suite
                           fields suite, key, config, label, repetition, error)
        DIR/summary.json   the statistics of the C++ side (format "rtplan-summary/1")
Writes  DIR/report.md      Markdown; figures referenced as figures/<name>.svg
        DIR/report.html    one self-contained page: the same content, figures embedded as
                           base64 data URIs, so it opens without a server
        DIR/figures/*.svg  the figures (matplotlib, Agg backend)

Every statistic (means, intervals, success rates, ellipses, tests, claims) comes from
summary.json, which the C++ side computes (docs/statistics.md); this script computes none.
trials.jsonl gives the single runs of the figures, the status totals and the error messages. A
group (scenario, experiment, config, samples) that appears in trials.jsonl but not in
summary.json (a stale summary) still gets a table row with its trial and status counts, and a
warning. See docs/reports.md.

Exit status: 0 on success, 2 on bad input (one line on stderr: "report.py: error: ...").
"""

from __future__ import annotations

import argparse
import base64
import dataclasses
import html
import json
import math
import re
import sys
from pathlib import Path
from typing import Any, Iterable, Optional

SUMMARY_FORMAT = "rtplan-summary/2"
STATUSES = ("reached_goal", "collision", "planner_failed", "timeout", "error")
SUCCESS_STATUS = "reached_goal"
REQUIRED_TRIAL_FIELDS = ("scenario", "experiment", "samples", "status")
EXPERIMENT_NAMES = {
    1: "Exp 1 (non-real-time baseline)",
    2: "Exp 2 (real-time, static world)",
    3: "Exp 3 (real-time, dynamic obstacles)",
}


@dataclasses.dataclass(frozen=True)
class Metric:
    key: str
    title: str
    unit: str


TABLE_METRICS = (
    Metric("planning_time_s", "Planning time", "s"),
    Metric("planning_cpu_s", "Planning CPU", "s"),
    Metric("executed_cost", "Executed cost", "m"),
    Metric("arrival_time_s", "Arrival time", "s"),
    Metric("first_motion_s", "First motion", "s"),
    Metric("tick_cpu_p99_us", "Tick CPU p99", "µs"),
)
METRIC_BY_KEY = {m.key: m for m in TABLE_METRICS + (Metric("planned_cost", "Planned cost", "m"),)}
FIG_WIDTH_IN = 10.0
# Text stays text (smaller files, crisp in browsers); a fixed hash salt makes the element ids,
# and so the files, identical from run to run.
FIGURE_RC = {"svg.fonttype": "none", "svg.hashsalt": "rtplan-report", "font.size": 9}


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


def groups_of(data: Dataset, scenario: str, experiment: int) -> list[dict]:
    """The groups of one scene and experiment, ordered by config then samples."""
    found = [g for (s, e, _, _), g in data.groups.items() if s == scenario and e == experiment]
    order = {c: i for i, c in enumerate(data.configs)}
    return sorted(found, key=lambda g: (order.get(g["config"], len(order)), g["samples"] or 0))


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


# --------------------------------------------------------------------------------------------
# Formatting
# --------------------------------------------------------------------------------------------


def fmt_num(value: Any, digits: int = 4) -> str:
    """`digits` significant digits (trailing zeros dropped), no exponent for ordinary
    magnitudes; integers as they are; '–' for missing."""
    x = finite(value)
    if x is None:
        return "–"
    if isinstance(value, int):
        return str(value)
    if x == 0:
        return "0"
    if abs(x) >= 1e4:
        return f"{x:.0f}"
    if abs(x) < 1e-3:
        return f"{x:.{min(digits, 3)}g}"
    return f"{x:.{digits}g}"


def fmt_p(value: Any) -> str:
    x = finite(value)
    if x is None:
        return "–"
    return f"{x:.2g}" if x < 0.001 else f"{x:.3f}"


def fmt_metric(stats: Optional[dict], trials: Optional[int]) -> "Cell":
    """'mean ± sd' over '[lo, hi]' (bootstrap 95 % interval of the mean), with '(n=k)' when
    the statistics cover fewer than all of the group's trials."""
    if stats is None:
        return Cell("–")
    sub = ""
    ci = interval(stats.get("boot95"))
    if ci:
        sub = f"[{fmt_num(ci[0])}, {fmt_num(ci[1])}]"
    if trials is not None and stats.get("n") != trials:
        sub += f" (n={stats.get('n')})"
    return Cell(f"{fmt_num(stats.get('mean'))} ± {fmt_num(stats.get('sd'), 3)}", sub=sub.strip())


def fmt_success(success: Any) -> "Cell":
    """'rate %' over its Wilson 95 % interval."""
    if not isinstance(success, dict) or finite(success.get("rate")) is None:
        return Cell("–")
    ci = interval(success.get("wilson95"))
    sub = f"[{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]" if ci else ""
    return Cell(f"{100 * success['rate']:.1f} %", sub=sub)


def ordered_counts(counts: dict) -> list[tuple[str, int]]:
    """Status counts in the canonical order, unknown statuses last, zero counts dropped."""
    names = list(STATUSES) + sorted(set(counts) - set(STATUSES))
    return [(s, counts[s]) for s in names if counts.get(s)]


def fmt_counts(counts: Any) -> str:
    if not isinstance(counts, dict) or not counts:
        return "–"
    return ", ".join(f"{name} {n}" for name, n in ordered_counts(counts))


def has_failures(counts: Any) -> bool:
    return isinstance(counts, dict) and any(n for s, n in counts.items() if s != SUCCESS_STATUS)


def fmt_holds(value: Any) -> str:
    return {True: "✓", False: "✗"}.get(value, "–")


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_-]+", "_", str(text)).strip("_") or "scene"


# --------------------------------------------------------------------------------------------
# Document model: a list of blocks rendered both to Markdown and to HTML
# --------------------------------------------------------------------------------------------


@dataclasses.dataclass
class Cell:
    text: str
    cls: str = ""  # HTML class: "fail", "ok", "bad"
    sub: str = ""  # secondary line (an interval): after a space in Markdown, below in HTML


@dataclasses.dataclass
class Heading:
    level: int
    text: str
    anchor: str = ""


@dataclasses.dataclass
class Para:
    text: str  # `backticks` become code


@dataclasses.dataclass
class Bullets:
    items: list[str]


@dataclasses.dataclass
class Table:
    headers: list[str]
    rows: list[list[Any]]  # str or Cell
    numeric: set = dataclasses.field(default_factory=set)  # right-aligned column indices


@dataclasses.dataclass
class Figure:
    path: Path  # absolute file
    rel: str  # relative to DIR
    caption: str


def header_blocks(data: Dataset, out_dir: Path) -> list:
    """Title, suite, totals, the note on failed trials, warnings and the files present."""
    suites = unique(t.get("suite") for t in data.trials) or ["(unnamed)"]
    totals: dict[str, int] = {}
    for trial in data.trials:
        totals[trial["status"]] = totals.get(trial["status"], 0) + 1
    n = len(data.trials)
    blocks: list = [
        Heading(1, f"rtplan report: {', '.join(suites)}"),
        Para(f"Suite `{'`, `'.join(suites)}`: {n} trials, "
             f"{len(data.scenarios)} scenes, {len(data.configs)} planner configurations "
             f"({', '.join(data.labels[c] for c in data.configs)})."),
        status_totals_table(totals, n),
    ]
    blocks += config_blocks(data)
    blocks += [
        Para("How failed trials are treated: the success rate counts all trials of a group "
             "(success = `reached_goal`; its interval is the Wilson 95 % score interval). "
             "Executed cost and arrival time statistics cover only the trials that reached "
             "the goal; the other metrics cover the trials in which they are defined (planning "
             "time, for one, needs a complete path). The summary's `excluded` counts the rest, "
             "and a cell shows `(n=k)` when its statistics cover only k of the group's "
             "trials. Every status is counted in the tables; none is dropped. Cells are "
             "mean ± sd [bootstrap 95 % interval of the mean]."),
    ]
    blocks += error_blocks(data.trials)
    if data.warnings:
        blocks += [Heading(3, "Warnings"), Bullets(data.warnings)]
    blocks += files_blocks(out_dir)
    return blocks


def status_totals_table(totals: dict[str, int], n: int) -> Table:
    rows = [[Cell(status, "fail" if status != SUCCESS_STATUS else ""), str(k),
             f"{100 * k / n:.1f} %"] for status, k in ordered_counts(totals)]
    return Table(["Status", "Trials", "Share"], rows or [["–", "0", "–"]], numeric={1, 2})


def config_blocks(data: Dataset) -> list:
    """The planner configurations of summary.json; where a planner came from (a plugin and
    its version) only when some configuration's planner is not built in."""
    if not data.config_info:
        return []
    plugins = any(c.get("planner_origin") not in (None, "", "builtin")
                  or c.get("planner_version") for c in data.config_info)
    headers = (["Config", "Name", "Planner"] + (["Origin", "Version"] if plugins else [])
               + ["Trials"])
    rows = []
    for c in data.config_info:
        row = [data.labels.get(c["config"], c["config"]), c["config"],
               str(c.get("planner") or "–")]
        if plugins:
            row += [str(c.get("planner_origin") or "–"), str(c.get("planner_version") or "–")]
        rows.append(row + [fmt_num(c.get("trials"))])
    return [Heading(3, "Planner configurations"),
            Table(headers, rows, numeric={len(headers) - 1})]


def error_blocks(trials: list[dict]) -> list:
    """The distinct messages of trials with status "error", with counts and one key each."""
    messages: dict[str, list[dict]] = {}
    for trial in trials:
        if trial["status"] == "error":
            messages.setdefault(str(trial.get("error") or "(no message)"), []).append(trial)
    if not messages:
        return []
    rows = [[msg, str(len(ts)), ts[0].get("key") or describe_key(group_key(ts[0]))]
            for msg, ts in messages.items()]
    return [Heading(3, "Trials that raised an error"),
            Table(["Error", "Trials", "First trial"], rows, numeric={1})]


def files_blocks(out_dir: Path) -> list:
    """A list of the machine-readable outputs found next to the report."""
    found = [f"`{p}`" for p in ("trials.jsonl", "trials.csv", "summary.json")
             if (out_dir / p).is_file()]
    logs = sorted(p.relative_to(out_dir).as_posix() for p in out_dir.rglob("*.log"))
    if logs:
        found.append(f"{len(logs)} OMPL benchmark logs (`{logs[0]}`"
                     + (", …)" if len(logs) > 1 else ")"))
    return [Para("Data files in this directory: " + ", ".join(found) + ".")] if found else []


def group_table(data: Dataset, groups: list[dict]) -> Table:
    """One row per config × samples: counts, success, the metrics, status counts."""
    headers = (["Config", "Samples", "Trials", "Success [Wilson 95 %]"]
               + [f"{m.title} ({m.unit})" for m in TABLE_METRICS] + ["Status counts"])
    rows = []
    for g in groups:
        trials = g.get("trials")
        row = [data.labels.get(g["config"], g["config"]), fmt_num(g.get("samples")),
               fmt_num(trials), fmt_success(g.get("success"))]
        row += [fmt_metric(metric_stats(g, m.key), trials) for m in TABLE_METRICS]
        counts = g.get("status_counts")
        note = " (not in summary.json)" if g.get("from_trials_only") else ""
        row.append(Cell(fmt_counts(counts) + note, "fail" if has_failures(counts) else ""))
        rows.append(row)
    return Table(headers, rows, numeric=set(range(1, 4 + len(TABLE_METRICS))))


def comparison_blocks(data: Dataset) -> list:
    """The paired Wilcoxon signed-rank tests of summary.json."""
    blocks: list = [Heading(2, "Paired comparisons (Wilcoxon signed-rank)", "comparisons")]
    if not data.comparisons:
        return blocks + [Para("summary.json has no comparisons.")]
    blocks.append(Para("Each row pairs the trials of configurations a and b that share a "
                       "seed (same scene, experiment, sample count and repetition). Pairs "
                       "have both values defined; Ranked are those with a non-zero "
                       "difference. W+ and W− are the rank sums of the positive and negative "
                       "differences a − b; z > 0 and a positive median difference mean a "
                       "tends to be larger; p is two-sided (normal approximation); "
                       "r = z/√n."))
    headers = ["Scene", "Exp", "Samples", "Metric", "a", "b", "Pairs", "Ranked", "W+", "W−",
               "z", "p", "r", "Rank-biserial", "Median a − b"]
    rows = []
    for c in data.comparisons:
        metric = METRIC_BY_KEY.get(c.get("metric"))
        rows.append([str(c.get("scenario", "–")), fmt_num(c.get("experiment")),
                     fmt_num(c.get("samples")),
                     f"{metric.title} ({metric.unit})" if metric else str(c.get("metric", "–")),
                     data.labels.get(c.get("a"), str(c.get("a"))),
                     data.labels.get(c.get("b"), str(c.get("b"))),
                     fmt_num(c.get("pairs", c.get("n_pairs"))), fmt_num(c.get("n_pairs")),
                     fmt_num(c.get("w_plus")),
                     fmt_num(c.get("w_minus")), fmt_num(c.get("z")), fmt_p(c.get("p")),
                     fmt_num(c.get("effect_r")), fmt_num(c.get("rank_biserial")),
                     fmt_num(c.get("median_difference"))])
    return blocks + [Table(headers, rows, numeric={1, 2} | set(range(6, 15)))]


def claim_blocks(data: Dataset) -> list:
    """The claims of the claim sets the suite named, as summary.json judges them; nothing when
    it named none."""
    if not data.claims and not data.claim_sets:
        return []
    blocks: list = [Heading(2, "Claims", "claims"),
                    Para("✓ the measurement supports the claim, ✗ it contradicts it, – it "
                         "cannot be judged from this sweep (missing data or an undecided "
                         "interval).")]
    sets = [cs for cs in data.claim_sets if isinstance(cs.get("name"), str)]
    named = {cs["name"] for cs in sets}
    # Claims of a set summary.json does not describe still get a table, under their set's name.
    sets += [{"name": n} for n in unique(c.get("claim_set") for c in data.claims)
             if n not in named]
    for claim_set in sets:
        name = claim_set["name"]
        claims = [c for c in data.claims if c.get("claim_set") == name]
        title = claim_set.get("title")
        blocks.append(Heading(3, f"Claim set {name}" + (f": {title}" if title else "")))
        blocks.append(claims_table(claims) if claims else Para("This claim set has no claims."))
        caveats = [str(c) for c in claim_set.get("caveats") or []]
        if caveats:
            blocks += [Para("Why the measurements can differ from the claims' source:"),
                       Bullets(caveats)]
    return blocks


def claims_table(claims: list[dict]) -> Table:
    rows = []
    for c in claims:
        holds = c.get("holds")
        rows.append([str(c.get("id", "")), str(c.get("scenario") or "–"),
                     fmt_num(c.get("samples")), str(c.get("claim", "")), str(c.get("paper", "")),
                     str(c.get("measured", "")), str(c.get("interval", "")),
                     Cell(fmt_holds(holds), {True: "ok", False: "bad"}.get(holds, "")),
                     str(c.get("note", ""))])
    return Table(["Id", "Scene", "Samples", "Claim", "Paper", "Measured", "Interval", "Holds",
                  "Note"], rows, numeric={2})


def scene_blocks(data: Dataset, scenario: str, figures: list[Figure]) -> list:
    blocks: list = [Heading(2, f"Scene {scenario}", f"scene-{slug(scenario)}")]
    if figures:
        blocks.append(Heading(3, "Figures"))
        blocks += figures
    for experiment in experiments_of(data, scenario):
        name = EXPERIMENT_NAMES.get(experiment, f"Exp {experiment}")
        blocks += [Heading(3, f"{scenario}: {name}"),
                   group_table(data, groups_of(data, scenario, experiment))]
    return blocks


def collision_blocks(data: Dataset) -> list:
    """Collisions per group by class (summary.json's `collisions`); nothing without any."""
    rows = []
    for key in sorted(data.groups, key=lambda k: tuple(str(x) for x in k)):
        counts = data.groups[key].get("collisions") or {}
        avoidable, unavoidable = counts.get("avoidable", 0), counts.get("unavoidable", 0)
        if avoidable or unavoidable:
            scenario, experiment, config, samples = key
            rows.append([scenario, fmt_num(experiment), data.labels.get(config, config),
                         fmt_num(samples), fmt_num(data.groups[key].get("trials")),
                         Cell(fmt_num(avoidable), "bad" if avoidable else ""),
                         fmt_num(unavoidable)])
    if not rows:
        return []
    return [Heading(2, "Collisions", "collisions"),
            Para("Each collision record is classified (docs/trial-record.md): avoidable when "
                 "the obstacle had been sensed for at least 0.5 s and the robot was driving "
                 "toward it; unavoidable when it stood still, was hit from behind or the "
                 "side, or sensed the obstacle too late."),
            Table(["Scene", "Exp", "Config", "Samples", "Trials", "Avoidable", "Unavoidable"],
                  rows, numeric={1, 3, 4, 5, 6})]


def leg_blocks(data: Dataset) -> list:
    """Goal sequences: planning time per leg (summary.json's `legs`); the second leg against
    the first shows tree reuse. Nothing when no group has more than one leg."""
    rows = []
    for key in sorted(data.groups, key=lambda k: tuple(str(x) for x in k)):
        legs = data.groups[key].get("legs") or []
        if len(legs) < 2:
            continue
        scenario, experiment, config, samples = key
        for leg in legs:
            time = leg.get("planning_time_s") or {}
            iterations = leg.get("planning_iterations") or {}
            rows.append([scenario, fmt_num(experiment), data.labels.get(config, config),
                         fmt_num(samples), fmt_num(leg.get("leg")), fmt_num(leg.get("given")),
                         fmt_num(leg.get("reached")), fmt_num(leg.get("tree_kept")),
                         fmt_num(time.get("mean")), fmt_num(time.get("median")),
                         fmt_num(iterations.get("mean"))])
    if not rows:
        return []
    return [Heading(2, "Goal sequences and tree reuse", "legs"),
            Para("Per leg of a goal sequence: trials given that goal, trials that reached it, "
                 "trials whose planner kept its tree for it, and the simulated time and "
                 "iterations from the leg's start to its first complete global path. A "
                 "planner that keeps its tree plans the later legs in a fraction of the "
                 "first leg's time; one set up afresh takes about as long as for the first."),
            Table(["Scene", "Exp", "Config", "Samples", "Leg", "Given", "Reached",
                   "Tree kept", "Planning time mean (s)", "Median (s)", "Iterations mean"],
                  rows, numeric=set(range(3, 11)))]


def walk_rate_blocks(data: Dataset) -> list:
    """Success and collisions of one scene at several random-walk rates, when the sweep has
    scenes named <base>[walk_rate_hz=R] beside <base>."""
    pattern = re.compile(r"^(.*)\[walk_rate_hz=([0-9.eE+-]+)\]$")
    variants = {}
    for scenario in data.scenarios:
        match = pattern.match(scenario or "")
        if match and match.group(1) in data.scenarios:
            variants.setdefault(match.group(1), []).append((float(match.group(2)), scenario))
    rows = []
    for base, rated in variants.items():
        for rate, scenario in [(0.0, base)] + sorted(rated):
            for (s, experiment, config, samples), g in sorted(data.groups.items(),
                                                             key=lambda kv: str(kv[0])):
                if s != scenario or experiment != 3:
                    continue
                counts = g.get("collisions") or {}
                rows.append([base, "per tick" if rate == 0.0 else f"{rate:g} Hz",
                             data.labels.get(config, config), fmt_num(samples),
                             fmt_num(g.get("trials")), fmt_success(g.get("success")),
                             fmt_num(counts.get("avoidable", 0)),
                             fmt_num(counts.get("unavoidable", 0))])
    if not rows:
        return []
    return [Heading(2, "Random-walk rate sensitivity (Exp 3)", "walk-rate"),
            Para("The same scene with its random-walk obstacles updated once per tick (the "
                 "default: 50 Hz at dt = 0.02 s) and at higher rates, closer to the authors' "
                 "per-frame updates (docs/scenario-format.md, Walk rate)."),
            Table(["Scene", "Walk rate", "Config", "Samples", "Trials",
                   "Success [Wilson 95 %]", "Avoidable collisions", "Unavoidable"], rows,
                  numeric={3, 4, 5, 6, 7})]


def build_document(data: Dataset, out_dir: Path, figures: dict[str, list[Figure]]) -> list:
    blocks = header_blocks(data, out_dir)
    links = [f"[Scene {s}](#scene-{slug(s)})" for s in data.scenarios]
    links.append("[Comparisons](#comparisons)")
    claims = claim_blocks(data)
    if claims:
        links.append("[Claims](#claims)")
    blocks.append(Para("Contents: " + " · ".join(links)))
    extra = walk_rate_blocks(data) + collision_blocks(data) + leg_blocks(data)
    for heading in (b for b in extra if isinstance(b, Heading)):
        links.insert(len(links) - (2 if claims else 1), f"[{heading.text}](#{heading.anchor})")
    blocks[-1] = Para("Contents: " + " · ".join(links))
    for scenario in data.scenarios:
        blocks += scene_blocks(data, scenario, figures.get(scenario, []))
    return blocks + extra + comparison_blocks(data) + claims


# ---- Markdown ----


def md_escape(text: str) -> str:
    return re.sub(r"([\\*_|<>])", r"\\\1", str(text)).replace("\n", " ")


def md_inline(text: str) -> str:
    """Escapes text outside `code` spans and [links](#x), which pass through."""
    parts = re.split(r"(`[^`]*`|\[[^\]]*\]\(#[^)]*\))", text)
    return "".join(p if p.startswith(("`", "[")) else md_escape(p) for p in parts)


def md_table(table: Table) -> list[str]:
    def text(cell: Any) -> str:
        if not isinstance(cell, Cell):
            return md_escape(cell)
        return md_escape(f"{cell.text} {cell.sub}" if cell.sub else cell.text)

    align = ["---:" if i in table.numeric else "---" for i in range(len(table.headers))]
    lines = ["| " + " | ".join(md_escape(h) for h in table.headers) + " |",
             "|" + "|".join(align) + "|"]
    lines += ["| " + " | ".join(text(c) for c in row) + " |" for row in table.rows]
    return lines


def render_markdown(blocks: list) -> str:
    out: list[str] = []
    for block in blocks:
        if isinstance(block, Heading):
            # A blank line after the anchor: an HTML block ends only at a blank line.
            anchor = f'<a id="{block.anchor}"></a>\n\n' if block.anchor else ""
            out.append(f"{anchor}{'#' * block.level} {md_escape(block.text)}")
        elif isinstance(block, Para):
            out.append(md_inline(block.text))
        elif isinstance(block, Bullets):
            out.append("\n".join(f"- {md_inline(item)}" for item in block.items))
        elif isinstance(block, Table):
            out.append("\n".join(md_table(block)))
        elif isinstance(block, Figure):
            out.append(f"![{md_escape(block.caption)}]({block.rel})\n\n"
                       f"*{md_escape(block.caption)}*")
    return "\n\n".join(out) + "\n"


# ---- HTML ----

HTML_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 2em auto;
       max-width: 1500px; padding: 0 1.5em; color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #345; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #ccc; margin-top: 2em; padding-bottom: .15em; }
h3 { margin-top: 1.6em; }
code { background: #f2f2f2; padding: 0 .25em; border-radius: 3px; font-size: 90%; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; font-size: 13px; margin: .6em 0 1.2em; }
th, td { border: 1px solid #d4d4d4; padding: 3px 7px; vertical-align: top; }
th { background: #eef1f5; text-align: left; }
tr:nth-child(even) td { background: #fafafa; }
td:first-child { white-space: nowrap; }
.sub { color: #666; font-size: 11px; }
td.num { text-align: right; white-space: nowrap; font-variant-numeric: tabular-nums; }
td.fail { color: #a31515; }
td.ok { color: #187a2f; font-weight: bold; text-align: center; }
td.bad { color: #a31515; font-weight: bold; text-align: center; }
figure { margin: 1em 0 2em; }
figure img { width: 100%; max-width: 1000px; height: auto; border: 1px solid #eee; }
figcaption { font-size: 13px; color: #555; margin-top: .3em; }
"""


def html_inline(text: str) -> str:
    """Escapes text; `code` spans become <code>, [text](#anchor) links become <a>."""
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]*)`", r"<code>\1</code>", out)
    return re.sub(r"\[([^\]]*)\]\((#[^)]*)\)", r'<a href="\2">\1</a>', out)


def html_table(table: Table) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in table.headers)
    body = []
    for row in table.rows:
        cells = []
        for i, cell in enumerate(row):
            cell = cell if isinstance(cell, Cell) else Cell(str(cell))
            classes = " ".join(c for c in (cell.cls, "num" if i in table.numeric else "") if c)
            attr = f' class="{classes}"' if classes else ""
            sub = f'<br><span class="sub">{html.escape(cell.sub)}</span>' if cell.sub else ""
            cells.append(f"<td{attr}>{html.escape(cell.text)}{sub}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return (f'<div class="scroll"><table><thead><tr>{head}</tr></thead>'
            f"<tbody>\n{chr(10).join(body)}\n</tbody></table></div>")


def html_figure(figure: Figure) -> str:
    data = base64.b64encode(figure.path.read_bytes()).decode("ascii")
    caption = html.escape(figure.caption)
    return (f'<figure><img alt="{caption}" src="data:image/svg+xml;base64,{data}">'
            f"<figcaption>{caption} <code>{html.escape(figure.rel)}</code></figcaption>"
            "</figure>")


def render_html(blocks: list) -> str:
    title = next((b.text for b in blocks if isinstance(b, Heading)), "rtplan report")
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>{html.escape(title)}</title><style>{HTML_STYLE}</style></head><body>"]
    for block in blocks:
        if isinstance(block, Heading):
            anchor = f' id="{block.anchor}"' if block.anchor else ""
            out.append(f"<h{block.level}{anchor}>{html.escape(block.text)}</h{block.level}>")
        elif isinstance(block, Para):
            out.append(f"<p>{html_inline(block.text)}</p>")
        elif isinstance(block, Bullets):
            items = "".join(f"<li>{html_inline(i)}</li>" for i in block.items)
            out.append(f"<ul>{items}</ul>")
        elif isinstance(block, Table):
            out.append(html_table(block))
        elif isinstance(block, Figure):
            out.append(html_figure(block))
    out.append("</body></html>")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------------


def import_pyplot():
    """matplotlib with the Agg backend; a ReportError if it is not installed."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise ReportError(f"matplotlib is not available to {sys.executable} ({exc}); "
                          "install python3-matplotlib") from exc
    return plt


def config_colours(data: Dataset) -> dict[str, Any]:
    """One colour per configuration, the same in every figure."""
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22", "#17becf"]
    return {c: palette[i % len(palette)] for i, c in enumerate(data.configs)}


def save_figure(plt, fig, path: Path) -> None:
    """SVG with text as text and without a date, so reruns give identical files."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="svg", bbox_inches="tight", metadata={"Date": None})
    plt.close(fig)


def runs_xy(data: Dataset, scenario: str, config: str, samples: int) -> list[tuple[float, float]]:
    """(planning time, executed cost) of the Exp 1 runs that reached the goal."""
    points = []
    for t in data.trials:
        if (t["scenario"], t["experiment"], t["config"], t["samples"]) != (scenario, 1, config,
                                                                           samples):
            continue
        x, y = finite(t.get("planning_time_s")), finite(t.get("executed_cost"))
        if t["status"] == SUCCESS_STATUS and x is not None and y is not None:
            points.append((x, y))
    return points


def valid_ellipse(ellipse: Any) -> bool:
    return (isinstance(ellipse, dict) and interval(ellipse.get("center")) is not None
            and finite(ellipse.get("semi_major")) is not None
            and finite(ellipse.get("semi_minor")) is not None
            and finite(ellipse.get("angle_rad")) is not None)


def draw_ellipse(ax, ellipse: dict, colour, gid: str) -> None:
    """Draws the ellipse; `gid` becomes the SVG group id (the test looks for it)."""
    from matplotlib.patches import Ellipse

    ax.add_patch(Ellipse(xy=tuple(ellipse["center"]), width=2 * ellipse["semi_major"],
                         height=2 * ellipse["semi_minor"],
                         angle=math.degrees(ellipse["angle_rad"]), fill=False,
                         edgecolor=colour, linewidth=1.0, alpha=0.8, gid=gid))


def time_cost_mean(group: dict) -> Optional[tuple[float, float]]:
    """summary.json's mean (planning time, executed cost) of the group's Fig. 3 points."""
    points = group.get("planning_time_vs_cost")
    return interval(points.get("mean")) if isinstance(points, dict) else None


def exp1_series(data: Dataset, scenario: str, config: str) -> list[dict]:
    """Fig. 3 data of one configuration, one entry per sample count: the single runs (from
    trials.jsonl), and their mean and 90 % ellipse (from summary.json; None where it has
    none)."""
    series = []
    for g in (g for g in groups_of(data, scenario, 1) if g["config"] == config):
        points = runs_xy(data, scenario, config, g["samples"])
        mean = time_cost_mean(g)
        ellipse = g.get("ellipse90")
        if points or mean:
            series.append({"samples": g["samples"], "points": points, "mean": mean,
                           "ellipse": ellipse if valid_ellipse(ellipse) else None})
    return series


def plot_exp1_config(ax, data: Dataset, scenario: str, config: str, colour) -> bool:
    """One configuration of Fig. 3: its runs, its ellipses, and its means joined by a line."""
    means = []
    for entry in exp1_series(data, scenario, config):
        if entry["points"]:
            xs, ys = zip(*entry["points"])
            ax.scatter(xs, ys, marker="s", s=16, facecolors="none", edgecolors=colour,
                       linewidths=0.7, alpha=0.6)
        if entry["mean"]:
            means.append((*entry["mean"], entry["samples"]))
        if entry["ellipse"]:
            draw_ellipse(ax, entry["ellipse"], colour,
                         f"ellipse90-{slug(config)}-{entry['samples']}")
    if not means:
        return False
    ax.plot([m[0] for m in means], [m[1] for m in means], "-o", color=colour, markersize=6,
            linewidth=1.2, zorder=3)
    for x, y, samples in means:
        ax.annotate(str(samples), (x, y), textcoords="offset points", xytext=(5, 4),
                    fontsize=7, color=colour)
    return True


def exp1_legend(ax, data: Dataset, configs: list[str], colours: dict) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=colours[c], marker="o", label=data.labels[c])
               for c in configs]
    handles += [Line2D([], [], color="grey", marker="s", markerfacecolor="none", linestyle="",
                       label="single run"),
                Line2D([], [], color="grey", marker="o", linestyle="",
                       label="mean per sample count"),
                Line2D([], [], color="grey", linewidth=1.0, label="90 % data ellipse")]
    ax.legend(handles=handles, fontsize=8, loc="best")


def figure_exp1_scatter(plt, data: Dataset, scenario: str, path: Path) -> bool:
    """Fig. 3 analogue: Exp 1 executed cost vs planning time, runs, means and 90 % ellipses."""
    groups = groups_of(data, scenario, 1)
    if not any(runs_xy(data, scenario, g["config"], g["samples"]) or time_cost_mean(g)
               for g in groups):
        return False
    colours = config_colours(data)
    fig, ax = plt.subplots(figsize=(FIG_WIDTH_IN * 0.75, FIG_WIDTH_IN * 0.5))
    shown = [c for c in data.configs if plot_exp1_config(ax, data, scenario, c, colours[c])]
    exp1_legend(ax, data, shown, colours)
    ax.set(xlabel="planning time (s, simulated)", ylabel="executed cost (m)",
           title=f"{scenario}: Exp 1, executed cost vs planning time (runs that reached the goal)")
    ax.title.set_fontsize(10)
    ax.grid(True, alpha=0.3)
    save_figure(plt, fig, path)
    return True


def samples_axis(ax, data: Dataset, scenario: str) -> None:
    """x axis 'samples' with a tick at every sample count of the scene (if not too many)."""
    counts = sorted({k[3] for k in data.groups if k[0] == scenario and k[3] is not None})
    if 0 < len(counts) <= 8:
        ax.set_xticks(counts)
    ax.set_xlabel("samples")


def series(data: Dataset, scenario: str, experiment: int, config: str, metric: str):
    """(samples, mean, lower error, upper error) of one metric, for the groups that have it."""
    xs, ys, lo, hi = [], [], [], []
    for g in groups_of(data, scenario, experiment):
        stats = metric_stats(g, metric) if g["config"] == config else None
        if stats is None:
            continue
        mean = float(stats["mean"])
        ci = interval(stats.get("boot95")) or (mean, mean)
        xs.append(g["samples"])
        ys.append(mean)
        lo.append(max(mean - ci[0], 0.0))
        hi.append(max(ci[1] - mean, 0.0))
    return xs, ys, lo, hi


def dodge(xs: list, index: int, count: int) -> list[float]:
    """Shifts x positions slightly so that error bars of different series do not overlap."""
    if not xs:
        return []
    span = (max(xs) - min(xs)) or max(xs) or 1
    step = span * 0.012
    return [x + (index - (count - 1) / 2) * step for x in xs]


def figure_vs_exp1(plt, data: Dataset, scenario: str, experiment: int, path: Path) -> bool:
    """Figs. 4-7 analogue: (a) executed cost and (b) arrival time vs samples, Exp e vs Exp 1."""
    panels = (("executed_cost", "(a) executed cost (m)"),
              ("arrival_time_s", "(b) arrival time (s, simulated)"))
    # Exp 1 is the reference of the configurations run in this experiment, not of the others
    # (batch baselines run only in Exp 1 appear in Fig. 3 and the tables).
    configs = [c for c in data.configs
               if any(series(data, scenario, experiment, c, m)[0] for m, _ in panels)]
    if not configs:
        return False
    colours = config_colours(data)
    fig, axes = plt.subplots(1, 2, figsize=(FIG_WIDTH_IN, FIG_WIDTH_IN * 0.38))
    for ax, (metric, title) in zip(axes, panels):
        lines = [(c, e) for c in configs for e in (1, experiment)
                 if series(data, scenario, e, c, metric)[0]]
        for index, (config, exp) in enumerate(lines):
            xs, ys, lo, hi = series(data, scenario, exp, config, metric)
            ax.errorbar(dodge(xs, index, len(lines)), ys, yerr=[lo, hi], capsize=3,
                        color=colours[config], linestyle="-" if exp == 1 else "--",
                        marker="o" if exp == 1 else "s", markersize=4, linewidth=1.2,
                        label=f"{data.labels[config]}, Exp {exp}")
        samples_axis(ax, data, scenario)
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
        if lines:
            ax.legend(fontsize=7, loc="best")
    fig.suptitle(f"{scenario}: Exp {experiment} (dashed) against Exp 1 (solid); "
                 "means of the runs that reached the goal, bootstrap 95 % intervals",
                 fontsize=10)
    save_figure(plt, fig, path)
    return True


def success_series(data: Dataset, scenario: str, experiment: int, config: str):
    xs, ys, lo, hi = [], [], [], []
    for g in groups_of(data, scenario, experiment):
        s = g.get("success") if g["config"] == config else None
        rate = finite(s.get("rate")) if isinstance(s, dict) else None
        if rate is None:
            continue
        ci = interval(s.get("wilson95")) or (rate, rate)
        xs.append(g["samples"])
        ys.append(100 * rate)
        lo.append(max(100 * (rate - ci[0]), 0.0))
        hi.append(max(100 * (ci[1] - rate), 0.0))
    return xs, ys, lo, hi


def figure_success(plt, data: Dataset, scenario: str, path: Path) -> bool:
    """Success rate vs samples, one panel per experiment, Wilson 95 % intervals."""
    experiments = [e for e in experiments_of(data, scenario)
                   if any(success_series(data, scenario, e, c)[0] for c in data.configs)]
    if not experiments:
        return False
    colours = config_colours(data)
    fig, axes = plt.subplots(1, len(experiments), squeeze=False, sharey=True,
                             figsize=(min(FIG_WIDTH_IN, 3.6 * len(experiments) + 1),
                                      FIG_WIDTH_IN * 0.33))
    handles = {}
    for ax, experiment in zip(axes[0], experiments):
        configs = [c for c in data.configs if success_series(data, scenario, experiment, c)[0]]
        for index, config in enumerate(configs):
            xs, ys, lo, hi = success_series(data, scenario, experiment, config)
            handles[config] = ax.errorbar(dodge(xs, index, len(configs)), ys, yerr=[lo, hi],
                                          capsize=3, marker="o", markersize=4,
                                          color=colours[config], label=data.labels[config])
        samples_axis(ax, data, scenario)
        ax.set_title(f"Exp {experiment}", fontsize=10)
        ax.set_ylim(-3, 103)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("success (% reached goal)")
    ordered = [c for c in data.configs if c in handles]  # one legend for all panels
    fig.legend([handles[c] for c in ordered], [data.labels[c] for c in ordered], fontsize=8,
               loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(len(ordered), 6))
    fig.suptitle(f"{scenario}: success rate, Wilson 95 % intervals", fontsize=10)
    save_figure(plt, fig, path)
    return True


def make_figures(data: Dataset, out_dir: Path) -> dict[str, list[Figure]]:
    """Writes every figure that has data; returns them per scene, in report order."""
    plt = import_pyplot()
    with plt.rc_context(FIGURE_RC):
        return {s: figs for s in data.scenarios if (figs := scene_figures(plt, data, s, out_dir))}


def scene_figures(plt, data: Dataset, scenario: str, out_dir: Path) -> list[Figure]:
    """The figures of one scene that have data: Fig. 3, Figs. 4-7 and success analogues."""
    name = slug(scenario)
    plans = [(f"{name}_exp1_cost_vs_planning_time.svg",
              f"{scenario}: Exp 1 executed cost vs planning time (Fig. 3 analogue)",
              lambda p: figure_exp1_scatter(plt, data, scenario, p))]
    for exp in (2, 3):
        plans.append((f"{name}_exp{exp}_vs_exp1.svg",
                      f"{scenario}: executed cost and arrival time vs samples, Exp {exp} "
                      f"against Exp 1 (Figs. {'4-5' if exp == 2 else '6-7'} analogue)",
                      lambda p, e=exp: figure_vs_exp1(plt, data, scenario, e, p)))
    plans.append((f"{name}_success.svg", f"{scenario}: success rate vs samples",
                  lambda p: figure_success(plt, data, scenario, p)))
    figures = []
    for filename, caption, draw in plans:
        path = out_dir / "figures" / filename
        if draw(path):
            figures.append(Figure(path=path, rel=f"figures/{filename}", caption=caption))
    return figures


# --------------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------------


def parse_args(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog="report.py",
        description="Render DIR/report.md, DIR/report.html and DIR/figures/*.svg from "
                    "DIR/trials.jsonl and DIR/summary.json (docs/reports.md).")
    parser.add_argument("dir", metavar="DIR", type=Path, help="the experiment output directory")
    parser.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    return parser.parse_args(argv)


def render(out_dir: Path) -> tuple[int, list[str]]:
    """Reads the inputs, writes the report; returns the number of figures and the warnings."""
    if not out_dir.is_dir():
        raise ReportError(f"{out_dir}: not a directory")
    trials, warnings = read_trials(out_dir / "trials.jsonl")
    summary = read_summary(out_dir / "summary.json")
    data = build_dataset(trials, summary, warnings)
    figures = make_figures(data, out_dir)
    blocks = build_document(data, out_dir, figures)
    try:
        (out_dir / "report.md").write_text(render_markdown(blocks), encoding="utf-8")
        (out_dir / "report.html").write_text(render_html(blocks), encoding="utf-8")
    except OSError as exc:
        raise ReportError(f"cannot write the report: {exc}") from exc
    return sum(len(f) for f in figures.values()), data.warnings


def main(argv: list[str]) -> int:
    args = parse_args(argv)
    try:
        count, warnings = render(args.dir)
    except ReportError as exc:
        print(f"report.py: error: {exc}", file=sys.stderr)
        return 2
    for warning in warnings:
        print(f"report.py: warning: {warning}", file=sys.stderr)
    if not args.quiet:
        print(f"report.py: wrote {args.dir / 'report.md'}, {args.dir / 'report.html'} "
              f"and {count} figures in {args.dir / 'figures'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
