import sys, math, collections
f=open(sys.argv[1]).read().split('\n')
i=f.index('Atoms')+2
P=[]
while i<len(f) and f[i].strip():
    t=f[i].split(); P.append((float(t[4]),float(t[5]),float(t[6]),0.5*float(t[2]))); i+=1
n=len(P)
rmax=max(p[3] for p in P); dmean=2*sum(p[3] for p in P)/n; skin=0.1*dmean
lo=[min(p[a] for p in P) for a in range(3)]; hi=[max(p[a] for p in P) for a in range(3)]
def part1by2(v):
    r=0
    for b in range(21):
        r|=((v>>b)&1)<<(3*b)
    return r
def morton(c): return part1by2(c[0])|(part1by2(c[1])<<1)|(part1by2(c[2])<<2)
def order_cell(cell):
    keys=[morton([min(int((p[a]-lo[a])/cell),2097151) for a in range(3)]) for p in P]
    return sorted(range(n),key=lambda k:keys[k])
# neighbour pairs within r_i+r_j+skin
cs=2*rmax+skin
grid=collections.defaultdict(list)
for k,p in enumerate(P): grid[tuple(int((p[a]-lo[a])/cs) for a in range(3))].append(k)
pairs=[]
for key,lst in grid.items():
    for dx in (-1,0,1):
        for dy in (-1,0,1):
            for dz in (-1,0,1):
                o=grid.get((key[0]+dx,key[1]+dy,key[2]+dz))
                if not o: continue
                for a in lst:
                    pa=P[a]
                    for b in o:
                        if b<=a: continue
                        pb=P[b]; d2=(pa[0]-pb[0])**2+(pa[1]-pb[1])**2+(pa[2]-pb[2])**2
                        c=pa[3]+pb[3]+skin
                        if d2<c*c: pairs.append((a,b))
print('pairs',len(pairs))
def report(name,order,parts=2):
    pos=[0]*n
    for k,o in enumerate(order): pos[o]=k
    bounds=[round(n*q/parts) for q in range(parts+1)]
    def part(k):
        for q in range(parts):
            if pos[k]<bounds[q+1]: return q
    ghosts=[set() for q in range(parts)]; cross=0
    for a,b in pairs:
        i,j=(a,b) if pos[a]<pos[b] else (b,a)
        pi,pj=part(i),part(j)
        if pi!=pj: ghosts[pi].add(j); cross+=1
    print(name,'parts',parts,'ghosts',[len(g) for g in ghosts],'cross pairs',cross)
report('morton cell=2rmax',order_cell(2*rmax))
ext=max(hi[a]-lo[a] for a in range(3))*(1+1e-12)
for k in (4,5,6):
    report('morton grid 2^%d'%k,order_cell(ext/2**k))
for a in range(3):
    report('planar axis %d'%a,sorted(range(n),key=lambda k:P[k][a]))
report('morton cell=2rmax',order_cell(2*rmax),4)
report('morton grid 2^5',order_cell(ext/32),4)
