#!/usr/bin/env bash
# vawt-optimize on bad input: exit status 2, a one-line error naming the key or flag, no output.
# Then the two other non-zero exits: an impossible problem (4, the least-violating design
# written, the message naming the constraint) and SIGINT (130, what was found written).
set -uo pipefail
tool=$1 good=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cfgdir=$(cd "$(dirname "$good")" && pwd)
fail=0

# shellcheck source=check_bad_input.sh
source "$(dirname "$0")/check_bad_input.sh"
check() { check_bad "$@"; }  # check NAME EXPECTED_FRAGMENT -- ARGS...

mk() {  # mk NAME SED_EXPRESSION : a broken copy of the good config, in $work (airfoil path absolute)
  sed -e "s|airfoil: \([^/]\)|airfoil: $cfgdir/\1|" -e "$2" "$good" >"$work/bad-$1.yaml"
}

check no_section "optimize" -- "$cfgdir/sandia-17m-shell.yaml"
mk bounds 's/section.chord_m: \[0.40, 0.90\]/section.chord_m: [0.90, 0.40]/'
check bounds optimize.variables.section.chord_m -- "$work/bad-bounds.yaml"
mk path 's/section.chord_m:/section.chord_mm:/'
check path optimize.variables.section.chord_mm -- "$work/bad-path.yaml"
mk constraint_key 's/margin_percent:/margin_pct:/'
check constraint_key optimize.constraints.margin_pct -- "$work/bad-constraint_key.yaml"
mk objective 's/objective: mass/objective: lightest/'
check objective optimize.objective -- "$work/bad-objective.yaml"
mk global 's/global: direct-l/global: simplex/'
check global optimize.search.global -- "$work/bad-global.yaml"
mk band 's/band_rpm: \[48, 52\]/band_rpm: [52, 48]/'
check band optimize.constraints.band_rpm -- "$work/bad-band.yaml"
mk material 's/^  objective: mass/  objective: mass\n  choices: {section.material: [steel, unobtainium]}/'
check material section.material -- "$work/bad-material.yaml"
mk no_aero '/^aero:/,/^  elements:/d'
check no_aero --verify -- "$work/bad-no_aero.yaml" --verify
check algorithm --algorithm -- "$good" --algorithm simplex+cobyla
check max_evals --max-evals -- "$good" --max-evals 0
check seed --seed -- "$good" --seed -3

# impossible: 40 % from every harmonic 1P..6P over 45-55 rpm
mk impossible 's/margin_percent: 5/margin_percent: 40/'
out="$work/out-impossible"
"$tool" "$work/bad-impossible.yaml" --out "$out" --max-evals 20 --quiet \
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
