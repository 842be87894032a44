# expect: 0 | 1 particle-wall overlaps of more than 5 % of the radius (deepest 50 %, id 1)
# A sphere sunk into a wall was fired out at ~276 m/s without a word (the physics audit):
# now warned about, as deep particle overlaps are.
particles: {data_file: wall_overlap.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
