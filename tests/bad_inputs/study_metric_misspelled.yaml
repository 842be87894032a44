# expect: 2 | metrics[1] = 'peak_qq' is no number of summary.json; allowed: one of particles, | study {file} --out {tmp}/s --list
# A misspelled summary metric is refused when the study is read (it passed --check and
# became an empty column after the whole study ran: the CLI audit).
base: base.yaml
vary:
  grid:
    time_step.rayleigh_fraction: [0.1, 0.2]
metrics: [peak_q, peak_qq]
