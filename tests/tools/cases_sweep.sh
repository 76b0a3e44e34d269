#!/usr/bin/env bash
# vawt-cases against the single-process sweep: gather(run(make(...))) gives the power curve of
# `vawt-transient --rigid --tsr-sweep` of the same points number for number (the same 10-digit
# CSV text: each point is an independent run of the same code on the same config), run locally
# (--jobs 2), with GNU parallel over run-one (when installed), and resumed after a kill half-way
# (only the missing cases run). A case whose config is gone fails with the tool's message, listed
# by gather and in cases.csv. Usage: cases_sweep.sh VAWT_CASES VAWT_TRANSIENT CONFIG OUT
set -euo pipefail
cases=$1 transient=$2 cfg=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
tsrs=3,4.5,6
small=(--sweep transient.revs=2 --sweep transient.steps_per_rev=12 --sweep aero.elements=6)

"$transient" "$cfg" --rigid --tsr-sweep "$tsrs" --revs 2 --steps-per-rev 12 --elements 6 \
  --out "$out/inprocess" --quiet
[ "$(wc -l <"$out/inprocess/power_curve.csv")" -eq 4 ] || { echo "in-process sweep: 3 points"; exit 1; }

# local run, two at a time
"$cases" make "$cfg" --out "$out/local" --tool transient-rigid --sweep wind.tsr=$tsrs "${small[@]}"
head -1 "$out/local/cases.csv" | grep -qx \
  'case_id,wind.tsr,transient.revs,transient.steps_per_rev,aero.elements,status,message' ||
  { echo "cases.csv header: $(head -1 "$out/local/cases.csv")"; exit 1; }
[ "$(grep -c ',pending,' "$out/local/cases.csv")" -eq 3 ] || { echo "3 pending cases"; exit 1; }
"$cases" run "$out/local" --jobs 2
"$cases" gather "$out/local"
diff "$out/inprocess/power_curve.csv" "$out/local/power_curve.csv" ||
  { echo "local run differs from the in-process sweep"; exit 1; }
[ "$(grep -c ',done,' "$out/local/cases.csv")" -eq 3 ] || { echo "3 done cases"; exit 1; }
head -1 "$out/local/results.csv" | grep -q '^case_id,wind.tsr,transient.revs,transient.steps_per_rev,aero.elements,status,.*cp' ||
  { echo "results.csv header: $(head -1 "$out/local/results.csv")"; exit 1; }
echo "ok: local run equals the in-process sweep"

# GNU parallel over run-one
if command -v parallel >/dev/null; then
  "$cases" make "$cfg" --out "$out/parallel" --tool transient-rigid --sweep wind.tsr=$tsrs \
    "${small[@]}"
  "$cases" list "$out/parallel" | parallel -j2 "$cases" run-one "$out/parallel" {}
  "$cases" gather "$out/parallel"
  diff "$out/inprocess/power_curve.csv" "$out/parallel/power_curve.csv" ||
    { echo "GNU parallel run differs from the in-process sweep"; exit 1; }
  echo "ok: GNU parallel run equals the in-process sweep"
else
  echo "GNU parallel not installed (scripts/setup installs it): skipped"
fi

# resume: kill a one-at-a-time run once the first case is done, then run again. These cases are
# larger (about a second each on 2 cores, against 0.1 s for the ones above) so that the kill
# lands while the second case runs even on a quiet machine.
"$cases" make "$cfg" --out "$out/resume" --tool transient-rigid --sweep wind.tsr=$tsrs \
  --sweep transient.revs=8 --sweep transient.steps_per_rev=24 --sweep aero.elements=8
setsid "$cases" run "$out/resume" --jobs 1 >"$out/resume-first.log" 2>&1 &
pid=$!
for _ in $(seq 1 3000); do
  [ -f "$out/resume/case-001/status.json" ] && break
  sleep 0.02
done
kill -KILL -- -"$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
# done = a status saying so (the kill may land between the status and the log line)
first=$(cat "$out/resume"/case-*/status.json 2>/dev/null | grep -c '"status": "done"' || true)
[ "$first" -ge 1 ] && [ "$first" -lt 3 ] || { echo "kill came too late or too early ($first done)"; cat "$out/resume-first.log"; exit 1; }
"$cases" run "$out/resume" --jobs 1 | tee "$out/resume-second.log"
skipped=$(grep -c 'done already (skipped)' "$out/resume-second.log" || true)
ran=$(grep -c ': done$' "$out/resume-second.log" || true)
[ "$skipped" -eq "$first" ] && [ "$ran" -eq $((3 - first)) ] ||
  { echo "resume: $skipped skipped (expected $first), $ran run (expected $((3 - first)))"; exit 1; }
"$cases" gather "$out/resume"
"$transient" "$cfg" --rigid --tsr-sweep "$tsrs" --revs 8 --steps-per-rev 24 --elements 8 \
  --out "$out/inprocess-resume" --quiet
diff "$out/inprocess-resume/power_curve.csv" "$out/resume/power_curve.csv" ||
  { echo "resumed run differs from the in-process sweep"; exit 1; }
echo "ok: resumed after a kill with $first of 3 done: ran only the $ran missing cases"

# a failing case: its message in cases.csv and from gather, exit status 1
rm "$out/local/case-002/status.json" "$out/local/case-002/config.yaml"
set +e
"$cases" run "$out/local" >"$out/fail.log" 2>&1
rc=$?
"$cases" gather "$out/local" >"$out/gather-fail.log" 2>&1
rc2=$?
set -e
[ "$rc" -eq 1 ] && [ "$rc2" -eq 1 ] || { echo "failed case: exit statuses $rc, $rc2"; exit 1; }
grep -q 'case-002,.*,failed,.*config.yaml' "$out/local/cases.csv" ||
  { echo "cases.csv lacks the failure:"; cat "$out/local/cases.csv"; exit 1; }
grep -q 'case-002: failed' "$out/gather-fail.log" || { echo "gather lacks the failure"; exit 1; }
grep -q 'done already' "$out/fail.log" || { echo "done cases rerun"; exit 1; }
echo "ok: a failed case is listed with its message"

# bad input: exit 2 naming the key, the case and the value; nothing written
for bad in "wind.tsrr=3,4:wind.tsrr" "wind.tsr=3,-4:wind.tsr" "wind.tsr:--sweep"; do
  sweep=${bad%%:*} key=${bad##*:}
  set +e
  msg=$("$cases" make "$cfg" --out "$out/bad" --tool transient-rigid --sweep "$sweep" 2>&1)
  rc=$?
  set -e
  [ "$rc" -eq 2 ] && grep -qF -- "$key" <<<"$msg" && [ ! -e "$out/bad" ] ||
    { echo "bad sweep $sweep: rc $rc, '$msg'"; exit 1; }
done
echo "ok: bad sweeps exit 2 naming the key ($msg)"
