# Local damping for consolidation (issue 11, item 6): the quickstart (2,000 particles,
# dense, 20 kPa suction, 10 kPa, sheared to 10 %) with its isotropic consolidation
# (stage 1) integrated by velocity Verlet as shipped, or by Cundall's local damping
# (integrator local-damping, alpha 0.2 as YADE, 0.7 as PFC for static problems);
# preparation and shearing stay velocity Verlet. What it buys: the steps and the CPU time
# of consolidation (it ends on the equilibrium criteria); what it costs: the consolidated
# void ratio and what the shearing inherits (peak q, q at 5 %, the fabric), each set
# against the seed scatter of studies/speed-accuracy.yaml.
#
#   pendular study studies/consolidation-damping.yaml --out out/consolidation-damping
base: ../configs/quickstart.yaml
vary:
  grid:
    stages.1.integrator: [velocity-verlet, {model: local-damping, damping: 0.2}, {model: local-damping, damping: 0.7}]
reference: {stages.1.integrator: velocity-verlet}
metrics: [stages.1.void_ratio, stages.1.steps, stages.0.elapsed_cpu_s, stages.1.elapsed_cpu_s, stages.1.omega_s, peak_q, axial_strain_at_peak, "q@0.05",
          "void_ratio@0.05", "omega_s@0.05", "omega_w@0.05", "D_s_aniso@0.05"]
