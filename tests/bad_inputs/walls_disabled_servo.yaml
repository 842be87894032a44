# expect: 2 | stages[0] (isotropic-compression) drives the walls, but walls.enabled = false
# A servo stage without walls moved planes that pushed nothing: the box it measured shrank
# through the particles (e -0.996, strains 0: the physics audit).
particles: {data_file: overlaps.data}
walls: {enabled: false}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
