#!/usr/bin/env bash
# Threads on this machine (issue 11, item 5): the two-thread speed-up, and what a
# second run sharing the cores does to it, for the three ways the engine's idle threads
# can wait (PENDULAR_WAIT_POLICY, core/engine/pendular/thread_team.hpp): adaptive (the
# default: spin as long as the thread's recent waits lasted, at most 50 us, then sleep),
# passive (sleep at once) and active (spin until released). On
# bench/configs/dense10k_dry.yaml (the vs-liggghts.sh packing), interleaved and repeated:
#   1 thread | 2 threads alone (each policy) | two 2-thread runs at once (each policy)
# and ends with one line:
#   speedup_passive=A speedup_adaptive=B speedup_active=C shared_passive=D shared_adaptive=E shared_active=F
# speedup: 2 threads alone / 1 thread; shared: the two concurrent runs' summed
# throughput / one 2-thread run's alone with the same policy (1.0: sharing costs
# nothing; 0.5: half the machine lost). The medians line has the absolute figures.
#   bench/threads.sh [REPEATS] [STEPS]        (defaults 5, 1500)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-5}
steps=${2:-1500}
cfg=$root/bench/configs/dense10k_dry.yaml
. "$root/bench/lib.sh"
dense10k_setup
# run THREADS POLICY
run() {
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT PENDULAR_WAIT_POLICY="$2" OMP_NUM_THREADS="$1" "$bin" "$cfg" --steps "$steps" \
    --warmup 100 --set threads="$1" | sed -n 's/^particle_steps_per_s=//p'
}
# Two 2-thread runs at once: their summed throughput.
pair() {
  local a b
  a=$(mktemp) b=$(mktemp)
  run 2 "$1" > "$a" &
  run 2 "$1" > "$b" &
  wait
  awk '{s += $1} END {print s}' "$a" "$b"
  rm -f "$a" "$b"
}
one=(); ap=(); aa=(); ac=(); sp=(); sa=(); sc=()
for r in $(seq "$repeats"); do
  one+=("$(run 1 passive)")
  ap+=("$(run 2 passive)")
  aa+=("$(run 2 adaptive)")
  ac+=("$(run 2 active)")
  sp+=("$(pair passive)")
  sa+=("$(pair adaptive)")
  sc+=("$(pair active)")
  echo "repeat $r: 1 thread ${one[-1]}; 2 threads alone: passive ${ap[-1]} adaptive ${aa[-1]} active ${ac[-1]}; two runs at once (sum): passive ${sp[-1]} adaptive ${sa[-1]} active ${sc[-1]} particle-steps/s" >&2
done
O=$(printf '%s\n' "${one[@]}" | median)
AP=$(printf '%s\n' "${ap[@]}" | median); AA=$(printf '%s\n' "${aa[@]}" | median); AC=$(printf '%s\n' "${ac[@]}" | median)
SP=$(printf '%s\n' "${sp[@]}" | median); SA=$(printf '%s\n' "${sa[@]}" | median); SC=$(printf '%s\n' "${sc[@]}" | median)
echo "medians: 1 thread $O; alone passive $AP adaptive $AA active $AC; shared (sum) passive $SP adaptive $SA active $SC particle-steps/s ($steps steps, $repeats repeats, $(nproc) cores)" >&2
# Each figure: the median over repeats of that repeat's ratio (bench/lib.sh).
awk -v a="$(ratio_median "${ap[*]}" "${one[*]}")" -v b="$(ratio_median "${aa[*]}" "${one[*]}")" \
  -v c="$(ratio_median "${ac[*]}" "${one[*]}")" -v d="$(ratio_median "${sp[*]}" "${ap[*]}")" \
  -v e="$(ratio_median "${sa[*]}" "${aa[*]}")" -v f="$(ratio_median "${sc[*]}" "${ac[*]}")" \
  'BEGIN { printf "speedup_passive=%.3f speedup_adaptive=%.3f speedup_active=%.3f shared_passive=%.3f shared_adaptive=%.3f shared_active=%.3f\n", a, b, c, d, e, f }'
