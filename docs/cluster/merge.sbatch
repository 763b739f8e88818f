#!/usr/bin/env bash
# Joins the shard files shard.sbatch wrote into what one unsharded run writes (docs/cluster.md).
# Chain it to the array so that it starts once every shard has succeeded:
#
#   jid=$(sbatch --parsable --array=1-N docs/cluster/shard.sbatch OUTDIR eval ARGS...)
#   sbatch --dependency=afterok:${jid%%;*} docs/cluster/merge.sbatch OUTDIR RESULT.csv [--json]
#
# Writes RESULT.csv (eval's episode rows, or generate's data) and the summary (eval's table, or
# with --json its JSON; generate's row counts) to OUTDIR/summary.txt and to the job's log.
# `anfis-osl merge` refuses a missing, repeated or foreign shard, so give each sweep its own
# OUTDIR.
#SBATCH --job-name=anfis-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=anfis-merge-%j.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --dependency=afterok:JOBID $0 OUTDIR RESULT.csv [--json]" >&2
  exit 2
fi
out=$1
result=$2
shift 2
"${ANFIS_OSL:-anfis-osl}" merge "$out"/shard-*.csv --out "$result" "$@" > "$out/summary.txt"
cat "$out/summary.txt"
