#!/usr/bin/env bash
# vawt-optimize --verify-top K: the K best distinct feasible designs of the search (objective
# order, checked here from history.csv) as a case list in DIR/verify-top, each verified by the
# aeroelastic transient; the best one's case gives --verify's numbers (verify.csv) to the 10
# digits written: the same config and code. A short search (40 evaluations) and short verify runs
# (2 revolutions of 12 steps, 6 aerodynamic elements): plumbing, not design.
# Usage: verify_top.sh VAWT_OPTIMIZE CONFIG OUT
set -euo pipefail
opt=$1 cfg=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
export VAWT_DATA_DIR
VAWT_DATA_DIR=$(dirname "$cfg")
sed -e 's/^  elements: 23/  elements: 6/' -e 's/max_evals: 500/max_evals: 40/' \
  -e 's/^    wind_speeds_mps: \[9, 13\]/    wind_speeds_mps: [9]\n    revs: 2\n    steps_per_rev: 12/' \
  "$cfg" >"$out/opt.yaml"
grep -q '^    steps_per_rev: 12' "$out/opt.yaml" || { echo "config edit failed"; exit 1; }
"$opt" "$out/opt.yaml" --out "$out/search" --verify --verify-top 3 --quiet
python3 - "$out/search" <<'PY'
import csv, sys
d = sys.argv[1]
hist = list(csv.DictReader(open(d + "/history.csv")))
feas = sorted((float(h["objective"]), int(h["evaluation"])) for h in hist if h["feasible"] == "1")
cases = list(csv.DictReader(open(d + "/verify-top/cases.csv")))
res = list(csv.DictReader(open(d + "/verify-top/results.csv")))
designs = [int(c["design"]) for c in cases]
assert all(c["status"] == "done" for c in cases), cases
assert len(designs) == 3 and len(set(designs)) == 3, designs
# best first, in objective order, each no better than the one before
obj = {e: o for o, e in feas}
assert designs[0] == feas[0][1], (designs, feas[:3])
assert obj[designs[0]] <= obj[designs[1]] <= obj[designs[2]], [obj[x] for x in designs]
ver = list(csv.DictReader(open(d + "/verify.csv")))[0]
best = res[0]
for k in ("cp", "equator_u_mean_m", "root_axial_force_mean_n"):
    assert best[k] == ver[k], (k, best[k], ver[k])
print("ok: verify-top designs", designs, "objectives", [obj[x] for x in designs],
      "; the best one's case equals --verify: cp", best["cp"])
PY
# a second run into the same folder would mix two searches: refused before searching
set +e
msg=$("$opt" "$out/opt.yaml" --out "$out/search" --verify-top 2 --quiet 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q -- '--verify-top' <<<"$msg" || { echo "rc $rc: $msg"; exit 1; }
echo "ok: an existing verify-top list is refused: $msg"
