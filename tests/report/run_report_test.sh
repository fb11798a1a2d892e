#!/usr/bin/env bash
# Runs the report renderer test (tests/report/test_report.py) with Debian's interpreter, which
# has python3-matplotlib and python3-numpy. Skips (exit 0, "SKIPPED: ...") only when
# matplotlib or numpy is not importable. RTPLAN_REPORT_PYTHON overrides the interpreter.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
python="${RTPLAN_REPORT_PYTHON:-/usr/bin/python3}"
if [[ ! -x "$python" ]]; then
  echo "SKIPPED: $python not found (python3-matplotlib not installed)"
  exit 0
fi
if ! "$python" -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "SKIPPED: python3-matplotlib not installed (apt-get install -y python3-matplotlib python3-numpy)"
  exit 0
fi
exec "$python" "$here/test_report.py" "$@"
