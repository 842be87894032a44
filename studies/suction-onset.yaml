# When is suction applied? The paper does not say in words; its one void ratio per
# density for all suctions says one sample, wetted (configs/paper/ do so since session
# 26). The quickstart has the bridges act from consolidation on, so a wet dense sample
# consolidates looser (e 0.683 against 0.631 dry at paper scale) and the wet/dry
# strength ratio mixes density with suction. Here both protocols, at quickstart scale
# (2,000 particles, dense, 10 kPa), dry and at 20 and 200 kPa:
#   stages.1.bridges: true   bridges from consolidation on (as shipped);
#   stages.1.bridges: false  consolidated dry to 10 kPa, then wetted at 10 kPa and
#                            re-equilibrated (stage 2: the servo holds 10 kPa with the
#                            bridges on until the equilibrium criteria hold again).
# Stage 2 is the same in both protocols; after a wet consolidation it is already in
# equilibrium and ends after its hold checks.
#
#   pendular study studies/suction-onset.yaml --out out/suction-onset
base: ../configs/quickstart.yaml
set:
  stages: [{type: radius-expansion, friction: 0.0, growth_steps: 20000, relax_steps: 5000},
           {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 100, friction_after: 0.5,
            stress_tolerance: 0.02, unbalanced_force_tolerance: 0.05, kinetic_energy_tolerance: 1e-4,
            check_interval: 500, hold_samples: 3, max_steps: 300000},
           {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 100, bridges: true,
            stress_tolerance: 0.02, unbalanced_force_tolerance: 0.05, kinetic_energy_tolerance: 1e-4,
            check_interval: 500, hold_samples: 3, max_steps: 300000},
           {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 150, max_axial_strain: 0.10}]
reference: {bridge: none, stages.1.bridges: true}
vary:
  - grid:
      bridge: [none]
  - grid:
      bridge: [{model: tabulated, source: toroidal}]
      capillary.suction: [20 kPa, 200 kPa]
      stages.1.bridges: [true, false]
metrics: [stages.1.void_ratio, stages.2.void_ratio, stages.2.omega_s, stages.2.omega_w, peak_q, axial_strain_at_peak,
          "q@0.05", "void_ratio@0.05", "omega_s@0.05", "omega_w@0.05"]
# (No critical_q, critical_e: these tests stop short of the 30 % a critical state needs,
# and the table would leave them blank with that reason.)
