# expect: 2 | threads_map.yaml:4: threads must be a single value
# threads given as a map.
particles: {generate: {count: 20}}
threads: {value: 2}
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
