# expect: 2 | statistics_unknown_in_file.yaml:5: statistics[0].type = 'foo' is not a known statistics plugin
# A bare module name in the file that no plugin has: the file's line, not --set (CLI audit).
particles: {generate: {count: 20}}
bridge: none
statistics: [foo]
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
