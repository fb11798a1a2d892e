#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the main job: the quick
# experiment suite (RT-FMT, RT-RRT*, FMT*, RRT* on the Maze and the Mine, Experiments 1-3),
# leaving results/quick/report.html. Extra arguments go to `rtplan experiment`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
./build/release/bin/rtplan experiment bench/suites/quick.json --out results/quick "$@"
echo "report: results/quick/report.html (tables: results/quick/report.md)"
