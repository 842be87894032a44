material:
  density: 2500
  friction: 0.5
  poisson_ratio: 0.25
  restitution: 0.2
  youngs_modulus: 70000000000
particles:
  generate:
    count: 10000
    diameter_max: 2.2e-05
    diameter_min: 1.8e-05
    initial_scale: 0.6
    seed: 1
    solid_fraction: 0.55
contact:
  model: hertz-mindlin
  damping: exact-restitution
bridge:
  model: tabulated
  evaluation: series
  max_error: 1e-07
  points: 0
  radius_points: 0
  source: toroidal
  source_options: ""
integrator:
  model: velocity-verlet
capillary:
  contact_angle: 0
  suction: 700000
  surface_tension: 0.073
walls:
  enabled: true
time_step:
  rayleigh_fraction: 0.2
  value: 0
  resolved_value: 1.8419200928676759e-09
neighbor:
  resort_disorder: 0.005
  resort_interval: 1000
  skin: 0
kernels:
  simd: auto
threads: 1
stages:
  - type: radius-expansion
    bridges: false
    friction: 0.9
    growth_steps: 100000
    relax_steps: 20000
    update_interval: 50
  - type: isotropic-compression
    bridges: false
    check_interval: 1000
    friction_after: 0.5
    friction_change_at: stress
    hold_samples: 5
    kinetic_energy_tolerance: 1e-05
    max_steps: 3000000
    max_strain_rate: 50
    servo_gain: 4
    servo_integral_steps: 20000
    servo_smoothing: 100
    stress: 10000
    stress_tolerance: 0.01
    unbalanced_force_tolerance: 0.01
  - type: isotropic-compression
    bridges: true
    check_interval: 1000
    friction_change_at: equilibrium
    hold_samples: 5
    kinetic_energy_tolerance: 1e-05
    max_steps: 3000000
    max_strain_rate: 50
    servo_gain: 4
    servo_integral_steps: 20000
    servo_smoothing: 100
    stress: 10000
    stress_tolerance: 0.01
    unbalanced_force_tolerance: 0.01
  - type: triaxial-compression
    bridges: true
    lateral_max_strain_rate: 0
    lateral_stress: 10000
    max_axial_strain: 0.35
    ramp_strain: 0
    servo_gain: 4
    servo_integral_steps: 20000
    servo_smoothing: 100
    strain_rate: 50
statistics:
  - type: stress-decomposition
    every: 1
  - type: coordination
    every: 1
  - type: fabric
    every: 1
  - type: force-fabric
    every: 1
  - type: independence
    bands: 20
    sectors: 40
    every: 1
  - type: sff
    capillary_force_anisotropy: false
    every: 1
output:
  checkpoint_interval: 0
  checkpoint_seconds: 60
  critical_window: 0.05
  sample_interval: 5000
  shear_start_rows: 12
  snapshot_interval: 500000
