# expect: 2 | diameter_order.yaml:6: particles.generate.diameter_max = 1e-05 m is below diameter_min
# The error named neither the file nor the line.
particles:
  generate:
    count: 20
    diameter_max: 0.01 mm
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
