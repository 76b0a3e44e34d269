#!/usr/bin/env bash
# vawt-transient: bad configs and flags give exit status 2, a one-line error naming the problem,
# and no output files (also for an error found during the run).
set -uo pipefail
tool=$1 good=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail=0
cfgdir=$(dirname "$good")

# shellcheck source=check_bad_input.sh
source "$(dirname "$0")/check_bad_input.sh"
check() {  # check NAME EXPECTED_FRAGMENT -- ARGS...  (a rigid run)
  check_bad "$@" --rigid --quiet
}
check_elastic() {  # check_elastic NAME EXPECTED_FRAGMENT -- ARGS...  (the aeroelastic run)
  check_bad "$@" --quiet
}

# configs are written next to the shipped one so that its relative airfoil path still resolves
mk() {  # mk NAME SED_EXPRESSION
  sed -e "$2" "$good" >"$cfgdir/.bad-$1.yaml"
}
trap 'rm -f "$cfgdir"/.bad-*.yaml "$cfgdir"/.bad-*.dat' EXIT

mk missing_airfoil 's|NACA_0015.dat|NACA_9999.dat|'
check missing_airfoil NACA_9999.dat -- "$cfgdir/.bad-missing_airfoil.yaml"

cat >"$cfgdir/.bad-descending.dat" <<'DAT'
Reynolds Number: 1e6
AOA (deg) CL CD Cm25
-180 0 1 0
5 0.5 0.01 0
2 0.2 0.01 0
180 0 1 0
DAT
mk alpha_order 's|airfoil: .*|airfoil: .bad-descending.dat|'
check alpha_order ascending -- "$cfgdir/.bad-alpha_order.yaml"

cat >"$cfgdir/.bad-highre.dat" <<'DAT'
Reynolds Number: 5e7
AOA (deg) CL CD Cm25
-180 0 1 0
0 0 0.01 0
10 1 0.02 0
180 0 1 0
Reynolds Number: 9e7
AOA (deg) CL CD Cm25
-180 0 1 0
0 0 0.01 0
10 1 0.02 0
180 0 1 0
DAT
mk re_range 's|airfoil: .*|airfoil: .bad-highre.dat\n  clamp_reynolds: false|'
check re_range "clamp_reynolds is false" -- "$cfgdir/.bad-re_range.yaml" --revs 1 --steps-per-rev 8 --elements 4

mk zero_blades 's|blades: 2|blades: 0|'
check zero_blades rotor.blades -- "$cfgdir/.bad-zero_blades.yaml"
mk zero_steps 's|steps_per_rev: 40|steps_per_rev: 0|'
check zero_steps steps_per_rev -- "$cfgdir/.bad-zero_steps.yaml"
check zero_steps_flag --steps-per-rev -- "$good" --steps-per-rev 0
check bad_sweep --tsr-sweep -- "$good" --tsr-sweep 5:3:1
check two_speeds "at most one" -- "$good" --tsr 4 --wind-speed 10

# the aeroelastic run
sed -e '/^section:/,/^[a-z]/{/^section:/d;/^  /d}' -e 's|^aero:|aero:\n  chord_m: 0.61|' "$good" \
  >"$cfgdir/.bad-no_section.yaml"
check_elastic no_section "or pass --rigid" -- "$cfgdir/.bad-no_section.yaml"
check_elastic zero_substeps --substeps -- "$good" --substeps 0
check substeps_rigid --substeps -- "$good" --substeps 4
check_elastic bad_wind_sweep --wind-speed-sweep-mph -- "$good" --wind-speed-sweep-mph 60:10:10
check_elastic sweep_and_tsr "at most one" -- "$good" --tsr 4 --wind-speed-sweep 5,10
mk negative_damping 's|^transient:|transient:\n  damping_ratio: -0.1|'
check_elastic negative_damping transient.damping_ratio -- "$cfgdir/.bad-negative_damping.yaml"
mk bad_start 's|^transient:|transient:\n  initial_state: moving|'
check_elastic bad_start transient.initial_state -- "$cfgdir/.bad-bad_start.yaml"
mk damping_mode 's|^transient:|transient:\n  damping_mode: 0|'
check_elastic damping_mode transient.damping_mode -- "$cfgdir/.bad-damping_mode.yaml"

# SIGINT: the run stops, exits 130 and keeps what it computed, marked partial
out="$work/out-sigint"
"$tool" "$good" --out "$out" --revs 50 --steps-per-rev 20 --elements 6 --quiet &
pid=$!
sleep 4
kill -INT $pid
wait $pid
rc=$?
if [ $rc -ne 130 ]; then
  echo "FAIL sigint: exit status $rc, expected 130"; fail=1
elif ! python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['partial'] is True, s" \
    "$out/summary.json"; then
  echo "FAIL sigint: summary.json not marked partial"; fail=1
elif [ "$(wc -l <"$out/history.csv")" -lt 3 ]; then
  echo "FAIL sigint: history.csv lost the computed steps"; fail=1
else
  echo "ok   sigint: exit 130, $(($(wc -l <"$out/history.csv") - 1)) steps kept, partial"
fi
exit $fail
