#!/usr/bin/python3
"""A wet snapshot's capillary conventions: the program's capillary stress, its statistics'
f_cap0 / v_cap0 / zeta_cap, every bridge's direction (attractive?) and a sample of bridge
forces against the independent toroid (toroid.py). Usage: wet_check.py SNAPSHOT_PREFIX S[Pa]"""
import re, json, sys, os, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__))); import toroid
S, suction = sys.argv[1], float(sys.argv[2])
txt = open(S + "_particles.vtu").read()
m = re.search(r'Name="stress_capillary"[^>]*>(.*?)</DataArray>', txt, re.S); sc = np.array(m.group(1).split(), float).reshape(3, 3)
print("program stress_capillary diag %.1f %.1f %.1f  p_cap %.1f  q_cap %.1f" % (sc[0, 0], sc[1, 1], sc[2, 2], np.trace(sc) / 3, sc[2, 2] - (sc[0, 0] + sc[1, 1]) / 2))
st = json.load(open(S + "_statistics.json"))
def find(d, keys, path=""):
    if isinstance(d, dict):
        for k, v in d.items():
            if any(x in k for x in keys) and not isinstance(v, (dict, list)): print("  ", path + k, v)
            find(v, keys, path + k + ".")
find(st, ["f_cap0", "v_cap0", "zeta_cap", "p_cap", "omega_w", "D_w_aniso", "f_cont0"])
rows = [l.strip().split(",") for l in open(S + "_interactions.csv") if l[0] not in "#i"]
rng = np.random.default_rng(0); errs = []; att = 0; nb = 0
for r in rows:
    if int(r[1]) < 0: continue
    fw = np.array(list(map(float, r[14:17])))
    if not fw.any(): continue
    nb += 1
    xi = np.array(list(map(float, r[2:5]))); xj = np.array(list(map(float, r[5:8]))); ri, rj = float(r[8]), float(r[9])
    n = (xj - xi) / np.linalg.norm(xj - xi)
    if fw @ n > 0: att += 1  # the force on i points towards j: attractive
    if rng.random() < 0.02:
        D = max(np.linalg.norm(xj - xi) - ri - rj, 0.0); R = 2 * ri * rj / (ri + rj)
        errs.append(np.linalg.norm(fw) / toroid.at_gap(D, R, suction, 0.073, 0.0)["F"] - 1)
print("bridges %d, attractive %d; %d sampled vs independent toroid: max |rel err| %.2e" % (nb, att, len(errs), max(map(abs, errs))))
