# The base of the paper's 14 runs (configs/paper/*.yaml, each a few lines over this
# file or base-loose.yaml): dense sample (radius expansion with friction 0, e = 0.629
# at 10 kPa in the paper), consolidated dry to 10 kPa, friction 0.5 for shearing, then
# wetted at 10 kPa (the bridges switched on and the sample re-equilibrated by a second
# isotropic stage; a dry run passes it in one hold), triaxial compression at 10 kPa
# lateral stress to 35 % axial strain (critical state: mean over the last 5 %). Paper
# fidelity: ~10,000 particles in a box of ~21 mean diameters, Table 1 material,
# quasi-static: inertial number ~5e-4, below the 1e-3 limit we adopt (DESIGN.md; the
# paper states no inertial number).
# Why wetted after a dry consolidation: the paper gives one void ratio per density
# (dense 0.629, loose 0.732 at 10 kPa) for all seven suctions, so one sample per density,
# and its dense samples peak at ~2 %. Consolidated with the bridges on, a sample stays
# 5-9 % looser, the looser the lower the suction (dense: 0.660 at 700 kPa to 0.683-0.687
# at 20 kPa against 0.631 dry), and peaks at 0.05-1.7 % (README, "When the bridges act";
# studies/suction-onset.yaml). stages.1.bridges: true gives that protocol back.
# Measured cost on the 2-core development machine: see README (about 4e10 particle-steps).
particles:
  generate:
    count: 10000
    diameter_min: 0.018 mm
    diameter_max: 0.022 mm
    solid_fraction: 0.55
    initial_scale: 0.6
    seed: 1
material:
  density: 2500 kg/m^3
  youngs_modulus: 70 GPa
  poisson_ratio: 0.25
  restitution: 0.2
  friction: 0.5
contact:
  model: hertz-mindlin
bridge:
  model: none
integrator:
  model: velocity-verlet
time_step:
  rayleigh_fraction: 0.2
threads: 2
# The paper's analysis (Eqs. 4-25) on every row of timeseries.csv and in every snapshot.
statistics: [stress-decomposition, coordination, fabric, force-fabric, independence, sff]
stages:
  - type: radius-expansion
    friction: 0.0
    growth_steps: 100000
    relax_steps: 20000
  - type: isotropic-compression
    stress: 10 kPa
    max_strain_rate: 50
    friction_after: 0.5
    # Friction to 0.5 once the stress is within stress_tolerance (1 %) of 10 kPa: a
    # frictionless sample held at 10 kPa creeps on until it jams near solid fraction
    # 0.64, far denser than the paper's;
    # integral action keeps the servo on target while the sample creeps.
    friction_change_at: stress
    servo_integral_steps: 20000
    stress_tolerance: 0.01
    unbalanced_force_tolerance: 0.01
    kinetic_energy_tolerance: 1e-5
    check_interval: 1000
    hold_samples: 5
    max_steps: 3000000
    # Dry: the bridges act from stage 2 on.
    bridges: false
  - type: isotropic-compression
    # Wetting at 10 kPa: the bridges switched on at constant suction, the servo holding
    # the stress until the sample is in equilibrium again (the same criteria as stage 1:
    # change both together).
    stress: 10 kPa
    max_strain_rate: 50
    servo_integral_steps: 20000
    stress_tolerance: 0.01
    unbalanced_force_tolerance: 0.01
    kinetic_energy_tolerance: 1e-5
    check_interval: 1000
    hold_samples: 5
    max_steps: 3000000
    bridges: true
  - type: triaxial-compression
    lateral_stress: 10 kPa
    # Integral action: the dilating sample would otherwise hold sigma_r ~5 % high.
    servo_integral_steps: 20000
    strain_rate: 50
    max_axial_strain: 0.35
output:
  sample_interval: 5000
  snapshot_interval: 500000
  checkpoint_seconds: 60
