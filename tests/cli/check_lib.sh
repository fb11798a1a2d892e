# Shared by the command-line test scripts: sourced after they set $rtplan and $tmp.
#   check <description> <command...>      the command must succeed
#   expect_error <substring> <args...>    `rtplan <args>` must exit 2 with one stderr line,
#                                         "rtplan: error: ...", containing <substring>; it
#                                         gets no stdin and 60 s (a hang fails the check)
#   finish <name>                         prints the counts; fails if any check failed
failures=0
passed=0

check() {
  local what="$1"
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    echo "FAIL: $what"
    failures=$((failures + 1))
  fi
}

expect_error() {
  local want="$1"
  shift
  timeout 60 "$rtplan" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local code=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [[ $code -ne 2 || $lines -ne 1 ]] || ! grep -qF -- "$want" "$tmp/err" ||
    ! grep -q "^rtplan: error: " "$tmp/err"; then
    echo "FAIL: rtplan $* -> exit $code, $lines stderr lines: $(head -c 400 "$tmp/err"), wanted: $want"
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}

finish() {
  echo "$1: $passed passed, $failures failed"
  [[ $failures -eq 0 ]]
}
