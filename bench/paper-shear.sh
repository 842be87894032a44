#!/usr/bin/env bash
# Shearing against the fixed-wall benchmark on the paper's dense dry sample at the end
# of consolidation (issue 11, item 7). Times, interleaved and repeated:
#   fixed walls, dry | shearing (pendular run: servo walls, statistics, rows), dry
#   | fixed walls, wet (20 kPa, tabulated toroid) | shearing, wet
# and ends with one line:
#   shear_over_fixed_dry=X shear_over_fixed_wet=Y
# the shearing throughput over the fixed-wall throughput (particle-steps per second), dry
# and wet, each the median over repeats of that repeat's ratio (bench/lib.sh).
# Shearing is timed between the log's "stage ... begins" and "... ends" lines, so it
# counts the runner's loop and not the scene's set-up.
#   bench/paper-shear.sh [REPEATS] [STEPS] [THREADS]     (defaults 3, 5000, 2: one sample interval)
# The sample (bench/data/paper-dense-consolidated.data) is made once, if missing, by the
# paper's own preparation and consolidation (configs/paper/dense-dry.yaml, stopped after
# consolidation: ~13 min on 2 cores); PACKING_PRESET=fast uses configs/fast.yaml's
# (0.4 x Rayleigh: ~6 min; e 0.6316 against 0.6309).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
steps=${2:-5000}
threads=${3:-2}
build=${BUILD:-$root/build/release}
pendular=$build/bin/pendular
throughput=$build/bin/bench_dem_throughput
if [ ! -x "$pendular" ] || [ ! -x "$throughput" ]; then
  (cd "$root" && cmake --preset release -G Ninja > /dev/null &&
    cmake --build --preset release --target pendular_app bench_dem_throughput > /dev/null)
fi
export OMP_WAIT_POLICY=PASSIVE
data=$root/bench/data/paper-dense-consolidated.data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ ! -f "$data" ]; then
  scene=$root/configs/paper/dense-dry.yaml
  [ "${PACKING_PRESET:-}" = fast ] && scene=$root/configs/fast.yaml
  echo "paper-shear.sh: making $data with $(basename "$scene")'s preparation and consolidation" >&2
  # The shearing stage ends at once (1e-6 of strain): the run's consolidated state is
  # its isotropic-compression.data.
  "$pendular" run "$scene" --out "$work/packing" --set stages.2.max_axial_strain=1e-6 --set stages.2.ramp_strain=0 \
    > "$work/packing.log" 2>&1 || { tail -5 "$work/packing.log" >&2; exit 1; }
  mkdir -p "$(dirname "$data")"
  cp "$work/packing/isotropic-compression.data" "$data"
fi
particles=$(awk '/ atoms$/ {print $1; exit}' "$data")
. "$root/bench/lib.sh"
fixed() {
  OMP_NUM_THREADS=$threads "$throughput" "$root/bench/configs/paper-fixed.yaml" --steps "$steps" --warmup 200 \
    --set threads="$threads" "$@" | sed -n 's/^particle_steps_per_s=//p'
}
# Strain per step = rate x dt; the shearing run is set to end after about `steps` steps.
dt=$("$pendular" run "$root/bench/configs/paper-shear.yaml" --check --out "$work/check" 2>&1 |
  sed -n 's/.*time step \([0-9.e+-]*\) s.*/\1/p' | head -1)
strain=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.6g", n * 50 * dt }')
shear() {
  local out=$work/shear-$RANDOM
  OMP_NUM_THREADS=$threads "$pendular" run "$root/bench/configs/paper-shear.yaml" --out "$out" \
    --set threads="$threads" --set stages.0.max_axial_strain="$strain" "$@" > "$out.log" 2>&1 ||
    { tail -5 "$out.log" >&2; exit 1; }
  shearing_steps_and_seconds "$out/log.txt" | awk -v n="$particles" '{ print n * $1 / $2 }'
  rm -rf "$out"
}
wet=(--set bridge.model=tabulated --set bridge.source=toroidal --set capillary.suction=20kPa)
fd=(); sd=(); fw=(); sw=()
for r in $(seq "$repeats"); do
  fd+=("$(fixed)")
  sd+=("$(shear)")
  fw+=("$(fixed "${wet[@]}")")
  sw+=("$(shear "${wet[@]}")")
  echo "repeat $r: fixed dry ${fd[-1]} shear dry ${sd[-1]} fixed wet ${fw[-1]} shear wet ${sw[-1]} particle-steps/s" >&2
done
FD=$(printf '%s\n' "${fd[@]}" | median); SD=$(printf '%s\n' "${sd[@]}" | median)
FW=$(printf '%s\n' "${fw[@]}" | median); SW=$(printf '%s\n' "${sw[@]}" | median)
echo "medians: fixed dry $FD, shear dry $SD, fixed wet $FW, shear wet $SW particle-steps/s ($particles particles, $steps steps, $threads threads, $repeats repeats, $(nproc) cores)" >&2
RD=$(ratio_median "${sd[*]}" "${fd[*]}"); RW=$(ratio_median "${sw[*]}" "${fw[*]}")
awk -v d="$RD" -v w="$RW" 'BEGIN { printf "shear_over_fixed_dry=%.3f shear_over_fixed_wet=%.3f\n", d, w }'
