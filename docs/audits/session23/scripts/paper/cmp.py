import json, subprocess, math, sys
import os; sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toroid
B = os.environ.get("PENDULAR", "build/release/bin/pendular")
T = 0.073
worst = {}
rows = []
for (r1, r2) in [(1e-5, 1e-5), (0.9e-5, 1.1e-5), (0.9e-5, 0.9e-5)]:
  for th_deg in [0, 20]:
    for S in [20e3, 50e3, 100e3, 200e3, 300e3, 700e3]:
      th = math.radians(th_deg)
      R = 2 * r1 * r2 / (r1 + r2)
      rup = toroid.rupture(R, S, T, th)
      gaps = [0, 0.25 * rup["D"], 0.5 * rup["D"], 0.9 * rup["D"], 0.999 * rup["D"], 1.01 * rup["D"]]
      for model, extra in [("toroidal", []), ("tabulated", ["--set", "source=toroidal", "--set", "points=64", "--set", "radius_points=8"])]:
        cmd = [B, "bridge", "--model", model, "--r1", repr(r1), "--r2", repr(r2), "--suction", repr(S), "--tension", repr(T), "--theta", repr(th_deg), "--json"] + extra
        for g in gaps: cmd += ["--gap", repr(g)]
        out = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
        dr = out["rupture_distance"] / rup["D"] - 1
        for g, p in zip(gaps, out["points"]):
          ref = toroid.at_gap(g, R, S, T, th, rup)
          if ref is None:
            ok = (not p["bridge"]) and p["force"] == 0
            err = 0.0 if ok else float("inf")
            verr = 0.0
          else:
            err = p["force"] / ref["F"] - 1
            verr = (p.get("volume", float("nan")) / ref["V"] - 1) if model == "toroidal" else 0.0
          key = model
          worst[key] = max(worst.get(key, 0), abs(err))
          worst[key + ".vol"] = max(worst.get(key + ".vol", 0), abs(verr))
        worst[model + ".rup"] = max(worst.get(model + ".rup", 0), abs(dr))
        if model == "toroidal" and r1 == r2 == 1e-5:
          rows.append((th_deg, S, rup["D"], out["rupture_distance"], toroid.at_gap(0, R, S, T, th, rup)["F"], out["points"][0]["force"], rup["V"], toroid.at_gap(0, R, S, T, th, rup)["V"]))
for r in rows: print("theta %2d S %6.0f kPa  Drup ind %.5e code %.5e  F0 ind %.5e code %.5e  Vrup %.3e V0 %.3e  Lian(V0) %.3e Lian(Vrup) %.3e" % (r[0], r[1]/1e3, r[2], r[3], r[4], r[5], r[6], r[7], (1+math.radians(r[0])/2)*r[7]**(1/3), (1+math.radians(r[0])/2)*r[6]**(1/3)))
print(json.dumps(worst, indent=1))
