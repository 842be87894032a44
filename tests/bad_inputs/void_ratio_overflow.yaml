# expect: 2 | gives a void ratio that overflows a double
# A box of +-1e100 m (8e300 m^3, finite) around one sphere: e = inf in every row and
# in the log (an audit of session 18).
particles: {data_file: void_ratio_overflow.data}
stages: [{type: isotropic-compression, stress: 10 kPa, max_steps: 10}]
