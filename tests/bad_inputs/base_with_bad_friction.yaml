# Support file of the corpus (no "expect" line): a base whose material.friction is out
# of range, for scene_over_bad_base.yaml: the error must name this file and line 5.
base: base.yaml
material:
  friction: -0.5
