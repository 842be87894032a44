# expect: 2 | non_scalar_key.yaml:5: material has a key that is a list or a map
# yaml-cpp's "bad conversion" for a key that is a list or a map; now a sentence.
particles: {generate: {count: 20}}
material:
  [density, friction]: 1
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
