#!/usr/bin/env bash
# Long integration test (ctest label `long`): the quickstart pair end to end.
# Checks: consolidation reached 10 kPa on every wall within 2 %; the lateral stress
# stayed within 10 % of 10 kPa during shearing; the wet sample is stronger than the dry
# one; the dense samples peak and then soften; a loose twin of the dry sample (prepared
# with friction 0.9) ends consolidation looser, contracts and hardens instead, while
# the dense one dilates; the SFF prediction
# of the wet run stays within a few per cent of Eq. (4) along shearing.
#   tests/quickstart_physics_test.sh PENDULAR_BIN SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
for scene in quickstart quickstart-dry; do
  "$bin" run "$src/configs/$scene.yaml" --out "$work/$scene" > "$work/$scene.log" 2>&1
done
"$bin" run "$src/configs/quickstart-dry.yaml" --out "$work/loose-dry" --set stages.0.friction=0.9 > "$work/loose-dry.log" 2>&1
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("PASS " if cond else "FAIL ") + what)
    ok = ok and cond
peaks = {}
for run in ("quickstart", "quickstart-dry"):
    s = json.load(open(f"{work}/{run}/summary.json"))
    sig = s["stages"][1]["sigma"]
    check(all(abs(x / 10e3 - 1) < 0.02 for x in sig), f"{run}: consolidation walls {sig} within 2 % of 10 kPa")
    rows = [r for r in csv.DictReader(open(f"{work}/{run}/timeseries.csv")) if r["stage"] == "triaxial-compression"]
    late = rows[len(rows) // 10:]
    dev = max(abs(float(r["sigma_r [Pa]"]) / 10e3 - 1) for r in late)
    check(dev < 0.10, f"{run}: lateral stress within 10 % of 10 kPa in shearing (largest deviation {dev:.3f})")
    check(s["peak_q"] > 1.05 * s["critical_q"], f"{run}: dense sample peaks then softens (peak {s['peak_q']:.0f} Pa, end {s['critical_q']:.0f} Pa)")
    peaks[run] = s["peak_q"]
loose = json.load(open(f"{work}/loose-dry/summary.json"))
dense = json.load(open(f"{work}/quickstart-dry/summary.json"))
check(loose["stages"][1]["void_ratio"] > dense["stages"][1]["void_ratio"] + 0.02,
      f"loose prep ends consolidation looser: e = {loose['stages'][1]['void_ratio']:.3f} vs dense {dense['stages'][1]['void_ratio']:.3f}")
def shear(run):
    rows = [r for r in csv.DictReader(open(f"{work}/{run}/timeseries.csv")) if r["stage"] == "triaxial-compression"]
    return [float(r["q [Pa]"]) for r in rows], [float(r["volumetric_strain"]) for r in rows]
def strain_of(run):
    rows = [r for r in csv.DictReader(open(f"{work}/{run}/timeseries.csv")) if r["stage"] == "triaxial-compression"]
    return [float(r["axial_strain"]) for r in rows]
def strain_mean(e, v, lo, hi):
    # The mean over an interval of axial strain (trapezoids): rows are not evenly
    # spaced (the start of shearing is sampled finer).
    num = den = 0.0
    for k in range(1, len(e)):
        if e[k - 1] >= lo and e[k] <= hi:
            num += 0.5 * (v[k] + v[k - 1]) * (e[k] - e[k - 1])
            den += e[k] - e[k - 1]
    return num / den
for run, loose_run in (("loose-dry", True), ("quickstart-dry", False)):
    q, ev = shear(run)
    e = strain_of(run)
    first, last = strain_mean(e, q, 0.0, 0.1 * e[-1]), strain_mean(e, q, 0.8 * e[-1], e[-1])
    if loose_run:
        check(first < 0.6 * last, f"loose sample hardens: mean q over the first tenth of shearing {first:.0f} Pa, over the last fifth {last:.0f} Pa")
        check(max(ev) > 0.002, f"loose sample contracts at first (largest volumetric strain {max(ev):.4f}, compression > 0)")
    else:
        check(first > 0.8 * last, f"dense sample is near its strength at once: first tenth {first:.0f} Pa, last fifth {last:.0f} Pa")
        check(ev[-1] < -0.02, f"dense sample dilates (volumetric strain at the end {ev[-1]:.4f})")
wet = [r for r in csv.DictReader(open(f"{work}/quickstart/timeseries.csv")) if r["stage"] == "triaxial-compression"
       and float(r["axial_strain"]) >= 0.01]
ep = max(abs(float(r["sff_p_error_pairs"])) for r in wet)
eq = max(abs(float(r["sff_q_error_pairs"])) for r in wet)
check(ep < 0.08 and eq < 0.10, f"wet run: SFF (Eq. 11) against Eq. (4) over pairs within a few per cent along shearing (p {ep:.3f}, q {eq:.3f})")
check(peaks["quickstart"] > 1.2 * peaks["quickstart-dry"],
      f"wet stronger than dry: peak q {peaks['quickstart']:.0f} vs {peaks['quickstart-dry']:.0f} Pa")
sys.exit(0 if ok else 1)
PY
