# Makes a dense dry packing with Pendular's own stages (bench/make-pendular-packing.sh
# runs it; the stage-end data file is the benchmark's start): the quickstart's radius
# expansion without friction inside fixed walls (2,000 particles: e = 0.724, p = 7.8 kPa)
# at the particle count given by --set. No consolidation: a throughput benchmark needs
# the dense contact network, not the stress state.
particles:
  generate:
    count: 2000
    diameter_min: 0.018 mm
    diameter_max: 0.022 mm
    solid_fraction: 0.58
    initial_scale: 0.6
    seed: 1
material:
  density: 2500 kg/m^3
  youngs_modulus: 70 GPa
  poisson_ratio: 0.25
  restitution: 0.2
  friction: 0.5
contact:
  model: hertz-mindlin
  damping: liggghts
bridge:
  model: none
integrator:
  model: velocity-verlet
time_step:
  rayleigh_fraction: 0.2
threads: 1
stages:
  - type: radius-expansion
    friction: 0.0
    growth_steps: 20000
    relax_steps: 5000
output:
  sample_interval: 5000
  checkpoint_seconds: 600
