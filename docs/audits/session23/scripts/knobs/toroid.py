#!/usr/bin/env python3
"""Independent toroidal bridge (Fisher / Lian-Willett) at constant suction, effective radius rule.
Pure python (no numpy). Given R1,R2,S,T,theta(deg): rupture distance and force at gap D."""
import math, sys, json, subprocess

def geom(beta, R, S, T, th):
    a = R*math.sin(beta); c = 1 - math.sin(beta+th); k = S/T
    if c < 1e-300:
        r1 = a/(1+k*a)
    else:
        B = 1 + c + k*a
        disc = B*B - 4*k*c*a
        # numerically stable smaller root: r1 = 2a / (B + sqrt(disc))
        r1 = 2*a/(B + math.sqrt(disc))
    r2 = a - c*r1
    D = 2*(r1*math.cos(beta+th) - 2*R*math.sin(0.5*beta)**2)
    F = 2*math.pi*r2*T + math.pi*r2*r2*S
    return D, r1, r2, F

def golden_max(f, lo, hi, it=200):
    g = (math.sqrt(5)-1)/2
    a, b = lo, hi
    c = b - g*(b-a); d = a + g*(b-a)
    fc, fd = f(c), f(d)
    for _ in range(it):
        if fc > fd: b, d, fd = d, c, fc; c = b - g*(b-a); fc = f(c)
        else: a, c, fc = c, d, fd; d = a + g*(b-a); fd = f(d)
    return 0.5*(a+b)

def solve(R1, R2, S, T, thdeg, gaps):
    R = 2*R1*R2/(R1+R2); th = math.radians(thdeg)
    bmax_allowed = math.pi/2 - th  # beta+theta < 90 deg keeps cos>0
    Dfun = lambda b: geom(b, R, S, T, th)[0]
    # coarse scan for the maximum of D(beta)
    N = 4000
    bs = [bmax_allowed*(i+0.5)/N for i in range(N)]
    Ds = [Dfun(b) for b in bs]
    i = max(range(N), key=lambda j: Ds[j])
    lo = bs[max(i-1,0)]; hi = bs[min(i+1,N-1)]
    bstar = golden_max(Dfun, lo, hi)
    Drup = Dfun(bstar)
    out = []
    for D in gaps:
        if D > Drup: out.append((D, None)); continue
        Dc = max(D, 0.0)
        # larger-beta branch: D decreasing from Drup at bstar; find beta in [bstar, bmax] with D(beta)=Dc
        a, b = bstar, bmax_allowed*(1-1e-15)
        if Dfun(b) > Dc: out.append((D, 'nobranch')); continue
        for _ in range(300):
            m = 0.5*(a+b)
            if Dfun(m) > Dc: a = m
            else: b = m
        beta = 0.5*(a+b)
        _, r1, r2, F = geom(beta, R, S, T, th)
        out.append((D, F, r1, r2, beta))
    return Drup, out

if __name__ == '__main__':
    R1, R2, S, T, th = map(float, sys.argv[1:6])
    fr = [float(x) for x in sys.argv[6:]]
    Drup, _ = solve(R1, R2, S, T, th, [])
    print(json.dumps({'rupture': Drup, 'points': solve(R1, R2, S, T, th, [f*Drup for f in fr])[1]}))
