"""The synthetic sweep of the report test (tests/report/test_report.py): 72 trials (2 scenes x 3
experiments x 2 configs x 2 sample counts x 3 repetitions, with collisions, planner failures, a
timeout and an error), the summary.json that matches them, and helpers that read a rendered
report.md (table rows, sections)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

SCENES = ("maze", "mine")
CONFIGS = (("rt_fmt", "RT-FMT", "rt_fmt"), ("rt_rrt_star", "RT-RRT*", "rt_rrt_star"))
SAMPLES = (500, 1500)
REPS = 3
OMITTED_GROUP = ("mine", 2, "rt_rrt_star", 1500)  # in trials.jsonl, not in summary.json
NULL_ELLIPSE_GROUP = ("maze", 1, "rt_fmt", 1500)  # ellipse90: null -> the report draws none
# Statistics in the synthetic summary.json that no computation from trials.jsonl would give:
# the report must show these, proving it takes its numbers from summary.json.
PLANTED_WILSON_GROUP = ("maze", 2, "rt_fmt", 500)
PLANTED_WILSON = [0.123, 0.987]
PLANTED_MEAN_GROUP = ("maze", 1, "rt_rrt_star", 500)
PLANTED_MEAN = [7.25, 42.5]
# summary.json's Exp 3 against Exp 2 for one group (the others have none): the report's
# "Cost vs Exp 2" cell shows it as planted.
PLANTED_VS_EXP2_GROUP = ("maze", 3, "rt_fmt", 1500)
PLANTED_VS_EXP2 = {"executed_cost": {"exp2_mean": 20.0, "exp2_n": 3, "relative": 0.0612,
                                     "test": {"pairs": 3, "p": 2.5e-8}},
                   "arrival_time_s": {"exp2_mean": 10.0, "exp2_n": 3, "relative": 0.05,
                                      "test": None}}
PLUGIN = {"planner_origin": "acme_plugin", "planner_version": "3.1.4"}  # rt_rrt_star's
ERROR_MESSAGE = "std::bad_alloc while building the tree"
CLAIM_SET = {"name": "synthetic_claims", "title": "Claims of a synthetic paper",
             "caveats": ["Synthetic caveat: the numbers are made up."]}
CLAIMS = [
    {"id": "exp1_cost", "claim": "RT-FMT has lower Exp 1 executed cost", "paper": "lower",
     "measured": "-3.1 m", "interval": "[-4.0, -2.2]", "holds": True, "note": "paired",
     "claim_set": "synthetic_claims"},
    {"id": "exp3_maze_success", "claim": "RT-FMT reaches 100 % in maze Exp 3", "paper": "100 %",
     "measured": "66.7 %", "interval": "[20.8, 93.9]", "holds": False, "note": "small n",
     "claim_set": "synthetic_claims"},
    {"id": "exp3_mine_success", "claim": "RT-FMT 84 % in mine Exp 3", "paper": "84 %",
     "measured": "–", "interval": "", "holds": None, "note": "not enough trials",
     "claim_set": "synthetic_claims"},
]


# ---- synthetic data --------------------------------------------------------------------------


def status_of(scene: str, exp: int, config: str, samples: int, rep: int) -> str:
    """Deterministic outcome pattern with every failure kind present."""
    if (scene, exp, config, samples, rep) == ("mine", 3, "rt_fmt", 1500, 2):
        return "error"
    if (scene, exp, config, samples, rep) == ("mine", 1, "rt_rrt_star", 500, 1):
        return "timeout"
    if config == "rt_rrt_star" and samples == 500 and rep == 0 and scene == "maze":
        return "planner_failed"
    if exp == 3 and (rep + samples // 500 + (config == "rt_rrt_star")) % 3 == 0:
        return "collision"
    return "reached_goal"


def make_trial(scene: str, exp: int, config: tuple, samples: int, rep: int) -> dict:
    name, label, planner = config
    status = status_of(scene, exp, name, samples, rep)
    key = f"{scene}/{name}/exp{exp}/n{samples}/rep{rep}"
    base = {"suite": "synthetic_suite", "key": key, "config": name, "label": label,
            "planner": planner, "scenario": scene, "experiment": exp, "samples": samples,
            "repetition": rep, "seed": 1000 + rep, "status": status}
    if status == "error":
        return dict(base, error=ERROR_MESSAGE)
    if name == "rt_rrt_star":
        base.update(PLUGIN)
    slow = 1.6 if name == "rt_rrt_star" else 1.0
    scale = 3.0 if scene == "mine" else 1.0
    plan = 0.4 * slow * samples / 500 + 0.03 * rep
    cost = scale * (60.0 * slow - samples / 250 + 1.5 * rep + (8 if exp == 3 else 0))
    found = status not in ("planner_failed", "timeout")
    reached = status == "reached_goal"
    first = plan if exp == 1 else 0.02
    return dict(base, planned_cost=cost - 1 if found else None,
                executed_cost=cost if status != "planner_failed" else 0.0,
                planning_time_s=plan if found else None,
                planning_cpu_s=plan / 4 if found else None,
                arrival_time_s=(first + cost / 2.0) if reached else None,
                first_motion_s=first if status != "planner_failed" else None,
                tick_cpu_p99_us=120.0 * slow + rep, tick_cpu_max_us=300.0 * slow,
                params={"gamma_s": 1.1}, failure_reason="")


def make_trials() -> list[dict]:
    return [make_trial(s, e, c, n, r) for s in SCENES for e in (1, 2, 3) for c in CONFIGS
            for n in SAMPLES for r in range(REPS)]


def wilson(k: int, n: int, z: float = 1.959963984540054) -> list[float]:
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return [max(0.0, c - h), min(1.0, c + h)]


def stats(values: list, trials: int) -> dict:
    vals = [v for v in values if v is not None]
    if not vals:
        return {"n": 0, "excluded": trials, "mean": None, "sd": 0.0, "median": None,
                "boot95": [None, None]}
    mean = sum(vals) / len(vals)
    sd = math.sqrt(sum((v - mean) ** 2 for v in vals) / (len(vals) - 1)) if len(vals) > 1 else 0
    return {"n": len(vals), "excluded": trials - len(vals), "mean": mean, "sd": sd,
            "median": sorted(vals)[len(vals) // 2], "boot95": [min(vals), max(vals)]}


def make_group(key: tuple, members: list[dict]) -> dict:
    scene, exp, config, samples = key
    n = len(members)
    counts: dict = {}
    for t in members:
        counts[t["status"]] = counts.get(t["status"], 0) + 1
    k = counts.get("reached_goal", 0)
    ok = [t for t in members if t["status"] == "reached_goal"]
    planned = [t for t in members if t.get("planned_cost") is not None]
    metrics = {
        "planning_time_s": stats([t["planning_time_s"] for t in planned], n),
        "planning_cpu_s": stats([t["planning_cpu_s"] for t in planned], n),
        "executed_cost": stats([t["executed_cost"] for t in ok], n),
        "arrival_time_s": stats([t["arrival_time_s"] for t in ok], n),
        "first_motion_s": stats([t.get("first_motion_s") for t in members], n),
        "tick_cpu_p99_us": stats([t.get("tick_cpu_p99_us") for t in members], n),
    }
    xs = [t["planning_time_s"] for t in ok]
    ys = [t["executed_cost"] for t in ok]
    mean = [sum(xs) / len(xs), sum(ys) / len(ys)] if ok else None
    if key == PLANTED_MEAN_GROUP:
        mean = PLANTED_MEAN
    ellipse = None
    if exp == 1 and key != NULL_ELLIPSE_GROUP and len(ok) >= 2:
        ellipse = {"center": mean, "semi_major": 3.0, "semi_minor": 0.05, "angle_rad": 1.5,
                   "level": 0.9, "n": len(ok)}
    success = {"k": k, "n": n, "rate": k / n, "wilson95": wilson(k, n)}
    if key == PLANTED_WILSON_GROUP:
        success["wilson95"] = PLANTED_WILSON
    return {"scenario": scene, "experiment": exp, "config": config,
            "label": members[0]["label"], "planner": members[0]["planner"], "samples": samples,
            "trials": n, "status_counts": counts, "success": success, "metrics": metrics,
            "planning_time_vs_cost": {"n": len(ok), "mean": mean}, "ellipse90": ellipse,
            "vs_exp2": PLANTED_VS_EXP2 if key == PLANTED_VS_EXP2_GROUP else None}


def make_summary(trials: list[dict]) -> dict:
    by_key: dict = {}
    for t in trials:
        by_key.setdefault((t["scenario"], t["experiment"], t["config"], t["samples"]),
                          []).append(t)
    groups = [make_group(k, m) for k, m in by_key.items() if k != OMITTED_GROUP]
    comparisons = [
        {"scenario": "maze", "experiment": 1, "samples": 1500, "metric": "executed_cost",
         "a": "rt_fmt", "b": "rt_rrt_star", "n_pairs": 3, "w_plus": 0, "w_minus": 6,
         "z": -1.6, "p": 0.1088, "effect_r": -0.92, "rank_biserial": -1.0,
         "median_difference": -36.0},
        {"scenario": "mine", "experiment": 2, "samples": 500, "metric": "arrival_time_s",
         "a": "rt_fmt", "b": "rt_rrt_star", "n_pairs": 3, "w_plus": 0, "w_minus": 6,
         "z": -1.6, "p": 2.5e-7, "effect_r": -0.92, "rank_biserial": -1.0,
         "median_difference": -54.0},
    ]
    configs = [{"config": name, "label": label, "planner": planner, "planner_origin": "builtin",
                "planner_version": "", "trials": sum(t["config"] == name for t in trials)}
               for name, label, planner in CONFIGS]
    configs[1].update(PLUGIN)
    return {"format": "rtplan-summary/2", "configs": configs, "groups": groups,
            "comparisons": comparisons, "claim_sets": [CLAIM_SET], "claims": CLAIMS}


def write_dir(path: Path, trials: list[dict], summary: dict) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    with open(path / "trials.jsonl", "w", encoding="utf-8") as f:
        for t in trials:
            f.write(json.dumps(t) + "\n")
    (path / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    return path


def md_label(label: str) -> str:
    return label.replace("*", "\\*")


def success_cell(group: dict) -> str:
    s = group["success"]
    lo, hi = s["wilson95"]
    return f"{100 * s['rate']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]"


def find_group(summary: dict, key: tuple) -> dict:
    return next(g for g in summary["groups"]
                if (g["scenario"], g["experiment"], g["config"], g["samples"]) == key)


def table_row(md: str, *cells: str) -> str:
    """The first Markdown table row that starts with these cells."""
    prefix = "| " + " | ".join(cells) + " |"
    rows = [line for line in md.splitlines() if line.startswith(prefix)]
    assert rows, f"no table row starting with {prefix!r}"
    return rows[0]


def section(md: str, heading: str) -> str:
    """The Markdown text from the '### heading' line to the next heading."""
    start = md.index(heading)
    rest = md[start + len(heading):]
    match = re.search(r"\n#{1,3} ", rest)
    return rest[: match.start()] if match else rest
