#!/usr/bin/env python3
"""Independent toroidal (circular-meridian) bridge at constant suction, equal spheres radius R
(paper Eqs. 2, 3, 16; Appendix 1). Parametrised by the filling angle beta."""
import math, sys, json

def state(beta, R, S, T, theta, vol=False):
    k = S / T
    b = R * math.sin(beta)
    s = math.sin(beta + theta); c = math.cos(beta + theta)
    m = 1 - s
    if c <= 0: return None
    # k m a^2 - (k b + m + 1) a + b = 0  (from 1/a - 1/(b - m a) = k)
    A = k * m; B = -(k * b + m + 1); C = b
    if abs(A) < 1e-300:
        a = -C / B
    else:
        disc = B * B - 4 * A * C
        if disc < 0: return None
        roots = [(-B - math.sqrt(disc)) / (2 * A), (-B + math.sqrt(disc)) / (2 * A)]
        cand = [r for r in roots if r > 0 and b - m * r > 0]
        if not cand: return None
        a = min(cand)
    rext = a; rint = b - m * a
    D = 2 * (rext * c - R * (1 - math.cos(beta)))
    F = S * math.pi * rint ** 2 + T * 2 * math.pi * rint
    if not vol: return dict(beta=beta, D=D, rint=rint, rext=rext, F=F, V=float('nan'), check=T * (1 / rext - 1 / rint) / S)
    # volume: 2 * (int_0^xc pi y^2 dx - cap), y = rint + rext - sqrt(rext^2 - x^2)
    xc = D / 2 + R * (1 - math.cos(beta))
    n = 4000; h = xc / n; acc = 0.0
    for i in range(n + 1):
        x = i * h
        y = rint + rext - math.sqrt(max(rext * rext - x * x, 0.0))
        w = 1 if i in (0, n) else (4 if i % 2 else 2)
        acc += w * y * y
    integral = math.pi * acc * h / 3
    hc = R * (1 - math.cos(beta))
    cap = math.pi * hc * hc * (3 * R - hc) / 3
    V = 2 * (integral - cap)
    return dict(beta=beta, D=D, rint=rint, rext=rext, F=F, V=V, check=T * (1 / rext - 1 / rint) / S)

def rupture(R, S, T, theta):
    # golden-section maximum of D(beta) on (0, pi/2 - theta)
    lo, hi = 1e-6, math.pi / 2 - theta - 1e-9
    # coarse scan first
    best = max((state(lo + (hi - lo) * i / 400, R, S, T, theta) or {"D": -1e99, "beta": 0} for i in range(401)), key=lambda s: s["D"])
    b0 = best["beta"]; d = (hi - lo) / 400
    a, bb = max(lo, b0 - d), min(hi, b0 + d)
    g = (math.sqrt(5) - 1) / 2
    for _ in range(200):
        x1 = bb - g * (bb - a); x2 = a + g * (bb - a)
        if state(x1, R, S, T, theta)["D"] > state(x2, R, S, T, theta)["D"]: bb = x2
        else: a = x1
    return state((a + bb) / 2, R, S, T, theta, True)

def at_gap(Dt, R, S, T, theta, r=None):
    """Large-beta branch solution at gap Dt (bisection between beta_rupture and pi/2-theta)."""
    r = r or rupture(R, S, T, theta)
    if Dt > r["D"]: return None
    lo, hi = r["beta"], math.pi / 2 - theta - 1e-12
    # D decreases from D_rup at lo as beta grows; find D(beta) = Dt
    f = lambda b: (state(b, R, S, T, theta) or {"D": -1e99})["D"] - Dt
    if f(hi) > 0: return state(hi, R, S, T, theta, True)
    for _ in range(200):
        mid = (lo + hi) / 2
        if f(mid) > 0: lo = mid
        else: hi = mid
    return state((lo + hi) / 2, R, S, T, theta, True)

if __name__ == "__main__":
    R1 = float(sys.argv[1]); R2 = float(sys.argv[2]); S = float(sys.argv[3]); T = float(sys.argv[4]); th = math.radians(float(sys.argv[5]))
    R = 2 * R1 * R2 / (R1 + R2)
    r = rupture(R, S, T, th)
    out = {"R_eff": R, "rupture": r}
    out["points"] = [at_gap(float(g), R, S, T, th) for g in sys.argv[6:]]
    print(json.dumps(out, indent=1))
