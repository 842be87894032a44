#!/usr/bin/env bash
# A/B of an env-guarded variant: rounds of trip, base two-thread, variant two-thread (alternating order).
root=$(cd "$(dirname "$0")/../../.." && pwd)
. "$root/bench/lib.sh"
dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
VAR=${VAR:-PROTO_FLAGBAR}
POL=${POL:-adaptive}
run() { env PENDULAR_WAIT_POLICY=$POL "$@" "$bin" "$cfg" --set threads=2 --set particles.data_file="$data" --steps ${STEPS:-1500} --warmup 200 | sed -n 's/^particle_steps_per_s=//p'; }
end=$(($(date +%s) + ${1:-300}))
r=0
while [ "$(date +%s)" -lt "$end" ]; do
  t=$(core_round_trip)
  if [ $((r % 2)) -eq 0 ]; then a=$(run); b=$(run $VAR=1); else b=$(run $VAR=1); a=$(run); fi
  t2=$(core_round_trip)
  echo "$(date +%T) $t $t2 $a $b $(ratio $b $a)"
  r=$((r+1))
done
