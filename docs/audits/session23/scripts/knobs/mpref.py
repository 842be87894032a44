# High-precision (mpmath, 60 digits) toroidal reference, equal spheres of radius R (effective rule)
import mpmath as mp, sys, json
mp.mp.dps = 60
def geom(beta, R, k, th):
    a = R*mp.sin(beta); c = 1 - mp.sin(beta+th)
    B = 1 + c + k*a
    r1 = 2*a/(B + mp.sqrt(B*B - 4*k*c*a))
    r2 = a - c*r1
    D = 2*(r1*mp.cos(beta+th) - R*(1-mp.cos(beta)))
    return D, r1, r2
def rupture(R, S, T, thdeg):
    R = mp.mpf(R); k = mp.mpf(S)/mp.mpf(T); th = mp.radians(mp.mpf(thdeg))
    f = lambda b: geom(b, R, k, th)[0]
    # the fold: dD/dbeta = 0; scan log-spaced then findroot on the derivative
    bmax = mp.pi/2 - th
    xs = [bmax*mp.mpf(10)**(-mp.mpf(20)*(1-mp.mpf(i)/2000)) for i in range(2001)]
    ds = [f(x) for x in xs]
    i = max(range(len(xs)), key=lambda j: ds[j])
    b = mp.findroot(lambda x: mp.diff(f, x), xs[i])
    return f(b), b, k, th, R
def force_at(R, S, T, thdeg, D):
    Drup, bstar, k, th, Rm = rupture(R, S, T, thdeg)
    f = lambda b: geom(b, Rm, k, th)[0] - D
    lo, hi = bstar, (mp.pi/2 - th)*(1-mp.mpf(10)**-30)
    for _ in range(250):
        m = (lo+hi)/2
        if f(m) > 0: lo = m
        else: hi = m
    _, r1, r2 = geom((lo+hi)/2, Rm, k, th)
    return 2*mp.pi*r2*mp.mpf(T) + mp.pi*r2*r2*mp.mpf(S)
if __name__ == '__main__':
    R, S, T, th = sys.argv[1:5]
    Drup = rupture(R, S, T, th)[0]
    print(mp.nstr(Drup, 17), mp.nstr(rupture(R,S,T,th)[1], 10))
