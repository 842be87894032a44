# expect: 2 | data_diameter_huge.data: atom id 7 has the diameter 1e+300 m; allowed: a diameter in m in [1e-09, 10]
# A diameter of 1e300 m in a data file (infinite mass, segfault in the cell list).
particles: {data_file: data_diameter_huge.data}
stages: [{type: isotropic-compression, stress: 10 kPa, max_steps: 10}]
