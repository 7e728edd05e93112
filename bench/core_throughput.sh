#!/usr/bin/env bash
# Core throughput benchmark: the default dam break under one plugin, REPEATS times at each thread
# count; prints the median of particle-steps/s (summary.json) and the 2-thread/1-thread ratio.
# Timings are measured here, never asserted by tests: the machine is shared and noisy.
#   bench/core_throughput.sh [BOUNDARY=dynamic] [REPEATS=3] [END=0.5] [extra --set ...]
set -euo pipefail
cd "$(dirname "$0")/.."
boundary=${1:-dynamic}; repeats=${2:-3}; end=${3:-0.5}; shift $(( $# < 3 ? $# : 3 ))
bin=build/bin/wallbench
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
declare -A med
for threads in 1 2; do
  for r in $(seq "$repeats"); do
    "$bin" run experiments/dam_break.json --boundary "$boundary" --out "$out/t$threads-$r" --threads "$threads" \
      --quiet --no-vtk --set time.end="$end" "$@" 2>/dev/null
    /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['particle_steps_per_second'], s['fluid_particles'], s['steps'], s['wall_seconds'])" \
      "$out/t$threads-$r/summary.json" >> "$out/t$threads.txt"
  done
  med[$threads]=$(cut -d' ' -f1 "$out/t$threads.txt" | median)
  read -r _ n steps _ < "$out/t$threads.txt"
  wall=$(cut -d' ' -f4 "$out/t$threads.txt" | median)
  printf "threads %d: %s fluid particles, %s steps to t = %s s, median wall %.2f s, median %.3g particle-steps/s (%d runs)\n" \
    "$threads" "$n" "$steps" "$end" "$wall" "${med[$threads]}" "$repeats"
done
/usr/bin/python3 -c "import sys; print('speed-up 2 threads / 1 thread: %.2f' % (float(sys.argv[2]) / float(sys.argv[1])))" "${med[1]}" "${med[2]}"
uptime
