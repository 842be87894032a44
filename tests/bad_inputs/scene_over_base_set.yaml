# expect: 2 | base_with_bad_set.yaml:5: stages[1].max_steps = '0' is refused (out of range)
# A value its base's set: section gave, named with the base's file and line.
base: base_with_bad_set.yaml
threads: 1
