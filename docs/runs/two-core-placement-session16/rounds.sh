#!/bin/bash
# Labelled interleaved rounds: probe, 1 thread, 2 threads, probe.
cd "$(dirname "$0")/../../.."; b=build/release/bin/bench_dem_throughput; pr=build/release/bin/bench_core_to_core
f(){ OMP_NUM_THREADS=$1 $b bench/configs/dense10k_dry.yaml --set threads=$1 --set particles.data_file=$PWD/bench/data/dense10k.data --steps 1500 --warmup 200 2>&1 | sed -n 's/^particle_steps_per_s=//p'; }
end=$(( $(date +%s) + ${1:-600} ))
while [ $(date +%s) -lt $end ]; do
 p1=$($pr 20000 3 | sed -n 's/^core_to_core_round_trip_ns=//p'); o=$(f 1); t=$(f 2); p2=$($pr 20000 3 | sed -n 's/^core_to_core_round_trip_ns=//p')
 echo "$(date +%T) $p1 $p2 $o $t $(awk -v a=$o -v b=$t 'BEGIN{printf "%.3f", b/a}')"
done
