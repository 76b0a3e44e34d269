#!/usr/bin/env bash
# Smoke test: vawt-transient --rigid runs a shipped config (short run), writes every output with
# the documented columns and finite numbers, and a TSR sweep writes the power curve.
set -euo pipefail
tool=$1 cfg=$2 out=$3
rm -rf "$out"
mkdir -p "$(dirname "$out")"
(cd "$(dirname "$out")" && "$tool" "$cfg" --rigid --out "$(basename "$out")" --revs 2 \
   --steps-per-rev 12 --elements 6 --plot --quiet)
for f in performance.csv elements.csv revolutions.csv power_curve.csv summary.json; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
head -1 "$out/performance.csv" | grep -qx 'tsr,time_s,azimuth_deg,torque_nm,power_w,cp' ||
  { echo "performance.csv header: $(head -1 "$out/performance.csv")"; exit 1; }
head -1 "$out/power_curve.csv" | grep -qx 'tsr,wind_speed_mps,cp,cq' || { echo "power_curve header"; exit 1; }
[ "$(wc -l <"$out/revolutions.csv")" -eq 3 ] || { echo "revolutions.csv: expected 2 revolutions"; exit 1; }
if grep -qiE 'nan|inf' "$out/performance.csv" "$out/elements.csv"; then echo "non-finite output"; exit 1; fi
python3 - "$out/summary.json" <<'PY'
import json, sys, math
s = json.load(open(sys.argv[1]))
assert math.isfinite(s["cp"]) and s["tsr"] > 0, s
print("ok:", s["case"], "cp", round(s["cp"], 4), "tsr", round(s["tsr"], 3))
PY
if command -v gnuplot >/dev/null; then
  [ -s "$out/torque.png" ] && [ -s "$out/elements.png" ] || { echo "plots missing"; exit 1; }
fi
# a two-point sweep
rm -rf "$out-sweep"
"$tool" "$cfg" --rigid --out "$out-sweep" --revs 1 --steps-per-rev 8 --elements 4 --tsr-sweep 3,5 --quiet
[ "$(wc -l <"$out-sweep/power_curve.csv")" -eq 3 ] || { echo "sweep: power_curve.csv rows"; exit 1; }
