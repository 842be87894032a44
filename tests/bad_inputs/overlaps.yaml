# expect: 0 | overlap a neighbour by more than 5 % of the smaller radius (1 pairs; deepest 200 %
# A data file with 99.5 % overlaps (here: centres 0.5 % of a radius apart) ran without a word: it now
# warns loudly with the numbers.
particles: {data_file: overlaps.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
