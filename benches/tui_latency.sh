#!/bin/bash
# Key-to-screen latency (tmux 200x60) and idle CPU of a dashboard binary, run from anywhere:
#   bash benches/tui_latency.sh BINARY LABEL
# 20 presses of ? (help on, then off), each timed until the screen changes; then CPU over 10 s
# paused and running x5 (utime+stime ticks of the pane's process, CLK_TCK 100).
BIN=$1; L=$2; S=lat$$
REPO=$(cd "$(dirname "$0")/.." && pwd); cd /tmp
tmux kill-session -t $S 2>/dev/null
tmux new-session -d -s $S -x 200 -y 60 "$BIN --preset $REPO/presets/default.ron --model $REPO/models/fu-anfis.ron --paused"; sleep 3
ms=()
for i in $(seq 1 20); do
  t0=$(date +%s%N); tmux send-keys -t $S '?'
  until tmux capture-pane -p -t $S | grep -q "help: keys"; do :; done
  ms+=($(( ($(date +%s%N) - t0) / 1000000 )))
  t0=$(date +%s%N); tmux send-keys -t $S '?'
  while tmux capture-pane -p -t $S | grep -q "help: keys"; do :; done
  ms+=($(( ($(date +%s%N) - t0) / 1000000 )))
done
printf '%s\n' "${ms[@]}" | awk -v l="$L" '{s+=$1; if($1>m)m=$1} END {printf "%s paused: key to screen mean %.1f ms, max %d ms over %d changes\n", l, s/NR, m, NR}'
pid=$(tmux display-message -p -t $S '#{pane_pid}')
cpu() { awk '{print $14+$15}' /proc/$pid/stat; }
a=$(cpu); sleep 10; b=$(cpu); echo "$L paused idle: $((b-a)) ticks in 10 s"
tmux send-keys -t $S ' '; sleep 1
a=$(cpu); sleep 10; b=$(cpu); echo "$L running x5: $((b-a)) ticks in 10 s"
tmux kill-session -t $S
