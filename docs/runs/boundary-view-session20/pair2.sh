#!/bin/bash
# two independent one-thread runs at once (pinned to cpu 0 and 1) against one alone: the
# speed-up bound of a parallelisation with no exchange at all, by placement
end=$(($(date +%s)+$1)); D=/work/main/bench/data/dense10k.data; cfg=/work/main/bench/configs/dense10k_dry.yaml; B=/work/main/build/release/bin/bench_dem_throughput
run1() { OMP_NUM_THREADS=1 taskset -c $1 $B $cfg --set threads=1 --set particles.data_file=$D --steps ${STEPS:-1500} --warmup 200 2>&1 | sed -n 's/^particle_steps_per_s=//p'; }
while [ $(date +%s) -lt $end ]; do
  rt=$(/work/main/build/release/bin/bench_core_to_core 20000 3 | tail -1 | sed 's/.*=//')
  one=$(run1 0)
  run1 0 > /tmp/p0.txt & run1 1 > /tmp/p1.txt; wait
  a=$(cat /tmp/p0.txt); b=$(cat /tmp/p1.txt)
  two=$(OMP_NUM_THREADS=2 $B $cfg --set threads=2 --set particles.data_file=$D --steps ${STEPS:-1500} --warmup 200 2>&1 | sed -n 's/^particle_steps_per_s=//p')
  rt2=$(/work/main/build/release/bin/bench_core_to_core 20000 3 | tail -1 | sed 's/.*=//')
  echo "$(date +%T) $rt $rt2 $one $a $b $two" | awk '{printf "%s rt=%s/%s one=%.4g indep=%.4g+%.4g bound=%.3f two_threads=%.3f\n", $1,$2,$3,$4,$5,$6,($5+$6)/$4,$7/$4}'
done
