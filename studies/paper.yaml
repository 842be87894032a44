# The paper's 14 runs (dense and loose x dry, 20, 50, 100, 200, 300, 700 kPa) from one
# base, configs/paper/base-dense.yaml; the loose sample is prepared with friction 0.9
# (stages.0.friction), the wet ones have tabulated toroidal bridges. Each case is the
# same scene as configs/paper/<density>-<suction>.yaml. About 20 min (dry) to 35 min
# (wet) per case at 2 threads on this 2-core machine (README, "Measured: the paper's
# runs"): checked by the tests with --check, never run in CI.
#
#   pendular study studies/paper.yaml --out out/paper [--jobs 1 --threads 2]
#   mpirun -n 15 pendular study studies/paper.yaml --out /shared/paper --mpi --threads 2
# (--jobs 2 --threads 1 runs two cases side by side at about the same rate on 2 cores:
# session 26, two dense wet runs side by side in 61-67 min each, against 31-36 min for
# one at two threads.)
base: ../configs/paper/base-dense.yaml
reference: {stages.0.friction: 0.0}
vary:
  - grid:                                # dry
      stages.0.friction: [0.0, 0.9]
  - grid:                                # wet
      stages.0.friction: [0.0, 0.9]
      bridge: [{model: tabulated, source: toroidal}]
      capillary.suction: [20 kPa, 50 kPa, 100 kPa, 200 kPa, 300 kPa, 700 kPa]
metrics: [stages.1.void_ratio, stages.2.void_ratio, peak_q, axial_strain_at_peak, critical_q, critical_e, "q@0.05", "omega_s@0.05",
          "omega_w@0.05", "D_s_aniso@0.05", "sff_p_error@critical", "sff_q_error@critical"]
