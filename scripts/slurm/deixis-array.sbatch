#!/usr/bin/env bash
# One shard of a deixis experiment: array task K of N runs
#   deixis run EXPERIMENT --shard K/N --db RESULTS/NAME.shard-K.db
# Submit through scripts/slurm/submit (it sets the variables below and the
# merge job); by hand: sbatch --array=0-3 scripts/slurm/deixis-array.sbatch experiments/smoke.yaml
# Array task ids must be 0..N-1. A resubmitted part of an array
# (sbatch --array=2 ...) needs DEIXIS_SHARD_COUNT=N: SLURM then counts 1 task.
#
# Environment: DEIXIS_BIN (default build/bin/deixis), DEIXIS_RESULTS (default
# results), DEIXIS_SHARD_COUNT (default SLURM_ARRAY_TASK_COUNT). Extra
# arguments after the experiment go to deixis run (e.g. --param KEY=VALUE).
# scancel sends SIGTERM: deixis saves the tasks in flight and exits 143; a
# resubmitted task resumes from its shard database.
#SBATCH --job-name=deixis-run
#SBATCH --cpus-per-task=2
#SBATCH --signal=B:TERM@60
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 EXPERIMENT.yaml [deixis run options]" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not an array job: submit with sbatch --array=0-(N-1)}"
exp="$1"
shift
name="$(basename "$exp" .yaml)"
bin="${DEIXIS_BIN:-build/bin/deixis}"
results="${DEIXIS_RESULTS:-results}"
shards="${DEIXIS_SHARD_COUNT:-${SLURM_ARRAY_TASK_COUNT:?}}"
k="$SLURM_ARRAY_TASK_ID"
mkdir -p "$results"
echo "deixis-array: $(hostname): shard $k/$shards of $exp -> $results/$name.shard-$k.db"
exec "$bin" run "$exp" --shard "$k/$shards" --db "$results/$name.shard-$k.db" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --progress log "$@"
