# expect: 2 | study_set_data_file_over_generate.yaml:6: set.particles.data_file cannot be combined with particles.generate | study {file} --out {tmp}/s
# The study's own set: gives data_file over a base that generates its packing: named by
# the study file's line (it named a line of the composed config, in --check a file
# already removed: the audit of session 21, item 10).
base: base.yaml
set: {particles.data_file: overlaps.data}
metrics: [peak_q]
