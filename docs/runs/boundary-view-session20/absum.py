import sys, re, statistics as st, collections
rows=[l.split() for l in open(sys.argv[1]) if ' rt=' in l]
# group into rounds: a round starts at the first label
labels=[]
for r in rows:
    if r[0] not in labels: labels.append(r[0])
first=labels[0]
rounds=[]; cur=None
for r in rows:
    if r[0]==first:
        cur={}; rounds.append(cur)
    if cur is not None: cur[r[0]]=r
def parse(r):
    tp=float(r[3].split('=')[1]); ph=re.findall(r't(\d): ([\d.]+)/([\d.]+)/([\d.]+)', ' '.join(r))
    return tp, [(float(a),float(b),float(c)) for _,a,b,c in ph]
out=collections.defaultdict(lambda: collections.defaultdict(list))
for rd in rounds:
    if len(rd)<len(labels): continue
    p=rd[first][1]
    base=parse(rd[first])[0]
    for l in labels:
        tp,ph=parse(rd[l])
        out[p][l].append((tp, tp/base, ph))
for p in out:
    print(p, 'rounds', len(out[p][first]))
    for l in labels:
        v=out[p][l]
        tp=st.median(x[0] for x in v); rel=st.median(x[1] for x in v)
        ph=[[st.median(x[2][t][k] for x in v if len(x[2])>t) for k in range(3)] for t in range(2)]
        print(f"  {l:10s} tp={tp:.4g} over_{first}={rel:.4f}  t0 {ph[0][0]:.1f}/{ph[0][1]:.1f}/{ph[0][2]:.1f}  t1 {ph[1][0]:.1f}/{ph[1][1]:.1f}/{ph[1][2]:.1f}")
