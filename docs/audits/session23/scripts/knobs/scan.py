import json, subprocess, math, sys, os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toroid
P=os.environ.get('PENDULAR', 'build/release/bin/pendular')
# refine scan near beta->0 for huge k R: use log-spaced beta grid
def solve_log(R1,R2,S,T,thdeg,fr):
    R=2*R1*R2/(R1+R2); th=math.radians(thdeg)
    f=lambda b: toroid.geom(b,R,S,T,th)[0]
    bmax=math.pi/2-th
    N=3000
    bs=[bmax*10**(-18*(1-i/N)) for i in range(N+1)]
    Ds=[f(b) for b in bs]
    i=max(range(len(bs)),key=lambda j:Ds[j])
    lo=bs[max(i-1,0)]; hi=bs[min(i+1,N)]
    bstar=toroid.golden_max(f,lo,hi,400)
    Drup=f(bstar)
    res=[]
    for x in fr:
        D=x*Drup; a,b=bstar,bmax*(1-1e-15)
        for _ in range(400):
            m=0.5*(a+b)
            if f(m)>D: a=m
            else: b=m
        res.append(toroid.geom(0.5*(a+b),R,S,T,th)[3])
    return Drup,res
for R, S, T in [(1e-5,2e4,0.073),(1e-5,1e9,0.073),(1e-3,1e9,0.073),(1e-1,1e9,0.073),(1,1e9,0.073),(5,1e9,0.073),(1e-5,2e4,1e-4),(1e-5,2e4,1e-6),(1e-5,2e4,1e-8),(1e-5,2e4,1e-10),(1e-5,2e4,1e-12),(1e-5,2e4,1e-15)]:
  for th in [0, 60]:
    Drup,F=solve_log(R,R,S,T,th,[0,0.5])
    for m in ['toroidal','tabulated','young-laplace']:
        cmd=[P,'bridge','--model',m,'--r1',repr(R),'--r2',repr(R),'--suction',repr(S),'--tension',repr(T),'--theta',repr(th),'--gap','0','--gap',repr(0.5*Drup),'--json']
        r=subprocess.run(cmd,capture_output=True,text=True,timeout=120)
        if r.returncode: print('kR=%.1e th=%g %s rc=%d %s'%(S*R/T,th,m,r.returncode,r.stderr.strip().splitlines()[-1][:200])); continue
        d=json.loads(r.stdout); p=d['points']
        print('kR=%.1e th=%g %-13s Drup ref %.4e rel %+.2e  F0 rel %+.2e  F(0.5) rel %s  2piRTcos %.4e'%(S*R/T,th,m,Drup,d['rupture_distance']/Drup-1,p[0]['force']/F[0]-1,('%+.2e'%(p[1]['force']/F[1]-1)) if p[1]['bridge'] else 'nobridge',2*math.pi*R*T*math.cos(math.radians(th))))
