#!/usr/bin/python3
"""The paper's Figs. 6-20 from `pendular run` output directories.

    plot_statistics.py OUT_DIR RUN_DIR [RUN_DIR ...] [--labels a,b,...]

Each RUN_DIR is the output of a run whose scene named the statistics modules
(`statistics: [stress-decomposition, coordination, fabric, force-fabric,
independence, sff]`, as the quickstart and paper configs do). The rows of the
`triaxial-compression` stage of RUN_DIR/timeseries.csv are plotted against axial
strain, runs overlaid; PNG files go into OUT_DIR:

  fig06_independence.png        zeta_cont, zeta_cap
  fig07_anisotropy.png          degrees of anisotropy (A11 - A33) of D^s, G^sf, D^w,
                                D^s G^sf, G^sv, G^wv, G^wf, D^w G^wf
  fig08_sff_stress.png          p and q: boundary and SFF (Eq. 11), and the SFF
                                errors of p and q over the measured p
  fig09_10_coordination.png     omega_s, omega_w (all particles, and without rattlers)
  fig11_12_mean_forces.png      f_cont0, f_cap0
  fig13_mean_stress_parts.png   p_cont, p_cap: Eq. (4) against Eqs. (12), (13)
  fig15_shear_stress_parts.png  q_cont, q_cap: Eq. (4) against Eqs. (14), (15)
  fig16_fabric_anisotropy.png   D^s_11 - D^s_33
  fig17_force_anisotropy.png    G^sf_11 - G^sf_33
  fig19_bridge_anisotropy.png   D^w_11 - D^w_33
and, for two or more wet runs, each quantity at the peak (maximum q) and at the
critical state (the window of summary.json) against suction (dry runs drawn as
horizontal lines):
  fig14_mean_stress_vs_suction.png    p_cont, p_cap
  fig18_shear_stress_vs_suction.png   q_cont
  fig20_bridges_vs_suction.png        D^w_11 - D^w_33, q_cap

Headers are `name [unit]` (matched by name); stresses are drawn in kPa. Needs only
the standard library and matplotlib (Debian's python3-matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

STAGE = "triaxial-compression"


def fail(message):
    print(f"plot_statistics.py: {message}", file=sys.stderr)
    sys.exit(2)


def name_of(cell):
    cell = cell.strip()
    return cell[: cell.index(" [")] if cell.endswith("]") and " [" in cell else cell


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def suction_of(run_dir):
    """Suction [Pa] from config.resolved.yaml; None for a dry run."""
    path = os.path.join(run_dir, "config.resolved.yaml")
    if not os.path.isfile(path):
        return None
    section, model, suction = None, None, None
    with open(path) as f:
        for line in f:
            if line and not line[0].isspace():
                section = line.split(":")[0].strip()
                continue
            key, _, value = line.strip().partition(":")
            if section == "bridge" and key == "model":
                model = value.strip()
            if section == "capillary" and key == "suction":
                suction = number(value.split()[0]) if value.strip() else None
    return None if model in (None, "none") else suction


def read_run(run_dir, label):
    path = os.path.join(run_dir, "timeseries.csv")
    if not os.path.isfile(path):
        fail(f"{path} does not exist; give the output directory of a `pendular run`")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [name_of(c) for c in rows[0]]
    if not any(n in names for n in ("zeta_cont", "sff_p", "D_s_aniso", "f_cont0", "omega_s_nonrattler")):
        fail(f"{path} has no statistics columns: name the modules in the scene's `statistics:` list")
    stage = names.index("stage")
    data = {n: [] for n in names}
    for r in rows[1:]:
        if len(r) != len(names) or r[stage] != STAGE:
            continue
        for n, c in zip(names, r):
            data[n].append(c if n == "stage" else number(c))
    if not data["axial_strain"]:
        fail(f"{path} has no rows of the {STAGE} stage")
    window = None
    summary = os.path.join(run_dir, "summary.json")
    if os.path.isfile(summary):
        with open(summary) as f:
            s = json.load(f)
        if "critical_window" in s:
            window = (s["critical_window"]["axial_strain_from"], s["critical_window"]["axial_strain_to"])
    return {"label": label, "data": data, "suction": suction_of(run_dir), "window": window}


def strain_pct(run):
    return [100 * e for e in run["data"]["axial_strain"]]


def kpa(values):
    return [v / 1000 for v in values]


def panel(ax, runs, column, ylabel, scale=None, style="-", suffix=""):
    for k, run in enumerate(runs):
        if column not in run["data"]:
            continue  # a dry run has no capillary columns
        y = run["data"][column]
        if scale:
            y = scale(y)
        ax.plot(strain_pct(run), y, style, color=f"C{k}", label=run["label"] + suffix, lw=1.2)
    ax.set_xlabel("axial strain [%]")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


MODULE_OF = {"zeta": "independence", "sff": "sff", "D_": "fabric", "G_": "force-fabric", "DG_": "force-fabric",
             "f_c": "force-fabric", "omega_s_n": "coordination", "omega_w_n": "coordination"}


# Columns a dry run does not write (they could only be zero): not a missing module.
CAPILLARY = {"omega_w", "n_bridges", "p_capillary", "q_capillary", "omega_w_nonrattler", "D_w_aniso", "f_cap0",
             "v_cap0", "G_wf_aniso", "G_wv_aniso", "DG_w_aniso", "zeta_cap", "sff_p_cap", "sff_q_cap",
             "sff_p_cap_error", "sff_q_cap_error"}


def have(runs, columns, figure, skipped):
    """Whether every run has these columns; otherwise note which module is missing."""
    for c in columns:
        for r in runs:
            if c not in r["data"] and not (c in CAPILLARY and not r["suction"]):
                module = next((m for k, m in MODULE_OF.items() if c.startswith(k)), "?")
                skipped.append(f"{figure}: {r['label']} lacks {c} (statistics module {module})")
                return False
    return True


def save(plt, fig, out_dir, name, made):
    fig.tight_layout()
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    made.append(path)


def at_peak_and_critical(run, column):
    d = run["data"]
    ip = max(range(len(d["q"])), key=lambda k: d["q"][k])
    peak = d[column][ip]
    lo, hi = run["window"] if run["window"] else (d["axial_strain"][-1] * 0.95, d["axial_strain"][-1])
    vals = [v for e, v in zip(d["axial_strain"], d[column]) if lo <= e <= hi and not math.isnan(v)]
    return peak, (sum(vals) / len(vals) if vals else math.nan)


def figure_fig_6(plt, runs, wet, out_dir, made):
    """Fig. 6: independence."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    panel(axes[0], runs, "zeta_cont", "zeta_cont")
    panel(axes[1], wet or runs, "zeta_cap", "zeta_cap")
    axes[0].legend(fontsize=8)
    save(plt, fig, out_dir, "fig06_independence.png", made)


def figure_fig_7(plt, runs, wet, out_dir, made):
    """Fig. 7: the degrees of anisotropy of one run (each run its own panel)."""
    keys = [("D_s_aniso", "D^s"), ("G_sf_aniso", "G^sf"), ("D_w_aniso", "D^w"), ("DG_s_aniso", "D^s G^sf"),
            ("G_sv_aniso", "G^sv"), ("G_wv_aniso", "G^wv"), ("G_wf_aniso", "G^wf"), ("DG_w_aniso", "D^w G^wf")]
    fig, axes = plt.subplots(1, len(runs), figsize=(4.6 * len(runs), 3.8), squeeze=False)
    for ax, run in zip(axes[0], runs):
        for k, (col, text) in enumerate(keys):
            if col in run["data"]:
                ax.plot(strain_pct(run), run["data"][col], color=f"C{k}", label=text, lw=1.2)
        ax.set_title(run["label"])
        ax.set_xlabel("axial strain [%]")
        ax.set_ylabel("A11 - A33")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=2)
    save(plt, fig, out_dir, "fig07_anisotropy.png", made)


def figure_fig_8(plt, runs, wet, out_dir, made):
    """Fig. 8: SFF against the measured stress."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for k, run in enumerate(runs):
        e = strain_pct(run)
        d = run["data"]
        axes[0].plot(e, kpa(d["p"]), "-", color=f"C{k}", label=run["label"] + " boundary")
        axes[0].plot(e, kpa(d["sff_p"]), "--", color=f"C{k}", label=run["label"] + " SFF Eq. (11)")
        axes[1].plot(e, kpa(d["q"]), "-", color=f"C{k}")
        axes[1].plot(e, kpa(d["sff_q"]), "--", color=f"C{k}")
        # Both errors over the measured p: q passes through zero at the start of loading.
        axes[2].plot(e, [100 * (a - b) / c for a, b, c in zip(d["sff_p"], d["p"], d["p"])], "-", color=f"C{k}",
                     label=run["label"] + " p")
        axes[2].plot(e, [100 * (a - b) / c for a, b, c in zip(d["sff_q"], d["q"], d["p"])], "--", color=f"C{k}",
                     label=run["label"] + " q")
    axes[0].set_ylabel("p [kPa]")
    axes[1].set_ylabel("q [kPa]")
    axes[2].set_ylabel("(SFF - boundary) / p [%]")
    for ax in axes:
        ax.set_xlabel("axial strain [%]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=6)
    save(plt, fig, out_dir, "fig08_sff_stress.png", made)


def figure_figs_9_10(plt, runs, wet, out_dir, made):
    """Figs. 9-10: coordination numbers."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    panel(axes[0], runs, "omega_s", "omega_s")
    panel(axes[0], runs, "omega_s_nonrattler", "omega_s", style=":", suffix=" (no rattlers)")
    panel(axes[1], wet or runs, "omega_w", "omega_w")
    panel(axes[1], wet or runs, "omega_w_nonrattler", "omega_w", style=":", suffix=" (no rattlers)")
    axes[0].legend(fontsize=7)
    save(plt, fig, out_dir, "fig09_10_coordination.png", made)


def figure_figs_11_12(plt, runs, wet, out_dir, made):
    """Figs. 11-12: directional mean forces."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    panel(axes[0], runs, "f_cont0", "f_cont0 [uN]", scale=lambda v: [x * 1e6 for x in v])
    panel(axes[1], wet or runs, "f_cap0", "f_cap0 [uN]", scale=lambda v: [x * 1e6 for x in v])
    axes[0].legend(fontsize=8)
    save(plt, fig, out_dir, "fig11_12_mean_forces.png", made)


def figure_figs_13_and_15(plt, runs, wet, out_dir, made):
    """Figs. 13 and 15: the contact and capillary parts, Eq. (4) against SFF."""
    for name, cols, text in [("fig13_mean_stress_parts.png", ("p_contact", "sff_p_cont", "p_capillary", "sff_p_cap"), "p"),
                             ("fig15_shear_stress_parts.png", ("q_contact", "sff_q_cont", "q_capillary", "sff_q_cap"), "q")]:
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
        panel(axes[0], runs, cols[0], f"{text}_cont [kPa]", scale=kpa, suffix=" Eq. (4)")
        panel(axes[0], runs, cols[1], f"{text}_cont [kPa]", scale=kpa, style="--", suffix=" SFF")
        panel(axes[1], wet or runs, cols[2], f"{text}_cap [kPa]", scale=kpa, suffix=" Eq. (4)")
        panel(axes[1], wet or runs, cols[3], f"{text}_cap [kPa]", scale=kpa, style="--", suffix=" SFF")
        axes[0].legend(fontsize=7)
        save(plt, fig, out_dir, name, made)


def figure_figs_16_17_19(plt, runs, wet, out_dir, made):
    """Figs. 16, 17, 19."""
    for name, col, text, sel in [("fig16_fabric_anisotropy.png", "D_s_aniso", "D^s_11 - D^s_33", runs),
                                 ("fig17_force_anisotropy.png", "G_sf_aniso", "G^sf_11 - G^sf_33", runs),
                                 ("fig19_bridge_anisotropy.png", "D_w_aniso", "D^w_11 - D^w_33", wet or runs)]:
        if any(col not in r["data"] for r in sel):
            continue  # G^sf: the force-fabric module
        fig, ax = plt.subplots(figsize=(5, 3.6))
        panel(ax, sel, col, text)
        ax.legend(fontsize=8)
        save(plt, fig, out_dir, name, made)


def figure_figs_14_18_20(plt, runs, wet, out_dir, made):
    """Figs. 14, 18, 20: values at the peak and at the critical state against suction."""
    if len(wet) >= 2:
        dry = [r for r in runs if not r["suction"]]
        for name, cols in [("fig14_mean_stress_vs_suction.png", [("p_contact", "p_cont [kPa]", True), ("p_capillary", "p_cap [kPa]", True)]),
                           ("fig18_shear_stress_vs_suction.png", [("q_contact", "q_cont [kPa]", True)]),
                           ("fig20_bridges_vs_suction.png", [("D_w_aniso", "D^w_11 - D^w_33", False), ("q_capillary", "q_cap [kPa]", True)])]:
            fig, axes = plt.subplots(1, len(cols), figsize=(4.6 * len(cols), 3.6), squeeze=False)
            for ax, (col, text, stress) in zip(axes[0], cols):
                f = (lambda v: v / 1000) if stress else (lambda v: v)
                s = [r["suction"] / 1000 for r in wet]
                pk = [f(at_peak_and_critical(r, col)[0]) for r in wet]
                cs = [f(at_peak_and_critical(r, col)[1]) for r in wet]
                ax.semilogx(s, pk, "o-", label="peak")
                ax.semilogx(s, cs, "s--", label="critical state")
                for r in dry if "cap" not in col and "_w_" not in col else []:
                    p0, c0 = at_peak_and_critical(r, col)
                    ax.axhline(f(p0), color="C0", ls=":", lw=1)
                    ax.axhline(f(c0), color="C1", ls=":", lw=1, label="dry")
                ax.set_xlabel("suction [kPa]")
                ax.set_ylabel(text)
                ax.grid(alpha=0.3, which="both")
            axes[0][0].legend(fontsize=8)
            save(plt, fig, out_dir, name, made)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out_dir")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--labels", default="")
    args = parser.parse_args()
    labels = args.labels.split(",") if args.labels else [os.path.basename(os.path.normpath(r)) for r in args.runs]
    if len(labels) != len(args.runs):
        fail(f"--labels has {len(labels)} names for {len(args.runs)} runs")
    runs = [read_run(r, l) for r, l in zip(args.runs, labels)]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(args.out_dir, exist_ok=True)
    made = []
    wet = [r for r in runs if r["suction"]]

    skipped = []
    if have(runs, ['zeta_cont', 'zeta_cap'], "Fig. 6", skipped):
        figure_fig_6(plt, runs, wet, args.out_dir, made)
    if have(runs, ['D_s_aniso', 'G_sf_aniso', 'DG_s_aniso', 'G_sv_aniso', 'G_wv_aniso', 'G_wf_aniso', 'DG_w_aniso', 'D_w_aniso'], "Fig. 7", skipped):
        figure_fig_7(plt, runs, wet, args.out_dir, made)
    if have(runs, ['sff_p', 'sff_q'], "Fig. 8", skipped):
        figure_fig_8(plt, runs, wet, args.out_dir, made)
    if have(runs, ['omega_s_nonrattler', 'omega_w_nonrattler'], "Figs. 9-10", skipped):
        figure_figs_9_10(plt, runs, wet, args.out_dir, made)
    if have(runs, ['f_cont0', 'f_cap0'], "Figs. 11-12", skipped):
        figure_figs_11_12(plt, runs, wet, args.out_dir, made)
    if have(runs, ['sff_p_cont', 'sff_q_cont', 'sff_p_cap', 'sff_q_cap'], "Figs. 13 and 15", skipped):
        figure_figs_13_and_15(plt, runs, wet, args.out_dir, made)
    if have(runs, ['D_s_aniso', 'D_w_aniso'], "Figs. 16, 17, 19", skipped):
        figure_figs_16_17_19(plt, runs, wet, args.out_dir, made)
    if have(runs, ['D_w_aniso'], "Figs. 14, 18, 20", skipped):
        figure_figs_14_18_20(plt, runs, wet, args.out_dir, made)
    for line in skipped:
        print(f"plot_statistics.py: skipped {line}", file=sys.stderr)
    for path in made:
        print(path)


if __name__ == "__main__":
    main()
