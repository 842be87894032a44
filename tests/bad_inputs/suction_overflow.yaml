# expect: 2 | suction_overflow.yaml:5: capillary.suction = '1e308 MPa' is refused (it is not a finite number in Pa)
# 1e308 MPa overflowed to an infinite suction after the finiteness check: a silently dry run.
particles: {generate: {count: 20}}
bridge: {model: toroidal}
capillary: {suction: 1e308 MPa}
stages: [{type: radius-expansion, growth_steps: 10, update_interval: 5, relax_steps: 10}]
