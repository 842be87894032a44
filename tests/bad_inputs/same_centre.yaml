# expect: 2 | atoms 1 and 2 have the same centre (5e-05, 5e-05, 5e-05) m; allowed: distinct centres
# Two spheres at one centre have no contact normal: it ran into a blow-up (the physics audit).
particles: {data_file: same_centre.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
