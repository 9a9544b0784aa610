#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# One pair of a cit_batch list per task of a Slurm job array; the summary table afterwards.
#
#   n=$(cit_batch --rows PAIRS.csv)
#   job=$(sbatch --parsable --array=1-$n tools/cit_batch/cit_batch.sbatch PAIRS.csv OUT)
#   sbatch --dependency=afterany:$job --wrap "cit_batch --summarize PAIRS.csv OUT"
#
# OUT must be on a file system that every node sees. A task that reaches its time limit is
# stopped by SIGTERM: cit_map writes its outputs with the status "cancelled" and cit_batch
# leaves the pair unfinished (no batch.json), so that submitting the array again runs only the
# unfinished pairs. CIT_BATCH names the cit_batch program (default: cit_batch on PATH).
#SBATCH --job-name=cit_batch
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=02:00:00
#SBATCH --output=cit_batch_%A_%a.log
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit with sbatch --array=1-N}"
exec "${CIT_BATCH:-cit_batch}" --row "$SLURM_ARRAY_TASK_ID" --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
