#!/usr/bin/env bash
# Installs rtplan's build dependencies from Debian 12's packages (needs root or sudo),
# Debian's matplotlib for the report figures (used through /usr/bin/python3), clang 14 with
# its libFuzzer runtime for the fuzz preset (docs/fuzzing.md), and GNU parallel, Slurm and
# munge for the scale-out tests (docs/cluster.md), and Chromium for the headless browser tests
# of the replay page and the report (docs/replay.md).
set -euo pipefail
packages=(
  build-essential cmake ninja-build clang-format clang-tidy
  libeigen3-dev libnanoflann-dev libfmt-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libpng-dev  # ROS map_server maps (docs/ros-maps.md)
  librsvg2-dev libcairo2-dev pkg-config  # --png: trial SVGs rendered to PNG (docs/cli.md)
  libompl-dev  # the OMPL bridge (ompl_bridge/, docs/ompl.md) and bench/micro/ompl_compare_bench.cpp
  python3-matplotlib python3-numpy
  clang-14 libclang-rt-14-dev
  parallel slurm-wlm munge
  chromium  # tests/browser: the replay page and report.html in a real browser, headless
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
