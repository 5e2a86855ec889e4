#!/usr/bin/env bash
# A dispersion study (campaign C8) as a Slurm job array: one shard per array task, then a merge
# job that starts when every shard has succeeded (docs/dispersion.md).
#
#   bash examples/deploy/slurm/dispersion.sbatch     # submits the array and the merge
#   sbatch examples/deploy/slurm/dispersion.sbatch   # the same, from a (cheap) batch job
#
# Settings (environment variables, with defaults):
#   ROLLOUT      the rollout binary                      (rollout on PATH)
#   SPEC         the spec file; empty = the embedded default study
#   SHARDS       number of shards N = array size         (64)
#   STUDY_DIR    where the shard folders and the merge go (./dispersion-study)
#   SAMPLES      --samples override; empty = the spec's
#   THREADS      worker threads per shard                 (the task's --cpus-per-task)
#
# This script is both the submitter and the array task: run with sbatch it submits itself as
# the array (ROLLOUT_ROLE=shard) and a dependent merge job (ROLLOUT_ROLE=merge). A task that is
# pre-empted or requeued reruns its shard into the same folder and resumes from its
# checkpoints, so `--requeue` is safe.
#SBATCH --job-name=rollout-dispersion
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=%x-%A_%a.out
set -euo pipefail

ROLLOUT=${ROLLOUT:-rollout}
SHARDS=${SHARDS:-64}
STUDY_DIR=${STUDY_DIR:-$PWD/dispersion-study}
SPEC=${SPEC:-}
SAMPLES=${SAMPLES:-}
role=${ROLLOUT_ROLE:-submit}

study_args=()
[[ -n "$SPEC" ]] && study_args+=(--spec "$SPEC")
[[ -n "$SAMPLES" ]] && study_args+=(--samples "$SAMPLES")

case "$role" in
  submit)
    mkdir -p "$STUDY_DIR"
    self=$(readlink -f "${BASH_SOURCE[0]}")
    # Under sbatch the script runs from a spool copy; the job record names the original.
    if [[ -n "${SLURM_JOB_ID:-}" ]]; then
      self=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/.*Command=\([^ ]*\).*/\1/p')
    fi
    export ROLLOUT SHARDS STUDY_DIR SPEC SAMPLES
    array=$(ROLLOUT_ROLE=shard sbatch --parsable --export=ALL --array=0-$((SHARDS - 1)) "$self")
    merge=$(ROLLOUT_ROLE=merge sbatch --parsable --export=ALL --dependency=afterok:"$array" \
      --job-name=rollout-dispersion-merge "$self")
    echo "submitted shard array $array and merge job $merge (study in $STUDY_DIR)"
    ;;
  shard)
    k=${SLURM_ARRAY_TASK_ID:?not an array task}
    "$ROLLOUT" campaign dispersion "${study_args[@]}" --shard "$k/$SHARDS" \
      --threads "${THREADS:-${SLURM_CPUS_PER_TASK:-1}}" --out "$STUDY_DIR/shard-$k"
    ;;
  merge)
    shards=()
    for ((k = 0; k < SHARDS; k++)); do shards+=("$STUDY_DIR/shard-$k"); done
    "$ROLLOUT" campaign merge "${shards[@]}" --out "$STUDY_DIR/merged"
    ;;
  *)
    echo "unknown ROLLOUT_ROLE=$role (submit, shard or merge)" >&2
    exit 2
    ;;
esac
