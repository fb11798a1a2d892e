"""The report of scripts/report.py as a list of blocks (headings, paragraphs, bullet lists,
tables, figures) that report_render.py turns into Markdown and HTML: the block types, the cell
formatting and one builder per section, in report order (build_document).
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path
from typing import Any, Optional

from report_blocks import Bullets, Cell, Figure, Heading, Para, Table
from report_data import (STATUSES, SUCCESS_STATUS, Dataset, describe_key, experiments_of,
                         finite, group_key, group_sort_key, groups_of, interval, metric_stats,
                         slug, unique)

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
REPLAY_FILE = re.compile(r"replays/[A-Za-z0-9._-]+\.html")
METRIC_BY_KEY = {m.key: m for m in TABLE_METRICS + (Metric("planned_cost", "Planned cost", "m"),)}
# A walk-rate variant of a scene (docs/scenario-format.md, Walk rate).
WALK_RATE = re.compile(r"^(.*)\[walk_rate_hz=([0-9.eE+-]+)\]$")
# Scenes whose obstacles do not random-walk, so that a walk rate does not apply to them
# (docs/scenario-format.md, Walk rate); the walk-rate section says so when the sweep has them.
NO_RANDOM_WALK = {"mine": "the mine's trucks move in straight lines at constant speed"}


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


def fmt_metric(stats: Optional[dict], trials: Optional[int]) -> Cell:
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


def fmt_success(success: Any) -> Cell:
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



# --------------------------------------------------------------------------------------------
# Sections
# --------------------------------------------------------------------------------------------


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
    blocks += error_blocks(data.trials) + clock_blocks(data.trials)
    if data.warnings:
        blocks += [Heading(3, "Warnings"), Bullets(data.warnings)]
    blocks += files_blocks(out_dir)
    return blocks


def clock_blocks(trials: list[dict]) -> list:
    """Which clock the CPU-time figures come from (records before the choice: thread CPU), and,
    for the monotonic clock, how many trials waited for a core: their figures include waits."""
    clocks = sorted({t.get("tick_clock", "thread_cpu") for t in trials})
    if not clocks:
        return []
    text = ("CPU-time figures (planning CPU, tick CPU percentiles) are measured on "
            + " and ".join({"thread_cpu": "the thread's CPU clock",
                            "monotonic": "the monotonic clock"}.get(c, f"`{c}`") for c in clocks)
            + " (docs/trial-record.md, Tick clock).")
    runs = sorted({t.get("min_cpu_of_runs", 1) for t in trials})
    if runs != [1]:  # --cpu-runs / trial.cpu_runs
        text += (" Each is the least over " + " or ".join(map(str, runs)) + " runs of its trial"
                 " (each tick's least for the tick percentiles; docs/trial-record.md, Least of"
                 " several runs).")
    monotonic = [t for t in trials if t.get("tick_clock") == "monotonic"]
    shared = [t for t in monotonic if (t.get("thread_cpu_share") or 1.0) < 0.9]
    if monotonic:
        text += (f" {len(shared)} of the {len(monotonic)} monotonic-clock trials had less than "
                 "90 % of a core (`thread_cpu_share`)"
                 + (": their CPU-time figures include time spent waiting for a core."
                    if shared else "."))
    blocks: list = [Para(text)]
    if shared:
        blocks[0] = Para(text + " Re-run on an idle machine, or with `--tick-clock thread_cpu`, "
                         "for CPU times unaffected by load.")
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
    # `paper` is where the claim comes from: the paper's statement, or a planner's target.
    return Table(["Id", "Scene", "Samples", "Claim", "Source", "Measured", "Interval", "Holds",
                  "Note"], rows, numeric={2})


def scene_blocks(data: Dataset, scenario: str, figures: list[Figure]) -> list:
    blocks: list = [Heading(2, f"Scene {scenario}", f"scene-{slug(scenario)}")]
    match = WALK_RATE.match(scenario or "")
    if match and match.group(1) in data.scenarios:
        blocks.append(Para(f"The {match.group(1)} with its random walk at {match.group(2)} Hz: "
                           "see [Random-walk rate sensitivity](#walk-rate) for it beside the "
                           f"{match.group(1)}."))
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
    for key in sorted(data.groups, key=group_sort_key(data)):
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


def replay_blocks(out_dir: Path, warnings: list[str]) -> list:
    """Links to the replay pages `rtplan experiment` wrote (replays/index.json): every failed
    trial up to the index's cap, and one successful trial per group. Nothing without them."""
    index_path = out_dir / "replays" / "index.json"
    if not index_path.is_file():
        return []
    try:
        index = json.loads(index_path.read_text(encoding="utf-8"))
        entries = index["replays"]
        cap, failed = int(index["max_failed"]), int(index["failed_trials"])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        warnings.append(f"{index_path}: unreadable ({exc}); no replay links")
        return []
    items = {"failed": [], "success example": []}
    for entry in entries:
        if not isinstance(entry, dict) or not REPLAY_FILE.fullmatch(str(entry.get("file"))):
            warnings.append(f"{index_path}: an entry without a replays/*.html file was skipped")
            continue
        if not (out_dir / entry["file"]).is_file():
            warnings.append(f"{index_path}: {entry['file']} is missing; not linked")
            continue
        note = (f" (its re-run ended {entry['rerun_status']}: a wall-clock trial)"
                if entry.get("rerun_status") else "")
        items.setdefault(str(entry.get("reason")), []).append(
            f"[{entry.get('key')}]({entry['file']}) {entry.get('status')}{note}")
    blocks = [Heading(2, "Replays", "replays"),
              Para("Each link opens a self-contained page that animates the trial tick by tick "
                   "(docs/replay.md); the trials were re-run from their seeds. "
                   f"Failed trials: {failed}, of which the first {min(failed, cap)} in key order "
                   f"are replayed (cap {cap}).")]
    if items["failed"]:
        blocks += [Para("Failed trials:"), Bullets(items["failed"])]
    if items["success example"]:
        blocks += [Para("One successful trial per group:"), Bullets(items["success example"])]
    return blocks
def realtime_overview_blocks(data: Dataset) -> list:
    """Exp 3 at a glance: one row per scene and configuration (at the scene's largest Exp 3
    sample count) with success, executed cost and collisions by class; nothing without Exp 3.
    Every configuration run in Exp 3 is a real-time planner (batch planners wait for their
    path, Exp 1)."""
    rows = []
    for scenario in data.scenarios:
        groups = groups_of(data, scenario, 3)
        if not groups:
            continue
        largest = max(g["samples"] or 0 for g in groups)
        for g in (g for g in groups if (g["samples"] or 0) == largest):
            trials = g.get("trials")
            counts = g.get("collisions") or {}
            avoidable, unavoidable = counts.get("avoidable", 0), counts.get("unavoidable", 0)
            rows.append([scenario, data.labels.get(g["config"], g["config"]),
                         fmt_num(g.get("samples")), fmt_num(trials), fmt_success(g.get("success")),
                         fmt_metric(metric_stats(g, "executed_cost"), trials),
                         fmt_vs_exp2(g), Cell(fmt_num(avoidable), "bad" if avoidable else ""),
                         fmt_num(unavoidable)])
    if not rows:
        return []
    headers = ["Scene", "Config", "Samples", "Trials", "Success [Wilson 95 %]",
               "Executed cost (m)", "Cost vs Exp 2", "Avoidable collisions", "Unavoidable"]
    against_exp2 = ("that cost against the same configuration's Exp 2 (the same scene without "
                    "moving obstacles; relative difference of the means, and the paired "
                    "Wilcoxon p of Exp 3 − Exp 2), ")
    if all(row[6].text == "–" for row in rows):  # no configuration ran Exp 2 as well
        headers.pop(6)
        rows = [row[:6] + row[7:] for row in rows]
        against_exp2 = ""
    return [Heading(2, "Real-time planners on every scene (Exp 3)", "exp3-overview"),
            Para("Per scene and configuration, at the scene's largest Exp 3 sample count: the "
                 "success rate over all trials, the executed cost over the trials that reached "
                 f"the goal, {against_exp2}and the collisions by class (avoidable: sensed for "
                 "at least 0.5 s and hit while driving toward it; docs/trial-record.md)."),
            Table(headers, rows, numeric=set(range(2, len(headers))))]


def fmt_vs_exp2(group: dict) -> Cell:
    """An Exp 3 group's executed cost against its configuration's Exp 2 (summary.json's
    `vs_exp2`): '+6.1 %' with the paired p below; '–' without an Exp 2 group."""
    cost = (group.get("vs_exp2") or {}).get("executed_cost") or {}
    relative = finite(cost.get("relative"))
    if relative is None:
        return Cell("–")
    test = cost.get("test") or {}
    return Cell(f"{100 * relative:+.1f} %", sub=f"p = {fmt_p(test['p'])}" if "p" in test else "")


def leg_blocks(data: Dataset) -> list:
    """Goal sequences: planning time per leg (summary.json's `legs`); the second leg against
    the first shows tree reuse. Nothing when no group has more than one leg."""
    rows = []
    for key in sorted(data.groups, key=group_sort_key(data)):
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


def walk_rate_variants(data: Dataset) -> dict[str, list[tuple[float, str]]]:
    """The scenes named <base>[walk_rate_hz=R] whose base the sweep also has, per base."""
    variants: dict[str, list[tuple[float, str]]] = {}
    for scenario in data.scenarios:
        match = WALK_RATE.match(scenario or "")
        if match and match.group(1) in data.scenarios:
            variants.setdefault(match.group(1), []).append((float(match.group(2)), scenario))
    return variants


def walk_rate_row(data: Dataset, scene: str, rate: str, key: tuple) -> list:
    g = data.groups[key]
    counts = g.get("collisions") or {}
    return [scene, rate, data.labels.get(key[2], key[2]), fmt_num(key[3]),
            fmt_num(g.get("trials")), fmt_success(g.get("success")),
            fmt_num(counts.get("avoidable", 0)), fmt_num(counts.get("unavoidable", 0))]


def walk_rate_blocks(data: Dataset) -> list:
    """Exp 3 success and collisions of one scene at several random-walk rates, when the sweep
    has scenes named <base>[walk_rate_hz=R] beside <base>: one row per rate at each
    (configuration, sample count) the variants ran. A scene without random-walk obstacles
    (NO_RANDOM_WALK) gets its rows at those cells, marked as not applicable."""
    variants = walk_rate_variants(data)
    order = {c: i for i, c in enumerate(data.configs)}

    def cells_of(scenes: list[str]) -> list[tuple]:
        found = {(c, n) for (s, e, c, n) in data.groups if s in scenes and e == 3}
        return sorted(found, key=lambda cn: (order.get(cn[0], len(order)), cn[1] or 0))

    rows = []
    ran = set()
    for base, rated in variants.items():
        cells = cells_of([s for _, s in rated])
        ran.update(cells)
        for config, samples in cells:
            for rate, scenario in [(0.0, base)] + sorted(rated):
                if (scenario, 3, config, samples) in data.groups:
                    rows.append(walk_rate_row(data, base, "per tick" if rate == 0.0 else
                                              f"{rate:g} Hz", (scenario, 3, config, samples)))
    if not rows:
        return []
    notes = []
    for scene, reason in NO_RANDOM_WALK.items():
        if scene in variants or scene not in data.scenarios:
            continue
        notes.append(f"The walk rate does not apply to the {scene}: {reason}, so the sweep "
                     f"has no variants of it; its rows at the same cells (once per tick, the "
                     f"only rate there is) are given for comparison.")
        for config, samples in sorted(ran, key=lambda cn: (order.get(cn[0], len(order)),
                                                            cn[1] or 0)):
            if (scene, 3, config, samples) in data.groups:
                rows.append(walk_rate_row(data, scene, "does not apply",
                                          (scene, 3, config, samples)))
    others = [s for s in data.scenarios if s not in variants and s not in NO_RANDOM_WALK
              and not WALK_RATE.match(s or "") and any(k[0] == s and k[1] == 3
                                                       for k in data.groups)]
    if others:
        notes.append("Scenes run in Exp 3 without walk-rate variants in this sweep: "
                     + ", ".join(others) + ".")
    return [Heading(2, "Random-walk rate sensitivity (Exp 3)", "walk-rate"),
            Para("The same scene with its random-walk obstacles updated once per tick (the "
                 "default: 50 Hz at dt = 0.02 s) and at higher rates, closer to the authors' "
                 "per-frame updates (docs/scenario-format.md, Walk rate). One row per rate at "
                 "each configuration and sample count the variants ran.")] + \
        [Para(note) for note in notes] + \
        [Table(["Scene", "Walk rate", "Config", "Samples", "Trials",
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
    extra = (realtime_overview_blocks(data) + walk_rate_blocks(data) + collision_blocks(data)
             + leg_blocks(data) + replay_blocks(out_dir, data.warnings))
    for heading in (b for b in extra if isinstance(b, Heading)):
        links.insert(len(links) - (2 if claims else 1), f"[{heading.text}](#{heading.anchor})")
    blocks[-1] = Para("Contents: " + " · ".join(links))
    for scenario in data.scenarios:
        blocks += scene_blocks(data, scenario, figures.get(scenario, []))
    return blocks + extra + comparison_blocks(data) + claims
