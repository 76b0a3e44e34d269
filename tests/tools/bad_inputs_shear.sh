#!/usr/bin/env bash
# vawt-transient: bad wind.shear / wind.ground_clearance_m values give exit status 2, a one-line
# error naming the key, and no output files.
set -uo pipefail
tool=$1 good=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail=0
cfgdir=$(dirname "$good")
# shellcheck source=check_bad_input.sh
source "$(dirname "$0")/check_bad_input.sh"
mk() {  # mk NAME WIND_LINES: the good config with lines added to its wind section
  sed -e "s|^wind:|wind:\n$2|" "$good" >"$cfgdir/.bad-shear-$1.yaml"
}
trap 'rm -f "$cfgdir"/.bad-shear-*.yaml' EXIT
mk exponent '  shear: {law: power, exponent: -0.1}'
check_bad exponent wind.shear.exponent -- "$cfgdir/.bad-shear-exponent.yaml" --rigid --quiet
mk z0 '  shear: {law: log, roughness_length_m: 0}'
check_bad z0 wind.shear.roughness_length_m -- "$cfgdir/.bad-shear-z0.yaml" --rigid --quiet
mk href '  shear: {law: power, exponent: 0.2, reference_height_m: -3}'
check_bad href wind.shear.reference_height_m -- "$cfgdir/.bad-shear-href.yaml" --rigid --quiet
mk clearance '  ground_clearance_m: -1'
check_bad clearance wind.ground_clearance_m -- "$cfgdir/.bad-shear-clearance.yaml" --rigid --quiet
exit $fail
