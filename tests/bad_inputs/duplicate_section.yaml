# expect: 2 | duplicate_section.yaml:5: material is given twice (also on line 4)
# A repeated section is refused like a repeated key.
particles: {generate: {count: 20}}
material: {density: 2500}
material: {density: 2600}
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
