# expect: 2 | tabulated_source.yaml:4: bridge: 
# An error from a plugin's constructor (an unknown tabulated source) named no file.
particles: {generate: {count: 20}}
bridge: {model: tabulated, source: nope}
capillary: {suction: 20 kPa}
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
