# Support file of the corpus (no "expect" line): base.yaml with toroidal bridges.
particles:
  generate: {count: 60, diameter_min: 0.018 mm, diameter_max: 0.022 mm, solid_fraction: 0.4, seed: 1}
bridge:
  model: toroidal
capillary:
  suction: 20 kPa
  surface_tension: 0.073 N/m
threads: 1
stages:
  - type: radius-expansion
    growth_steps: 200
    relax_steps: 100
output:
  sample_interval: 100
  checkpoint_seconds: 0
