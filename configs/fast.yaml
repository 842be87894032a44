# The fast preset: the paper's dense dry run (configs/paper/dense-dry.yaml: 10,000
# particles, Table 1 material, the paper's preparation and consolidation, triaxial
# compression at 10 kPa to 35 %) with the two knobs the speed-accuracy study found
# worth moving:
#   time_step.rayleigh_fraction 0.4 (the paper configs: 0.2)  -> half the steps;
#   stages.3.strain_rate 150 /s     (the paper configs: 50)    -> a third of the
#                                     shearing steps (inertial number ~1.3e-3 against ~4e-4),
#   ramped in over the first 0.2 % of axial strain (stages.3.ramp_strain): started at
#   full speed, the axial walls send a stress wave through the paper-scale sample whose
#   q (18.7 kPa at 4e-6 strain) exceeded the material's peak (~14 kPa at ~2 %).
# Left as they are, because moving them buys nothing or costs accuracy: the table's 64
# points (16 points save 4 %), the Verlet skin (the default is the fastest; it changes no
# result), the particle count, the preparation and consolidation tolerances.
#
# MEASURED ERROR AND COST (this 2-core VM, 2026-12-15; README, "the fast preset at paper
# scale"). This file as it is, against configs/paper/dense-dry.yaml at full fidelity:
#   wall time 18.7 min against 1 h 42.5 min (5.5x faster; 2 threads);
#   e after consolidation 0.6316 (+0.1 %), peak q 14.07 kPa (+1.0 %; at 3.7 % against
#   2.4 %: a flat peak), critical q 9.62 kPa (+4.2 %, about the critical state's own
#   window-to-window fluctuation of 3 %), critical e 0.745 (+0.7 %).
# At quickstart scale, wet at 20 kPa (studies/fast-preset.yaml, 2,000 particles, the same
# two seeds each way, errors of fast against full fidelity): CPU time 0.26-0.32x;
#   peak q -3.0 / -1.9 %, q at 5 % -7.0 / -10.1 %, q at 10 % -2.5 / +2.1 %, e after
#   consolidation +0.7 / -0.4 %, e at 5 % -0.4 / -1.0 %, omega_s at 5 % -1.5 / -2.2 %,
#   omega_w at 5 % -0.2 / +0.6 %, D^s anisotropy at 5 % -6.8 / -5.0 %.
# So: densities, bridge counts and strengths within ~3 %; the pre-peak rise (q at 5 %)
# ~8 % low and the contact fabric ~6 % less anisotropic: shearing 3x faster is not
# quasi-static for the fabric. Use full fidelity for fabric and SFF studies.
#
# For another of the paper's runs, set its bridge and suction, e.g.
#   pendular run configs/fast.yaml --set bridge=tabulated --set capillary.suction=20kPa --out out/fast-20kPa
# (bridge tabulated from the toroid, as configs/paper/dense-20kPa.yaml), or a loose sample
# with --set particles.generate.solid_fraction=... as in configs/paper/base-loose.yaml.
base: paper/dense-dry.yaml
set:
  time_step.rayleigh_fraction: 0.4
  stages.3.strain_rate: 150
  stages.3.ramp_strain: 0.002
