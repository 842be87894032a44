# The per-pair bridge series against the table's stencil over a whole run (issue 11,
# item 3): the quickstart (2,000 particles, dense, 20 kPa suction, 10 kPa, sheared to
# 10 %) with its tabulated toroidal bridges evaluated by the per-pair Chebyshev series
# (the default) or by the 4 x 4 stencil, everything else unchanged. The two differ by
# ~4e-8 in force per evaluation (pendular verify: bridge.tabulated.series-vs-stencil);
# what a whole run shows of that, against the seed scatter of
# studies/speed-accuracy.yaml, and what each costs.
#
#   pendular study studies/bridge-evaluation.yaml --out out/bridge-evaluation
base: ../configs/quickstart.yaml
vary:
  grid:
    bridge.evaluation: [series, stencil]
reference: {bridge.evaluation: stencil}
metrics: [stages.1.void_ratio, stages.1.omega_s, peak_q, axial_strain_at_peak, "q@0.05", "q@0.1", "void_ratio@0.05",
          "omega_s@0.05", "omega_w@0.05", "D_s_aniso@0.05", stages.2.elapsed_cpu_s]
