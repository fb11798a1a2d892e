#!/usr/bin/env python3
"""The OMPL logs of a suite with OMPL planners, read by scripts/ompl_log_db.py (the grammar of
OMPL's ompl_benchmark_statistics.py) into a Planner Arena database; and the reader's errors
on logs that break the grammar.

    ompl_log_db_test.py RTPLAN SOURCE_DIR WORK_DIR
"""

import glob
import json
import os
import shutil
import sqlite3
import subprocess
import sys

rtplan, source, work = sys.argv[1:4]
reader = os.path.join(source, "scripts", "ompl_log_db.py")
failures = 0


def check(condition, message):
    global failures
    if not condition:
        failures += 1
        print("FAIL: " + message)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "suite")
suite = os.path.join(source, "ompl_bridge", "tests", "small_ompl_suite.json")
env = dict(os.environ, RTPLAN_DATA_DIR=os.path.join(work, "no-data"))  # no report: logs only
run = subprocess.run([rtplan, "experiment", suite, "--out", out, "--jobs", "2"], env=env,
                     capture_output=True, text=True)
# Without a data folder the report step fails; the trials and the OMPL logs are written first.
trials = [json.loads(line) for line in open(os.path.join(out, "trials.jsonl"))]
logs = sorted(glob.glob(os.path.join(out, "ompl", "*.log")))
check(len(trials) == 16, f"{len(trials)} trials, expected 16: {run.stderr[-500:]}")
check(len(logs) == 2, f"{len(logs)} logs, expected one per experiment")

db = os.path.join(work, "arena.db")
read = subprocess.run([sys.executable, reader, "-d", db] + logs, capture_output=True, text=True)
check(read.returncode == 0, "reader failed: " + read.stderr)
c = sqlite3.connect(db).cursor()
c.execute("SELECT count(*) FROM experiments")
check(c.fetchone()[0] == 2, "two experiments")
c.execute("SELECT name FROM plannerConfigs ORDER BY name")
names = [row[0] for row in c.fetchall()]
check(names == ["fmt_star", "ompl_BITstar", "ompl_PRMstar", "ompl_RRTConnect"], f"planners {names}")
c.execute("SELECT settings FROM plannerConfigs WHERE name = 'ompl_RRTConnect'")
check("planner = ompl.RRTConnect\n;" in c.fetchone()[0], "settings hold the planner's name")
c.execute("SELECT count(*) FROM runs")
check(c.fetchone()[0] == len(trials), "one run row per trial")
c.execute("SELECT DISTINCT experiment FROM experiments ORDER BY experiment")
check([r[0] for r in c.fetchall()] == [1, 3], "the experiment property is a column")
c.execute("SELECT description FROM enums WHERE name = 'end_reason' ORDER BY value")
check([r[0] for r in c.fetchall()][:2] == ["reached_goal", "collision"], "the end_reason enum")
# Every trial's planned cost and status, as the records say.
by_seed = {(t["config"], t["experiment"], str(t["planner_seed"])): t for t in trials}
c.execute("""SELECT p.name, e.experiment, r.planner_seed, r.solution_length, r.end_reason
             FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id
             JOIN experiments e ON r.experimentid = e.id""")
reasons = ["reached_goal", "collision", "planner_failed", "timeout", "error"]
for name, experiment, seed, length, reason in c.fetchall():
    t = by_seed.get((name, experiment, str(seed)))
    check(t is not None, f"a run of {name} with seed {seed} matches a record")
    if t is not None:
        cost = t.get("planned_cost")
        check((length is None) == (cost is None) and
              (cost is None or abs(float(length) - cost) <= 1e-9 * (1 + cost)),
              f"{name} seed {seed}: solution length {length} vs planned cost {cost}")
        check(reasons[int(reason)] == t["status"], f"{name} seed {seed}: end reason")

# Logs that break the grammar: one line, file:line, exit code 2.
text = open(logs[0]).read()
broken = {
    "no_planners": text.replace(" planners\n", " plans\n", 1),
    "short_run": text.replace("; \n", "\n", 1),
    "no_end": text[: text.rfind(".\n")],
}
for label, content in broken.items():
    path = os.path.join(work, label + ".log")
    open(path, "w").write(content)
    bad = subprocess.run([sys.executable, reader, "-d", os.path.join(work, label + ".db"), path],
                         capture_output=True, text=True)
    check(bad.returncode == 2, f"{label}: exit code {bad.returncode}")
    check(bad.stderr.startswith(f"ompl_log_db.py: error: {path}:") and
          bad.stderr.count("\n") == 1, f"{label}: one line naming the file: {bad.stderr}")

print(f"ompl.log_db: {failures} failures")
sys.exit(1 if failures else 0)
