#!/bin/bash
# Interleaved rounds: the cores' round trip, then bench_team_meetings of the team before
# session 21 (OLD, a build of 3dec5f1 with this bench added) and of this tree (NEW), in
# alternating order. usage: meetings-ab.sh SECONDS [OLD_BUILD NEW_BUILD]
end=$(($(date +%s)+$1)); old=${2:-/work/base/build/release}; new=${3:-/work/main/build/release}; k=0
probe=$new/bin/bench_core_to_core
m() { $1/bin/bench_team_meetings 20000 5 | tail -1 | sed 's/.*=//'; }
while [ $(date +%s) -lt $end ]; do
  rt=$($probe 20000 3 | tail -1 | sed 's/.*=//')
  if [ $((k%2)) = 0 ]; then o=$(m $old); n=$(m $new); else n=$(m $new); o=$(m $old); fi
  echo "$(date +%T) rt=$rt old=$o new=$n"; k=$((k+1))
done
