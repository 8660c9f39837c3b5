# Shared by the shell tests: counters, pass/fail, an expectation on a command's exit and
# output, and the closing line CI reads ("N passed, M failed"). Source it after setting
# `work` to the test's scratch folder.
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() {
  echo "FAIL: $*" >&2
  failed=$((failed + 1))
}
# expect NAME RC FRAGMENT COMMAND...: RC 0 for success, anything else for a refusal; the
# combined output must contain FRAGMENT. The output stays in $work/out for further checks.
expect() {
  local name=$1 rc_expected=$2 fragment=$3
  shift 3
  "$@" >"$work/out" 2>&1
  local rc=$?
  if [ "$rc_expected" = 0 ] && [ $rc -ne 0 ]; then
    fail "$name: exit $rc: $(tail -3 "$work/out")"
    return
  fi
  if [ "$rc_expected" != 0 ] && [ $rc -eq 0 ]; then
    fail "$name: exit 0, expected failure: $(tail -3 "$work/out")"
    return
  fi
  grep -qF -- "$fragment" "$work/out" || {
    fail "$name: output lacks '$fragment': $(head -c 600 "$work/out")"
    return
  }
  pass
}
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
