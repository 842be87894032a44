# expect: 0 | run finished | run {file} --out {tmp}/out
# Huge finite coordinates (1e89 m in a box of +-1e90 m) crashed NeighborList::build (unchecked double -> int cell
# index). Now the cells are indexed without overflow; such a scene then runs
# as any run does; never a segfault. (Walls enabled: a servo stage without walls is
# refused since session 18.)
particles: {data_file: huge_coordinates.data}
threads: 1
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 50}
output: {sample_interval: 10, checkpoint_seconds: 0}
