# The paper's run: dense sample at constant suction 50 kPa (toroidal bridges, tabulated:
# error logged); otherwise base-dense.yaml.
base: base-dense.yaml
bridge: {model: tabulated, source: toroidal, points: 64, radius_points: 8}
capillary: {suction: 50 kPa, surface_tension: 0.073 N/m, contact_angle: 0 deg}
