# expect: 2 | is not below the box's 1e-12 m^3
# More solid than box is a negative void ratio, no state (the physics audit).
particles: {data_file: spheres_fill_more_than_box.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
