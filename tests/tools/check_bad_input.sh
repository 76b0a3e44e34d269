# Sourced by the bad_inputs_*.sh scripts. Needs $tool, $work and $fail set by the caller.
#   check_bad NAME EXPECTED_FRAGMENT -- ARGS...
# runs "$tool" ARGS... --out $work/out-NAME and expects exit status 2, exactly one line of error
# output naming EXPECTED_FRAGMENT, and no output directory; sets fail=1 otherwise.
check_bad() {
  local name=$1 frag=$2
  shift 3
  local out="$work/out-$name"
  "$tool" "$@" --out "$out" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/$name.stderr")
  if [ $rc -ne 2 ]; then
    echo "FAIL $name: exit status $rc, expected 2"; cat "$work/$name.stderr"; fail=1
  elif [ "$lines" -ne 1 ]; then
    echo "FAIL $name: $lines lines of error output, expected 1:"; cat "$work/$name.stderr"; fail=1
  elif ! grep -qF -- "$frag" "$work/$name.stderr"; then
    echo "FAIL $name: error does not name '$frag':"; cat "$work/$name.stderr"; fail=1
  elif [ -e "$out" ]; then
    echo "FAIL $name: output directory was created"; fail=1
  else
    echo "ok   $name: $(cat "$work/$name.stderr")"
  fi
}
