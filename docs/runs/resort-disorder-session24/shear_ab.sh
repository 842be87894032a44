#!/bin/bash
# A/B of resort_disorder on the paper shear (50/s), STEPS steps, 2 threads.
cd /work/scratch/s24
steps=${1:-200000}
strain=$(awk -v n=$steps 'BEGIN{printf "%.6g", n*50*1.842e-9}')
run() {
  out=/work/scratch/s24/shear/ab-$1-$RANDOM
  OMP_NUM_THREADS=2 /work/main/build/release/bin/pendular run /work/main/bench/configs/paper-shear.yaml --out $out --set threads=2 --set stages.0.max_axial_strain=$strain --set neighbor.resort_disorder=$1 > $out.log 2>&1
  /usr/bin/python3 - $out/log.txt <<'PY'
import re, sys
from datetime import datetime
t = {}
for line in open(sys.argv[1]):
    m = re.match(r"\[(\S+ \S+)\] \[\w+\] \[info\] stage triaxial-compression (?:\(1 of 1\) begins|ends) at step (\d+)", line)
    if m:
        t["begins" if "begins" in line else "ends"] = (datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S.%f"), int(m.group(2)))
(t0, s0), (t1, s1) = t["begins"], t["ends"]
print("%d steps %.2f s %.1f steps/s" % (s1 - s0, (t1 - t0).total_seconds(), (s1 - s0) / (t1 - t0).total_seconds()))
PY
  rm -rf $out
}
for r in 1 2; do
  echo "rep $r disorder=0: $(run 0)"
  echo "rep $r disorder=0.005: $(run 0.005)"
done
