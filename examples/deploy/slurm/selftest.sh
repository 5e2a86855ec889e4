#!/usr/bin/env bash
# Opt-in end-to-end test of the Slurm path of docs/dispersion.md on this machine: starts a
# single-node Slurm (munged, slurmctld, slurmd on 127.0.0.1), submits a small study with
# dispersion.sbatch (a 4-task array and the dependent merge), runs the same study unsharded
# with the same binary, and checks that samples.csv and summary.json are byte-identical.
#
#   sudo examples/deploy/slurm/selftest.sh [path/to/rollout]
#
# Needs root and Debian's slurm-wlm and munge packages (installed with apt-get if missing).
# Everything it starts is stopped on exit; its files live in a temporary folder.
set -euo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
rollout=$(readlink -f "${1:-$repo/target/release/rollout}")
[[ -x "$rollout" ]] || { echo "no rollout binary at $rollout (cargo build --release -p rollout-cli)" >&2; exit 2; }
[[ $(id -u) -eq 0 ]] || { echo "run as root (it starts munged, slurmctld and slurmd)" >&2; exit 2; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge
fi

work=$(mktemp -d -t rollout-slurm-selftest.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 1
}
trap cleanup EXIT

# --- munge (authentication between the Slurm daemons) ---
mkdir -p "$work/munge" && chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munge.seed"
pids+=("$(cat "$work/munge/munged.pid")")

# --- a single-node cluster on the loopback address ---
node=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/spool/ctld" "$work/spool/d" "$work/log"
cat > "$work/slurm.conf" <<CONF
ClusterName=rollout-selftest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=selftest Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -c -f "$SLURM_CONF"
sleep 2
pids+=("$(cat "$work/slurmctld.pid")")
slurmd -f "$SLURM_CONF"
sleep 2
pids+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 1
done
sinfo

# --- the study: 32 samples, two latencies, roll-outs cut at 8 s ---
cat > "$work/base.ron" <<'RON'
(stop: (time_cap_s: 8.0))
RON
cat > "$work/spec.ron" <<'RON'
(
    name: "slurm-selftest",
    base: File("base.ron"),
    samples: 32,
    seed: 17,
    draws: (
        crosswind_m_s: Weibull(scale: 8.5, shape: 2.0),
        runway_condition: [(dry, 0.5), (wet, 0.5)],
        failure_time_s: Uniform(low: 3.5, high: 6.0),
    ),
    sweep: (parameter: standby_latency_s, values: [0.0, 0.5]),
)
RON

cd "$work"
submitted=$(ROLLOUT="$rollout" SPEC="$work/spec.ron" SHARDS=4 STUDY_DIR="$work/study" \
  bash "$repo/examples/deploy/slurm/dispersion.sbatch")
echo "$submitted"
merge_job=$(echo "$submitted" | sed -n 's/.*merge job \([0-9]*\).*/\1/p')
for _ in $(seq 600); do
  state=$(scontrol show job "$merge_job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case "$state" in COMPLETED) break ;; FAILED|CANCELLED|TIMEOUT|NODE_FAIL) echo "merge job $state" >&2; cat "$work"/*.out >&2; exit 1 ;; esac
  sleep 1
done
[[ "$state" == COMPLETED ]] || { echo "merge job did not complete (state $state)" >&2; exit 1; }

"$rollout" campaign dispersion --spec "$work/spec.ron" --out "$work/unsharded" >/dev/null
for f in samples.csv summary.json; do
  cmp "$work/unsharded/$f" "$work/study/merged/$f"
  echo "identical: $f ($(wc -c < "$work/unsharded/$f") bytes)"
done
echo "slurm selftest passed: 4-task array + dependent merge == unsharded run ($work)"
