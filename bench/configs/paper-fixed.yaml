# bench/paper-shear.sh, the fixed-wall figure: the paper's dense dry sample at the end of
# consolidation (bench/data/paper-dense-consolidated.data, made by paper-shear.sh if
# missing), Table 1 material with the shearing friction 0.5, Hertz-Mindlin, 0.2 x
# Rayleigh, six fixed smooth walls, nothing but the engine's step.
particles:
  data_file: ../data/paper-dense-consolidated.data
material:
  density: 2500 kg/m^3
  youngs_modulus: 70 GPa
  poisson_ratio: 0.25
  restitution: 0.2
  friction: 0.5
contact:
  model: hertz-mindlin
bridge:
  model: none
integrator:
  model: velocity-verlet
time_step:
  rayleigh_fraction: 0.2
threads: 2
