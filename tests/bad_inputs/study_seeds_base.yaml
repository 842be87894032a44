# Support file of the corpus (no "expect" line): base.yaml with its particles read from
# a data file (never read here: the study refuses its seeds before any run).
base: base.yaml
particles: {generate: ~, data_file: overlaps.data}
