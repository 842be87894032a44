#!/usr/bin/env python3
"""A compact Markdown table of a finished (or partly finished) study: per case the
wall-time and CPU-time factors against the reference and each metric's relative error, next to the
seed-to-seed scatter of that metric at the reference point (sample standard deviation
over the mean, from study.json).

    python3 scripts/study_summary_table.py DIR [metric ...]
"""
import csv
import json
import math
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: study_summary_table.py DIR [metric ...]")
    d = sys.argv[1]
    rows = list(csv.DictReader(open(f"{d}/study.csv")))
    study = json.load(open(f"{d}/study.json"))
    metrics = sys.argv[2:] or [k for k in rows[0] if k.endswith("_error") and k != "reason"]
    metrics = [m[:-6] if m.endswith("_error") else m for m in metrics]
    ref = next((c["case"] for c in study["cases"] if c.get("reference")), None)
    ref_cpu = next((float(r["cpu_time_s"]) for r in rows if r["case"] == ref and r["cpu_time_s"]), None)
    ref_wall = next((float(r["wall_time_s"]) for r in rows if r["case"] == ref and r["wall_time_s"]), None)
    scatter = {}
    for g in study.get("seed_scatter", []):
        for m, s in g.get("metrics", {}).items():
            if s.get("mean") and s.get("std") is not None:
                scatter[m] = abs(s["std"] / s["mean"])
    print("| case | status | wall-time factor | CPU-time factor | " + " | ".join(metrics) + " |")
    print("|---|---|---|---|" + "---|" * len(metrics))
    print("| seed scatter (std/mean) | | | | " + " | ".join(
        f"{100 * scatter[m]:.1f} %" if m in scatter else "" for m in metrics) + " |")
    for r in rows:
        cpu = float(r["cpu_time_s"]) if r["cpu_time_s"] else None
        factor = f"{cpu / ref_cpu:.2f}" if cpu and ref_cpu else ""
        wall = float(r["wall_time_s"]) if r["wall_time_s"] else None
        wall_factor = f"{wall / ref_wall:.2f}" if wall and ref_wall else ""
        cells = []
        for m in metrics:
            e = r.get(m + "_error", "")
            cells.append(f"{100 * float(e):+.1f} %" if e not in ("", None) and not math.isnan(float(e)) else "")
        print(f"| {r['case']} | {r['status']} | {wall_factor} | {factor} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
