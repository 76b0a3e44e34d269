#!/usr/bin/env bash
# vawt-modal never reads the aero section's data: a config whose airfoil table does not exist
# still gives its Campbell diagram (the aerodynamic tools resolve the table, not io).
set -euo pipefail
tool=$1 cfg=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
sed 's|^\(  airfoil:\).*|\1 no-such-airfoil-table.dat|' "$cfg" >"$work/missing-airfoil.yaml"
grep -q 'no-such-airfoil-table.dat' "$work/missing-airfoil.yaml" || { echo "no airfoil key in $cfg"; exit 1; }
"$tool" "$work/missing-airfoil.yaml" --out "$work/out" --mesh-elements 24 --rpm-min 0 \
  --rpm-max 20 --rpm-step 10 --modes 3 --quiet
[ "$(wc -l <"$work/out/campbell.csv")" -eq 10 ] || { echo "campbell.csv: expected 3 speeds x 3 modes"; exit 1; }
echo "ok: vawt-modal ran with a missing airfoil table"
