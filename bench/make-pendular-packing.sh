#!/usr/bin/env bash
# Makes a dense dry packing with Pendular's own stages (bench/configs/prepare-dense.yaml:
# radius expansion without friction in fixed walls), for benchmarks that need no LIGGGHTS:
#   bench/make-pendular-packing.sh [OUT.data] [COUNT]   (defaults bench/data/pendular-dense-COUNT.data, 2000)
# 2,000 particles: 25,000 steps, 6 s of one core (more on a shared machine).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
count=${2:-2000}
out=${1:-$root/bench/data/pendular-dense-$count.data}
bin=${BUILD:-$root/build/release}/bin/pendular
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$bin" run "$root/bench/configs/prepare-dense.yaml" --out "$work" \
  --set particles.generate.count="$count" > "$work/log" 2>&1 || { tail -5 "$work/log" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
cp "$work/radius-expansion.data" "$out"
echo "$out"
