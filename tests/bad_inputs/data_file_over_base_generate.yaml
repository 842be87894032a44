# expect: 2 | data_file_over_base_generate.yaml:6: particles.data_file cannot be combined with particles.generate
# A key this scene adds to a section of its base: named with this file's line (it named
# `--set particles.data_file` before; the merge made the key).
base: base.yaml
particles:
  data_file: overlaps.data
