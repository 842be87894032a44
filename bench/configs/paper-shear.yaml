# bench/paper-shear.sh, the shearing figure: the same sample and engine as
# paper-fixed.yaml, sheared as configs/paper/dense-dry.yaml shears (servo-controlled
# lateral walls with integral action, 50 /s, the paper's statistics on every sampled
# row, its sample interval and checkpoints every 60 s): the runner's per-step work.
# The script sets max_axial_strain for the number of steps it times.
base: paper-fixed.yaml
statistics: [stress-decomposition, coordination, fabric, force-fabric, independence, sff]
stages:
  - type: triaxial-compression
    lateral_stress: 10 kPa
    servo_integral_steps: 20000
    strain_rate: 50
    max_axial_strain: 0.001
output:
  sample_interval: 5000
  # A paper run's shearing writes a row every 5000 steps, plus 12 log-spaced rows in
  # its first 5000 steps (a one-off cost of ~12 statistics samples per run, README).
  # The bench times steady shearing: one row per sample interval, as a run's millions
  # of shearing steps see it.
  shear_start_rows: 0
  snapshot_interval: 500000
  checkpoint_seconds: 60
