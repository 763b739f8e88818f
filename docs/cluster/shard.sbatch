#!/usr/bin/env bash
# One shard of an anfis-osl sweep per task of a Slurm job array (docs/cluster.md):
#
#   sbatch --array=1-N docs/cluster/shard.sbatch OUTDIR eval     EVAL-ARGS...
#   sbatch --array=1-N docs/cluster/shard.sbatch OUTDIR generate GENERATE-ARGS...
#
# Array task K runs `anfis-osl COMMAND ARGS... --shard K/N` on --cpus-per-task threads and
# writes the shard file OUTDIR/shard-K.csv (its summary goes to OUTDIR/shard-K.txt). N is the
# array's last index, so the array must be 1-N, every task from 1 to N. Every task gets the
# same ARGS. ANFIS_OSL names the binary (default: anfis-osl on PATH). Join the shards with
# merge.sbatch, chained with --dependency=afterok (docs/cluster/submit.sh does both).
#SBATCH --job-name=anfis-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=anfis-shard-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 OUTDIR eval|generate ARGS..." >&2
  exit 2
fi
out=$1
cmd=$2
shift 2
k=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_MAX:?}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_COUNT:-$n}" != "$n" ]; then
  echo "the array must be --array=1-N (every task from 1 to N); got ${SLURM_ARRAY_TASK_MIN}-$n" \
    "with ${SLURM_ARRAY_TASK_COUNT} tasks" >&2
  exit 2
fi
case $cmd in
  eval) file_flag=--csv ;;
  generate) file_flag=--out ;;
  *)
    echo "COMMAND must be eval or generate, got \`$cmd\`" >&2
    exit 2
    ;;
esac
mkdir -p "$out"
"${ANFIS_OSL:-anfis-osl}" "$cmd" "$@" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  "$file_flag" "$out/shard-$k.csv" > "$out/shard-$k.txt"
