import csv, json, sys
def row(d):
    s = json.load(open(f"{d}/summary.json"))
    rows = list(csv.DictReader(open(f"{d}/timeseries.csv")))
    tri = [r for r in rows if r["stage"] == "triaxial-compression"]
    def f(r, k): return float(r[k]) if r.get(k, "") != "" else float("nan")
    crit = [r for r in tri if f(r, "axial_strain") >= 0.30]
    mean = lambda k: sum(f(r, k) for r in crit) / len(crit)
    # q at 5 %: interpolate
    q5 = e5 = None
    for a, b in zip(tri, tri[1:]):
        if f(a, "axial_strain") <= 0.05 <= f(b, "axial_strain"):
            t = (0.05 - f(a, "axial_strain")) / (f(b, "axial_strain") - f(a, "axial_strain"))
            q5 = f(a, "q [Pa]") + t * (f(b, "q [Pa]") - f(a, "q [Pa]"))
            e5 = f(a, "void_ratio") + t * (f(b, "void_ratio") - f(a, "void_ratio"))
            break
    st = s["stages"]
    print(d)
    print(f"  wall {s['wall_time_s']/60:.1f} min, steps {s['steps']}, stage steps", [x.get('steps') for x in st])
    print(f"  e consolidated {st[1]['void_ratio']:.4f}, after wetting {st[2]['void_ratio']:.4f}, omega_s/w {st[2]['omega_s']:.2f} / {st[2]['omega_w']:.2f}")
    print(f"  peak q {s['peak_q']/1e3:.2f} kPa at {100*s['axial_strain_at_peak']:.2f} %; q@5% {q5/1e3:.2f} kPa (e {e5:.3f})")
    print(f"  critical q {s['critical_q']/1e3:.2f} kPa, e {s['critical_e']:.3f}, reached {s['critical_state_reached']}")
    print(f"  critical omega_s/w {mean('omega_s'):.2f} / {mean('omega_w'):.2f}; D_s, D_w, G_sf aniso {mean('D_s_aniso'):.2f}, {mean('D_w_aniso'):.2f}, {mean('G_sf_aniso'):.2f}; p_cap, q_cap {mean('p_capillary [Pa]')/1e3:.2f}, {mean('q_capillary [Pa]')/1e3:.2f} kPa")
    t = st[3]
    print(f"  lateral stress error mean {100*t.get('lateral_stress_error_mean', float('nan')):+.3f} %, largest {100*t.get('lateral_stress_error_max', float('nan')):.1f} %")
for d in sys.argv[1:]: row(d)
