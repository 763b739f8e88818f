#!/usr/bin/env bash
# Submits a sharded sweep as a Slurm job array and its merge, chained (docs/cluster.md):
#
#   docs/cluster/submit.sh N OUTDIR RESULT.csv eval     EVAL-ARGS...
#   docs/cluster/submit.sh N OUTDIR RESULT.csv generate GENERATE-ARGS...
#
# Prints the two job ids. Slurm options for the array (partition, time, CPUs per task) go in
# SBATCH_* environment variables or in the scripts' #SBATCH lines.
set -euo pipefail

if [ $# -lt 4 ]; then
  echo "usage: $0 N OUTDIR RESULT.csv eval|generate ARGS..." >&2
  exit 2
fi
n=$1
out=$2
result=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
array=$(sbatch --parsable --array=1-"$n" --output="$out/slurm-%A_%a.out" \
  "$here/shard.sbatch" "$out" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --output="$out/slurm-merge-%j.out" \
  "$here/merge.sbatch" "$out" "$result")
merge=${merge%%;*}
echo "shards: job array $array (1-$n); merge: job $merge, after every shard succeeded"
