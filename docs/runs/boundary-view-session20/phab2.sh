#!/bin/bash
# phases A/B/C by placement: rounds of probe, then each variant's two-thread --phases run
# usage: phab2.sh SECONDS WANT(distant|close|any) label=BUILD[,ENV=V] ...
end=$(($(date +%s)+$1)); want=$2; shift 2
D=/work/main/bench/data/dense10k.data; cfg=/work/main/bench/configs/dense10k_${CFG:-dry}.yaml
while [ $(date +%s) -lt $end ]; do
  rt=$(/work/main/build/release/bin/bench_core_to_core 20000 3 | tail -1 | sed 's/.*=//')
  p=close; [ "${rt%.*}" -ge 150 ] && p=distant
  if [ "$want" != any ] && [ $p != $want ]; then sleep 2; continue; fi
  for v in "$@"; do
    label=${v%%=*}; rest=${v#*=}; b=${rest%%,*}; envs=""; [ "$rest" != "$b" ] && envs=${rest#*,}
    d=$D; case "$envs" in DATA=*) d=${envs#DATA=}; envs="";; esac
    env $envs OMP_NUM_THREADS=2 $b/bin/bench_dem_throughput $cfg --set threads=2 --set particles.data_file=$d --steps ${STEPS:-1500} --warmup 200 --phases 2>&1 |
      awk -v p=$p -v rt=$rt -v b=$label '/^phases/ {for(i=2;i<=NF;i++){split($i,kv,"="); v[kv[1]]=kv[2]}; s=s sprintf(" t%s: %s/%s/%s", v["thread"], v["first_half_us"], v["pairs_us"], v["sums_kick_us"])} /^particle_steps_per_s=/ {split($0,kv,"="); tp=kv[2]} END {printf "%s %s rt=%s tp=%s%s\n", b, p, rt, tp, s}'
  done
done
