# The paper's run: loose sample at constant suction 100 kPa (toroidal bridges, tabulated to
# max_error 1e-7 of the toroid, sized and logged at the start); otherwise base-loose.yaml.
base: base-loose.yaml
bridge: {model: tabulated, source: toroidal}
capillary: {suction: 100 kPa, surface_tension: 0.073 N/m, contact_angle: 0 deg}
