#!/usr/bin/env bash
# The force loop's vector kernels against its scalar reference loops (kernels.simd:
# auto / off) on the dense 10,000-particle packing (bench/data/dense10k.data, made by
# bench/make-dense-packing.sh if missing), dry and wet (20 kPa, tabulated), one thread,
# interleaved (off auto off auto ...; these machines are noisy):
#   bench/simd.sh [REPEATS] [STEPS]        (defaults 5, 2000)
# Last line:
#   vector_over_scalar_dry=X vector_over_scalar_wet=Y target=NAME
# each the median over repeats of that repeat's ratio of particle-steps per second of
# CPU time (bench/lib.sh); NAME the instruction set the vector kernels ran with.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-5}
steps=${2:-2000}
. "$root/bench/lib.sh"
dense10k_setup
run() {
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$bin" "$root/bench/configs/dense10k_$1.yaml" --set threads=1 \
    --set kernels.simd="$2" --steps "$steps" --warmup 200 | sed -n 's/.*cpu_particle_steps_per_s=//p'
}
sd=(); vd=(); sw=(); vw=()
for r in $(seq "$repeats"); do
  sd+=("$(run dry off)"); vd+=("$(run dry auto)"); sw+=("$(run wet off)"); vw+=("$(run wet auto)")
  echo "repeat $r: dry scalar ${sd[-1]} vector ${vd[-1]}, wet scalar ${sw[-1]} vector ${vw[-1]} particle-steps/s (CPU time)" >&2
done
target=$("$bin" "$root/bench/configs/dense10k_dry.yaml" --set threads=1 --steps 1 --warmup 0 2>&1 | sed -n 's/.* kernels=\([A-Za-z0-9_]*\).*/\1/p')
D=$(ratio_median "${vd[*]}" "${sd[*]}"); W=$(ratio_median "${vw[*]}" "${sw[*]}")
awk -v a="$D" -v b="$W" -v t="${target:-unknown}" 'BEGIN { printf "vector_over_scalar_dry=%.3f vector_over_scalar_wet=%.3f target=%s\n", a, b, t }'
