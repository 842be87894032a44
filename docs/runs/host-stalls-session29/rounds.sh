#!/usr/bin/env bash
# Rounds of: the host's stalls (bench_host_stalls 0.5), the core-to-core round trip,
# dense10k dry at one thread, at two threads with --phases. One line per round:
#   HH:MM:SS TRIP_NS STALL_ALONE% STALL_EITHER% ONE TWO SPEED_UP IMB_FIRST IMB_PAIRS IMB_SUMS PAIRS_P50_T0,T1
#   bash docs/runs/host-stalls-session29/rounds.sh SECONDS
root=$(cd "$(dirname "$0")/../../.." && pwd)
. "$root/bench/lib.sh"
dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
end=$(($(date +%s) + ${1:-600}))
while [ "$(date +%s)" -lt "$end" ]; do
  read -r sa se <<< "$(host_stalls)"
  trip=$(core_round_trip)
  one=$(OMP_NUM_THREADS=1 "$bin" "$cfg" --set threads=1 --steps 2000 --warmup 200 | sed -n 's/^particle_steps_per_s=//p')
  out=$("$bin" "$cfg" --set threads=2 --steps 2000 --warmup 200 --phases)
  two=$(sed -n 's/^particle_steps_per_s=//p' <<< "$out")
  imb=$(sed -n 's/^phase_imbalance first_half_us=\([0-9.]*\) pairs_us=\([0-9.]*\) sums_kick_us=\([0-9.]*\) pairs_p50_us=\([0-9.,]*\).*/\1 \2 \3 \4/p' <<< "$out")
  echo "$(date +%T) $trip $sa $se $one $two $(ratio "$two" "$one") $imb"
done
