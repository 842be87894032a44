# Support file of the corpus (no "expect" line): a base whose set: section gives an
# isotropic stage max_steps out of range, for scene_over_base_set.yaml.
base: base.yaml
set:
  stages.1.max_steps: 0
