#!/usr/bin/env bash
# README cannot drift from the tools: every command README shows ("$ " lines in its code blocks
# and `build/...` commands in its text) runs as written after scripts/quickstart, from a folder
# laid out like the checkout (configs/, build/ -> this build tree), and must exit 0. Long ones run
# at reduced size by appending the options listed below. Every program they name must be one that
# scripts/quickstart builds, and `cmake --install` must put the tools in PREFIX/bin.
#   readme_commands.sh SOURCE_DIR BUILD_DIR WORK
set -uo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work/run"
ln -s "$src/configs" "$work/run/configs"
ln -s "$build" "$work/run/build"
fail=0

# appended to reduce the size (same outputs, fewer steps): the test's only change to a command
reduce() {  # reduce COMMAND -> extra options
  case "$1" in
    *vawt-transient*--rigid*) echo "--revs 1 --steps-per-rev 8 --elements 4" ;;
    *vawt-transient*) echo "--revs 1 --steps-per-rev 8 --elements 4 --substeps 2" ;;
    *vawt-optimize*) echo "--max-evals 8" ;;
    *) echo "" ;;
  esac
}
# shown in README but not run here, with the reason
skip() {  # skip COMMAND -> reason or nothing
  case "$1" in
    *calibrate_17m*) echo "a calibration (tens of modal solves); checked to be built only" ;;
    *slurm_localhost.sh*) echo "root and Slurm daemons: the ctest tools.cases.slurm runs it" ;;
    *) echo "" ;;
  esac
}

targets=$(sed -n 's/.*--target \(.*\)$/\1/p' "$src/scripts/quickstart")
mapfile -t commands < <(python3 - "$src/README.md" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
cmds = []
block = False
for line in text.splitlines():
    if line.startswith("```"):
        block = not block
        continue
    if block and line.startswith("$ "):
        cmds.append(line[2:].strip())
    elif not block:
        cmds += [m for m in re.findall(r"`(build/[^`]+)`", line) if "..." not in m]
# the command scripts/quickstart itself runs (README shows its output)
for line in open(sys.argv[1].replace("README.md", "scripts/quickstart"), encoding="utf-8"):
    if line.startswith("build/tools/"):
        cmds.append(line.strip())
for c in dict.fromkeys(cmds):
    print(c)
PY
)
if [ "${#commands[@]}" -lt 4 ]; then
  echo "FAIL: only ${#commands[@]} commands found in README"; fail=1
fi
for cmd in "${commands[@]}"; do
  prog=$(basename "${cmd%% *}")
  if [ "$prog" = slurm_localhost.sh ]; then
    echo "skip '$cmd': $(skip "$cmd")"
    continue
  fi
  if ! grep -qw -- "$prog" <<<"$targets"; then
    echo "FAIL '$cmd': $prog is not built by scripts/quickstart (targets: $targets)"; fail=1
    continue
  fi
  if [ ! -x "$work/run/${cmd%% *}" ]; then
    echo "FAIL '$cmd': ${cmd%% *} does not exist after the build"; fail=1
    continue
  fi
  why=$(skip "$cmd")
  if [ -n "$why" ]; then
    echo "skip '$cmd': $why"
    continue
  fi
  # the reducing options a command does not set itself (a flag given twice is an error)
  extra=""
  read -r -a opts <<<"$(reduce "$cmd")"
  for ((k = 0; k < ${#opts[@]}; k += 2)); do
    grep -q -- "${opts[k]} " <<<"$cmd " || extra+=" ${opts[k]} ${opts[k + 1]}"
  done
  # shellcheck disable=SC2086
  (cd "$work/run" && eval "$cmd $extra") >"$work/out.txt" 2>&1
  rc=$?
  # a search cut to 8 evaluations may end infeasible: exit 4 is a finished run with every output
  ok_rc=0
  case "$cmd" in *vawt-optimize*) [ $rc -eq 4 ] && ok_rc=4 ;; esac
  if [ $rc -ne $ok_rc ]; then
    echo "FAIL '$cmd $extra': exit status $rc"; tail -5 "$work/out.txt"; fail=1
  else
    echo "ok   '$cmd' + '$extra'"
  fi
done

# install: the tools land in PREFIX/bin and run from there
if cmake --install "$build" --prefix "$work/prefix" >"$work/install.txt" 2>&1; then
  for t in vawt-modal vawt-transient vawt-optimize; do
    if ! PATH="$work/prefix/bin:$PATH" "$t" --help >/dev/null 2>&1; then
      echo "FAIL install: $t not runnable from $work/prefix/bin"; fail=1
    fi
  done
  [ $fail -eq 0 ] && echo "ok   cmake --install: the three tools in PREFIX/bin"
else
  echo "FAIL cmake --install:"; cat "$work/install.txt"; fail=1
fi
exit $fail
