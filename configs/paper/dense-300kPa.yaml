# The paper's run: dense sample at constant suction 300 kPa (toroidal bridges, tabulated to
# max_error 1e-7 of the toroid, sized and logged at the start); otherwise base-dense.yaml.
base: base-dense.yaml
bridge: {model: tabulated, source: toroidal}
capillary: {suction: 300 kPa, surface_tension: 0.073 N/m, contact_angle: 0 deg}
