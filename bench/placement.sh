#!/usr/bin/env bash
# The two-thread speed-up by the placement of the machine's two cores (issue 11,
# session 16). On this project's VMs the host places the two virtual cores now close
# together, now far apart, now on one physical core in turns, and the two-thread
# speed-up follows (README: "Where the two-thread speed-up goes"). For SECONDS, rounds
# of: the round trip of a cache line between the two cores (bench_core_to_core), dense10k
# dry at one thread and at two (STEPS steps each after 200), the round trip again.
# One line per round:
#   HH:MM:SS ROUND_TRIP_BEFORE_NS ROUND_TRIP_AFTER_NS ONE_THREAD TWO_THREADS SPEED_UP
# then, per placement (both round trips below NEAR_NS, default 150: close; both at or
# above: distant; a round whose two threads ran no faster than 1.4 x one thread:
# co-scheduled; else changed within the round), the rounds' count and speed-up median,
# and last:
#   speedup_close=A speedup_distant=B speedup_coscheduled=C rounds_close=N rounds_distant=M rounds_coscheduled=K
# With PEER=liggghts, each round also runs LIGGGHTS on the same packing
# (bench/run-liggghts.sh, STEPS steps) with one MPI process and with two, after the
# Pendular pair; its lines gain LIGGGHTS_ONE LIGGGHTS_TWO LIGGGHTS_SPEED_UP, and the
# last line liggghts_close=A' liggghts_distant=B' (the speed-up of LIGGGHTS' own domain
# decomposition on the same placements: a peer's view of the same host).
# With OTHER=BUILD_DIR (another build of Pendular, e.g. an older commit's), each round
# also runs that build's bench_dem_throughput at one thread and at two, after this
# build's: the lines gain OTHER_ONE OTHER_TWO OTHER_SPEED_UP, and the last line
# other_close=A'' other_distant=B'' two_over_other_close=R two_over_other_distant=S
# (this build's two-thread throughput over the other's, median by placement): an A/B
# of two builds that says which placement each comparison ran on (PEER and OTHER
# exclude each other).
#   bench/placement.sh [SECONDS] [STEPS]        (defaults 300, 1500)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-300}
steps=${2:-1500}
near_ns=${NEAR_NS:-150}
case "${PEER:-}" in
  "" | liggghts) ;;
  *) echo "placement.sh: PEER = '$PEER' is not a peer code; allowed: liggghts (or PEER unset)" >&2; exit 2 ;;
esac
if [ -n "${OTHER:-}" ]; then
  if [ -n "${PEER:-}" ]; then
    echo "placement.sh: PEER = '$PEER' and OTHER = '$OTHER' both set; allowed: one of them" >&2
    exit 2
  fi
  if [ ! -x "$OTHER/bin/bench_dem_throughput" ]; then
    echo "placement.sh: OTHER = '$OTHER' has no bin/bench_dem_throughput; allowed: a Pendular build directory (e.g. build/release of another checkout)" >&2
    exit 2
  fi
fi
. "$root/bench/lib.sh"
dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
# run THREADS [BINARY]
run() {
  OMP_NUM_THREADS=$1 "${2:-$bin}" "$cfg" --set threads="$1" --set particles.data_file="$data" --steps "$steps" --warmup 200 |
    sed -n 's/^particle_steps_per_s=//p'
}
rounds=$(mktemp)
trap 'rm -f "$rounds"' EXIT
end=$(($(date +%s) + seconds))
while [ "$(date +%s)" -lt "$end" ]; do
  before=$(core_round_trip)
  one=$(run 1)
  two=$(run 2)
  peer=""
  if [ "${PEER:-}" = liggghts ]; then
    l1=$(bash "$root/bench/run-liggghts.sh" "$steps" "$data" 2> /dev/null | sed -n 's/^liggghts_particle_steps_per_s=//p')
    l2=$(PROCS=2 bash "$root/bench/run-liggghts.sh" "$steps" "$data" 2> /dev/null | sed -n 's/^liggghts_particle_steps_per_s=//p')
    peer=" $l1 $l2 $(ratio "$l2" "$l1")"
  elif [ -n "${OTHER:-}" ]; then
    o1=$(run 1 "$OTHER/bin/bench_dem_throughput")
    o2=$(run 2 "$OTHER/bin/bench_dem_throughput")
    peer=" $o1 $o2 $(ratio "$o2" "$o1")"
  fi
  after=$(core_round_trip)
  line="$(date +%T) $before $after $one $two $(ratio "$two" "$one")$peer"
  echo "$line" | tee -a "$rounds"
done
# Each round's placement (co-scheduled: two threads no faster than 1.4 x one), its
# speed-up, LIGGGHTS' or the other build's (where PEER or OTHER ran), and with OTHER
# this build's two-thread throughput over the other's.
placed=$(awk -v t="$near_ns" -v other="${OTHER:+1}" '$2 != "n/a" && $3 != "n/a" {
  c = $6 < 1.4 ? "coscheduled" : ($2 < t && $3 < t ? "close" : ($2 >= t && $3 >= t ? "distant" : "mixed"))
  print c, $6, (NF >= 9 ? $9 : ""), (other && NF >= 9 && $8 > 0 ? $5 / $8 : "") }' "$rounds")
# column N (2: Pendular, 3: LIGGGHTS or the other build, 4: two threads over the other's)
# of the rounds of placement C
of() { awk -v c="$1" -v k="$2" '$1 == c && $k != "" { print $k }' <<< "$placed"; }
rounds_of() { of "$1" 2 | grep -c . || true; }
echo "close cores (round trip < $near_ns ns): $(rounds_of close) rounds, speed-up median $(of close 2 | median_or_na)" >&2
echo "distant cores: $(rounds_of distant) rounds, speed-up median $(of distant 2 | median_or_na)" >&2
echo "co-scheduled (two threads <= 1.4 x one): $(rounds_of coscheduled) rounds, speed-up median $(of coscheduled 2 | median_or_na)" >&2
echo "changed within the round: $(rounds_of mixed) rounds, speed-up median $(of mixed 2 | median_or_na)" >&2
last="speedup_close=$(of close 2 | median_or_na) speedup_distant=$(of distant 2 | median_or_na)"
last+=" speedup_coscheduled=$(of coscheduled 2 | median_or_na) rounds_close=$(rounds_of close)"
last+=" rounds_distant=$(rounds_of distant) rounds_coscheduled=$(rounds_of coscheduled)"
if [ -n "${OTHER:-}" ]; then
  last+=" other_close=$(of close 3 | median_or_na) other_distant=$(of distant 3 | median_or_na)"
  last+=" two_over_other_close=$(of close 4 | median_or_na) two_over_other_distant=$(of distant 4 | median_or_na)"
elif awk 'NF >= 3' <<< "$placed" | grep -q .; then
  last+=" liggghts_close=$(of close 3 | median_or_na) liggghts_distant=$(of distant 3 | median_or_na)"
fi
echo "$last"
