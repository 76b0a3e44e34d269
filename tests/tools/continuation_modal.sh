#!/usr/bin/env bash
# Issue 12 item 3: vawt-modal's default sweep (continuation over speeds) against the same sweep
# with --no-continuation (a cold Arnoldi solve per speed) and with modal.continuation: false in
# the config: the 17-m at 96 elements, 0-120 rpm by 2 (61 speeds: one run continued from its cold
# start at 0 rpm), 10 modes. Frequencies must agree to 1e-8 relative and damping ratios to 1e-8
# (the issue's bound; measured 3.3e-12 and 1.2e-13 on 368 elements, BENCHMARKS.md: the
# continuation's eigenvalue error is about the square of its accepted backward error, 1e-6, and
# the cold path's own error is about 1e-12; campbell.csv's 10 significant digits resolve 5e-10),
# labels and status identical; the config key and the flag must give the same cold sweep, bit
# for bit.
set -euo pipefail
tool=$1 cfg=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
args=(--mesh-elements 96 --rpm-min 0 --rpm-max 120 --rpm-step 2 --modes 10 --quiet)
"$tool" "$cfg" --out "$work/warm" "${args[@]}"
"$tool" "$cfg" --out "$work/cold" "${args[@]}" --no-continuation
sed -e 's/^  rpm_step: 1$/  rpm_step: 1\n  continuation: false/' "$cfg" >"$work/cold.yaml"
grep -q '^  continuation: false$' "$work/cold.yaml" || { echo "could not set modal.continuation"; exit 1; }
"$tool" "$work/cold.yaml" --out "$work/cold-key" "${args[@]}"
cmp "$work/cold/campbell.csv" "$work/cold-key/campbell.csv" ||
  { echo "modal.continuation: false and --no-continuation differ"; exit 1; }
python3 - "$work/warm/campbell.csv" "$work/cold/campbell.csv" <<'PY'
import csv, json, os, sys
# the default is the continuation, and it answered (61 speeds, 2 mirror classes, one cold start:
# 120 possible, 104 measured; 80 % leaves room for a few more fallbacks); the flag turns it off
ws = json.load(open(os.path.join(os.path.dirname(sys.argv[1]), "summary.json")))["settings"]
cs = json.load(open(os.path.join(os.path.dirname(sys.argv[2]), "summary.json")))["settings"]
assert ws["continuation"] is True and ws["continued_solves"] >= 96, ws
assert cs["continuation"] is False and cs["continued_solves"] == 0, cs
warm = list(csv.DictReader(open(sys.argv[1])))
cold = list(csv.DictReader(open(sys.argv[2])))
assert len(warm) == len(cold) == 61 * 10, (len(warm), len(cold))
df = dz = 0.0
for a, b in zip(warm, cold):
    assert (a["rpm"], a["mode"], a["label"], a["status"]) == (b["rpm"], b["mode"], b["label"], b["status"]), (a, b)
    df = max(df, abs(float(a["freq_rad_s"]) - float(b["freq_rad_s"])) / float(b["freq_rad_s"]))
    dz = max(dz, abs(float(a["damping_ratio"]) - float(b["damping_ratio"])))
assert df <= 1e-8, f"frequencies differ by {df:.2e} relative"
assert dz <= 1e-8, f"damping ratios differ by {dz:.2e}"
print(f"ok: continuation vs cold: frequencies {df:.1e} relative, damping {dz:.1e}")
PY
