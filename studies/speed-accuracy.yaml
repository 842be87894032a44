# The speed-accuracy study (issue 10, item 7): the quickstart's wet sample (2,000
# particles, dense, 20 kPa suction, 10 kPa lateral stress) with one knob moved at a
# time from the reference (the quickstart as shipped: tabulated toroidal bridges with
# 64 points, 0.2 x Rayleigh, strain rate 150 /s, i.e. inertial number ~1.3e-3, the
# default Verlet skin of 0.1 mean diameters), and 3 seeds at the reference point to
# set every error against the seed-to-seed scatter.
#
#   pendular study studies/speed-accuracy.yaml --out out/speed-accuracy
#
# 18 cases; every knob's list holds the reference value too, which is run once.
# Shearing goes to 10.5 % so that q@0.1 is interpolated between two rows at every
# strain rate and time step (the rows are up to 0.35 % of strain apart).
base: ../configs/quickstart.yaml
set:
  stages.2.max_axial_strain: 0.105
reference:
  bridge: {model: tabulated, source: toroidal, points: 64}
  time_step.rayleigh_fraction: 0.2
  stages.2.strain_rate: 150
  particles.generate.count: 2000
  neighbor.skin: 0
  seed: 1
vary:
  - seeds: [1, 2, 3]                     # the reference point, three seeds
  - seeds: [1]
    one_at_a_time:
      bridge:                            # the model: tabulated from toroidal (reference), the
        - {model: tabulated, source: toroidal, points: 64}        # root finder directly,
        - {model: toroidal}                                      # tabulated from the exact
        - {model: tabulated, source: young-laplace, points: 64}  # meniscus; 16 table points
        - {model: tabulated, source: toroidal, points: 16}
        - {model: tabulated, source: young-laplace, points: 16}
      time_step.rayleigh_fraction: [0.1, 0.2, 0.4]
      # Inertial number ~2.6e-4, 5.2e-4, 1.3e-3, 2.0e-3, 4.0e-3 (I ~ 8.7e-6 s x rate here).
      stages.2.strain_rate: [30, 60, 150, 230, 460]
      particles.generate.count: [1000, 2000, 4000]
      # Verlet skin [m]: 0 is the default, 0.1 x the mean diameter (2 um).
      neighbor.skin: [0, 1e-6, 4e-6, 8e-6]
metrics: [peak_q, axial_strain_at_peak, "q@0.05", "q@0.1", stages.1.void_ratio, "void_ratio@0.05", "void_ratio@0.1",
          "omega_s@0.05", "omega_w@0.05", "D_s_aniso@0.05", "D_w_aniso@0.05", "sff_p_error@0.05", "sff_q_error@0.05"]
# (No critical_q, critical_e: a 10.5 % test has no critical state, which needs 30 %; the
# table would leave them blank with that reason.)
