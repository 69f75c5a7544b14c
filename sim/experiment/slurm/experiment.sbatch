#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The experiment as a Slurm array job: array task K of N runs `fwsim experiment --shard K/N` into
# $FWSIM_OUT/shard-K (a directory every node can write); `fwsim merge` then combines the shards into
# the same summary and report as a local run. Options after the script go to `fwsim experiment`
# and must be the same for every task (they are: sbatch passes them to each).
#
#   export FWSIM=$PWD/build/host/sim/fwsim FWSIM_OUT=/shared/fwsim-run
#   sbatch --wait --array=0-7 sim/experiment/slurm/experiment.sbatch --seeds 40
#   $FWSIM merge --output $FWSIM_OUT/merged $FWSIM_OUT/shard-*
# or chain the merge: sbatch --dependency=afterok:<jobid> --wrap "$FWSIM merge --output ... $FWSIM_OUT/shard-*"
#
#SBATCH --job-name=fwsim-experiment
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --output=fwsim-experiment-%A_%a.out
set -euo pipefail
fwsim=${FWSIM:-fwsim}
out=${FWSIM_OUT:?set FWSIM_OUT to a directory every node can write}
: "${SLURM_ARRAY_TASK_ID:?submit this script as an array job: sbatch --array=0-(N-1)}"
n=${SLURM_ARRAY_TASK_COUNT:?}
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
echo "fwsim experiment shard $k/$n on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} cpus"
exec "$fwsim" experiment --shard "$k/$n" --output "$out/shard-$k" --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-progress "$@"
