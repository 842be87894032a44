import sys, statistics as st, collections
d=collections.defaultdict(lambda: ([],[],[]))
for l in open(sys.argv[1]):
    f=dict(kv.split('=') for kv in l.split()[1:])
    rt=float(f['rt']); p='distant' if rt>150 else 'close'
    d[p][0].append(float(f['old'])); d[p][1].append(float(f['new'])); d[p][2].append(float(f['new'])/float(f['old']))
for p,(o,n,r) in d.items():
    print(f"{p}: {len(o)} rounds, old median {st.median(o):.0f} ns (quartiles {st.quantiles(o)[0]:.0f}-{st.quantiles(o)[2]:.0f}), new {st.median(n):.0f} ns ({st.quantiles(n)[0]:.0f}-{st.quantiles(n)[2]:.0f}), new/old {st.median(r):.3f}")
