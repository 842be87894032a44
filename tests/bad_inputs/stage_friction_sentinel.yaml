# expect: 2 | stage_friction_sentinel.yaml:6: stages[1].friction = '-0.5' is refused (out of range); allowed: a number in [0, 10]
# -0.5 was read as "keep the current friction" (the old sentinel was any value < 0).
particles: {generate: {count: 20}}
stages:
  - {type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}
  - {type: isotropic-compression, stress: 10 kPa, friction: -0.5}
