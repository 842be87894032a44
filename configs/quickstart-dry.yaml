# Quickstart, dry twin: the same sample and protocol as quickstart.yaml without water
# (bridge: none; the capillary section removed), prepared dense, consolidated to 10 kPa
# and sheared to 10 % axial strain. See quickstart.yaml for the relaxed fidelity.
base: quickstart.yaml
bridge: none
capillary: ~
