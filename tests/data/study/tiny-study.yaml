# Two strain rates x two seeds of the tiny scene, the reference at the first.
base: tiny.yaml
set: {output.sample_interval: 200}
vary:
  grid:
    stages.2.strain_rate: [1000, 2000]
seeds: [1, 2]
reference: {stages.2.strain_rate: 1000, seed: 1}
metrics: [peak_q, axial_strain_at_peak, "q@0.01", "void_ratio@peak", "omega_s@critical", "q@0.5", "nothing@peak"]
