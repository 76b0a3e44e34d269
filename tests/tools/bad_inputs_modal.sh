#!/usr/bin/env bash
# Bad configs and flags: exit status 2, a one-line error naming the key or flag, no output files.
set -uo pipefail
tool=$1 good=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail=0

# shellcheck source=check_bad_input.sh
source "$(dirname "$0")/check_bad_input.sh"
check() { check_bad "$@"; }  # check NAME EXPECTED_FRAGMENT -- ARGS...

mk() {  # mk NAME SED_EXPRESSION : a broken copy of the good config
  sed -e "$2" "$good" >"$work/$1.yaml"
}

mk missing_key '/straight_length_m/d'
check missing_key geometry.straight_length_m -- "$work/missing_key.yaml"
mk unknown_key 's/arc_radius_m:/arc_radus_m:/'
check unknown_key geometry.arc_radus_m -- "$work/unknown_key.yaml"
mk negative_stiffness 's/edgewise_stiffness_factor: .*/edgewise_stiffness_factor: -1.0/'
check negative_stiffness section.edgewise_stiffness_factor -- "$work/negative_stiffness.yaml"
mk inverted_rpm 's/rpm_max: 120/rpm_max: -5/'
check inverted_rpm "inverted_rpm.yaml: modal.rpm_max" -- "$work/inverted_rpm.yaml"
mk few_elements 's/mesh_elements: 368/mesh_elements: 1/'
check few_elements "few_elements.yaml: structure.mesh_elements" -- "$work/few_elements.yaml"
cat >"$work/non_monotonic.yaml" <<'YAML'
rotor: {blades: 2, rotor_speed_rpm: 50}
geometry:
  type: points
  points_m: [[0, 0], [3, 2], [4, 5], [3.5, 4.5], [0, 9]]
section: {type: naca_shell, chord_m: 0.4, thickness_ratio: 0.15, wall_thickness_m: 0.004, material: steel}
YAML
check non_monotonic 'non_monotonic.yaml: geometry.points_m[3].z' -- "$work/non_monotonic.yaml"
check inverted_rpm_flags --rpm-max -- "$good" --rpm-min 80 --rpm-max 40
check few_elements_flag --mesh-elements -- "$good" --mesh-elements 1
check missing_file nonexistent.yaml -- "$work/nonexistent.yaml"
check bad_flag --no-such-flag -- "$good" --no-such-flag
# issue 13: sizes against what the run would allocate, modes beyond the mesh (used to exit 3),
# non-finite flags, a directory as the config
check huge_mesh "--mesh-elements: got '1000000000'" -- "$good" --mesh-elements 1000000000
mk huge_mesh_key 's/mesh_elements: 368/mesh_elements: 1000000000/'
check huge_mesh_key "huge_mesh_key.yaml: structure.mesh_elements" -- "$work/huge_mesh_key.yaml"
check many_modes "--modes: got '100000'" -- "$good" --modes 100000
check inf_rpm "--rpm-max: got 'inf'" -- "$good" --rpm-max inf
check nan_step "--rpm-step: got 'nan'" -- "$good" --rpm-step nan
mkdir -p "$work/dir.yaml"
check dir_config "a directory" -- "$work/dir.yaml"

# issue 12: --sensitivity and --set name the key path (numbers of the structural model only)
check sens_unknown_key section.chrd_m -- "$good" --sensitivity section.chrd_m
check sens_not_a_number geometry.type -- "$good" --sensitivity geometry.type
check sens_count structure.mesh_elements -- "$good" --sensitivity structure.mesh_elements
check sens_not_structural aero.elements -- "$good" --sensitivity aero.elements
check sens_twice "--sensitivity: got 'section.chord_m'" -- "$good" --sensitivity section.chord_m \
  --sensitivity section.chord_m
check sens_rotor_count rotor.tower.elements -- "$(dirname "$good")/rotor-17m-illustrative.yaml" \
  --sensitivity rotor.tower.elements
check sens_rpm_alone --sensitivity-rpm -- "$good" --sensitivity-rpm 10,40
# struts (rotor.struts): a bad section value, a height outside the blades' attachments
struts=$(dirname "$good")/rotor-17m-struts.yaml
sed -e 's/EA_n: 1.4e8/EA_n: -1.4e8/' "$struts" >"$work/strut_ea.yaml"
check strut_ea 'rotor.struts[0].EA_n' -- "$work/strut_ea.yaml"
sed -e 's/- s_over_length: 0.5 /- z_m: 20 /' "$struts" >"$work/strut_z.yaml"
check strut_z 'rotor.struts[0].z_m' -- "$work/strut_z.yaml"
check sens_rpm_bad --sensitivity-rpm -- "$good" --sensitivity rotor.rotor_speed_rpm \
  --sensitivity-rpm 10,x
check set_no_value --set -- "$good" --set section.chord_m
check set_bad_number --set -- "$good" --set section.chord_m=0.6x
check set_unknown_key geometry.equator_radius -- "$good" --set geometry.equator_radius=8
check set_invalid_value section.chord_m -- "$good" --set section.chord_m=-1

# issue 12 item 3: --refine-tol-rpm and modal.refine_tol_rpm (a bracket width, 1e-12 rpm up to the
# sweep's step), --refine-tol-rpm without the refinement asked
check refine_tol_alone --refine-tol-rpm -- "$good" --refine-tol-rpm 1e-6
check refine_tol_zero "--refine-tol-rpm: got '0'" -- "$good" --refine --refine-tol-rpm 0
check refine_tol_negative "--refine-tol-rpm: got '-1e-06'" -- "$good" --refine --refine-tol-rpm -1e-6
check refine_tol_nan "--refine-tol-rpm: got 'nan'" -- "$good" --refine --refine-tol-rpm nan
check refine_tol_text --refine-tol-rpm -- "$good" --refine --refine-tol-rpm tight
check refine_tol_above_step "--refine-tol-rpm: got '2'" -- "$good" --refine --refine-tol-rpm 2
mk refine_tol_key 's/rpm_step: 1/rpm_step: 1\n  refine: true\n  refine_tol_rpm: -3/'
check refine_tol_key "refine_tol_key.yaml: modal.refine_tol_rpm" -- "$work/refine_tol_key.yaml"
mk refine_not_bool 's/rpm_step: 1/rpm_step: 1\n  refine: maybe/'
check refine_not_bool "refine_not_bool.yaml: modal.refine" -- "$work/refine_not_bool.yaml"
# issue 12 item 3: modal.continuation is true or false
mk continuation_not_bool 's/rpm_step: 1/rpm_step: 1\n  continuation: often/'
check continuation_not_bool "continuation_not_bool.yaml: modal.continuation" -- \
  "$work/continuation_not_bool.yaml"

# SIGINT in the sweep (a long one: 6001 speeds): exit 130, the speeds solved written and marked
# partial, no staging folder left; the speeds kept an unbroken run from the first
check_sigint sigint 4 campbell.csv -- "$good" --mesh-elements 200 --rpm-min 0 --rpm-max 120 \
  --rpm-step 0.02
if [ -s "$work/out-sigint/campbell.csv" ] && ! python3 - "$work/out-sigint/campbell.csv" <<'PY'
import csv, sys
rpm = sorted({float(r["rpm"]) for r in csv.DictReader(open(sys.argv[1]))})
assert len(rpm) >= 1 and rpm[-1] < 120.0, rpm[-3:]
assert all(abs(b - a - 0.02) < 1e-9 for a, b in zip(rpm, rpm[1:])), "gap in the speeds"
PY
then
  echo "FAIL sigint: campbell.csv is not an unbroken prefix of the sweep"; fail=1
fi
exit $fail
