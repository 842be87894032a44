# suction-onset.yaml's two protocols on the tiny scene (wet, 20 kPa): the bridges act
# from consolidation on (stages.1.bridges: true), or only after a dry consolidation,
# re-equilibrated at 10 kPa by the second isotropic stage (false).
base: tiny.yaml
set:
  bridge: {model: tabulated, source: toroidal, points: 16, radius_points: 4}
  capillary.suction: 20 kPa
  stages: [{type: radius-expansion, friction: 0.0, growth_steps: 2000, relax_steps: 500},
           {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,
            stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,
            check_interval: 200, hold_samples: 2, max_steps: 8000},
           {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, bridges: true,
            stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,
            check_interval: 200, hold_samples: 2, max_steps: 8000},
           {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 1000, max_axial_strain: 0.01}]
vary:
  grid:
    stages.1.bridges: [true, false]
metrics: [stages.1.omega_w, stages.2.omega_w, stages.2.void_ratio, peak_q]
