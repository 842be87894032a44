#!/usr/bin/env bash
# Pendular against LIGGGHTS on the same dense, consolidated 10,000-particle packing
# (bench/data/dense10k.data, made by bench/make-dense-packing.sh if missing), same
# material, Hertz-Mindlin with history, same time step, six smooth fixed walls.
# Runs, interleaved and repeated (these machines are noisy):
#   LIGGGHTS dry, 1 thread | Pendular dry 1 thread | Pendular wet (20 kPa, tabulated) 1 thread
#   | Pendular dry 2 threads
# and ends with one line:
#   dry_ratio=X wet_over_dry=Y speedup_2threads=Z
# dry_ratio = Pendular / LIGGGHTS particle-steps per second (one thread each; each figure
# the median over repeats of that repeat's ratio, bench/lib.sh),
# wet_over_dry = Pendular's dry / wet throughput (the cost factor of the bridges),
# speedup_2threads = Pendular dry 2 threads / 1 thread.
# Each repeat also reports the round trip of a cache line between the two cores just
# before its two-thread run (bench/core_to_core.cpp): the host of this project's virtual
# machines places the two virtual cores now close together, now far apart, and the
# two-thread speed-up follows (README, issue 11, session 16). And what the host takes
# from the cores just before it (bench/host_stalls.cpp): the percent of a spinning core's
# time stalled alone, and the percent during which either core was stalled while both
# spun, the most a team that meets at barriers loses to them (session 29). A line before the last
# gives the speed-up's median over the repeats on close cores (round trip below
# NEAR_NS, default 150 ns) and over the others.
#   bench/vs-liggghts.sh [REPEATS] [STEPS]        (defaults 3, 2000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
steps=${2:-2000}
if ! command -v liggghts > /dev/null; then
  echo "vs-liggghts.sh: installing LIGGGHTS (Debian package liggghts)" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq liggghts > /dev/null
fi
. "$root/bench/lib.sh"
dense10k_setup
pend() { "$bin" "$@" --steps "$steps" --warmup 200 | sed -n 's/^particle_steps_per_s=//p'; }
lig=(); dry=(); wet=(); two=(); trip=(); speedup=()
near_ns=${NEAR_NS:-150}
for r in $(seq "$repeats"); do
  lig+=("$(bash "$root/bench/run-liggghts.sh" "$steps" "$data" 2> /dev/null | sed -n 's/^liggghts_particle_steps_per_s=//p')")
  dry+=("$(OMP_NUM_THREADS=1 pend "$root/bench/configs/dense10k_dry.yaml" --set threads=1)")
  wet+=("$(OMP_NUM_THREADS=1 pend "$root/bench/configs/dense10k_wet.yaml" --set threads=1)")
  trip+=("$(core_round_trip)")
  read -r stall_alone stall_either <<< "$(host_stalls)"
  two+=("$(pend "$root/bench/configs/dense10k_dry.yaml" --set threads=2)")
  speedup+=("$(ratio "${two[-1]}" "${dry[-1]}")")
  echo "repeat $r: liggghts ${lig[-1]} pendular dry ${dry[-1]} wet ${wet[-1]} dry-2-threads ${two[-1]} particle-steps/s;" \
    "core-to-core round trip ${trip[-1]} ns, host stalls ${stall_alone} % alone, ${stall_either} % either core," \
    "speed-up ${speedup[-1]}" >&2
done
L=$(printf '%s\n' "${lig[@]}" | median); D=$(printf '%s\n' "${dry[@]}" | median)
W=$(printf '%s\n' "${wet[@]}" | median); T=$(printf '%s\n' "${two[@]}" | median)
echo "medians: liggghts $L, pendular dry $D, wet $W, dry 2 threads $T particle-steps/s ($steps steps, $repeats repeats, $(nproc) cores)" >&2
# Each ratio: the median over repeats of that repeat's ratio (bench/lib.sh).
DR=$(ratio_median "${dry[*]}" "${lig[*]}"); WD=$(ratio_median "${dry[*]}" "${wet[*]}"); SU=$(ratio_median "${two[*]}" "${dry[*]}")
# The speed-up on close and on distant cores (the repeats' own ratios, by the round trip).
placed=$(for r in "${!two[@]}"; do echo "${trip[$r]} ${speedup[$r]}"; done |
  awk -v t="$near_ns" '$1 != "n/a" { print ($1 < t ? "close" : "distant"), $2 }')
on() { awk -v c="$1" '$1 == c { print $2 }' <<< "$placed"; }
echo "speedup_2threads by placement: close cores (round trip < $near_ns ns) $(on close | median_or_na) over" \
  "$(on close | grep -c . || true) repeats, distant cores $(on distant | median_or_na) over $(on distant | grep -c . || true)" >&2
awk -v a="$DR" -v b="$WD" -v c="$SU" 'BEGIN { printf "dry_ratio=%.3f wet_over_dry=%.3f speedup_2threads=%.3f\n", a, b, c }'
