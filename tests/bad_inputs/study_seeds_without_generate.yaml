# expect: 2 | study_seeds_without_generate.yaml:6: seeds = 1 is refused: a seed is particles.generate.seed, and the case's particles come from data_file | study {file} --out {tmp}/s
# Seeds over a base whose particles come from a data file: said as the seeds' fault
# (it was "particles.data_file cannot be combined with particles.generate", a line of
# the composed config: the audit of session 21, item 10).
base: study_seeds_base.yaml
seeds: [1, 2]
metrics: [peak_q]
