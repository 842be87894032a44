# Support file of the corpus (no "expect" line): a valid, tiny dry scene that the
# cases of cases.txt break with --set. 60 spheres, a few hundred steps.
particles:
  generate:
    count: 60
    diameter_min: 0.018 mm
    diameter_max: 0.022 mm
    solid_fraction: 0.4
    initial_scale: 0.6
    seed: 1
material:
  density: 2500 kg/m^3
  youngs_modulus: 70 GPa
  poisson_ratio: 0.25
  restitution: 0.2
  friction: 0.5
bridge:
  model: none
threads: 1
stages:
  - type: radius-expansion
    friction: 0.0
    growth_steps: 200
    relax_steps: 100
  - type: isotropic-compression
    stress: 10 kPa
    max_steps: 200
output:
  sample_interval: 100
  checkpoint_seconds: 0
