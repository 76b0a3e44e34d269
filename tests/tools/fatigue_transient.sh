#!/usr/bin/env bash
# Fatigue from the elastic vawt-transient: a config with a `fatigue` section and a wind-speed
# sweep writes fatigue.csv (units in every header, one row per station and wind bin, hours adding
# up to the Rayleigh closed form over the bins) and the life keys of summary.json; the same sweep
# as a case list gathers to the same fatigue.csv number for number (each wind speed is an
# independent run). A bad fatigue key exits 2 naming it. Short runs (2 revolutions, 6 aerodynamic
# and 46 structural elements): numbers for plumbing, not for design.
# Usage: fatigue_transient.sh VAWT_TRANSIENT VAWT_CASES CONFIG OUT
set -euo pipefail
transient=$1 cases=$2 cfg=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
# the config's airfoil path is relative to its folder: found through the data directory
export VAWT_DATA_DIR
VAWT_DATA_DIR=$(dirname "$cfg")
sed -e 's/^  mesh_elements: 368/  mesh_elements: 46/' "$cfg" >"$out/case.yaml"
cat >>"$out/case.yaml" <<'EOF'
fatigue:
  mean_stress: goodman
  wind: {mean_mps: 6.0}
EOF
"$transient" "$out/case.yaml" --wind-speed-sweep 6,10 --revs 2 --steps-per-rev 12 --elements 6 \
  --out "$out/inprocess" --quiet --plot
head -1 "$out/inprocess/fatigue.csv" | grep -qx \
  'station,s_over_length,wind_speed_mps,bin_low_mps,bin_high_mps,hours_per_year_h,cycles_per_hour,cycles_per_year,damage_per_hour,damage_per_year,del_1p_amplitude_pa,mean_stress_pa' ||
  { echo "fatigue.csv header: $(head -1 "$out/inprocess/fatigue.csv")"; exit 1; }
# root and the config's station s/l = 0.5, two wind bins each
[ "$(wc -l <"$out/inprocess/fatigue.csv")" -eq 5 ] || { echo "fatigue.csv: 4 rows"; exit 1; }
python3 - "$out/inprocess" <<'PY'
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
rows = list(csv.DictReader(open(d + "/fatigue.csv")))
assert s["fatigue_life_station"] in ("root_te", "s0.5_te"), s["fatigue_life_station"]
life = s["fatigue_life_years_min"]
assert life > 0 and math.isfinite(life), life
# bins 4-8 and 8-12 m/s of a Rayleigh of mean 6 m/s: hours 8766 (F(12) - F(4)), closed form
c = 6.0 / math.gamma(1.5)
F = lambda u: 1 - math.exp(-(u / c) ** 2)
hours = sum(float(r["hours_per_year_h"]) for r in rows if r["station"] == "root_te")
assert abs(hours - 8766 * (F(12) - F(4))) < 1e-6 * hours, hours
per_year = {}
for r in rows:
    per_year[r["station"]] = per_year.get(r["station"], 0) + float(r["damage_per_year"])
assert abs(1 / max(per_year.values()) - life) < 1e-6 * life, (per_year, life)
for p in s["points"]:
    assert [q["station"] for q in p["fatigue"]] == ["root_te", "s0.5_te"], p["fatigue"]
print("ok: life %.4g years at %s (Rayleigh mean 6 m/s, 2 bins)" % (life, s["fatigue_life_station"]))
PY
if command -v gnuplot >/dev/null; then
  [ -s "$out/inprocess/fatigue_damage.png" ] || { echo "fatigue_damage.png missing"; exit 1; }
fi
# the same sweep as a case list
"$cases" make "$out/case.yaml" --out "$out/cases" --tool transient --sweep wind.wind_speed_mps=6,10 \
  --sweep transient.revs=2 --sweep transient.steps_per_rev=12 --sweep aero.elements=6
"$cases" run "$out/cases" --jobs 2
"$cases" gather "$out/cases" --plot
diff "$out/inprocess/fatigue.csv" "$out/cases/fatigue.csv" ||
  { echo "gathered fatigue differs from the in-process sweep"; exit 1; }
diff "$out/inprocess/vibratory_stress.csv" "$out/cases/vibratory_stress.csv" ||
  { echo "gathered vibratory stress differs from the in-process sweep"; exit 1; }
echo "ok: the case list gathers the in-process fatigue.csv and vibratory_stress.csv"
# a bad key of the fatigue section: exit 2 naming it, nothing written
sed -e 's/mean_stress: goodman/mean_stress: soderberg/' "$out/case.yaml" >"$out/bad.yaml"
set +e
msg=$("$transient" "$out/bad.yaml" --out "$out/bad" --quiet 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q 'fatigue.mean_stress' <<<"$msg" && [ ! -e "$out/bad" ] ||
  { echo "bad fatigue key: rc $rc, '$msg'"; exit 1; }
echo "ok: a bad fatigue key exits 2: $msg"
