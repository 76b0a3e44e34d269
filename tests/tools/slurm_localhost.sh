#!/usr/bin/env bash
# A real single-node Slurm on localhost runs a case list as a job array: gather equals the
# in-process `vawt-transient --rigid --tsr-sweep` number for number. Starts its own munged,
# slurmctld and slurmd (Debian's munge and slurm-wlm; scripts/setup --slurm installs them) with a
# private config, socket and spool under OUT, on ports 6917/6918, and stops them on exit.
# Needs root (munged and slurmd as root). Prints "skipped" and exits 0 without the daemons.
# Usage: slurm_localhost.sh VAWT_CASES VAWT_TRANSIENT CONFIG OUT
set -euo pipefail
cases=$1 transient=$2 cfg=$3 out=$4
for exe in munged slurmctld slurmd sbatch; do
  command -v "$exe" >/dev/null || { echo "skipped: $exe not installed (scripts/setup --slurm)"; exit 0; }
done
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root to start munged and slurmd"; exit 0; }
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
etc=$out/etc
mkdir -p "$etc/state" "$etc/spool" "$etc/munge"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT

# munge with its own key and socket (no system service touched)
dd if=/dev/urandom of="$etc/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$etc/munge/munge.key"
chmod 0700 "$etc/munge"
munged --foreground --force --key-file="$etc/munge/munge.key" --socket="$etc/munge/socket" \
  --pid-file="$etc/munge/pid" --log-file="$etc/munge/log" --seed-file="$etc/munge/seed" \
  2>"$etc/munge/stderr" &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$etc/munge/socket" ] && break; sleep 0.1; done

host=$(hostname -s)
cat >"$etc/slurm.conf" <<EOF
ClusterName=vawt-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=6917
SlurmdPort=6918
AuthType=auth/munge
AuthInfo=socket=$etc/munge/socket
CredType=cred/munge
StateSaveLocation=$etc/state
SlurmdSpoolDir=$etc/spool
SlurmctldPidFile=$etc/slurmctld.pid
SlurmdPidFile=$etc/slurmd.pid
SlurmctldLogFile=$etc/slurmctld.log
SlurmdLogFile=$etc/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$etc/slurm.conf
slurmctld -D -i >"$etc/slurmctld.out" 2>&1 &
pids+=($!)
sleep 1
slurmd -D >"$etc/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do
  sinfo -h -o '%T' 2>/dev/null | grep -qE '^idle' && break
  sleep 0.2
done
sinfo -h -o '%T' | grep -qE '^idle' ||
  { echo "slurm did not come up:"; tail -5 "$etc/slurmctld.log" "$etc/slurmd.log"; exit 1; }
echo "slurm up: $(sinfo -h -o '%P %D %c %T')"

tsrs=3,4,5,6
"$transient" "$cfg" --rigid --tsr-sweep "$tsrs" --revs 2 --steps-per-rev 12 --elements 6 \
  --out "$out/inprocess" --quiet
"$cases" make "$cfg" --out "$out/cases" --tool transient-rigid --sweep wind.tsr=$tsrs \
  --sweep transient.revs=2 --sweep transient.steps_per_rev=12 --sweep aero.elements=6
script=$("$cases" slurm "$out/cases" --cpus-per-task 1)
grep -q '^#SBATCH --array=1-4$' "$script" || { echo "array line:"; cat "$script"; exit 1; }
sbatch --wait --quiet "$script"
"$cases" gather "$out/cases"
diff "$out/inprocess/power_curve.csv" "$out/cases/power_curve.csv" ||
  { echo "Slurm job array differs from the in-process sweep"; exit 1; }
ls "$out/cases"/slurm-*_*.out >/dev/null
echo "ok: a Slurm job array of 4 tasks equals the in-process sweep:"
cat "$out/cases/power_curve.csv"
