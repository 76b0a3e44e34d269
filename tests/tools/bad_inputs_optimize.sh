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
# issue 13: the constrained modes beyond the mesh (used to reach the eigen engine: exit 3)
mk many_modes 's/^    modes: 4/    modes: 100000/'
check many_modes "optimize.constraints.modes: got '100000'" -- "$work/bad-many_modes.yaml"
# issue 15 item 6: the whole-rotor keys (the rotor config beside the good one)
rotor_cfg="$cfgdir/optimize-rotor-17m.yaml"
mkr() {  # mkr NAME SED_EXPRESSION : a broken copy of the rotor config, in $work
  sed -e "s|airfoil: \([^/]\)|airfoil: $cfgdir/\1|" -e "$2" "$rotor_cfg" >"$work/bad-$1.yaml"
}
mkr family 's/rotor_modes: \[blade, tower, drive_train\]/rotor_modes: [blade, nacelle]/'
check family "optimize.constraints.rotor_modes: got 'nacelle'" -- "$work/bad-family.yaml"
mkr family_twice 's/rotor_modes: \[blade, tower, drive_train\]/rotor_modes: [tower, tower]/'
check family_twice "optimize.constraints.rotor_modes: got 'tower'" -- "$work/bad-family_twice.yaml"
mkr family_empty 's/rotor_modes: \[blade, tower, drive_train\]/rotor_modes: []/'
check family_empty optimize.constraints.rotor_modes -- "$work/bad-family_empty.yaml"
mk family_no_tower 's/^    safety_factor: 2/    safety_factor: 2\n    rotor_modes: [tower]/'
check family_no_tower "optimize.constraints.rotor_modes: got 'given without rotor.tower'" -- \
  "$work/bad-family_no_tower.yaml"
mkr tower_key 's/rotor.tower.EI_nm2: \[/rotor.tower.EJ_nm2: [/'
check tower_key optimize.variables.rotor.tower.EJ_nm2 -- "$work/bad-tower_key.yaml"
mkr tower_unbound 's/rotor.tower.EI_nm2: \[2.0e7, 2.0e8\]/rotor.tower.top_m: [16, 18]/'
check tower_unbound optimize.variables.rotor.tower.top_m -- "$work/bad-tower_unbound.yaml"
mk tower_no_tower 's/section.chord_m: \[0.40, 0.90\]/rotor.tower.EI_nm2: [1e7, 1e8]/'
check tower_no_tower optimize.variables.rotor.tower.EI_nm2 -- "$work/bad-tower_no_tower.yaml"
mkr gradient_local 's/local: cobyla/local: slsqp/'
check gradient_local "optimize.search.local: got 'slsqp'" -- "$work/bad-gradient_local.yaml"
check gradient_flag "--algorithm: got 'direct-l+mma'" -- "$rotor_cfg" --algorithm direct-l+mma
check verify_tower "--verify: got '$rotor_cfg', expected a blade-only config" -- "$rotor_cfg" --verify
mkr tower_bound 's/rotor.tower.EI_nm2: \[2.0e7, 2.0e8\]/rotor.tower.EI_nm2: [2.0e8, 2.0e7]/'
check tower_bound optimize.variables.rotor.tower.EI_nm2 -- "$work/bad-tower_bound.yaml"
# station keys (configs/optimize-17m-stations.yaml): an index past the list, a key the station
# has not (a step's side and YAML aliases: tests/optimize, Binding.StationKeys...)
st="$cfgdir/optimize-17m-stations.yaml"
mks() {  # mks NAME SED_EXPRESSION : a broken copy of the stations config
  sed -e "s|airfoil: \([^/]\)|airfoil: $cfgdir/\1|" -e "$2" "$st" >"$work/bad-$1.yaml"
}
mks station_index 's/section.stations\[3\].chord_m:/section.stations[7].chord_m:/'
check station_index "optimize.variables.section.stations[7].chord_m: got '7', expected a station index 0 to 3" \
  -- "$work/bad-station_index.yaml"
mks station_key 's/section.stations\[2\].chord_m:/section.stations[2].chord_mm:/'
check station_key optimize.variables.section.stations[2].chord_mm -- "$work/bad-station_key.yaml"
# the rotor speed as a variable: its band must follow it (band_percent), its bounds above 0 rpm;
# mlsl is a global method (one of the list)
sp="$cfgdir/optimize-17m-stations-speed.yaml"
mksp() {  # mksp NAME SED_EXPRESSION : a broken copy of the rotor-speed config
  sed -e "s|airfoil: \([^/]\)|airfoil: $cfgdir/\1|" -e "$2" "$sp" >"$work/bad-$1.yaml"
}
mksp speed_band 's/band_percent: 4/band_rpm: [48, 52]/'
check speed_band "optimize.constraints.band_rpm: got '48, 52', expected constraints.band_percent" \
  -- "$work/bad-speed_band.yaml"
mksp speed_bound 's/rotor.rotor_speed_rpm: \[40, 60\]/rotor.rotor_speed_rpm: [0, 60]/'
check speed_bound "optimize.variables.rotor.rotor_speed_rpm: got '[0, 60]', expected bounds of a rotor speed above 0 rpm" -- "$work/bad-speed_bound.yaml"
check mlsl_local "multistart, mlsl and LOCAL" -- "$good" --algorithm mlsl+lbfgs
mkdir -p "$work/dir.yaml"
check dir_config "a directory" -- "$work/dir.yaml"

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

# SIGINT during --verify: the search is kept (it used to be lost: the handler was dropped before
# the verification), the verification run so far is written marked partial, no staging folder
airfoil_rel=$(sed -n 's/^  airfoil: *\([^ #]*\).*/\1/p' "$good" | head -1)
airfoil=$(cd "$cfgdir" && realpath "$airfoil_rel")
sed -e "s|airfoil: $airfoil_rel|airfoil: $airfoil|" \
  -e 's|^  verify:$|  verify:\n    revs: 500\n    steps_per_rev: 20|' "$good" >"$work/verify-long.yaml"
out="$work/out-sigint-verify"
"$tool" "$work/verify-long.yaml" --out "$out" --max-evals 6 --verify >/dev/null \
  2>"$work/verify.stderr" &
pid=$!
# the verification's progress line (after its first 2 s) says it is running
for _ in $(seq 240); do
  grep -q "aeroelastic (TSR" "$work/verify.stderr" && break
  sleep 0.5
done
kill -INT $pid
wait $pid
rc=$?
if [ $rc -ne 130 ]; then
  echo "FAIL sigint_verify: exit status $rc, expected 130"; fail=1
elif [ "$(($(wc -l <"$out/history.csv") - 1))" -ne 6 ]; then
  echo "FAIL sigint_verify: history.csv does not hold the 6 evaluations"; fail=1
elif ! python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['stopped'] is True and s['verify_partial'] is True, s" \
    "$out/summary.json"; then
  echo "FAIL sigint_verify: summary.json not marked stopped with a partial verification"; fail=1
elif [ ! -s "$out/best.yaml" ] || [ ! -s "$out/verify.csv" ]; then
  echo "FAIL sigint_verify: best.yaml or verify.csv missing"; fail=1
elif ls -A "$out" | grep -q '^\.staging-'; then
  echo "FAIL sigint_verify: the staging folder was left"; fail=1
else
  echo "ok   sigint_verify: exit 130, the search and a partial verification written"
fi
exit $fail
