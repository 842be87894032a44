#!/usr/bin/env bash
root=/work/main; . $root/bench/lib.sh; dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
run() { OMP_NUM_THREADS=$1 "$bin" "$cfg" --set threads="$1" --steps 2000 --warmup 200 | sed -n 's/^particle_steps_per_s=//p'; }
for r in $(seq $1); do
  bash "$root/bench/run-liggghts.sh" 2000 "$data" >/dev/null 2>&1; a=$(run 1)
  b=$(run 1)
  core_round_trip >/dev/null; c=$(run 1)
  echo "after_liggghts $a after_pendular $b after_roundtrip $c"
done
