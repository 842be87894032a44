# The loose sample of the paper's runs: base-dense.yaml with the preparation friction
# 0.9 during radius expansion (e = 0.732 at 10 kPa in the paper).
base: base-dense.yaml
set:
  stages.0.friction: 0.9
