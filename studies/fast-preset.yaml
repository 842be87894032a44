# The fast preset (configs/fast.yaml) against full fidelity, at quickstart scale: the
# paper's dense wet sample (configs/paper/dense-20kPa.yaml: Table 1 material, toroidal
# bridges tabulated, 20 kPa suction, the paper's preparation and consolidation) with
# 2,000 particles, sheared to 10.5 %, two seeds each:
#   fidelity: 0.2 x Rayleigh, shearing at 50 /s (the paper configs; inertial number ~4e-4);
#   fast:     the knobs of configs/fast.yaml (0.4 x Rayleigh, 150 /s ramped in over 0.2 %:
#             inertial number ~1.3e-3).
# The errors of the fast cases against the fidelity ones (same seed), set against the
# seed-to-seed scatter, are the error stated at the top of configs/fast.yaml.
#
#   pendular study studies/fast-preset.yaml --out out/fast-preset
base: ../configs/paper/dense-20kPa.yaml
set:
  particles.generate.count: 2000
  stages.3.max_axial_strain: 0.105
  output.sample_interval: 2000
vary:
  zip:
    time_step.rayleigh_fraction: [0.2, 0.4]
    stages.3.strain_rate: [50, 150]
    stages.3.ramp_strain: [0, 0.002]
  seeds: [1, 2]
reference: {time_step.rayleigh_fraction: 0.2, stages.3.strain_rate: 50, stages.3.ramp_strain: 0, seed: 1}
metrics: [peak_q, axial_strain_at_peak, "q@0.05", "q@0.1", stages.1.void_ratio, "void_ratio@0.05", "void_ratio@0.1",
          "omega_s@0.05", "omega_w@0.05", "D_s_aniso@0.05", "D_w_aniso@0.05", "sff_p_error@0.05", "sff_q_error@0.05"]
