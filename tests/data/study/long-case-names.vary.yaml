# The session-21 audit's s7.yaml without its base: a zip of 13 paths, so that the two
# cases' names are 274 and 284 bytes (over a file name's 255). The tests put a base: line before it.
vary:
  zip:
    stages.1.unbalanced_force_tolerance: [0.3, 0.31]
    stages.1.kinetic_energy_tolerance: [0.01, 0.011]
    stages.1.stress_tolerance: [0.1, 0.11]
    stages.1.max_strain_rate: [3000, 3001]
    stages.1.check_interval: [200, 201]
    stages.0.growth_steps: [1000, 1001]
    stages.0.relax_steps: [200, 201]
    stages.2.lateral_stress: [10 kPa, 10.1 kPa]
    stages.2.max_axial_strain: [0.01, 0.0101]
    material.youngs_modulus: [70 GPa, 70.1 GPa]
    material.poisson_ratio: [0.25, 0.251]
    material.density: [2500 kg/m^3, 2501 kg/m^3]
    stages.2.strain_rate: [1000, 1001]
metrics: [peak_q]
