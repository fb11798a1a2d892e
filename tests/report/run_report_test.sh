#!/usr/bin/env bash
# Runs the report renderer test (tests/report/test_report.py) with Debian's interpreter, which
# has python3-matplotlib. The test itself prints "SKIPPED: ..." and exits 0 when matplotlib is
# not importable (checked in the same process that then renders, so it is imported once).
# RTPLAN_REPORT_PYTHON overrides the interpreter.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
python="${RTPLAN_REPORT_PYTHON:-/usr/bin/python3}"
if [[ ! -x "$python" ]]; then
  echo "SKIPPED: $python not found (python3-matplotlib not installed)"
  exit 0
fi
exec "$python" "$here/test_report.py" "$@"
