#!/usr/bin/env bash
# The same shards on one big machine with GNU parallel instead of Slurm (docs/cluster.md):
#
#   docs/cluster/parallel.sh N JOBS OUTDIR RESULT.csv eval     EVAL-ARGS...
#   docs/cluster/parallel.sh N JOBS OUTDIR RESULT.csv generate GENERATE-ARGS...
#
# Runs the N shards JOBS at a time, one thread each, then merges them. A failed shard stops
# the run; rerun the script and only shards without a file are run again.
set -euo pipefail

if [ $# -lt 5 ]; then
  echo "usage: $0 N JOBS OUTDIR RESULT.csv eval|generate ARGS..." >&2
  exit 2
fi
n=$1
jobs=$2
out=$3
result=$4
cmd=$5
shift 5
bin=${ANFIS_OSL:-anfis-osl}
case $cmd in
  eval) file_flag=--csv ;;
  generate) file_flag=--out ;;
  *)
    echo "COMMAND must be eval or generate, got \`$cmd\`" >&2
    exit 2
    ;;
esac
mkdir -p "$out"
# -q passes every argument as it is (no shell re-splitting); shards already written are skipped.
for k in $(seq 1 "$n"); do [ -e "$out/shard-$k.csv" ] || echo "$k"; done |
  parallel -q -j "$jobs" --halt now,fail=1 \
    "$bin" "$cmd" "$@" --shard "{}/$n" --threads 1 "$file_flag" "$out/shard-{}.csv" \
    > "$out/shards.txt"
"$bin" merge "$out"/shard-*.csv --out "$result"
