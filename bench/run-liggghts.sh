#!/usr/bin/env bash
# The LIGGGHTS side of the dry Hertz-Mindlin comparison: runs bench/liggghts/dry_hertz.in
# on the dense 10,000-particle packing, one MPI process (PROCS=N: N processes under
# mpirun, LIGGGHTS' own domain decomposition), one thread each, and prints
#
#   liggghts_particle_steps_per_s=X
#
# on stdout (atoms x steps / the "Loop time of ..." LIGGGHTS reports; set-up, input
# reading and output are not in it). Details (loop time, steps, atoms, the LIGGGHTS log)
# go to stderr.
#
#   bench/run-liggghts.sh [STEPS] [DATA]     (defaults 2000, bench/data/dense10k.data)
#
# Make the packing first with bench/make-dense-packing.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
steps=${1:-2000}
data=${2:-$root/bench/data/dense10k.data}
command -v liggghts > /dev/null || { echo "run-liggghts.sh: liggghts is not installed (Debian 12: apt-get install liggghts)" >&2; exit 2; }
[[ -f "$data" ]] || { echo "run-liggghts.sh: $data does not exist; make it with bench/make-dense-packing.sh" >&2; exit 2; }
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || { echo "run-liggghts.sh: STEPS '$steps' is refused; give a positive whole number" >&2; exit 2; }
data=$(cd "$(dirname "$data")" && pwd)/$(basename "$data")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
procs_wanted=${PROCS:-1}
[[ "$procs_wanted" =~ ^[1-9][0-9]*$ ]] || { echo "run-liggghts.sh: PROCS '$procs_wanted' is refused; give a positive whole number" >&2; exit 2; }
launch=()
if [ "$procs_wanted" -gt 1 ]; then
  command -v mpirun > /dev/null || { echo "run-liggghts.sh: PROCS=$procs_wanted needs mpirun (Debian 12: apt-get install openmpi-bin)" >&2; exit 2; }
  launch=(mpirun --allow-run-as-root --oversubscribe -np "$procs_wanted")
fi
(cd "$work" && OMP_NUM_THREADS=1 "${launch[@]}" liggghts -in "$root/bench/liggghts/dry_hertz.in" -var data "$data" \
    -var steps "$steps" -log none -echo none > "$work/screen.txt" 2>&1) || {
  echo "run-liggghts.sh: LIGGGHTS failed; its last lines:" >&2
  tail -20 "$work/screen.txt" >&2
  exit 1
}
# Loop time of 8.54 on 1 procs for 2000 steps with 10000 atoms[, finish time ...]
line=$(grep -m1 '^Loop time of ' "$work/screen.txt") || { echo "run-liggghts.sh: no 'Loop time of' line in the LIGGGHTS output" >&2; exit 1; }
read -r t procs n atoms < <(sed -E 's/^Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps with ([0-9]+) atoms.*/\1 \2 \3 \4/' <<< "$line")
grep -E '^ +[0-9]+ +[0-9]+ ' "$work/screen.txt" | sed 's/^/run-liggghts.sh: thermo /' >&2 || true
echo "run-liggghts.sh: $line" >&2
echo "run-liggghts.sh: liggghts_loop_time_s=$t procs=$procs steps=$n atoms=$atoms" >&2
awk -v t="$t" -v n="$n" -v a="$atoms" 'BEGIN { printf "liggghts_particle_steps_per_s=%.6g\n", a * n / t }'
