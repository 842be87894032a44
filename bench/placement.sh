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
. "$root/bench/lib.sh"
dense10k_setup
cfg=$root/bench/configs/dense10k_dry.yaml
run() {
  OMP_NUM_THREADS=$1 "$bin" "$cfg" --set threads="$1" --set particles.data_file="$data" --steps "$steps" --warmup 200 |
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
    peer=" $l1 $l2 $(awk -v a="$l1" -v b="$l2" 'BEGIN { printf "%.3f", b / a }')"
  fi
  after=$(core_round_trip)
  line="$(date +%T) $before $after $one $two $(awk -v a="$one" -v b="$two" 'BEGIN { printf "%.3f", b / a }')$peer"
  echo "$line" | tee -a "$rounds"
done
awk -v t="$near_ns" '
  function med(a, k,   i, j, x) {
    for (i = 2; i <= k; ++i) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; --j) a[j + 1] = a[j]; a[j + 1] = x }
    return k == 0 ? "n/a" : (k % 2 ? sprintf("%.3f", a[(k + 1) / 2]) : sprintf("%.3f", (a[k / 2] + a[k / 2 + 1]) / 2))
  }
  $2 == "n/a" || $3 == "n/a" { next }
  {
    if ($6 < 1.4) co[++nco] = $6
    else if ($2 < t && $3 < t) { close_[++ncl] = $6; if (NF >= 9) pclose[++npc] = $9 }
    else if ($2 >= t && $3 >= t) { far[++nfar] = $6; if (NF >= 9) pfar[++npf] = $9 }
    else mixed[++nmix] = $6
  }
  END {
    printf "close cores (round trip < %s ns): %d rounds, speed-up median %s\n", t, ncl, med(close_, ncl) > "/dev/stderr"
    printf "distant cores: %d rounds, speed-up median %s\n", nfar, med(far, nfar) > "/dev/stderr"
    printf "co-scheduled (two threads <= 1.4 x one): %d rounds, speed-up median %s\n", nco, med(co, nco) > "/dev/stderr"
    printf "changed within the round: %d rounds, speed-up median %s\n", nmix, med(mixed, nmix) > "/dev/stderr"
    printf "speedup_close=%s speedup_distant=%s speedup_coscheduled=%s rounds_close=%d rounds_distant=%d rounds_coscheduled=%d",
      med(close_, ncl), med(far, nfar), med(co, nco), ncl, nfar, nco
    if (npc + npf > 0) printf " liggghts_close=%s liggghts_distant=%s", med(pclose, npc), med(pfar, npf)
    printf "\n"
  }' "$rounds"
