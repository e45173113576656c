#!/bin/bash
# A Slurm job array over the shards of a study (rubstudy, issue 14).
#
#   sbatch --array=1-8 scripts/cluster/rubstudy.sbatch STUDY.toml [rubstudy options]
#   sbatch --dependency=afterany:JOBID --wrap "rubstudy collect STUDY.toml"
#
# Task K of an array of N runs the K-th of N shards of the study (every N-th
# case from the K-th) with --resume, so a task that is requeued or rerun after a
# node failure skips the cases it finished; every case writes its own folder
# under the study's output folder, which must be on a file system all nodes see.
# `rubstudy collect` merges the rows into study.csv when the array is done (exit
# 1 and the missing cases named if some task did not finish: resubmit the array,
# which reruns only those). RUBSTUDY names the executable (default: rubstudy on
# the PATH). Submit from the folder the study's relative paths start at, or give
# absolute paths.
#SBATCH --job-name=rubstudy
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
if [ $# -lt 1 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 STUDY.toml [rubstudy options]" >&2
  exit 2
fi
N=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
K=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
exec "${RUBSTUDY:-rubstudy}" "$@" --quiet --resume --shard "$K/$N"
