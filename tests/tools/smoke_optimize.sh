#!/usr/bin/env bash
# Smoke test of vawt-optimize on a shipped config, and the independent check of its answer:
# the best design (best.yaml) is re-analysed by vawt-modal on its own, and every margin, the
# overspeed and the band are checked from that run's campbell.csv, not from the optimizer's
# bookkeeping. With --verify the aeroelastic transient runs on it (verify.csv).
set -euo pipefail
opt=$1 modal=$2 cfg=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
# --verify where the config has an aero section (a whole-rotor config has none: the aeroelastic
# run is the blade-only model's)
verify=()
grep -q '^aero:' "$cfg" && verify=(--verify)
"$opt" "$cfg" --out "$out/search" ${verify[@]+"${verify[@]}"} --plot >"$out/search.stdout" 2>"$out/search.stderr" || {
  rc=$?
  echo "vawt-optimize exit status $rc"
  cat "$out/search.stderr"
  exit 1
}
cat "$out/search.stdout"
files=(history.csv best.yaml summary.json best-modal/campbell.csv)
[ ${#verify[@]} -eq 0 ] || files+=(verify.csv)
for f in "${files[@]}"; do
  [ -s "$out/search/$f" ] || { echo "missing $f"; exit 1; }
done
if command -v gnuplot >/dev/null; then
  [ -s "$out/search/best-modal/campbell.png" ] || { echo "Campbell plot missing"; exit 1; }
fi
grep -q "^vawt-optimize: eval .* feasible" "$out/search.stderr" || { echo "no progress lines"; exit 1; }
# the best design as is, through vawt-modal
"$modal" "$out/search/best.yaml" --out "$out/reanalysis" --quiet
python3 - "$out/search/summary.json" "$out/reanalysis/campbell.csv" "$out/search/history.csv" \
  "$out/search/verify.csv" <<'PY'
import csv, json, math, os, re, sys
s = json.load(open(sys.argv[1]))
k = s["problem"]["constraints"]
assert s["feasible"] is True, s["limiting"]
rows = list(csv.DictReader(open(sys.argv[2])))
if k["band_rpm"] is not None:
    lo, hi = k["band_rpm"]
else:  # the band follows the best design's rotor speed (a variable, or the config's)
    rpm = s["variables"].get("rotor.rotor_speed_rpm")
    if rpm is None:
        text = open(os.path.join(os.path.dirname(sys.argv[1]), "best.yaml")).read()
        rpm = float(re.search(r"rotor_speed_rpm:\s*([0-9.eE+-]+)", text).group(1))
    lo, hi = rpm * (1 - k["band_percent"] / 100), rpm * (1 + k["band_percent"] / 100)
freq = {}
for r in rows:
    freq.setdefault(int(r["mode"]), {})[float(r["rpm"])] = float(r["freq_hz"])
worst = (math.inf, None)
for m in range(1, k["modes"] + 1):
    # the campbell.csv speeds are written to 10 digits: the band's ends to that
    tol = 1e-8 * hi
    speeds = sorted(w for w in freq[m] if lo - tol <= w <= hi + tol)
    assert abs(speeds[0] - lo) <= tol and abs(speeds[-1] - hi) <= tol, (m, lo, hi, speeds)
    for n in range(1, k["harmonics"] + 1):
        prev = None
        for w in speeds:
            r = freq[m][w] / (n * w / 60.0) - 1.0
            assert prev is None or prev * r > 0, f"mode {m} crosses {n}P near {w} rpm"
            prev = r
            worst = min(worst, (100 * abs(r), (m, n, w)))
# 1e-6 %: COBYLA's constraint tolerance (1e-9 on the normalized margin)
assert worst[0] >= k["margin_percent"] - 1e-6, worst
assert abs(worst[0] - s["min_margin_percent"]) < 1e-6 * max(1.0, worst[0]), (worst, s["min_margin_percent"])
# the first frequency has not gone to zero anywhere from the band to the overspeed
f1_over = min(f for w, f in freq[1].items() if hi <= w <= k["overspeed_rpm"])
assert max(freq[1]) >= k["overspeed_rpm"] and f1_over > 0.1, f1_over
evals = sum(1 for _ in open(sys.argv[3])) - 1
assert evals == s["evaluations"] <= s["problem"]["search"]["max_evals"], (evals, s["evaluations"])
for v in csv.DictReader(open(sys.argv[4])) if os.path.exists(sys.argv[4]) else []:
    assert 0.0 < float(v["cp"]) < 0.6 and float(v["root_te_vibratory_stress_pa"]) > 0, v
print(f"ok: {s['evaluations']} evaluations, objective {s['objective']:.4g}, re-analysed min "
      f"margin {worst[0]:.4f} % (mode {worst[1][0]} vs {worst[1][1]}P at {worst[1][2]:.0f} rpm), "
      f"lowest f1 up to the overspeed {f1_over:.3f} Hz")
PY
