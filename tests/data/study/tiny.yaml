# A tiny dry scene for the study tests: 300 particles, a few thousand steps per stage,
# sheared to 2 % axial strain (seconds per case on one thread).
particles:
  generate: {count: 300, solid_fraction: 0.45, initial_scale: 0.6, seed: 3}
bridge: none
threads: 1
stages:
  - {type: radius-expansion, friction: 0.0, growth_steps: 2000, relax_steps: 500}
  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,
     stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,
     check_interval: 200, hold_samples: 2, max_steps: 8000}
  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 1000, max_axial_strain: 0.02}
output: {sample_interval: 250, checkpoint_seconds: 0, checkpoint_interval: 1000}
