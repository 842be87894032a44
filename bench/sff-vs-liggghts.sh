#!/usr/bin/env bash
# Cross-check of `pendular sff` against LIGGGHTS on one state: LIGGGHTS writes the pair
# forces of the dense 10,000-particle packing (bench/liggghts/pair_dump.in, `compute
# pair/gran/local pos id force`) and its own virial pressure tensor; the dump is
# converted to an interactions CSV (scripts/liggghts_pair_dump_to_interactions.py) and
# analysed by `pendular sff --json`. Prints the six components from both and
#
#   max_relative_difference=X      (of Eq. 4 over particle pairs against LIGGGHTS' virial)
#
#   bench/sff-vs-liggghts.sh [DATA]    (default bench/data/dense10k.data; env BUILD=build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
data=${1:-$root/bench/data/dense10k.data}
bin=${BUILD:-$root/build/release}/bin/pendular
command -v liggghts > /dev/null || { echo "sff-vs-liggghts.sh: liggghts is not installed (Debian 12: apt-get install liggghts)" >&2; exit 2; }
[[ -f "$data" ]] || { echo "sff-vs-liggghts.sh: $data does not exist; make it with bench/make-dense-packing.sh" >&2; exit 2; }
[[ -x "$bin" ]] || { echo "sff-vs-liggghts.sh: $bin does not exist; build first (or set BUILD)" >&2; exit 2; }
data=$(cd "$(dirname "$data")" && pwd)/$(basename "$data")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && OMP_NUM_THREADS=1 liggghts -in "$root/bench/liggghts/pair_dump.in" -var data "$data" -var out pairs.dump \
   -log none -echo none > screen.txt 2>&1) || { tail -20 "$work/screen.txt" >&2; exit 1; }
/usr/bin/python3 "$root/scripts/liggghts_pair_dump_to_interactions.py" "$work/pairs.dump" "$data" "$work/state.csv" >&2
"$bin" sff "$work/state.csv" --json > "$work/sff.json"
/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
lines = open(f"{work}/screen.txt").read().splitlines()
k = next(i for i, l in enumerate(lines) if l.split()[:2] == ["Step", "Atoms"])
lg = [float(x) for x in lines[k + 1].split()[2:8]]  # pxx pyy pzz pxy pxz pyz
t = json.load(open(f"{work}/sff.json"))["stress_internal"]
pe = [t[0][0], t[1][1], t[2][2], t[0][1], t[0][2], t[1][2]]
scale = sum(lg[:3]) / 3
for name, a, b in zip(["xx", "yy", "zz", "xy", "xz", "yz"], lg, pe):
    print(f"{name}: liggghts {a:.10g} Pa, pendular {b:.10g} Pa")
print(f"max_relative_difference={max(abs(a - b) for a, b in zip(lg, pe)) / scale:.3g}")
PY
