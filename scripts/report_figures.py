"""The figures of scripts/report.py (matplotlib, Agg backend, SVG): per scene the analogue of
the paper's Fig. 3 (Exp 1 executed cost vs planning time), of Figs. 4-7 (Exp 2 and 3 against
Exp 1) and the success rates. The single runs come from trials.jsonl, every mean, interval and
ellipse from summary.json. matplotlib is imported only when the figures are drawn.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any, Optional

from report_blocks import Figure
from report_data import (SUCCESS_STATUS, Dataset, ReportError, experiments_of, finite,
                         groups_of, interval, metric_stats, slug)

FIG_WIDTH_IN = 10.0
# Text stays text (smaller files, crisp in browsers); a fixed hash salt makes the element ids,
# and so the files, identical from run to run.
FIGURE_RC = {"svg.fonttype": "none", "svg.hashsalt": "rtplan-report", "font.size": 9}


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
    if not any(series(data, scenario, 1, c, m)[0] for c in configs for m, _ in panels):
        return False  # nothing to set against (a scene run in Exp 2 or 3 only)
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
    """Success rate vs samples, one panel per experiment, Wilson 95 % intervals; none for a
    scene run at one sample count (its table gives the same numbers)."""
    if len({k[3] for k in data.groups if k[0] == scenario}) < 2:
        return False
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
