#!/usr/bin/env python3
"""Reads OMPL benchmark logs into a Planner Arena database (SQLite), standard library only.

    scripts/ompl_log_db.py -d results.db DIR/ompl/*.log

It follows the grammar and the database layout of OMPL's own ompl_benchmark_statistics.py
(readBenchmarkLog: tables experiments, plannerConfigs, enums, runs, progress; experiment
properties become columns of experiments, run properties columns of runs; empty, nan and inf
values become NULL), so that a log this script reads is one that script reads, and the
database is one Planner Arena (plannerarena.org) opens. Unlike that script it is strict: a
line that does not match the grammar is an error naming the file, the line number and what
was expected (exit code 2), instead of a Python traceback or a silently shifted parse.
"""

import argparse
import sqlite3
import sys


class LogError(Exception):
    pass


class Lines:
    """The log's lines, with the number of the last one read, for error messages."""

    def __init__(self, path):
        self.path = path
        with open(path, "r", encoding="utf-8") as f:
            self.lines = f.read().split("\n")
        if self.lines and self.lines[-1] == "":
            self.lines.pop()
        self.index = 0

    def peek(self):
        return self.lines[self.index] if self.index < len(self.lines) else None

    def next(self, what):
        if self.index >= len(self.lines):
            self.fail(f"unexpected end of file, expected {what}")
        self.index += 1
        return self.lines[self.index - 1]

    def fail(self, message):
        raise LogError(f"{self.path}:{self.index}: {message}")

    def value(self, what, position, words):
        """A line whose words at the given positions are `words` ({position: word}); returns
        the word at `position` (ompl_benchmark_statistics.py's readRequiredLogValue)."""
        line = self.next(what)
        fields = line.split()
        for pos, word in words.items():
            if len(fields) <= max(pos, -pos - 1) or fields[pos] != word:
                self.fail(f"expected {what}, got '{line}'")
        if len(fields) <= max(position, -position - 1):
            self.fail(f"expected {what}, got '{line}'")
        return fields[position]

    def count(self, what, words):
        text = self.value(what, 0, words)
        try:
            return int(text)
        except ValueError:
            self.fail(f"expected a count of {what}, got '{text}'")
            return 0

    def number(self, what, words):
        text = self.value(what, 0, words)
        try:
            return float(text)
        except ValueError:
            self.fail(f"expected a number for {what}, got '{text}'")
            return 0.0

    def multiline(self, what):
        if self.next(what) != "<<<|":
            self.fail(f"expected '<<<|' opening {what}")
        text = ""
        while True:
            line = self.next(f"'|>>>' closing {what}")
            if line == "|>>>":
                return text
            text += line + "\n"


SCHEMA = """
CREATE TABLE IF NOT EXISTS experiments
    (id INTEGER PRIMARY KEY ON CONFLICT REPLACE AUTOINCREMENT, name VARCHAR(512),
     totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
     version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
     date DATETIME, seed INTEGER, setup TEXT);
CREATE TABLE IF NOT EXISTS plannerConfigs
    (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE IF NOT EXISTS enums
    (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
    (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
     FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
     FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
    (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
     FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
"""


def columns(cursor, table):
    cursor.execute(f"PRAGMA table_info({table})")
    return [row[1] for row in cursor.fetchall()]


def sql_name(lines, name):
    if not name or not all(c.isalnum() or c == "_" for c in name):
        lines.fail(f"'{name}' is not a column name (letters, digits and '_')")
    return name


def read_log(cursor, path):
    """One log into the database; returns the number of runs read."""
    lines = Lines(path)
    first = lines.next("the version line").split()
    if len(first) < 3 or first[1] != "version":
        lines.fail("expected '<library> version <x.y.z>'")
    version = f"{first[0]} {first[-1]}"
    name = lines.value("the experiment name", -1, {0: "Experiment"})
    properties = {}
    if lines.peek() is not None and lines.peek().endswith("experiment properties"):
        for _ in range(lines.count("experiment properties", {-2: "experiment", -1: "properties"})):
            line = lines.next("an experiment property")
            if "=" not in line:
                lines.fail(f"expected 'name TYPE = value', got '{line}'")
            declaration, value = line.split("=", 1)
            words = declaration.split()
            if len(words) != 2:
                lines.fail(f"expected 'name TYPE = value', got '{line}'")
            properties[sql_name(lines, words[0])] = (value.strip(), words[1])
    existing = columns(cursor, "experiments")
    for key in sorted(properties):
        if key not in existing:
            cursor.execute(f"ALTER TABLE experiments ADD {key} {properties[key][1]}")
    hostname = lines.value("the host name", -1, {0: "Running", 1: "on"})
    started = lines.next("the start date")
    if not started.startswith("Starting at"):
        lines.fail(f"expected 'Starting at <date>', got '{started}'")
    date = " ".join(started.split()[2:])
    setup = lines.multiline("the set-up")
    cpuinfo = lines.multiline("the CPU information") if lines.peek() == "<<<|" else None
    seed = lines.count("the random seed", {-2: "random", -1: "seed"})
    time_limit = lines.number("the time limit", {-3: "seconds", -2: "per", -1: "run"})
    memory_limit = lines.number("the memory limit", {-3: "MB", -2: "per", -1: "run"})
    run_count = lines.count("the runs per planner", {-3: "runs", -2: "per", -1: "planner"})
    total_time = lines.number("the total time", {-3: "collect", -2: "the", -1: "data"})
    for _ in range(lines.count("enum types", {-2: "enum"})):
        enum = lines.next("an enum").split("|")
        if len(enum) < 2:
            lines.fail("expected 'name|value|value...'")
        cursor.execute("SELECT * FROM enums WHERE name IS ?", (enum[0],))
        if cursor.fetchone() is None:
            for value, description in enumerate(enum[1:]):
                cursor.execute("INSERT INTO enums VALUES (?,?,?)", (enum[0], value, description))
    entry = [None, name, total_time, time_limit, memory_limit, run_count, version, hostname,
             cpuinfo, date, seed, setup] + [properties[k][0] for k in sorted(properties)]
    cursor.execute(f"INSERT INTO experiments VALUES ({','.join('?' * len(entry))})", entry)
    experiment = cursor.lastrowid
    runs = 0
    for _ in range(lines.count("planners", {-1: "planners"})):
        planner = lines.next("a planner name")
        settings = ""
        for _ in range(lines.count("common properties", {-2: "common", -1: "properties"})):
            settings += lines.next("a common property") + "\n;"
        cursor.execute("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)",
                       (planner, settings))
        found = cursor.fetchone()
        if found is None:
            cursor.execute("INSERT INTO plannerConfigs VALUES (?,?,?)", (None, planner, settings))
            planner_id = cursor.lastrowid
        else:
            planner_id = found[0]
        existing = columns(cursor, "runs")
        names = ["experimentid", "plannerid"]
        declared = lines.count("run properties", {-4: "properties", -3: "for", -2: "each",
                                                  -1: "run"})
        for _ in range(declared):
            words = lines.next("a run property").split()
            if len(words) < 2:
                lines.fail("expected 'name words TYPE'")
            column = sql_name(lines, "_".join(words[:-1]))
            if column not in existing:
                cursor.execute(f"ALTER TABLE runs ADD {column} {words[-1]}")
                existing.append(column)
            names.append(column)
        insert = f"INSERT INTO runs ({','.join(names)}) VALUES ({','.join('?' * len(names))})"
        for _ in range(lines.count("runs", {-1: "runs"})):
            line = lines.next("a run")
            if not line.endswith("; "):
                lines.fail("a run's values each end with '; '")
            values = line.split("; ")[:-1]
            if len(values) != declared:
                lines.fail(f"{len(values)} values for {declared} run properties")
            cursor.execute(insert, [experiment, planner_id] +
                           [None if v in ("", "nan", "inf") else v for v in values])
            runs += 1
        if lines.next("'.' after the runs") != ".":
            lines.fail("expected '.' after the runs (progress properties are not written by rtplan)")
    if lines.peek() is not None:
        lines.next("the end")
        lines.fail("content after the last planner")
    return runs


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-d", "--database", required=True, help="SQLite database to create or extend")
    parser.add_argument("logs", nargs="+", help="OMPL benchmark log files")
    args = parser.parse_args(argv)
    connection = sqlite3.connect(args.database)
    cursor = connection.cursor()
    cursor.execute("PRAGMA FOREIGN_KEYS = ON")
    cursor.executescript(SCHEMA)
    try:
        total = sum(read_log(cursor, path) for path in args.logs)
    except (LogError, OSError, UnicodeDecodeError, sqlite3.Error) as error:
        print(f"ompl_log_db.py: error: {error}", file=sys.stderr)
        return 2
    connection.commit()
    print(f"{total} runs from {len(args.logs)} logs into {args.database}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
