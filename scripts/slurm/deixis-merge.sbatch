#!/usr/bin/env bash
# Merges the N shard databases of an experiment into RESULTS/NAME.db and writes
# its report (RESULTS/NAME-report/). Submitted by scripts/slurm/submit with
# --dependency=afterok on the array job, so it runs only when every shard
# finished; a missing shard database is an error.
#   sbatch scripts/slurm/deixis-merge.sbatch EXPERIMENT.yaml N
#SBATCH --job-name=deixis-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch $0 EXPERIMENT.yaml N" >&2
  exit 2
fi
exp="$1"
shards="$2"
name="$(basename "$exp" .yaml)"
bin="${DEIXIS_BIN:-build/bin/deixis}"
results="${DEIXIS_RESULTS:-results}"
inputs=()
for ((k = 0; k < shards; k++)); do
  f="$results/$name.shard-$k.db"
  if [ ! -f "$f" ]; then
    echo "deixis-merge: $f is missing (did array task $k run?)" >&2
    exit 1
  fi
  inputs+=("$f")
done
"$bin" merge "$results/$name.db" "${inputs[@]}"
"$bin" report "$results/$name.db" --out "$results/$name-report"
echo "deixis-merge: $results/$name.db, report in $results/$name-report/"
