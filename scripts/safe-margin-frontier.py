#!/usr/bin/python3
"""The safe preset's cost against its collisions, by erratic margin (docs/rt-fmt-safe.md).

    /usr/bin/python3 scripts/safe-margin-frontier.py build/release/bin/rtplan \
        --json frontier.json --png docs/images/safe_margin_frontier.png

Runs RT-FMT's `safe` preset in Experiment 3 at 4500 samples on maze seeds 1-150 and crowd
seeds 1-200 for each erratic margin, flat (erratic_reach_s = 0) and with the mobility term
(erratic_reach_s = 0.3 s), plus the maze's Experiment 2 on the same seeds, and prints one
table row per setting. About 3 minutes with two jobs on two cores. The plot needs
python3-matplotlib (Debian's, hence /usr/bin/python3).
"""

import argparse
import json
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

FLAT = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8)
MOBILITY = (0.1, 0.2, 0.3, 0.4)
SHIPPED = ("mobility", 0.2)


def run_trial(rtplan, scene, experiment, seed, extra):
    command = [rtplan, "run", "--scenario", scene, "--planner", "rt_fmt", "--samples", "4500",
               "--seed", str(seed), "--experiment", str(experiment), "--json"] + extra
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} exited with {done.returncode}: {done.stderr}")
    record = json.loads(done.stdout)
    collision = (record.get("collision") or {}).get("classification")
    return scene, record["status"], record["executed_cost"], collision


def settings(kind, margin):
    reach = "0" if kind == "flat" else "0.3"
    return ["--set", "preset=safe", "--set", f"erratic_margin={margin}",
            "--set", f"erratic_reach_s={reach}"]


def measure(rtplan, jobs):
    with ThreadPoolExecutor(jobs) as pool:
        reference = list(pool.map(lambda s: run_trial(rtplan, "maze", 2, s, []), range(1, 151)))
        result = {"exp2": reference, "points": []}
        for kind, margins in (("flat", FLAT), ("mobility", MOBILITY)):
            for margin in margins:
                extra = settings(kind, margin)
                trials = [("maze", s) for s in range(1, 151)] + [("crowd", s) for s in range(1, 201)]
                rows = list(pool.map(lambda t, e=extra: run_trial(rtplan, t[0], 3, t[1], e), trials))
                result["points"].append({"kind": kind, "margin": margin, "trials": rows})
    return result


def summarise(result):
    exp2 = statistics.mean(c for _, st, c, _ in result["exp2"] if st == "reached_goal")
    print(f"maze Experiment 2, seeds 1-150: {exp2:.2f} m")
    for point in result["points"]:
        cells = []
        for scene in ("maze", "crowd"):
            rows = [r for r in point["trials"] if r[0] == scene]
            costs = [c for _, st, c, _ in rows if st == "reached_goal"]
            kinds = [k for *_, k in rows if k]
            cost = statistics.mean(costs)
            over = f" ({100 * (cost / exp2 - 1):+.1f} %)" if scene == "maze" else ""
            cells.append(f"{len(costs)} / {len(rows)}, {kinds.count('avoidable')} / "
                         f"{kinds.count('unavoidable')}, {cost:.2f} m{over}")
            if scene == "maze":
                point["maze_excess_pct"] = 100 * (cost / exp2 - 1)
        point["collisions"] = sum(1 for *_, k in point["trials"] if k)
        print(f"| {point['kind']} erratic_margin={point['margin']} | " + " | ".join(cells) + " |")


def plot(result, path):
    import matplotlib  # pylint: disable=import-outside-toplevel
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # pylint: disable=import-outside-toplevel

    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    ax.axvline(5.0, color="0.6", ls="--", lw=1)
    ax.text(5.05, 0.92, "cost target (+5 %)", color="0.4", fontsize=8, va="top",
            transform=ax.get_xaxis_transform())
    for kind, style, label in (("flat", "o-", "flat margin (erratic_reach_s = 0)"),
                               ("mobility", "s-", "mobility margin (erratic_reach_s = 0.3 s)")):
        points = sorted((p for p in result["points"] if p["kind"] == kind),
                        key=lambda p: p["maze_excess_pct"])
        ax.plot([p["maze_excess_pct"] for p in points], [p["collisions"] for p in points], style,
                label=label, ms=5)
        for p in points:
            ax.annotate(f"{p['margin']}", (p["maze_excess_pct"], p["collisions"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
    shipped = next(p for p in result["points"] if (p["kind"], p["margin"]) == SHIPPED)
    ax.plot(shipped["maze_excess_pct"], shipped["collisions"], "r*", ms=14, label="safe preset")
    ax.set_xlabel("maze Exp 3 executed cost over Exp 2 [%] (seeds 1-150, 4500 samples)")
    ax.set_ylabel("collisions in 350 trials\n(maze 1-150 and crowd 1-200)")
    ax.set_title("RT-FMT safe: cost against collisions by erratic_margin [m]", fontsize=10)
    ax.legend(fontsize=8, loc="center right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("rtplan", help="the rtplan binary")
    parser.add_argument("--json", help="write the trials to this file")
    parser.add_argument("--png", help="draw the frontier to this PNG file")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    try:
        result = measure(args.rtplan, args.jobs)
    except (OSError, RuntimeError, ValueError) as error:
        print(f"safe-margin-frontier: {error}", file=sys.stderr)
        return 2
    summarise(result)
    try:
        if args.json:
            with open(args.json, "w", encoding="utf-8") as out:
                json.dump(result, out)
        if args.png:
            plot(result, args.png)
    except OSError as error:
        print(f"safe-margin-frontier: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
