#pragma once
// The stress servo shared by the stages: a proportional(-integral) controller with
// saturation that moves a pair of opposite walls symmetrically so that the boundary
// stress on that axis approaches its target. v = clamp(gain v_max (e + I), -v_max,
// v_max) with e = (sigma - target) / target, outward when the stress is too high, and
// I the optional integral term. With v_max = rate_max * L / 2 the strain rate never
// exceeds rate_max, which keeps the inertial number bounded.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "pendular/walls.hpp"

namespace pendular::stage {

// Exponential moving average of the measured stresses: a few hundred particles give a
// wall stress that fluctuates by tens of per cent from step to step, and a servo that
// chases those fluctuations drives the walls into oscillation.
struct StressFilter {
  double value[3] = {0, 0, 0};
  bool primed = false;
  void update(const double sigma[3], double steps) {
    const double a = steps > 1 ? 1.0 / steps : 1.0;
    for (int k = 0; k < 3; ++k) value[k] = primed ? value[k] + a * (sigma[k] - value[k]) : sigma[k];
    primed = true;
  }
};

// With integral action: a sample that creeps under its walls (a frictionless
// packing held at its target) needs a steady wall speed, which a proportional servo
// only gives with a steady stress error. The integral of the relative error over
// `integral_steps` steps supplies it. It accumulates only while the proportional part
// alone does not saturate the walls (no wind-up during the approach at full speed),
// and is limited to what saturates them by itself.
inline void servo_axis_pi(WallBox& w, int axis, double sigma, double target, double rate_max, double gain,
                          double integral_steps, double& integral) {
  const double err = (sigma - target) / target;
  if (integral_steps > 0 && std::fabs(gain * err) < 1.0)
    integral = std::clamp(integral + err / integral_steps, -1.0 / gain, 1.0 / gain);
  const double vmax = rate_max * 0.5 * w.length(axis);
  const double v = std::clamp(gain * vmax * (err + (integral_steps > 0 ? integral : 0.0)), -vmax, vmax);
  w.upper(axis).velocity = v;
  w.lower(axis).velocity = -v;
}

inline void stop_walls(WallBox& w) {
  for (auto& wall : w.walls) wall.velocity = 0.0;
}

// Stage state as "key=value;key=value" text (checkpoints).
inline std::string encode_state(const std::map<std::string, double>& kv) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& [k, v] : kv) os << k << '=' << v << ';';
  return os.str();
}

inline std::map<std::string, double> decode_state(const std::string& s) {
  std::map<std::string, double> kv;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ';');) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) kv[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
  }
  return kv;
}

}  // namespace pendular::stage
