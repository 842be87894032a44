# expect: 2 | duplicate_key.yaml:6: material.density is given twice (also on line 5)
# yaml-cpp keeps both entries of a repeated key; the scene refuses it.
particles: {generate: {count: 20}}
material:
  density: 2500 kg/m^3
  density: 2600 kg/m^3
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
