#!/usr/bin/python3
"""Render the report of an rtplan experiment sweep.

Usage:  /usr/bin/python3 scripts/report.py DIR

Reads   DIR/trials.jsonl   one JSON trial record per line (docs/trial-record.md plus the suite
                           fields suite, key, config, label, repetition, error)
        DIR/summary.json   the statistics of the C++ side (format "rtplan-summary/2")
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

This file is the program: arguments, the order of the steps, messages and exit status. The work
is in the modules beside it, which it imports from its own folder (installed together in
share/rtplan/scripts/):
  report_blocks.py    the block types (heading, paragraph, bullets, table, figure)
  report_data.py      reading and checking the inputs; the Dataset indexed by group
  report_document.py  the report as blocks (headings, tables, figures): every section, in order
  report_render.py    the blocks as Markdown and as self-contained HTML
  report_figures.py   the figures (matplotlib, imported only when drawing)

Exit status: 0 on success, 2 on bad input (one line on stderr: "report.py: error: ...").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from report_data import ReportError, build_dataset, read_summary, read_trials
from report_document import build_document
from report_figures import make_figures
from report_render import render_html, render_markdown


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