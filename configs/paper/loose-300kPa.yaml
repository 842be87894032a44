# The paper's run: loose sample at constant suction 300 kPa (toroidal bridges, tabulated:
# error logged); otherwise base-loose.yaml.
base: base-loose.yaml
bridge: {model: tabulated, source: toroidal, points: 64, radius_points: 8}
capillary: {suction: 300 kPa, surface_tension: 0.073 N/m, contact_angle: 0 deg}
