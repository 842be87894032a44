#!/bin/bash
# A/B of resort_disorder on the paper shear (50/s), STEPS steps, 2 threads (as run in
# session 24 from its scratch folder; outputs under $OUT, default /tmp/shear-ab).
root=$(cd "$(dirname "$0")/../../.." && pwd)
. "$root/bench/lib.sh"
out_root=${OUT:-/tmp/shear-ab}
steps=${1:-200000}
strain=$(awk -v n=$steps 'BEGIN{printf "%.6g", n*50*1.842e-9}')
run() {
  out=$out_root/ab-$1-$RANDOM
  mkdir -p "$out_root"
  OMP_NUM_THREADS=2 "$root/build/release/bin/pendular" run "$root/bench/configs/paper-shear.yaml" --out $out --set threads=2 --set stages.0.max_axial_strain=$strain --set neighbor.resort_disorder=$1 > $out.log 2>&1
  shearing_steps_and_seconds $out/log.txt | awk '{ printf "%d steps %.2f s %.1f steps/s\n", $1, $2, $1 / $2 }'
  rm -rf $out
}
for r in 1 2; do
  echo "rep $r disorder=0: $(run 0)"
  echo "rep $r disorder=0.005: $(run 0.005)"
done
