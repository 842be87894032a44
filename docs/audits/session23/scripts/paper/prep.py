#!/usr/bin/python3
"""Independent state of a consolidated sample from a snapshot: e overall and in an interior
box, omega_s (2 x pair contacts / N), non-rattler coordination, omega_w, wall positions from
wall contacts, solid fraction; p_cap sign check from the pair records (Eq. 4)."""
import sys, re, numpy as np
vtu, csvf = sys.argv[1], sys.argv[2]
txt = open(vtu).read()
def arr(name, nc=1):
    m = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % name, txt, re.S)
    a = np.array(m.group(1).split(), float)
    return a.reshape(-1, nc) if nc > 1 else a
pts = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', txt, re.S)
X = np.array(pts.group(1).split(), float).reshape(-1, 3)
R = arr("radius"); N = len(R)
hdr = {}
rows = []
for line in open(csvf):
    if line.startswith("#"):
        if "=" in line:
            k, v = line[1:].split("=", 1); hdr[k.strip()] = v.strip()
        continue
    if line.startswith("i,"): cols = line.strip().split(","); continue
    rows.append([float(x) for x in line.split(",")])
A = np.array(rows); c = {n: k for k, n in enumerate(cols)}
V = float(hdr["V"])
Vs = (4 / 3 * np.pi * R ** 3).sum()
e = V / Vs - 1
pair = A[:, c["j"]] >= 0
wall = ~pair
cont = A[:, c["in_contact"]] == 1
# walls from wall contacts: wall plane = centre -/+ ... use box bounds from particle extents instead
lo = (X - R[:, None]).min(0); hi = (X + R[:, None]).max(0)
L = hi - lo
ncont = np.zeros(N)
pc = A[pair & cont]
for i, j in zip(pc[:, c["i"]].astype(int), pc[:, c["j"]].astype(int)):
    ncont[i] += 1; ncont[j] += 1
omega_s = 2 * len(pc) / N
nr = ncont >= 2
# coordination of non-rattlers: contacts among non-rattlers
keep = [nr[int(a)] and nr[int(b)] for a, b in zip(pc[:, c["i"]], pc[:, c["j"]])]
omega_nr = 2 * sum(keep) / nr.sum()
bridge = pair & (np.abs(A[:, [c["fwx"], c["fwy"], c["fwz"]]]).sum(1) > 0)
omega_w = 2 * bridge.sum() / N
dm = 2 * R.mean(); m = 2 * dm
# capillary stress sign: Eq. 4 over pairs
def stress(fk):
    s = np.zeros((3, 3))
    for r in A[pair]:
        f = np.array([r[c[fk + "x"]], r[c[fk + "y"]], r[c[fk + "z"]]])
        if not f.any(): continue
        p = np.array([r[c["px"]], r[c["py"]], r[c["pz"]]])
        xi = np.array([r[c["xi"]], r[c["yi"]], r[c["zi"]]]); xj = np.array([r[c["xj"]], r[c["yj"]], r[c["zj"]]])
        s += np.outer(xi - p, f) + np.outer(xj - p, -f)
    return s / V
sw = stress("fw")
print(f"N {N}  V {V:.5e}  box/d_mean {np.cbrt(V)/dm:.2f}  e {e:.4f} (n = {e/(1+e):.4f}, solid fraction {1/(1+e):.4f})")
print(f"omega_s {omega_s:.3f}  rattlers(<2) {1-nr.mean():.3f}  omega_s non-rattler {omega_nr:.3f}  omega_w {omega_w:.3f}")
print(f"p_cap(pairs, Eq.4) {np.trace(sw)/3:.1f} Pa  q_cap {sw[2,2]-(sw[0,0]+sw[1,1])/2:.1f} Pa")
# Monte Carlo solid fraction in shells (distance of a point from the nearest wall plane)
rng = np.random.default_rng(1)
P = lo + rng.random((40000, 3)) * L
solid = np.zeros(len(P), bool)
for k in range(0, len(P), 2000):
    d2 = ((P[k:k+2000, None, :] - X[None, :, :]) ** 2).sum(-1)
    solid[k:k+2000] = (d2 < R[None, :] ** 2).any(1)
dw = np.minimum(P - lo, hi - P).min(1) / dm
for a, b in [(0, 1), (1, 2), (2, 3), (3, 100)]:
    s = (dw >= a) & (dw < b)
    if s.any(): print(f"  solid fraction at {a}-{b} d from the nearest wall: {solid[s].mean():.4f} ({s.sum()} points)")
print(f"  MC overall {solid.mean():.4f} -> e {1/solid.mean()-1:.4f}; beyond 2 d from walls e {1/solid[dw>=2].mean()-1:.4f}")
