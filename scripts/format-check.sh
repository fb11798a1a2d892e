#!/usr/bin/env bash
# Fails when a tracked C++ file differs from clang-format 14's output.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${files[@]}"
echo "format-check: ${#files[@]} files formatted"
