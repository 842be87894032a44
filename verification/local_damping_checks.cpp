// Verification of the `local-damping` integrator (Cundall's non-viscous local damping):
// one particle of the paper's size on a linear spring, in translation and in rotation,
// integrated through the registry's plugin with the force computed by this driver.
//
// Reference (closed form): from a turning point (v = 0) to the spring's rest position
// the force drives the motion and is reduced to (1 - alpha) F; from there to the next
// turning point it opposes the motion and is raised to (1 + alpha) F. The work balance
// of the two quarter periods gives the ratio of successive amplitudes
//   A_{n+1} / A_n = sqrt((1 - alpha) / (1 + alpha)),
// independent of mass, stiffness and amplitude. With alpha = 0 the scheme is velocity
// Verlet, bit for bit.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "checks.hpp"
#include "plugin_support.hpp"
#include "pendular/integrator.hpp"
#include "pendular/parameters.hpp"
#include "pendular/particles.hpp"
#include "pendular/registry.hpp"

namespace pendular::verification {
namespace {

constexpr double R = 1e-5;       // m, a paper particle
constexpr double RHO = 2500.0;   // kg/m^3
constexpr double K = 1.0e3;      // N/m, spring on the x position
constexpr double K_ROT = 1.0e-7; // N m/rad, spring on the rotation about z (angle integrated by the driver)

struct Decay {
  std::vector<double> ratios;  // successive amplitude ratios, translation
  std::vector<double> ratios_rot;
  std::vector<double> x;       // the trajectory (for the alpha = 0 comparison)
};

// `half_periods` half periods of the spring from x0 (and angle theta0), `steps_per_period` steps a period.
Decay oscillate(const Integrator& integ, int half_periods, int steps_per_period) {
  Particles p;
  p.add(0.0, 0.0, 0.0, R, RHO);
  const double m = 1.0 / p.inv_mass[0], inertia = 1.0 / p.inv_inertia[0];
  const double period = 2.0 * std::numbers::pi * std::sqrt(m / K);
  const double period_rot = 2.0 * std::numbers::pi * std::sqrt(inertia / K_ROT);
  // One time step serves both: the rotation's period is matched to the translation's
  // by the choice of K_ROT only roughly; the step resolves the shorter of the two.
  const double dt = std::min(period, period_rot) / steps_per_period;
  p.position.x[0] = 1e-7;  // 1 % of the radius
  double theta = 1e-3;     // rad
  auto forces = [&] {
    p.force.x[0] = -K * p.position.x[0];
    p.torque.z[0] = -K_ROT * theta;
  };
  forces();
  Decay d;
  // The turning points: where the velocity changes sign, the larger |x| of the two
  // steps around it (the extremum lies between them: an error of O((omega dt)^2)).
  double last_v = 0.0, last_w = 0.0, last_x = p.position.x[0], last_theta = theta;
  std::vector<double> peaks{std::fabs(last_x)}, peaks_rot{std::fabs(theta)};
  // Two half periods more than asked, so that the last turning point asked for is seen.
  const long steps = static_cast<long>(half_periods + 2) * (std::max(period, period_rot) / dt) / 2 + 1;
  for (long s = 0; s < steps; ++s) {
    integ.first_half(p, dt);
    theta += p.angular_velocity.z[0] * dt;  // spheres: the driver tracks the one angle it springs
    forces();
    integ.second_half(p, dt);
    d.x.push_back(p.position.x[0]);
    const double v = p.velocity.x[0], w = p.angular_velocity.z[0], x = p.position.x[0];
    if (last_v != 0.0 && (v > 0.0) != (last_v > 0.0)) peaks.push_back(std::max(std::fabs(x), std::fabs(last_x)));
    if (last_w != 0.0 && (w > 0.0) != (last_w > 0.0))
      peaks_rot.push_back(std::max(std::fabs(theta), std::fabs(last_theta)));
    last_v = v;
    last_w = w;
    last_x = x;
    last_theta = theta;
  }
  for (size_t k = 1; k < peaks.size() && static_cast<int>(k) <= half_periods; ++k)
    d.ratios.push_back(peaks[k] / peaks[k - 1]);
  for (size_t k = 1; k < peaks_rot.size() && static_cast<int>(k) <= half_periods; ++k)
    d.ratios_rot.push_back(peaks_rot[k] / peaks_rot[k - 1]);
  return d;
}

}  // namespace

void local_damping_checks(Suite& suite) {
  const int half_periods = 6;
  const std::vector<int> resolutions = {50, 200, 800};
  std::ostringstream md;
  md << "One paper particle (R = 0.01 mm) on a linear spring in translation and in rotation, integrated with "
        "`local-damping`; the amplitude ratio of successive half periods against the closed form "
        "sqrt((1 - alpha)/(1 + alpha)). Largest relative error over the first "
     << half_periods << " half periods.\n\n"
     << "| alpha | closed form | steps per period | ratio, translation (first) | largest error, translation | "
        "largest error, rotation |\n|---|---|---|---|---|---|\n";
  double worst_fine = 0.0;
  bool converges = true;
  bool all_ratios = true;
  for (double alpha : {0.1, 0.2, 0.5, 0.7}) {
    auto integ = plugin_by_name<Integrator>("local-damping", {"damping=" + num(alpha, 17)});
    const double exact = std::sqrt((1.0 - alpha) / (1.0 + alpha));
    double previous = 1e300;
    for (int n : resolutions) {
      const Decay d = oscillate(*integ, half_periods, n);
      if (d.ratios.size() < static_cast<size_t>(half_periods) || d.ratios_rot.size() < static_cast<size_t>(half_periods))
        all_ratios = false;
      double err = 0.0, err_rot = 0.0;
      for (double r : d.ratios) err = std::max(err, std::fabs(r / exact - 1.0));
      for (double r : d.ratios_rot) err_rot = std::max(err_rot, std::fabs(r / exact - 1.0));
      const double e = std::max(err, err_rot);
      converges = converges && e < previous;
      previous = e;
      if (n == resolutions.back()) worst_fine = std::max(worst_fine, e);
      md << "| " << alpha << " | " << num(exact, 8) << " | " << n << " | "
         << (d.ratios.empty() ? std::string("-") : num(d.ratios.front(), 8)) << " | " << num(100.0 * err, 3) << " % | "
         << num(100.0 * err_rot, 3) << " % |\n";
    }
  }
  suite.check_true("integrator.local-damping.half-periods", all_ratios,
                   "every run shows " + std::to_string(half_periods) +
                       " half periods in translation and in rotation (the damping does not stop the oscillator early)");
  suite.check_below("integrator.local-damping.amplitude-ratio", worst_fine, 0.01, "relative",
                    "largest |A_{n+1}/A_n / sqrt((1-alpha)/(1+alpha)) - 1| at 800 steps a period, alpha 0.1 ... 0.7, "
                    "translation and rotation");
  suite.check_true("integrator.local-damping.amplitude-ratio.converges", converges,
                   "the largest ratio error falls as the step shrinks (50, 200, 800 steps a period) for every alpha");

  // alpha = 0: velocity Verlet, bit for bit.
  const auto undamped = plugin_by_name<Integrator>("local-damping", {"damping=0"});
  const auto verlet = plugin_by_name<Integrator>("velocity-verlet");
  const Decay a = oscillate(*undamped, 4, 200), b = oscillate(*verlet, 4, 200);
  bool same = a.x.size() == b.x.size();
  for (size_t k = 0; same && k < a.x.size(); ++k) same = a.x[k] == b.x[k];
  suite.check_true("integrator.local-damping.zero-is-verlet", same,
                   "damping 0 gives velocity Verlet's trajectory bit for bit (" + std::to_string(a.x.size()) +
                       " steps)");

  // Cost per particle-step, 10^5 particles (one thread; this machine, noisy).
  Particles many;
  for (int k = 0; k < 100000; ++k) many.add(3e-5 * (k % 100), 3e-5 * ((k / 100) % 100), 3e-5 * (k / 10000), R, RHO);
  for (size_t k = 0; k < many.size(); ++k) many.force.x[k] = 1e-9 * static_cast<double>(k % 7) - 3e-9;
  auto cost = [&](const Integrator& integ) {
    const int reps = suite.quick() ? 20 : 100;
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) {
      integ.first_half(many, 1e-9);
      integ.second_half(many, 1e-9);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps /
           static_cast<double>(many.size());
  };
  const auto damped = plugin_by_name<Integrator>("local-damping", {"damping=0.2"});
  const double c_v = cost(*verlet), c_d = cost(*damped);
  md << "\nCost of one step's integration, 10^5 particles, one thread (this machine, noisy): velocity-verlet "
     << num(c_v * 1e9, 3) << " ns, local-damping " << num(c_d * 1e9, 3)
     << " ns per particle-step; the force loop costs ~300 ns per particle-step on the paper's sample, so the "
        "integrator's share stays a few per cent either way.\n";
  suite.section("Integrator: local-damping (Cundall's non-viscous damping)", md.str());
}

}  // namespace pendular::verification
