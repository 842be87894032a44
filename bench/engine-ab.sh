#!/usr/bin/env bash
# Two builds of Pendular's engine on the same dense packing, interleaved (A B A B ...,
# these machines are noisy), dry and wet (20 kPa, tabulated toroidal bridges), one
# thread, Hertz-Mindlin with history, six fixed smooth walls (bench/configs/dense10k_*.yaml
# with another data file):
#   bench/engine-ab.sh OLD_BUILD_DIR [NEW_BUILD_DIR] [DATA] [REPEATS] [STEPS]
# (defaults: build/release, bench/data/pendular-dense-2000.data made by
# bench/make-pendular-packing.sh, 5 repeats, 2000 steps). Last line:
#   new_over_old_dry=X new_over_old_wet=Y new_wet_over_dry=Z
# ratios of median particle-steps per second of CPU time (METRIC=wall: of wall time).
# On a shared machine a one-thread run gets a varying share of a core: CPU time is
# the steadier figure; on a quiet one the two agree.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=${1:?usage: bench/engine-ab.sh OLD_BUILD_DIR [NEW_BUILD_DIR] [DATA] [REPEATS] [STEPS]}
new=${2:-$root/build/release}
data=${3:-$root/bench/data/pendular-dense-2000.data}
repeats=${4:-5}
steps=${5:-2000}
[ -f "$data" ] || BUILD=$new bash "$root/bench/make-pendular-packing.sh" "$data" >&2
data=$(cd "$(dirname "$data")" && pwd)/$(basename "$data")
. "$root/bench/lib.sh"
run() {
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$1/bin/bench_dem_throughput" "$root/bench/configs/dense10k_$2.yaml" \
    --set threads=1 --set particles.data_file="$data" --steps "$steps" --warmup 200 |
    if [ "${METRIC:-cpu}" = wall ]; then sed -n 's/^particle_steps_per_s=//p'; else sed -n 's/.*cpu_particle_steps_per_s=//p'; fi
}
od=(); nd=(); ow=(); nw=()
for r in $(seq "$repeats"); do
  od+=("$(run "$old" dry)"); nd+=("$(run "$new" dry)")
  ow+=("$(run "$old" wet)"); nw+=("$(run "$new" wet)")
  echo "repeat $r: dry old ${od[-1]} new ${nd[-1]}, wet old ${ow[-1]} new ${nw[-1]} particle-steps/s" >&2
done
OD=$(printf '%s\n' "${od[@]}" | median); ND=$(printf '%s\n' "${nd[@]}" | median)
OW=$(printf '%s\n' "${ow[@]}" | median); NW=$(printf '%s\n' "${nw[@]}" | median)
echo "medians (${METRIC:-cpu} time): dry old $OD new $ND, wet old $OW new $NW particle-steps/s ($steps steps, $repeats repeats, $(nproc) cores)" >&2
awk -v a="$OD" -v b="$ND" -v c="$OW" -v d="$NW" \
  'BEGIN { printf "new_over_old_dry=%.3f new_over_old_wet=%.3f new_wet_over_dry=%.3f\n", b / a, d / c, d / b }'
