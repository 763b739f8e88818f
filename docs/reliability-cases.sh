#!/usr/bin/env bash
# Issue 25's cases (docs/reliability.md), from a fresh folder outside the repository: each
# prints its exit status, wall seconds, peak memory (KB) and the first line it said.
# Usage: bash docs/reliability-cases.sh target/release/anfis-osl "$PWD"
BIN=$(realpath "$1"); REPO=$(realpath "$2")
W=$(mktemp -d); cd "$W" || exit 1
cp -r "$REPO/presets" "$REPO/models" .
python3 - <<'PY'
import random
random.seed(1)
with open("d.csv","w") as f:
    for i in range(20):
        f.write(",".join(f"{random.random():.4f}" for _ in range(7))+"\n")
PY
case_() { # name, command...
  local name=$1; shift
  local out
  out=$( { /usr/bin/time -f "TIME %e %M" timeout 120 "$@" >/dev/null; } 2>&1 )
  local rc=$?
  local t=$(grep '^TIME' <<<"$out" | tail -1)
  local msg=$(grep -v '^TIME' <<<"$out" | grep -v '^Command exited' | head -1 | cut -c1-150)
  printf '%-28s rc=%-3s %-18s %s\n' "$name" "$rc" "${t#TIME }" "$msg"
}
mkfifo fifo.ron
case_ "train --out /dev/null"   "$BIN" train --data d.csv --out /dev/null --epochs 1
[ -c /dev/null ] && echo "  /dev/null is still a character device"
case_ "train --out FIFO"        "$BIN" train --data d.csv --out fifo.ron --epochs 1
printf '(presets: ["presets/paper-test2.ron"], set: [("noise.zeta", [1, 3])])\n' > sweep.ron
cp presets/paper-test2.ron keep.ron
case_ "eval --csv over a swept preset" "$BIN" eval --sweep sweep.ron --navigator moth --seeds 1 --csv presets/paper-test2.ron
case_ "generate --out swept preset" "$BIN" generate --sweep sweep.ron --instructor moth --episodes 1 --out presets/paper-test2.ron
cmp -s keep.ron presets/paper-test2.ron && echo "  the swept preset is unchanged"
echo old > old.log; ln -s victim link.log
case_ "train --log symlink"     "$BIN" train --data d.csv --out m1.ron --log link.log --epochs 2
[ ! -e victim ] && [ ! -L link.log ] && echo "  the planted link is replaced by the log, not followed"
case_ "train refused keeps log" "$BIN" train --data d.csv --out m2.ron --log old.log --mfs 0
[ "$(cat old.log)" = old ] && echo "  the old log is kept"
case_ "--preset /dev/zero"      "$BIN" run --preset /dev/zero
case_ "merge /dev/zero"         "$BIN" merge /dev/zero --out m.csv
case_ "predict --model FIFO"    "$BIN" predict --model fifo.ron --data d.csv
case_ "run --preset FIFO"       "$BIN" run --preset fifo.ron
sed 's/cell_m: [0-9.]*/cell_m: 0.1/' presets/default.ron > fine.ron
grep -q "cell_m: 0.1" fine.ron || echo "  (no cell_m in default.ron: fine.ron unchanged)"
case_ "bayes cell_m 0.1"        "$BIN" run --preset fine.ron --navigator bayes
sed 's/time_limit_s: [0-9.]*/time_limit_s: 1e7/' presets/paper-test2.ron > long.ron
case_ "run --trace 1e8 steps"   "$BIN" run --preset long.ron --navigator moth --trace t.csv
case_ "--threads 100000"        "$BIN" eval --preset presets/paper-test2.ron --navigator moth --seeds 2 --threads 100000
case_ "train --epochs 1e9"      "$BIN" train --data d.csv --out m3.ron --epochs 1000000000
case_ "train 3 MFs x 6 inputs"  "$BIN" train --data d.csv --out m4.ron --mfs 3 --epochs 10
case_ "bench sim --seconds 1e300" "$BIN" bench sim --seconds 1e300
args=(); for i in $(seq 1 2000); do args+=(--source "$i,0"); done
mkdir -p many; pargs=(); for i in $(seq 1 2000); do cp presets/paper-test2.ron many/p$i.ron; pargs+=(--preset many/p$i.ron); done
case_ "2000 sources x 2000 presets" "$BIN" eval "${pargs[@]}" "${args[@]}" --navigator moth --seeds 1
python3 -c "print('(presets: [\"presets/paper-test2.ron\"], set: [(\"noise.zeta\", [' + ','.join(str(1+i*1e-6) for i in range(100001)) + '])])')" > big.ron
case_ "sweep axis 100001 values" "$BIN" eval --sweep big.ron --navigator moth --seeds 1
case_ "plume-stats 155 pts 1200 s" "$BIN" plume-stats --preset presets/paper-test2.ron --x 40 --from 0 --to 1200 --dy 0.5
mkdir -p a b; cp presets/paper-test2.ron a/x.ron; cp presets/paper-test3.ron b/x.ron
"$BIN" eval --preset a/x.ron --preset b/x.ron --navigator moth --seeds 2 2>&1 | head -4 | sed 's/^/  /'
case_ "--navigator moth twice"  "$BIN" eval --preset presets/paper-test2.ron --navigator moth --navigator moth --seeds 2
printf '\xff\xfe(bad' > bad.ron
case_ "non-UTF-8 preset"        "$BIN" run --preset bad.ron
case_ "control chars in name"   "$BIN" run --preset $'a\x1b[31mred.ron'
"$BIN" run --preset presets/paper-test2.ron --navigator moth >&- 2>/dev/null; echo "closed stdout: rc=$?"
echo "folder: $W"
