#!/usr/bin/env bash
# Measures every bridge model, solver and table resolution (bench/bridge_models.cpp)
# and prints the README's speed/accuracy table. Usage: bench/bridge-speed-accuracy.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build/release}
out=$(mktemp)
"$build/bin/bench_bridge_models" --benchmark_format=json --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true > "$out"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("machine: %s, %d cpus @ %.0f MHz, %s" % (d["context"].get("host_name", "?"), d["context"]["num_cpus"],
      d["context"]["mhz_per_cpu"], d["context"]["date"]))
print()
print("| configuration | ns per force, wall / CPU (median of 3) | max force error vs young-laplace | rupture error vs young-laplace | table error vs its source |")
print("|---|---|---|---|---|")
scale = {"ns": 1, "us": 1e3, "ms": 1e6}
for b in d["benchmarks"]:
    if b.get("aggregate_name") != "median": continue
    name = b["run_name"].replace("BM_force/", "").replace("BM_pair_constants/", "pair constants: ")
    name = name.replace("BM_force_polydisperse/", "polydisperse: ")
    ns = b["real_time"] * scale[b["time_unit"]]
    cpu = b["cpu_time"] * scale[b["time_unit"]]
    if "pair constants" in name:
        print("| %s | %.0f / %.0f (per pair) | | | |" % (name, ns, cpu))
    elif "polydisperse" in name:
        # Errors of the table against its source (toroidal) over radii R..100 R.
        print("| %s | %.1f / %.1f | force vs source %.1e | rupture vs source %.1e | %.1e (logged) |" % (
              name, ns, cpu, b["force_err_vs_source"], b["rupture_err_vs_source"], b["err_vs_source"]))
    else:
        print("| %s | %.1f / %.1f | %.2e | %.2e | %s |" % (name, ns, cpu, b["max_force_err_vs_yl"], b["rupture_err_vs_yl"],
              ("%.1e" % b["err_vs_source"]) if b["err_vs_source"] > 0 else "-"))
PY
rm -f "$out"
