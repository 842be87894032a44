# Quickstart: a small wet sample at 20 kPa suction, prepared dense, consolidated to
# 10 kPa and sheared to 10 % axial strain -- the paper's protocol at reduced fidelity so
# that it runs in a few minutes on 2 cores. Relaxed against configs/paper/:
#   - 2,000 particles instead of ~10,000 (box ~12 instead of ~20 mean diameters);
#   - strain rates 3x the paper configs' (shearing at 150 against 50 /s, the servo's
#     limit 100 against 50 /s): inertial number ~1.25e-3 in shearing (measured, dry),
#     above the 1e-3 quasi-static limit we adopt (the paper states no inertial number;
#     the run warns about it);
#   - looser equilibrium tolerances in consolidation;
#   - 10 % axial strain instead of the critical state (>= 30 %);
#   - the bridges act from consolidation on (configs/paper/ consolidate dry and wet the
#     sample at 10 kPa before shearing: README, "When the bridges act"), so this wet
#     sample is ~5 % looser than its dry twin and peaks earlier.
# Everything else is the paper's: Table 1 material, Hertz-Mindlin, toroidal bridges
# (tabulated, error logged), friction 0 during preparation and 0.5 for shearing,
# 10 kPa lateral stress, constant suction.
particles:
  generate:
    count: 2000
    diameter_min: 0.018 mm
    diameter_max: 0.022 mm
    solid_fraction: 0.58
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
  model: tabulated
  source: toroidal
capillary:
  suction: 20 kPa
  surface_tension: 0.073 N/m
  contact_angle: 0 deg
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
    growth_steps: 20000
    relax_steps: 5000
  - type: isotropic-compression
    stress: 10 kPa
    max_strain_rate: 100
    friction_after: 0.5
    stress_tolerance: 0.02
    unbalanced_force_tolerance: 0.05
    kinetic_energy_tolerance: 1e-4
    check_interval: 500
    hold_samples: 3
    max_steps: 300000
  - type: triaxial-compression
    lateral_stress: 10 kPa
    strain_rate: 150
    max_axial_strain: 0.10
output:
  sample_interval: 2000
  checkpoint_seconds: 60
