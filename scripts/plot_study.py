#!/usr/bin/python3
"""Plots of a study (pendular study ... --out DIR): each metric against each axis, and
cost against error with the cases on the Pareto front marked.

    python3 scripts/plot_study.py DIR [--out PLOTS_DIR] [--error METRIC]

Reads DIR/study.json. Along an axis, the cases are those that differ from the
reference in that axis only (the one-knob-at-a-time cases; for a grid, the reference's
row through it); values that are sections (bridge models) are shown as categories.
Cost is wall_time_s; error is |<metric>_error| of --error, or the largest |error| over
all metrics when not given. Writes PNG files into PLOTS_DIR (default DIR/plots).
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def as_number(text):
    try:
        return float(text.split()[0])
    except (ValueError, IndexError, AttributeError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir")
    ap.add_argument("--out", help="folder for the PNG files (default STUDY_DIR/plots)")
    ap.add_argument("--error", help="the metric whose error is the cost-error plot's y axis")
    a = ap.parse_args()
    path = os.path.join(a.study_dir, "study.json")
    if not os.path.exists(path):
        sys.exit(f"error: {path} does not exist; give the --out folder of a pendular study.")
    doc = json.load(open(path))
    out = a.out or os.path.join(a.study_dir, "plots")
    os.makedirs(out, exist_ok=True)
    cases = doc["cases"]
    axes, metrics = doc["axes"], doc["metrics"]
    ref = next((c for c in cases if c.get("reference")), None)
    done = [c for c in cases if c["status"] == "done"]
    written = []

    # Each metric against each axis.
    for axis in axes:
        along = [c for c in done if ref is None or all(
            c["values"].get(b) == ref["values"].get(b) for b in axes if b != axis) and c.get("seed") == ref.get("seed")]
        if len(along) < 2:
            continue
        labels = [c["values"].get(axis, "") for c in along]
        numeric = all(as_number(x) is not None for x in labels)
        xs = [as_number(x) for x in labels] if numeric else list(range(len(labels)))
        order = sorted(range(len(along)), key=lambda i: xs[i])
        n = len(metrics)
        cols = min(4, n)
        rows = math.ceil(n / cols)
        fig, axs = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
        for k, m in enumerate(metrics):
            ax = axs[k // cols][k % cols]
            pts = [(xs[i], along[i]["metrics"].get(m)) for i in order if along[i]["metrics"].get(m) is not None]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-")
            if ref is not None and ref["metrics"].get(m) is not None:
                ax.axhline(ref["metrics"][m], color="grey", lw=0.8, ls="--")
            # The seed scatter at the reference, as a band.
            for g in doc.get("seed_scatter", []):
                s = g["metrics"].get(m, {})
                if ref is not None and ref["case"] in g["cases"] and s.get("std") is not None:
                    ax.axhspan(s["mean"] - s["std"], s["mean"] + s["std"], color="grey", alpha=0.2)
            ax.set_title(m, fontsize=9)
            if not numeric:
                ax.set_xticks([xs[i] for i in order])
                ax.set_xticklabels([labels[i] for i in order], rotation=30, ha="right", fontsize=6)
        for k in range(n, rows * cols):
            axs[k // cols][k % cols].axis("off")
        fig.suptitle(f"{axis} (dashed: reference; band: +- 1 std over seeds)", fontsize=10)
        fig.tight_layout()
        name = os.path.join(out, "axis-" + "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in axis) + ".png")
        fig.savefig(name, dpi=120)
        plt.close(fig)
        written.append(name)

    # Cost against error, the Pareto front marked.
    def error_of(c):
        errs = c.get("errors", {})
        if a.error:
            e = errs.get(a.error)
            return abs(e) if e is not None else None
        vals = [abs(v) for v in errs.values() if v is not None]
        return max(vals) if vals else None

    pts = [(c["wall_time_s"], error_of(c), c["case"]) for c in done
           if c.get("wall_time_s") is not None and error_of(c) is not None]
    if pts:
        front = [p for p in pts if not any(q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1]) for q in pts)]
        fig, ax = plt.subplots(figsize=(7, 5))
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], color="tab:blue", label="cases")
        f = sorted(front)
        ax.plot([p[0] for p in f], [p[1] for p in f], "o-", color="tab:red", label="Pareto front")
        for p in pts:
            ax.annotate(p[2], (p[0], p[1]), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(f"|{a.error}_error|" if a.error else "largest |metric error| against the reference")
        ax.legend()
        fig.tight_layout()
        name = os.path.join(out, "cost-vs-error.png")
        fig.savefig(name, dpi=120)
        plt.close(fig)
        written.append(name)
        print("Pareto front:", ", ".join(p[2] for p in f))
    for w in written:
        print(w)


if __name__ == "__main__":
    main()
