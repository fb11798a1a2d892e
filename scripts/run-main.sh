#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the main job: FMT* and RRT*
# on the paper's three scenes, Experiment 1, printed as a comparison table.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
./build/release/apps/rtplan compare --scenarios maze,mine,wall --planners fmt_star,rrt_star \
  --samples 4500 --seeds 5 --experiment 1 "$@"
