# Shared by the package test scripts (package_test.sh, example_test.sh): sourced after
# `set -euo pipefail`.
#   fail <message...>              prints "FAIL: <message>" and exits 1
#   run_logged <log> <command...>  runs the command quietly into <log>; on failure prints the
#                                  log and fails
fail() {
  echo "FAIL: $*"
  exit 1
}

run_logged() {
  local log="$1"
  shift
  "$@" >"$log" 2>&1 || {
    cat "$log"
    fail "$*"
  }
}
