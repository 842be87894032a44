# expect: 2 | outside_box.data:13: atom id 2 has z = 0.00029999999999999997 is outside the box
# An atom outside its data file's box crashed the neighbour search while stepping; it is
# refused at load (and so by --check), with the file, line and atom id.
particles: {data_file: outside_box.data}
stages:
  - {type: isotropic-compression, stress: 10 kPa, max_steps: 10}
