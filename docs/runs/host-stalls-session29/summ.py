# Medians of rounds.txt (rounds.sh): by host stall excess (either - alone) and overall,
# and the speed-up's correlation with the stall excess and the pairs' imbalance.
#   /usr/bin/python3 summ.py rounds.txt
import sys, statistics as st
rows = []
for line in open(sys.argv[1]):
    f = line.split()
    if len(f) < 11 or 'n/a' in f: continue
    trip, sa, se, one, two, su, i1, ip, i3 = map(float, f[1:10])
    rows.append(dict(trip=trip, sa=sa, se=se, ex=se - sa, one=one, two=two, su=su, i1=i1, ip=ip, i3=i3))
def med(k, rs): return st.median(r[k] for r in rs)
def corr(a, b, rs):
    xa = [r[a] for r in rs]; xb = [r[b] for r in rs]
    ma, mb = st.mean(xa), st.mean(xb)
    sab = sum((x - ma) * (y - mb) for x, y in zip(xa, xb))
    return sab / (sum((x - ma) ** 2 for x in xa) * sum((y - mb) ** 2 for y in xb)) ** 0.5
dist = [r for r in rows if r['trip'] >= 150]
print(f"rounds {len(rows)} (distant {len(dist)}): speed-up median {med('su', dist):.3f}, one thread {med('one', dist):.4g}, two {med('two', dist):.4g}")
print(f"host stalls: alone {med('sa', dist):.2f} %, either core {med('se', dist):.2f} %, excess {med('ex', dist):.2f} %")
print(f"imbalance per step (us): first half {med('i1', dist):.2f}, pairs {med('ip', dist):.2f}, sums and kick {med('i3', dist):.2f}")
one_us = 1e4 / med('one', dist) * 1e6; two_us = 1e4 / med('two', dist) * 1e6
print(f"step: one thread {one_us:.1f} us, two {two_us:.1f} us, two less half of one {two_us - one_us / 2:.1f} us")
print(f"correlation of the speed-up with the stall excess {corr('su', 'ex', dist):.2f}, with the pairs' imbalance {corr('su', 'ip', dist):.2f}")
lo = sorted(dist, key=lambda r: r['ip'])
h = len(lo) // 2
print(f"speed-up of the half of the rounds with the smaller pairs imbalance ({med('ip', lo[:h]):.1f} us) {med('su', lo[:h]):.3f}, the other half ({med('ip', lo[h:]):.1f} us) {med('su', lo[h:]):.3f}")
