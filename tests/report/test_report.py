#!/usr/bin/python3
"""End-to-end test of scripts/report.py (and the report_*.py modules it imports) on a
synthetic sweep directory.

Builds DIR/trials.jsonl (synthetic_sweep.py: 72 trials, 2 scenes x 3 experiments x 2 configs x 2 sample counts x
3 repetitions, with collisions, planner failures, a timeout and an error) and a matching
DIR/summary.json, renders the report, and checks the tables, the claims, the figures, that
every statistic shown is summary.json's, and the error handling. Prints one line per check and
"report: N passed, M failed"; exits 1 if any check failed.

The report module is imported once and run in this process (matplotlib is imported once: a
separate interpreter per rendering spent most of the test's time importing it); one case runs
report.py as a program, to check its command-line contract (exit status 2, one stderr line).

Usage: /usr/bin/python3 tests/report/test_report.py [--keep DIR]
  --keep DIR   build the synthetic sweep in DIR and keep it (to look at the report)
Prints "SKIPPED: ..." and exits 0 when matplotlib is not importable.
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import dataclasses
import importlib.util
import io
import json
import random
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
REPORT_MODULE = None  # scripts/report.py, loaded once by main()
DATA_MODULE = None  # scripts/report_data.py, which report.py imports
FIGURES_MODULE = None  # scripts/report_figures.py
REPORT_DOCUMENT = None  # scripts/report_document.py
REPORT = REPO / "scripts" / "report.py"
PYTHON = sys.executable
from synthetic_sweep import (  # noqa: E402 - the folder of this script is on sys.path
    SCENES,
    CONFIGS,
    SAMPLES,
    REPS,
    OMITTED_GROUP,
    PLANTED_WILSON_GROUP,
    PLANTED_WILSON,
    PLANTED_MEAN_GROUP,
    PLANTED_MEAN,
    PLANTED_VS_EXP2_GROUP,
    ERROR_MESSAGE,
    CLAIMS,
    make_trial,
    make_trials,
    make_group,
    make_summary,
    write_dir,
    md_label,
    success_cell,
    find_group,
    table_row,
    section)

def load_report_module():
    """scripts/report.py as the module "report". Its sibling modules (report_data.py, ...)
    resolve as they do when it runs as a program, from its folder on sys.path."""
    scripts = str(REPORT.parent)
    if scripts not in sys.path:
        sys.path.insert(0, scripts)
    spec = importlib.util.spec_from_file_location("report", REPORT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["report"] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


@dataclasses.dataclass
class Run:
    returncode: int
    stdout: str
    stderr: str


def run_report(path: Path) -> Run:
    """report.py's main() on DIR, in this process (matplotlib stays imported)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = REPORT_MODULE.main([str(path)])
        except SystemExit as exc:  # argparse
            code = exc.code if isinstance(exc.code, int) else 2
    return Run(code, out.getvalue(), err.getvalue())


def run_report_program(path: Path) -> subprocess.CompletedProcess:
    """report.py as a separate program: its exit status and stderr as a caller sees them."""
    return subprocess.run([PYTHON, str(REPORT), str(path)], capture_output=True, text=True,
                          timeout=300)


# ---- checks ----------------------------------------------------------------------------------


def check_full_report(ctx: dict) -> None:
    assert ctx["result"].returncode == 0, ctx["result"].stderr
    assert (ctx["dir"] / "report.md").is_file() and (ctx["dir"] / "report.html").is_file()


def check_header(ctx: dict) -> None:
    md, trials = ctx["md"], ctx["trials"]
    first = md.splitlines()[0]
    assert first == "# rtplan report: synthetic\\_suite", first
    assert f"{len(trials)} trials" in md
    for status in ("reached_goal", "collision", "planner_failed", "timeout", "error"):
        n = sum(t["status"] == status for t in trials)
        assert n > 0, status
        table_row(md, status.replace("_", "\\_"), str(n))
    assert "How failed trials are treated" in md and "excluded" in md


def check_group_rows(ctx: dict) -> None:
    md, summary = ctx["md"], ctx["summary"]
    for key in [("maze", 1, "rt_fmt", 500), ("maze", 3, "rt_rrt_star", 1500),
                ("mine", 3, "rt_fmt", 1500), ("mine", 1, "rt_rrt_star", 500)]:
        group = find_group(summary, key)
        scene, exp, config, samples = key
        label = md_label(group["label"])
        part = section(md, f"### {scene}: Exp {exp} ")
        prefix = "| " + " | ".join([label, str(samples), str(group["trials"]),
                                    success_cell(group)]) + " |"
        rows = [line for line in part.splitlines() if line.startswith(prefix)]
        assert rows, f"{key}: no row starting with {prefix!r}"
        for status, n in group["status_counts"].items():
            assert f"{status.replace('_', chr(92) + '_')} {n}" in rows[0], (key, rows[0])
    mean = find_group(summary, ("maze", 1, "rt_fmt", 500))["metrics"]["executed_cost"]["mean"]
    assert f"| {mean:.4g} ± " in md, mean


def check_statistics_come_from_summary(ctx: dict) -> None:
    """A planted interval and a planted Fig. 3 mean, which the trials do not give, are what
    the report shows; and report.py has no statistics of its own left."""
    scene, exp, config, samples = PLANTED_WILSON_GROUP
    row = table_row(section(ctx["md"], f"### {scene}: Exp {exp} "), "RT-FMT", str(samples))
    lo, hi = PLANTED_WILSON
    assert f"[{100 * lo:.1f}, {100 * hi:.1f}]" in row, row
    data = dataset(ctx["dir"])
    scene, _, config, samples = PLANTED_MEAN_GROUP
    series = {e["samples"]: e for e in FIGURES_MODULE.exp1_series(data, scene, config)}
    assert series[samples]["mean"] == tuple(PLANTED_MEAN), series[samples]
    assert series[samples]["points"], "the single runs come from trials.jsonl"
    sources = sorted(REPORT.parent.glob("report*.py"))
    assert len(sources) >= 5, sources  # report.py and its modules
    for path in sources:
        source = path.read_text()
        for name in ("def wilson", "bootstrap(", "np.cov", "np.linalg", "import numpy"):
            assert name not in source, f"{path.name} computes statistics itself: {name!r}"


def dataset(out: Path):
    trials, warnings = DATA_MODULE.read_trials(out / "trials.jsonl")
    return DATA_MODULE.build_dataset(trials, DATA_MODULE.read_summary(out / "summary.json"),
                                     warnings)


def check_config_table(ctx: dict) -> None:
    """The configurations with their planner, and where a plugin planner came from."""
    part = section(ctx["md"], "### Planner configurations")
    assert "| Config | Name | Planner | Origin | Version | Trials |" in part, part
    row = table_row(part, "RT-RRT\\*", "rt\\_rrt\\_star", "rt\\_rrt\\_star")
    assert "| acme\\_plugin | 3.1.4 | 36 |" in row, row
    row = table_row(part, "RT-FMT", "rt\\_fmt", "rt\\_fmt")
    assert "| builtin | – | 36 |" in row, row


def check_excluded_visible(ctx: dict) -> None:
    """Groups with failures show (n=k) on the metrics that exclude them."""
    group = find_group(ctx["summary"], ("maze", 3, "rt_rrt_star", 1500))
    n_cost = group["metrics"]["executed_cost"]["n"]
    assert 0 < n_cost < group["trials"], group
    row = table_row(section(ctx["md"], "### maze: Exp 3 "), "RT-RRT\\*", "1500")
    assert f"(n={n_cost})" in row, row


def check_omitted_group(ctx: dict) -> None:
    scene, exp, config, samples = OMITTED_GROUP
    row = table_row(section(ctx["md"], f"### {scene}: Exp {exp} "), "RT-RRT\\*", str(samples))
    assert "(not in summary.json)" in row, row
    assert "| 3 | – |" in row, row  # its counts, but no success rate: no statistics here
    assert "is not in summary.json" in ctx["md"]


def check_error_visible(ctx: dict) -> None:
    md, html = ctx["md"], ctx["html"]
    assert ERROR_MESSAGE.replace("_", "\\_") in md and ERROR_MESSAGE in html
    row = table_row(section(md, "### mine: Exp 3 "), "RT-FMT", "1500")
    assert "error 1" in row, row


def check_comparisons(ctx: dict) -> None:
    md = ctx["md"]
    row = table_row(md, "maze", "1", "1500", "Executed cost (m)", "RT-FMT", "RT-RRT\\*", "3")
    assert "-36" in row and "0.109" in row, row
    row = table_row(md, "mine", "2", "500", "Arrival time (s)")
    assert "2.5e-07" in row, row


def check_claims_last(ctx: dict) -> None:
    md = ctx["md"]
    h2 = [line for line in md.splitlines() if line.startswith("## ")]
    assert h2[-1] == "## Claims", h2
    claims_part = md[md.index("## Claims"):]
    assert "### Claim set synthetic\\_claims: Claims of a synthetic paper" in claims_part
    assert "- Synthetic caveat: the numbers are made up." in claims_part, claims_part
    assert "| Claim | Source | Measured |" in claims_part, "the claim's source column"
    for claim, mark in zip(CLAIMS, ("✓", "✗", "–")):
        row = table_row(claims_part, claim["id"].replace("_", "\\_"))
        assert f"| {mark} |" in row, row
        assert claim["note"] in row
    html = ctx["html"]
    assert html.rindex("<h2") == html.index('<h2 id="claims">')
    assert '<td class="ok">✓</td>' in html and '<td class="bad">✗</td>' in html


def check_figures(ctx: dict) -> None:
    md, html, out = ctx["md"], ctx["html"], ctx["dir"]
    refs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    expected = {f"figures/{s}_{f}.svg" for s in SCENES
                for f in ("exp1_cost_vs_planning_time", "exp2_vs_exp1", "exp3_vs_exp1",
                          "success")}
    assert set(refs) == expected, sorted(set(refs) ^ expected)
    for ref in refs:
        root = ET.parse(out / ref).getroot()
        assert root.tag.endswith("svg"), ref
    embedded = re.findall(r'src="data:image/svg\+xml;base64,([^"]+)"', html)
    assert len(embedded) == len(refs), (len(embedded), len(refs))
    for data in embedded:
        assert ET.fromstring(base64.b64decode(data)).tag.endswith("svg")
    others = [s for s in re.findall(r'src="([^"]*)"', html) if not s.startswith("data:")]
    assert not others, others


def check_ellipses_from_summary(ctx: dict) -> None:
    """An ellipse is drawn exactly for the Exp 1 groups whose ellipse90 summary.json gives,
    with its parameters; none for the group whose ellipse90 is null (no fallback)."""
    svg = (ctx["dir"] / "figures" / "maze_exp1_cost_vs_planning_time.svg").read_text()
    ids = sorted(re.findall(r'id="(ellipse90-[^"]+)"', svg))
    assert ids == ["ellipse90-rt_fmt-500", "ellipse90-rt_rrt_star-1500",
                   "ellipse90-rt_rrt_star-500"], ids
    data = dataset(ctx["dir"])
    for entry in FIGURES_MODULE.exp1_series(data, "maze", "rt_fmt"):
        group = find_group(ctx["summary"], ("maze", 1, "rt_fmt", entry["samples"]))
        assert entry["ellipse"] == group["ellipse90"], (entry["ellipse"], group["ellipse90"])


def check_html_tables(ctx: dict) -> None:
    md_tables = sum(1 for line in ctx["md"].splitlines() if re.match(r"^\|(---:?\|)+$", line))
    assert ctx["html"].count("<table>") == md_tables, (ctx["html"].count("<table>"), md_tables)
    assert ctx["html"].startswith("<!DOCTYPE html>") and ctx["html"].rstrip().endswith("</html>")


def check_partial_dir(ctx: dict) -> None:
    """Only Exp 1 of one scene, a sparse summary without configurations and claim sets:
    report works, absent figures are skipped, no claims section."""
    trials = [t for t in ctx["trials"] if t["scenario"] == "maze" and t["experiment"] == 1]
    summary = {"format": "rtplan-summary/2",
               "groups": [{"scenario": "maze", "experiment": 1, "config": "rt_fmt",
                           "samples": 500, "trials": 3, "ellipse90": None,
                           "success": {"k": 2, "n": 3, "rate": 2 / 3, "wilson95": [0.2, 0.94]},
                           "metrics": {"executed_cost": {"n": 0}}}]}
    out = write_dir(ctx["tmp"] / "partial", trials, summary)
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    # Only the group in summary.json has a success rate; the others get no success figure.
    names = sorted(p.name for p in (out / "figures").iterdir())
    assert names == ["maze_exp1_cost_vs_planning_time.svg", "maze_success.svg"], names
    md = (out / "report.md").read_text()
    assert "summary.json has no comparisons." in md
    assert "## Claims" not in md and "(#claims)" not in md, "a suite without claim sets"
    assert "### Planner configurations" not in md


def check_empty_dir(ctx: dict) -> None:
    """No trials yet and an empty summary: a report that says so, no figures."""
    out = write_dir(ctx["tmp"] / "empty", [], {"format": "rtplan-summary/2", "groups": []})
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    md = (out / "report.md").read_text()
    assert ": 0 trials" in md, md[:300]
    assert not re.findall(r"!\[", md)


def check_truncated_last_line(ctx: dict) -> None:
    out = write_dir(ctx["tmp"] / "truncated", ctx["trials"][:6], make_summary(ctx["trials"][:6]))
    with open(out / "trials.jsonl", "a", encoding="utf-8") as f:
        f.write('{"scenario": "maze", "exper')
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    assert "line 7 is truncated" in result.stderr, result.stderr


def bad_input_cases(ctx: dict) -> list[tuple[str, Path, str]]:
    """(name, DIR, expected fragment of the message)."""
    tmp, trials = ctx["tmp"], ctx["trials"][:6]
    summary = make_summary(trials)
    cases = [("missing dir", tmp / "does-not-exist", "not a directory")]
    d = write_dir(tmp / "no_trials", trials, summary)
    (d / "trials.jsonl").unlink()
    cases.append(("missing trials.jsonl", d, "trials.jsonl: not found"))
    d = write_dir(tmp / "no_summary", trials, summary)
    (d / "summary.json").unlink()
    cases.append(("missing summary.json", d, "summary.json: not found"))
    d = write_dir(tmp / "bad_line", trials, summary)
    lines = (d / "trials.jsonl").read_text().splitlines(keepends=True)
    lines[2] = lines[2][:40] + "\n"
    (d / "trials.jsonl").write_text("".join(lines))
    cases.append(("malformed line 3", d, "trials.jsonl:3: malformed JSON"))
    d = write_dir(tmp / "no_status", trials, summary)
    lines = (d / "trials.jsonl").read_text().splitlines(keepends=True)
    record = json.loads(lines[4])
    del record["status"]
    lines[4] = json.dumps(record) + "\n"
    (d / "trials.jsonl").write_text("".join(lines))
    cases.append(("record without status", d, "trials.jsonl:5: trial record lacks status"))
    d = write_dir(tmp / "bad_summary", trials, summary)
    (d / "summary.json").write_text('{"format": "rtplan-summary/2", "groups": [')
    cases.append(("malformed summary", d, "summary.json:1: malformed JSON"))
    d = write_dir(tmp / "wrong_format", trials, dict(summary, format="other/2"))
    cases.append(("wrong summary format", d, "format is 'other/2'"))
    d = write_dir(tmp / "old_format", trials, dict(summary, format="rtplan-summary/1"))
    cases.append(("summary of an older rtplan", d,
                  "format is 'rtplan-summary/1', expected 'rtplan-summary/2'"))
    return cases


def check_bad_inputs(ctx: dict) -> None:
    cases = bad_input_cases(ctx)
    for number, (name, path, fragment) in enumerate(cases):
        # The first case runs as a program (the exit status a caller sees), the rest in-process.
        result = run_report_program(path) if number == 0 else run_report(path)
        lines = result.stderr.strip().splitlines()
        assert result.returncode == 2, f"{name}: exit {result.returncode}"
        assert len(lines) == 1, f"{name}: {len(lines)} lines: {result.stderr!r}"
        assert lines[0].startswith("report.py: error: "), f"{name}: {lines[0]!r}"
        assert fragment in lines[0], f"{name}: {lines[0]!r} lacks {fragment!r}"
        print(f"    {name}: {lines[0]}")


def report_files(out: Path) -> dict[str, bytes]:
    files = [out / "report.md", out / "report.html", *sorted((out / "figures").iterdir())]
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in files}


def check_deterministic(ctx: dict) -> None:
    """A second rendering writes byte-identical files, even from a trials.jsonl with the same
    records in another order (trials finish in any order): no dates, fixed SVG ids, and
    figures drawn in the canonical order of the trials."""
    before = report_files(ctx["dir"])
    shuffled = list(ctx["trials"])
    random.Random(5).shuffle(shuffled)
    other = write_dir(ctx["tmp"] / "shuffled", shuffled, ctx["summary"])
    (other / "trials.csv").write_text("scenario,planner\n")
    result = run_report(other)
    assert result.returncode == 0, result.stderr
    after = report_files(other)
    assert after.keys() == before.keys(), sorted(after.keys() ^ before.keys())
    changed = [name for name, data in after.items() if before[name] != data]
    assert not changed, changed


def check_traffic_sections(ctx: dict) -> None:
    """Collisions by class, legs of goal sequences and the walk-rate table appear when the
    summary has them, with the summary's numbers; none of them without."""
    assert "## Collisions" not in ctx["md"] and "## Goal sequences" not in ctx["md"]
    assert "## Random-walk rate" not in ctx["md"]
    trials, groups = [], []
    for scene in ("maze", "maze[walk_rate_hz=500]"):
        members = [dict(make_trial("maze", 3, CONFIGS[0], 500, r), scenario=scene)
                   for r in range(REPS)]
        group = make_group((scene, 3, "rt_fmt", 500), members)
        group["collisions"] = {"avoidable": 2 if scene == "maze" else 0, "unavoidable": 1}
        group["legs"] = [
            {"leg": 1, "given": 3, "reached": 3, "tree_kept": 3,
             "planning_time_s": {"n": 3, "mean": 2.25, "median": 2.0},
             "planning_iterations": {"n": 3, "mean": 4100.0, "median": 4000.0}},
            {"leg": 2, "given": 3, "reached": 2, "tree_kept": 3,
             "planning_time_s": {"n": 3, "mean": 0.0625, "median": 0.02},
             "planning_iterations": {"n": 3, "mean": 12.5, "median": 10.0}}]
        trials += members
        groups.append(group)
    summary = {"format": "rtplan-summary/2", "groups": groups, "comparisons": [],
               "configs": [], "claim_sets": [], "claims": []}
    out = write_dir(ctx["tmp"] / "traffic", trials, summary)
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    md = (out / "report.md").read_text()
    collisions = section(md, "## Collisions")
    assert table_row(collisions, "maze", "3", "RT-FMT", "500", "3", "2", "1") in collisions
    legs = section(md, "## Goal sequences and tree reuse")
    assert table_row(legs, "maze", "3", "RT-FMT", "500", "2", "3", "2", "3", "0.0625", "0.02",
                     "12.5") in legs, legs
    rates = section(md, "## Random-walk rate sensitivity (Exp 3)")
    assert "| maze | per tick | RT-FMT |" in rates and "| maze | 500 Hz | RT-FMT |" in rates, rates
    assert "(#walk-rate)" in md and "(#collisions)" in md and "(#legs)" in md


def check_collision_rows_in_order(ctx: dict) -> None:
    """The collisions table orders sample counts by number (500 before 1500), as the scene
    tables do; it once sorted them as text."""
    trials, groups = [], []
    for samples in (1500, 500):
        members = [make_trial("maze", 3, CONFIGS[0], samples, r) for r in range(REPS)]
        group = make_group(("maze", 3, CONFIGS[0][0], samples), members)
        group["collisions"] = {"avoidable": 1, "unavoidable": samples // 500}
        trials += members
        groups.append(group)
    summary = {"format": "rtplan-summary/2", "groups": groups, "comparisons": [],
               "configs": [], "claim_sets": [], "claims": []}
    out = write_dir(ctx["tmp"] / "collision_order", trials, summary)
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    collisions = section((out / "report.md").read_text(), "## Collisions")
    rows = [line.split(" | ")[3] for line in collisions.splitlines() if line.startswith("| maze")]
    assert rows == ["500", "1500"], rows


def check_walk_rate_section(ctx: dict) -> None:
    """The paper suite's shape: maze and mine in Exp 3 at two sample counts, the maze's
    walk-rate variants at one (RT-FMT only), and one more scene. The table has one row per
    rate at the variants' cells only, the mine's rows marked as not applicable with a
    sentence saying why; a variant's scene section links to it and has no degenerate
    figures (one sample count, no Exp 1)."""
    cells = [(scene, CONFIGS[c], n) for scene in ("maze", "mine", "wall") for c in (0, 1)
             for n in SAMPLES]
    cells += [(f"maze[walk_rate_hz={rate}]", CONFIGS[0], 1500) for rate in (500, 200)]
    trials, groups = [], []
    for scene, config, samples in cells:
        members = [dict(make_trial("maze", 3, config, samples, r), scenario=scene)
                   for r in range(REPS)]
        trials += members
        groups.append(make_group((scene, 3, config[0], samples), members))
    summary = {"format": "rtplan-summary/2", "groups": groups, "comparisons": [],
               "configs": [], "claim_sets": [], "claims": []}
    out = write_dir(ctx["tmp"] / "walk_rate", trials, summary)
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    md = (out / "report.md").read_text()
    rates = section(md, "## Random-walk rate sensitivity (Exp 3)")
    rows = [line.split(" | ")[:4] for line in rates.splitlines() if line.startswith("| ")][1:]
    assert rows == [["| maze", "per tick", "RT-FMT", "1500"],
                    ["| maze", "200 Hz", "RT-FMT", "1500"],
                    ["| maze", "500 Hz", "RT-FMT", "1500"],
                    ["| mine", "does not apply", "RT-FMT", "1500"]], rows
    assert "The walk rate does not apply to the mine: the mine's trucks move in straight " \
           "lines at constant speed" in rates, rates
    assert "Scenes run in Exp 3 without walk-rate variants in this sweep: wall." in rates
    variant = section(md, "## Scene maze[walk\\_rate\\_hz=200]")
    assert "(#walk-rate)" in variant and "### Figures" not in variant, variant
    # The contents link to a variant's section, whose name has brackets, in both formats.
    contents = next(line for line in md.splitlines() if line.startswith("Contents: "))
    assert "[Scene maze[walk_rate_hz=200]](#scene-maze_walk_rate_hz_200)" in contents, contents
    html_text = (out / "report.html").read_text()
    assert ('<a href="#scene-maze_walk_rate_hz_200">Scene maze[walk_rate_hz=200]</a>'
            in html_text)
    assert 'id="scene-maze_walk_rate_hz_200"' in html_text
    figures = sorted(p.name for p in (out / "figures").iterdir())
    assert figures == ["maze_success.svg", "mine_success.svg", "wall_success.svg"], figures


def check_replay_links(ctx: dict) -> None:
    """replays/index.json gives a Replays section with relative links (Markdown and HTML); an
    entry whose page is missing is left out with a warning; without the index no section."""
    assert "## Replays" not in ctx["md"]
    trials = [t for t in ctx["trials"] if t["scenario"] == "maze" and t["experiment"] == 3]
    out = write_dir(ctx["tmp"] / "replays", trials, make_summary(trials))
    (out / "replays").mkdir()
    (out / "replays" / "maze_rt_fmt_exp3_n500_rep0.html").write_text("<!DOCTYPE html>")
    entries = [{"key": "maze/rt_fmt/exp3/n500/rep0",
                "file": "replays/maze_rt_fmt_exp3_n500_rep0.html",
                "status": "collision", "reason": "failed"},
               {"key": "maze/rt_fmt/exp3/n500/rep1", "file": "replays/gone.html",
                "status": "reached_goal", "reason": "success example"}]
    (out / "replays" / "index.json").write_text(json.dumps(
        {"format": "rtplan-replays/1", "max_failed": 20, "failed_trials": 7, "replays": entries}))
    result = run_report(out)
    assert result.returncode == 0, result.stderr
    assert "replays/gone.html is missing" in result.stderr, result.stderr
    md = (out / "report.md").read_text()
    replays = section(md, "## Replays")
    assert "Failed trials: 7, of which the first 7" in replays, replays
    assert "[maze/rt_fmt/exp3/n500/rep0](replays/maze_rt_fmt_exp3_n500_rep0.html)" in replays
    assert "gone.html" not in md and "(#replays)" in md
    html_text = (out / "report.html").read_text()
    assert ('<a href="replays/maze_rt_fmt_exp3_n500_rep0.html">maze/rt_fmt/exp3/n500/rep0</a>'
            in html_text)
def check_realtime_overview(ctx: dict) -> None:
    """One row per scene and configuration of Exp 3 at the scene's largest sample count, with
    success, executed cost and collisions from summary.json."""
    overview = section(ctx["md"], "## Real-time planners on every scene (Exp 3)")
    rows = [line for line in overview.splitlines() if line.startswith("| ") and "---" not in line]
    assert len(rows) == 1 + len(SCENES) * len(CONFIGS), rows  # the header and the rows
    by_key = {tuple(g[k] for k in ("scenario", "experiment", "config", "samples")): g
              for g in ctx["summary"]["groups"]}
    for scene in SCENES:
        for config, label, _ in CONFIGS:
            group = by_key[(scene, 3, config, max(SAMPLES))]
            cost = group["metrics"]["executed_cost"]
            row = table_row(overview, scene, label.replace("*", "\\*"), str(max(SAMPLES)),
                            str(group["trials"]))
            if cost["n"]:
                assert f"{REPORT_DOCUMENT.fmt_num(cost['mean'])} ±" in row, row
            assert row.endswith("| 0 | 0 |"), row  # no collisions in the synthetic summary
            planted = (scene, 3, config, max(SAMPLES)) == PLANTED_VS_EXP2_GROUP
            assert ("| +6.1 % p = 2.5e-08 |" in row) == planted, row  # Cost vs Exp 2
            assert planted or "| – | 0 | 0 |" in row, row
    assert "| 500 |" not in overview
    assert "(#exp3-overview)" in ctx["md"]
    bare = json.loads(json.dumps(ctx["summary"]))  # no configuration ran Exp 2 as well
    for group in bare["groups"]:
        group["vs_exp2"] = None
    table = REPORT_DOCUMENT.realtime_overview_blocks(
        DATA_MODULE.build_dataset(ctx["trials"], bare, []))[-1]
    assert "Cost vs Exp 2" not in table.headers and len(table.rows[0]) == len(table.headers)


def check_tick_clock_note(ctx: dict) -> None:
    """The header names the clock of the CPU-time figures; with the monotonic clock it counts
    the trials that waited for a core."""
    assert "measured on the thread's CPU clock" in ctx["md"]  # records without tick_clock
    trials = [{"tick_clock": "monotonic", "thread_cpu_share": 0.99},
              {"tick_clock": "monotonic", "thread_cpu_share": 0.5}, {}]
    text = " ".join(b.text for b in REPORT_DOCUMENT.clock_blocks(trials))
    assert "the thread's CPU clock and the monotonic clock" not in text, text  # sorted names
    assert "the monotonic clock and the thread's CPU clock" in text, text
    assert "1 of the 2 monotonic-clock trials had less than 90 % of a core" in text, text
    assert "include time spent waiting" in text, text
    calm = " ".join(b.text for b in REPORT_DOCUMENT.clock_blocks(trials[:1]))
    assert "0 of the 1 monotonic-clock trials" in calm and "waiting" not in calm, calm
    assert "least over" not in text, text  # single runs
    least = " ".join(b.text for b in REPORT_DOCUMENT.clock_blocks([{"min_cpu_of_runs": 3}]))
    assert "Each is the least over 3 runs of its trial" in least, least


CHECKS = [check_full_report, check_header, check_config_table, check_group_rows,
          check_statistics_come_from_summary, check_excluded_visible, check_omitted_group,
          check_error_visible, check_comparisons, check_claims_last, check_figures,
          check_ellipses_from_summary, check_html_tables, check_partial_dir, check_empty_dir,
          check_truncated_last_line, check_bad_inputs, check_deterministic,
          check_traffic_sections, check_collision_rows_in_order, check_walk_rate_section,
          check_replay_links,
          check_realtime_overview, check_tick_clock_note]


def main() -> int:
    global REPORT_MODULE, DATA_MODULE, FIGURES_MODULE, REPORT_DOCUMENT
    parser = argparse.ArgumentParser()
    parser.add_argument("--keep", type=Path, help="build the sweep here and keep it")
    args = parser.parse_args()
    try:
        importlib.import_module("matplotlib")  # imported once here, used by every rendering
    except ImportError:
        print(f"SKIPPED: python3-matplotlib not importable by {PYTHON} "
              "(apt-get install -y python3-matplotlib)")
        return 0
    REPORT_MODULE = load_report_module()
    DATA_MODULE = importlib.import_module("report_data")  # already imported by report.py
    FIGURES_MODULE = importlib.import_module("report_figures")
    REPORT_DOCUMENT = importlib.import_module("report_document")
    tmp = Path(tempfile.mkdtemp(prefix="rtplan_report_test_"))
    out = args.keep or tmp / "sweep"
    if args.keep and out.exists():
        shutil.rmtree(out)
    trials = make_trials()
    summary = make_summary(trials)
    write_dir(out, trials, summary)
    (out / "trials.csv").write_text("scenario,planner\n")
    result = run_report(out)
    ctx = {"tmp": tmp, "dir": out, "trials": trials, "summary": summary, "result": result,
           "md": (out / "report.md").read_text() if result.returncode == 0 else "",
           "html": (out / "report.html").read_text() if result.returncode == 0 else ""}
    passed = failed = 0
    for check in CHECKS:
        try:
            check(ctx)
        except Exception as exc:  # noqa: BLE001 - report every failing check
            failed += 1
            print(f"FAIL {check.__name__}: {type(exc).__name__}: {exc}")
        else:
            passed += 1
            print(f"ok   {check.__name__}")
    if failed:
        print(f"kept the test directory {tmp}")
    else:
        shutil.rmtree(tmp)
    print(f"report: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
