#!/bin/bash
# The ANFIS epoch against its floating-point bound, 64, 243 and 729 rules x 2000, 16823 and
# 100000 rows: one `bench anfis --json` per cell into OUTDIR/RULESxROWS.json, then the figure
# (docs/benchmarks.md, "Many rules"; docs/figures.md):
#   bash benches/anfis_epochs.sh BINARY OUTDIR FIGURE.svg
# Epochs per cell: 3, one for 729 rules at 16823 and 100000 rows (several seconds each).
set -euo pipefail
BIN=$1; OUT=$2; FIG=$3
mkdir -p "$OUT"
args=()
for cell in "2 6" "3 5" "3 6"; do
  set -- $cell; mfs=$1; inputs=$2; rules=$((mfs ** inputs))
  for rows in 2000 16823 100000; do
    epochs=3
    if [ $rules -ge 729 ] && [ $rows -gt 2000 ]; then epochs=1; fi
    f="$OUT/${rules}x${rows}.json"
    "$BIN" bench anfis --inputs $inputs --mfs $mfs --rows $rows --epochs $epochs --json --allow-long > "$f"
    echo "$f: $(grep -E '"(seconds_per_epoch|bound_seconds|epoch_over_bound)"' "$f" | tr -d ' \n')"
    args+=(--json "$f")
  done
done
"$BIN" plot epochs "${args[@]}" --title "ANFIS hybrid epoch against its floating-point bound" --out "$FIG"
