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

# Broken configs go into $work (never into configs/: a read-only checkout, parallel runs), with
# the shipped config's airfoil table given by its absolute path.
airfoil_rel=$(sed -n 's/^  airfoil: *\([^ #]*\).*/\1/p' "$good" | head -1)
airfoil=$(cd "$cfgdir" && realpath "$airfoil_rel")
mk() {  # mk NAME SED_EXPRESSION
  sed -e "s|airfoil: $airfoil_rel|airfoil: $airfoil|" -e "$2" "$good" >"$work/.bad-$1.yaml"
}
cfgdir=$work

mk missing_airfoil 's|NACA_0015.dat|NACA_9999.dat|'
# a whole rotor (a tower) in the aeroelastic run, which models the blades alone: refused
mk rotor_tower 's|^  rotor_speed_rpm: 50.6|  rotor_speed_rpm: 50.6\n  tower: {tube: {outer_diameter_m: 0.4, wall_thickness_m: 0.01, youngs_modulus_pa: 2.1e11, shear_modulus_pa: 8.1e10, density_kg_m3: 7850}}|'
check_elastic rotor_tower "rotor.tower" -- "$cfgdir/.bad-rotor_tower.yaml"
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
sed -e "s|airfoil: $airfoil_rel|airfoil: $airfoil|" \
  -e '/^section:/,/^[a-z]/{/^section:/d;/^  /d}' -e 's|^aero:|aero:\n  chord_m: 0.61|' "$good" \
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

# dynamic stall (issue 10): the model named, by key and by flag
mk dyn_stall 's|^aero:|aero:\n  dynamic_stall: gormont|'
check dyn_stall aero.dynamic_stall -- "$cfgdir/.bad-dyn_stall.yaml"
check dyn_stall_flag "--dynamic-stall" -- "$good" --dynamic-stall onera
mk thickness 's|^aero:|aero:\n  thickness_over_chord: 1.5|'
check thickness aero.thickness_over_chord -- "$cfgdir/.bad-thickness.yaml"
mk flow_curvature 's|^aero:|aero:\n  flow_curvature: curved|'
check flow_curvature aero.flow_curvature -- "$cfgdir/.bad-flow_curvature.yaml"
mk spacing 's|^aero:|aero:\n  element_spacing: sine|'
check spacing aero.element_spacing -- "$cfgdir/.bad-spacing.yaml"
mk mount 's|^aero:|aero:\n  mount_x_over_c: -0.1|'
check mount aero.mount_x_over_c -- "$cfgdir/.bad-mount.yaml"
mk strut 's|^aero:|aero:\n  losses: {struts: [{z_m: 1, r_inner_m: 0, r_outer_m: 4, chord_m: 0.2, cd: -1}]}|'
check strut "aero.losses.struts[0].cd" -- "$cfgdir/.bad-strut.yaml"
mk shadow 's|^aero:|aero:\n  losses: {column: {diameter_m: 0.4, shadow: wake}}|'
check shadow "aero.losses.column.shadow" -- "$cfgdir/.bad-shadow.yaml"
mk theta_loads 's|^aero:|aero:\n  wake_theta_loads: 1.5|'
check theta_loads "aero.wake_theta_loads" -- "$cfgdir/.bad-theta_loads.yaml"
check theta_loads_flag "--wake-theta-loads: got '-0.1'" -- "$good" --wake-theta-loads -0.1

# --- issue 13, one check per class
small=(--revs 1 --steps-per-rev 8 --elements 4)
# sizes: checked against what the run would allocate, before allocating
check huge_elements --elements -- "$good" --elements 1000000000
check huge_revs "aerodynamic steps" -- "$good" --revs 1000000000
# non-finite and out-of-range flags, named with their value
check inf_tsr "--tsr: got 'inf'" -- "$good" --tsr inf
check inf_wind "--wind-speed: got 'inf'" -- "$good" --wind-speed inf
check huge_tsr "--tsr: got '1e+300'" -- "$good" --tsr 1e300
check nan_sweep --tsr-sweep -- "$good" --tsr-sweep 2,nan
check tiny_step --tsr-sweep -- "$good" --tsr-sweep 1:2:1e-300
# files: a directory, bytes that are not UTF-8, a key given twice, an airfoil row that does not
# parse
mkdir -p "$work/a-directory.yaml"
check dir_config "a directory" -- "$work/a-directory.yaml"
mk latin1 's|^name: .*|name: caf\xe9|'
check latin1 ".bad-latin1.yaml:" -- "$cfgdir/.bad-latin1.yaml"
mk duplicate 's|^transient:|transient:\n  revs: 3\n  revs: 4|'
check duplicate "given twice" -- "$cfgdir/.bad-duplicate.yaml"
sed -e '/^-5.0000/s/.*/-5.0000\t-0.4?00\t0.0120\t0.0000/' "$airfoil" >"$cfgdir/.bad-row.dat"
mk bad_row 's|airfoil: .*|airfoil: .bad-row.dat|'
check bad_row "data row" -- "$cfgdir/.bad-bad_row.yaml" "${small[@]}"
# a rotor at rest: the keys it needs are named, with the file
mk at_rest 's|rotor_speed_rpm: .*|rotor_speed_rpm: 0|'
check at_rest ".bad-at_rest.yaml: wind.tsr" -- "$cfgdir/.bad-at_rest.yaml"
check_elastic at_rest_elastic ".bad-at_rest.yaml: " -- "$cfgdir/.bad-at_rest.yaml" --wind-speed 8

# output folders: a folder of other files is refused before computing; a folder of an earlier
# run is replaced completely (its wake snapshot does not stay beside the new summary)
mkdir -p "$work/foreign"
echo mine >"$work/foreign/notes.txt"
"$tool" "$good" --rigid --quiet --out "$work/foreign" "${small[@]}" 2>"$work/foreign.stderr"
rc=$?
if [ $rc -ne 2 ] || ! grep -q "notes.txt" "$work/foreign.stderr" ||
  [ "$(ls -A "$work/foreign")" != notes.txt ]; then
  echo "FAIL foreign_folder: exit $rc, expected 2 naming notes.txt and nothing written"
  cat "$work/foreign.stderr"; fail=1
else
  echo "ok   foreign_folder: $(cat "$work/foreign.stderr")"
fi
rerun="$work/rerun"
"$tool" "$good" --rigid --quiet --out "$rerun" --revs 6 --steps-per-rev 8 --elements 4 || fail=1
snap=$(ls "$rerun" | grep '^wake_' | head -1)
"$tool" "$good" --rigid --quiet --out "$rerun" "${small[@]}" || fail=1
if [ -z "$snap" ]; then
  echo "FAIL rerun: the first run wrote no wake snapshot"; fail=1
elif [ -e "$rerun/$snap" ]; then
  echo "FAIL rerun: $snap of the earlier run is still beside the new outputs"; fail=1
elif ls -A "$rerun" | grep -q '^\.staging-'; then
  echo "FAIL rerun: a staging folder was left"; fail=1
else
  echo "ok   rerun: the earlier run's $snap was replaced"
fi

# SIGINT in the rigid run and in the aeroelastic run: exit 130, what was computed written and
# marked partial, no staging folder left
check_sigint sigint_rigid 3 performance.csv -- "$good" --rigid --revs 200 --steps-per-rev 20 \
  --elements 6
check_sigint sigint 4 history.csv -- "$good" --revs 50 --steps-per-rev 20 --elements 6
# nothing of this script lands beside the shipped configs (a read-only checkout, parallel runs)
if ls -A "$(dirname "$good")" | grep -q '^\.bad-'; then
  echo "FAIL: broken configs were written into $(dirname "$good")"; fail=1
fi
exit $fail
