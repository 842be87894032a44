# expect: 2 | box_volume_overflow.data: the box (lines 6 to 8) has a volume that is not a finite number
# A box of +-1e300 m gave an infinite volume and void ratio.
particles: {data_file: box_volume_overflow.data}
stages: [{type: isotropic-compression, stress: 10 kPa, max_steps: 10}]
