#!/usr/bin/env bash
# vawt-optimize on bad input: exit status 2, a one-line error naming the key or flag, no output.
# Then the two other non-zero exits: an impossible problem (4, the least-violating design
# written, the message naming the constraint) and SIGINT (130, what was found written).
set -uo pipefail
tool=$1 good=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cfgdir=$(dirname "$good")  # broken copies live beside the good one (relative airfoil path)
fail=0

check() {  # check NAME EXPECTED_FRAGMENT -- ARGS...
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

mk() {  # mk NAME SED_EXPRESSION : a broken copy of the good config
  sed -e "$2" "$good" >"$cfgdir/.bad-opt-$1.yaml"
}
trap 'rm -f "$cfgdir"/.bad-opt-*.yaml' EXIT

check no_section "optimize" -- "$cfgdir/sandia-17m-shell.yaml"
mk bounds 's/section.chord_m: \[0.40, 0.90\]/section.chord_m: [0.90, 0.40]/'
check bounds optimize.variables.section.chord_m -- "$cfgdir/.bad-opt-bounds.yaml"
mk path 's/section.chord_m:/section.chord_mm:/'
check path optimize.variables.section.chord_mm -- "$cfgdir/.bad-opt-path.yaml"
mk constraint_key 's/margin_percent:/margin_pct:/'
check constraint_key optimize.constraints.margin_pct -- "$cfgdir/.bad-opt-constraint_key.yaml"
mk objective 's/objective: mass/objective: lightest/'
check objective optimize.objective -- "$cfgdir/.bad-opt-objective.yaml"
mk global 's/global: direct-l/global: simplex/'
check global optimize.search.global -- "$cfgdir/.bad-opt-global.yaml"
mk band 's/band_rpm: \[45, 55\]/band_rpm: [55, 45]/'
check band optimize.constraints.band_rpm -- "$cfgdir/.bad-opt-band.yaml"
mk material 's/^  objective: mass/  objective: mass\n  choices: {section.material: [steel, unobtainium]}/'
check material section.material -- "$cfgdir/.bad-opt-material.yaml"
mk no_aero '/^aero:/,/^  elements:/d'
check no_aero --verify -- "$cfgdir/.bad-opt-no_aero.yaml" --verify
check algorithm --algorithm -- "$good" --algorithm simplex+cobyla
check max_evals --max-evals -- "$good" --max-evals 0
check seed --seed -- "$good" --seed -3

# impossible: 40 % from every harmonic 1P..6P over 45-55 rpm
mk impossible 's/margin_percent: 5/margin_percent: 40/'
out="$work/out-impossible"
"$tool" "$cfgdir/.bad-opt-impossible.yaml" --out "$out" --max-evals 20 --quiet \
  >"$work/impossible.stdout" 2>"$work/impossible.stderr"
rc=$?
if [ $rc -ne 4 ]; then
  echo "FAIL impossible: exit status $rc, expected 4"; cat "$work/impossible.stderr"; fail=1
elif ! grep -q "no feasible design.*margin:" "$work/impossible.stderr"; then
  echo "FAIL impossible: message does not name the margin:"; cat "$work/impossible.stderr"; fail=1
elif ! python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['feasible'] is False and s['constraints_g']['margin'] > 0, s" \
    "$out/summary.json" || [ ! -s "$out/best.yaml" ]; then
  echo "FAIL impossible: summary.json/best.yaml of the least-violating design missing"; fail=1
else
  echo "ok   impossible: exit 4, $(cat "$work/impossible.stderr")"
fi

# SIGINT: the search stops, exits 130 and writes what it found
out="$work/out-sigint"
"$tool" "$good" --out "$out" --max-evals 100000 --quiet &
pid=$!
sleep 3
kill -INT $pid
wait $pid
rc=$?
if [ $rc -ne 130 ]; then
  echo "FAIL sigint: exit status $rc, expected 130"; fail=1
elif ! python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['stopped'] is True, s" \
    "$out/summary.json"; then
  echo "FAIL sigint: summary.json not marked stopped"; fail=1
elif [ "$(wc -l <"$out/history.csv")" -lt 3 ]; then
  echo "FAIL sigint: history.csv lost the evaluations"; fail=1
else
  echo "ok   sigint: exit 130, $(($(wc -l <"$out/history.csv") - 1)) evaluations kept"
fi
exit $fail
