#!/usr/bin/env bash
# Threads on this machine (issue 11, item 5): the two-thread speed-up, and what a
# second run sharing the cores does to it, for the two ways idle OpenMP threads can
# wait: sleeping (OMP_WAIT_POLICY=PASSIVE, what `pendular` sets unless the user chose),
# libgomp's default (spin ~0.3 ms, then sleep) and a short spin (GOMP_SPINCOUNT=$SHORT_SPIN,
# default 1000: a few microseconds, then sleep). On bench/configs/dense10k_dry.yaml
# (the vs-liggghts.sh packing), interleaved and repeated:
#   1 thread | 2 threads alone (each policy) | two 2-thread runs at once (each policy)
# and ends with one line:
#   speedup_passive=A speedup_spin=B shared_passive=C shared_spin=D speedup_short=E shared_short=F
# speedup: 2 threads alone / 1 thread; shared: the two concurrent runs' summed
# throughput / one run's alone (1.0: sharing costs nothing; 0.5: half the machine lost).
#   bench/threads.sh [REPEATS] [STEPS]        (defaults 5, 1500)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-5}
steps=${2:-1500}
cfg=$root/bench/configs/dense10k_dry.yaml
. "$root/bench/lib.sh"
dense10k_setup
short_spin=${SHORT_SPIN:-1000}
# run THREADS POLICY: POLICY is passive, spin (libgomp's default: no variable set) or short.
run() {
  local policy=()
  [ "$2" = passive ] && policy=(OMP_WAIT_POLICY=PASSIVE)
  [ "$2" = short ] && policy=(GOMP_SPINCOUNT="$short_spin")
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "${policy[@]}" OMP_NUM_THREADS="$1" "$bin" "$cfg" --steps "$steps" \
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
one=(); ap=(); as=(); sp=(); ss=(); ah=(); sh=()
for r in $(seq "$repeats"); do
  one+=("$(run 1 passive)")
  ap+=("$(run 2 passive)")
  as+=("$(run 2 spin)")
  sp+=("$(pair passive)")
  ss+=("$(pair spin)")
  ah+=("$(run 2 short)")
  sh+=("$(pair short)")
  echo "repeat $r: 1 thread ${one[-1]}; 2 threads alone: passive ${ap[-1]} spin ${as[-1]} short ${ah[-1]}; two runs at once (sum): passive ${sp[-1]} spin ${ss[-1]} short ${sh[-1]} particle-steps/s" >&2
done
O=$(printf '%s\n' "${one[@]}" | median)
AP=$(printf '%s\n' "${ap[@]}" | median); AS=$(printf '%s\n' "${as[@]}" | median)
SP=$(printf '%s\n' "${sp[@]}" | median); SS=$(printf '%s\n' "${ss[@]}" | median)
AH=$(printf '%s\n' "${ah[@]}" | median); SH=$(printf '%s\n' "${sh[@]}" | median)
echo "medians: 1 thread $O; alone passive $AP spin $AS short $AH; shared (sum) passive $SP spin $SS short $SH particle-steps/s ($steps steps, $repeats repeats, GOMP_SPINCOUNT=$short_spin for short, $(nproc) cores)" >&2
# Each figure: the median over repeats of that repeat's ratio (bench/lib.sh).
awk -v a="$(ratio_median "${ap[*]}" "${one[*]}")" -v b="$(ratio_median "${as[*]}" "${one[*]}")" \
  -v c="$(ratio_median "${sp[*]}" "${ap[*]}")" -v d="$(ratio_median "${ss[*]}" "${as[*]}")" \
  -v e="$(ratio_median "${ah[*]}" "${one[*]}")" -v f="$(ratio_median "${sh[*]}" "${ah[*]}")" \
  'BEGIN { printf "speedup_passive=%.3f speedup_spin=%.3f shared_passive=%.3f shared_spin=%.3f speedup_short=%.3f shared_short=%.3f\n", a, b, c, d, e, f }'
