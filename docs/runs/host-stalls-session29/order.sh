#!/usr/bin/env bash
root=/work/main; . $root/bench/lib.sh; dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
run() { OMP_NUM_THREADS=$1 "$bin" "$cfg" --set threads="$1" --set particles.data_file="$data" --steps $2 --warmup 200 | sed -n 's/^particle_steps_per_s=//p'; }
for r in $(seq $1); do
  for steps in 1500 2000; do
    t=$(core_round_trip); a1=$(run 1 $steps); a2=$(run 2 $steps)
    t2=$(core_round_trip); b2=$(run 2 $steps); b1=$(run 1 $steps)
    echo "$steps $t $t2 onefirst $a1 $a2 $(ratio $a2 $a1) twofirst $b1 $b2 $(ratio $b2 $b1)"
  done
done
