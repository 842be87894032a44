# expect: 2 | atom id 1 has the diameter 2e-05 m, wider than the box (1e-05 m along x)
# It ran from the first row at a void ratio of -0.76 and 17.6 GPa (the physics audit).
particles: {data_file: sphere_wider_than_box.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
