# expect: 2 | vary.grid is given twice | study {file} --out {tmp}/s --list
base: base.yaml
vary:
  grid:
    time_step.rayleigh_fraction: [0.1, 0.2]
  grid:
    material.friction: [0.3, 0.5]
metrics: [peak_q]
