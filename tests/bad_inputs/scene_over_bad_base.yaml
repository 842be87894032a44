# expect: 2 | base_with_bad_friction.yaml:5: material.friction = '-0.5' is refused (out of range)
# A value its base gave, named with the base's file and line (it named this file at the
# base's line before).
base: base_with_bad_friction.yaml
threads: 1
