# Shared by the bench scripts (sourced): statistics of repeated, interleaved timings.
# This VM's speed drifts by up to 2x over minutes, in phases: the runs of one repeat are
# seconds apart and see the same phase, so a ratio is taken per repeat and the median of
# those ratios reported (a ratio of medians would pair runs from different phases).

# The median of the numbers on standard input, one per line (median FORMAT: printed
# with that printf format).
median() {
  sort -g | awk -v fmt="${1:-}" '{a[NR]=$1} END {m = NR % 2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2
    if (fmt == "") print m; else printf fmt "\n", m}'
}

# The median of the numbers on standard input (blank lines skipped) to three decimals,
# or n/a where there are none.
median_or_na() {
  local values
  values=$(awk 'NF')
  if [ -z "$values" ]; then echo n/a; else median %.3f <<< "$values"; fi
}

# ratio A B: A / B to three decimals.
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f\n", a / b }'; }

# ratio_median "A1 A2 ..." "B1 B2 ...": the median over repeats of A_r / B_r.
ratio_median() {
  paste <(tr ' ' '\n' <<< "$1") <(tr ' ' '\n' <<< "$2") | awk 'NF == 2 && $2 != 0 { print $1 / $2 }' | median
}

# The dense10k benchmarks' set-up (needs $root): sets bin, bench_dem_throughput of
# $BUILD (default build/release, built if missing), probe, bench_core_to_core of the same
# build (the round trip of a cache line between two cores, bench/core_to_core.cpp),
# stall_probe, its bench_host_stalls (bench/host_stalls.cpp), and data, bench/data/dense10k.data
# (made by bench/make-dense-packing.sh if missing).
dense10k_setup() {
  bin=${BUILD:-$root/build/release}/bin/bench_dem_throughput
  if [ ! -x "$bin" ]; then
    (cd "$root" && cmake --preset release -G Ninja > /dev/null && cmake --build --preset release --target bench_dem_throughput > /dev/null)
  fi
  probe=${BUILD:-$root/build/release}/bin/bench_core_to_core
  if [ ! -x "$probe" ]; then
    (cd "$root" && cmake --preset release -G Ninja > /dev/null && cmake --build --preset release --target bench_core_to_core > /dev/null)
  fi
  stall_probe=${BUILD:-$root/build/release}/bin/bench_host_stalls
  if [ ! -x "$stall_probe" ]; then
    (cd "$root" && cmake --preset release -G Ninja > /dev/null && cmake --build --preset release --target bench_host_stalls > /dev/null)
  fi
  data=$root/bench/data/dense10k.data
  [ -f "$data" ] || bash "$root/bench/make-dense-packing.sh" "$data" >&2
}

# The round trip in ns of a cache line between the first two CPUs now (needs probe;
# "n/a" on a machine with one).
core_round_trip() { "$probe" 20000 3 2> /dev/null | sed -n 's/^core_to_core_round_trip_ns=//p' | grep . || echo n/a; }

# What the host takes from the cores now (needs stall_probe, bench/host_stalls.cpp): "A B",
# the percent of a spinning core's time stalled alone on the first CPU and the percent
# during which either of the first two was stalled while both spun ("n/a n/a" on a
# machine with one CPU). 0.5 s each way.
host_stalls() {
  "$stall_probe" 0.5 2> /dev/null |
    sed -n 's/^host_stalled_percent_alone=\([0-9.]*\) host_stalled_percent_either=\([0-9.]*\)$/\1 \2/p' | grep . ||
    echo "n/a n/a"
}

# shearing_steps_and_seconds LOG: "STEPS SECONDS" of the run's one triaxial-compression
# stage, from the log's "stage ... (1 of 1) begins" and "... ends" lines (so the scene's
# set-up is not counted; needs python3).
shearing_steps_and_seconds() {
  python3 - "$1" << 'PY'
import re, sys
from datetime import datetime
t = {}
for line in open(sys.argv[1]):
    m = re.match(r"\[(\S+ \S+)\] \[\w+\] \[info\] stage triaxial-compression (?:\(1 of 1\) begins|ends) at step (\d+)", line)
    if m:
        t["begins" if "begins" in line else "ends"] = (datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S.%f"), int(m.group(2)))
(t0, s0), (t1, s1) = t["begins"], t["ends"]
print(s1 - s0, repr((t1 - t0).total_seconds()))
PY
}
