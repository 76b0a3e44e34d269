#!/usr/bin/env bash
# The test labels reach ctest whole (issue 13: gtest_discover_tests kept only the first label of a
# list, so `ctest -L aero` and the asan preset's `slow` exclusion selected nothing). Checks, in
# the build folder BUILD: every test carries one kind label (unit, verification, regression or
# smoke); the gtest executables' tests carry their module label too (the labels after the first);
# and the thesis reruns carry `slow`, so presets can select or exclude them by label.
#   labels.sh CTEST BUILD
set -u
ctest=$1
build=$2
fail=0
count() {  # count ARGS...: number of tests ctest -N selects
  "$ctest" --test-dir "$build" -N "$@" | awk '/^Total Tests:/ {print $3}'
}
# A partial build (only some targets) leaves gtest_discover_tests' placeholders NAME_NOT_BUILT,
# which carry no labels: say so instead of reporting every module's tests as unlabelled.
unbuilt=$("$ctest" --test-dir "$build" -N | sed -n 's/.*: \(.*\)_NOT_BUILT$/\1/p' | tr '\n' ' ')
if [ -n "$unbuilt" ]; then
  echo "FAIL: test executables not built: ${unbuilt}(build every target, then rerun)"
  exit 1
fi
total=$(count)
kinds=$(count -L '^(unit|verification|regression|smoke)$')
echo "tests: $total, with a kind label: $kinds"
[ "$total" -gt 0 ] && [ "$kinds" -eq "$total" ] || { echo "FAIL: tests without a kind label"; fail=1; }
# check_labelled NAME_REGEX LABEL: every test whose name matches carries LABEL (and there are some).
check_labelled() {
  local named labelled
  named=$(count -R "$1")
  labelled=$(count -R "$1" -L "^$2\$")
  echo "$1: $named tests, $labelled labelled $2"
  if [ "$named" -eq 0 ] || [ "$labelled" -ne "$named" ]; then
    echo "FAIL: $1: $labelled of $named tests carry the label $2"; fail=1
  fi
}
# Every test named MODULE.KIND.* carries the label MODULE (the second label of its list).
for module in core geometry section beam modal aero coupling io optimize post drivers; do
  check_labelled "^${module}[.]" "$module"
done
# The thesis reruns (aero.regression.*, coupling.regression.*) are the slow ones.
check_labelled '^aero[.]regression[.]' slow
check_labelled '^coupling[.]regression[.]' slow
exit $fail
