#!/bin/bash
# One shard of a batch per task of a Slurm job array (README "Running sweeps on a cluster").
# Submit from the repository's root, on a file system that every node sees:
#   sbatch --array=0-15 --cpus-per-task=4 --wait scripts/shard.sbatch 16 shards scenarios/
#   ./build/lc3sim merge shards/{0..15} -o results/sweep
# Task I runs `lc3sim run PATH... -j <its CPUs> --shard I/N -o OUT_DIR/I`; PATHs default to
# scenarios/. N is given, not read from the array, so that a failed shard can be run again
# alone (sbatch --array=7 ... 16 shards scenarios/). The program is ./build/lc3sim, or
# $LC3SIM (an installed one: sbatch --export=ALL,LC3SIM=/opt/lc3sim/bin/lc3sim ...).
#SBATCH --job-name=lc3sim-shard
set -euo pipefail
usage="usage: sbatch --array=0-<N-1> scripts/shard.sbatch N OUT_DIR [SCENARIO_PATH...]"
count=${1:?$usage}
out=${2:?$usage}
shift 2
exec "${LC3SIM:-./build/lc3sim}" run "$@" -j "${SLURM_CPUS_PER_TASK:-1}" --shard "${SLURM_ARRAY_TASK_ID:?$usage}/$count" \
  -o "$out/$SLURM_ARRAY_TASK_ID"
