// Verification of the `cvode` reference integrator (issue 11, item 6) through the
// engine itself (Simulation::step with the plugin, forces by the scene's contact law
// and bridge model), on two paper particles (R = 0.01 mm, Table 1 material,
// frictionless), against velocity Verlet at the scene's step (0.2 x Rayleigh) and at a
// 16x smaller one:
// - a dry head-on impact at 0.05 m/s (Hertz-Mindlin, e = 0.2): the restitution;
// - a wet approach (20 kPa, tabulated toroidal bridge): two spheres at rest at half
//   the rupture distance, pulled together by the bridge: where they are when the
//   first one has moved a given distance (the time), and the closing speed there.
// Velocity Verlet is second order: at dt/16 its error is 1/256 of that at dt, so the
// fine Verlet run and CVODE must agree to well within the scene step's error, and
// that error, measured against CVODE, is what the reference is for. Costs: force
// evaluations per step and wall time against velocity Verlet.
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "checks.hpp"
#include "plugin_support.hpp"
#include "integrator/cvode_reference.hpp"
#include "pendular/error.hpp"
#include "pendular/material.hpp"
#include "pendular/registry.hpp"
#include "pendular/simulation.hpp"

namespace pendular::verification {
namespace {

constexpr double R = 1e-5;

Material frictionless() {
  Material m;  // Table 1
  m.friction = 0.0;
  return m;
}

std::unique_ptr<Simulation> two_spheres(const std::string& integrator, bool wet, double gap, double v, double dt,
                                        const std::vector<std::string>& sets = {},
                                        const Material& material = frictionless()) {
  Particles p;
  const double rho = Material{}.density;
  p.add(-R - 0.5 * gap, 0, 0, R, rho);
  p.add(R + 0.5 * gap, 0, 0, R, rho);
  p.velocity.x[0] = 0.5 * v;
  p.velocity.x[1] = -0.5 * v;
  SimulationModels m;
  m.contact = plugin_by_name<ContactLaw>("hertz-mindlin");
  m.bridge = plugin_by_name<BridgeModel>(wet ? "tabulated" : "none");
  m.integrator = plugin_by_name<Integrator>(integrator, sets);
  const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
  WallBox w = WallBox::cube(lo, hi);
  w.enabled = false;
  SimulationOptions o;
  o.time_step = dt;
  o.threads = 1;
  return std::make_unique<Simulation>(std::move(p), w, material, std::move(m),
                                      CapillaryConditions{20e3, 0.073, 0.0}, o);
}

struct Outcome {
  double value = 0.0;   // restitution, or time to the travel mark [s]
  double speed = 0.0;   // closing speed at the mark [m/s] (wet)
  long steps = 0;
  double wall_s = 0.0;
  long evaluations = 0;  // cvode: right-hand sides
};

// Dry: steps until the spheres separate after touching; restitution.
Outcome impact(const std::string& integrator, double dt, const std::vector<std::string>& sets = {}) {
  const double v = 0.05;
  auto sim = two_spheres(integrator, false, 0.37 * v * dt, v, dt, sets);
  const auto t0 = std::chrono::steady_clock::now();
  bool touched = false;
  Outcome o;
  for (long s = 0; s < 10000000; ++s) {
    sim->step();
    ++o.steps;
    const Particles& p = sim->particles();
    const double gap = p.position.x[1] - p.position.x[0] - 2 * R;
    if (gap < 0) touched = true;
    if (touched && gap > 0) {
      o.value = (p.velocity.x[1] - p.velocity.x[0]) / v;
      break;
    }
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (auto* c = dynamic_cast<const integrator::CvodeReference*>(&sim->integrator())) o.evaluations = c->force_evaluations();
  return o;
}

// Wet: from rest at half the rupture distance, until each sphere has moved `travel`
// (before they touch): the time (interpolated within the step) and the closing speed.
Outcome approach(const std::string& integrator, double dt, double gap0, double travel) {
  auto sim = two_spheres(integrator, true, gap0, 0.0, dt);
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  double x_prev = sim->particles().position.x[0], v_prev = 0.0, w_prev = 0.0, t_prev = 0.0;
  const double x_mark = x_prev + travel;
  for (long s = 0; s < 10000000; ++s) {
    sim->step();
    ++o.steps;
    const Particles& p = sim->particles();
    const double x = p.position.x[0], v = p.velocity.x[0], w = p.velocity.x[0] - p.velocity.x[1];
    if (x >= x_mark) {
      // The crossing inside the step on the cubic Hermite through both ends' positions
      // and velocities (error O(dt^4), where a straight line's, O(dt^2), would exceed
      // the fine run's own error), by bisection; the closing speed linearly there.
      const double h = sim->time() - t_prev;
      auto hermite = [&](double f) {
        const double f2 = f * f, f3 = f2 * f;
        return (2 * f3 - 3 * f2 + 1) * x_prev + (f3 - 2 * f2 + f) * h * v_prev + (-2 * f3 + 3 * f2) * x +
               (f3 - f2) * h * v;
      };
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 60; ++it) (hermite(0.5 * (lo + hi)) < x_mark ? lo : hi) = 0.5 * (lo + hi);
      const double f = 0.5 * (lo + hi);
      o.value = t_prev + f * h;
      o.speed = w_prev + f * (w - w_prev);
      break;
    }
    x_prev = x;
    v_prev = v;
    w_prev = w;
    t_prev = sim->time();
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (auto* c = dynamic_cast<const integrator::CvodeReference*>(&sim->integrator())) o.evaluations = c->force_evaluations();
  return o;
}

}  // namespace

void cvode_integrator_checks(Suite& suite) {
  const double dt = 0.2 * rayleigh_time_step(frictionless(), R);
  // Dry impact.
  // The law's damping is calibrated (CVODE + Brent, once) so that a normal impact
  // restitutes exactly e: the analytical reference of the impact.
  const double e = frictionless().restitution;
  const Outcome ref = impact("cvode", dt), loose = impact("cvode", dt, {"rel_tol=1e-10", "abs_tol=1e-12"});
  const Outcome vv = impact("velocity-verlet", dt), fine = impact("velocity-verlet", dt / 16);
  const double err_ref = std::fabs(ref.value / e - 1), err_loose = std::fabs(loose.value / e - 1);
  const double err_vv = std::fabs(vv.value / ref.value - 1), err_fine = std::fabs(fine.value / ref.value - 1);
  suite.check_below("integrator.cvode.impact-restitution", err_ref, 1e-6, "relative",
                    "dry head-on impact at 0.05 m/s through the engine, Hertz-Mindlin calibrated to e = " + num(e) +
                        ", frictionless, dt = 0.2 x Rayleigh = " + num(dt * 1e9, 4) + " ns: cvode (defaults, rel_tol "
                        "1e-12) restitutes " + num(ref.value, 12) + ", " + num(static_cast<double>(ref.evaluations) / ref.steps, 3) +
                        " force evaluations per step, " + num(ref.wall_s / vv.wall_s, 3) +
                        "x velocity Verlet's wall time; at rel_tol 1e-10 it is " + num(err_loose, 3) +
                        " off (the contact's onset is a kink in the right-hand side)");
  suite.check_below("integrator.cvode.verlet-restitution-error", err_vv, 0.05, "relative",
                    "velocity Verlet on the same impact against cvode: " + num(err_vv, 3) + " at dt, " +
                        num(err_fine, 3) + " at dt/16 (ratio " + num(err_vv / err_fine, 3) +
                        ": first order, since the damping force acts with the half-step velocity)");
  // Wet approach: the bridge's pull alone (no contact yet).
  auto bridge = plugin_by_name<BridgeModel>("tabulated");
  bridge->prepare({20e3, 0.073, 0.0}, {R, R});
  const double gap0 = 0.5 * bridge->rupture_distance(R, R), travel = 0.2 * gap0;
  const Outcome wr = approach("cvode", dt, gap0, travel), wv = approach("velocity-verlet", dt, gap0, travel),
                wf = approach("velocity-verlet", dt / 16, gap0, travel);
  const double terr_fine = std::fabs(wf.value / wr.value - 1), verr_fine = std::fabs(wf.speed / wr.speed - 1);
  suite.check_below("integrator.cvode.bridge-approach-vs-fine-verlet", std::max(terr_fine, verr_fine), 5e-7,
                    "relative",
                    "two spheres from rest at half the rupture distance (20 kPa, tabulated toroid), each until it has "
                    "moved 0.1 of the gap: time " + num(wr.value * 1e9, 10) + " ns and closing speed " +
                        num(wr.speed, 10) + " m/s by cvode, against velocity Verlet at dt/16 (time " +
                        num(terr_fine, 3) + ", speed " + num(verr_fine, 3) + " off); at dt velocity Verlet is off by " +
                        num(std::fabs(wv.value / wr.value - 1), 3) + " in time and " +
                        num(std::fabs(wv.speed / wr.speed - 1), 3) + " in speed; cvode: " +
                        num(static_cast<double>(wr.evaluations) / wr.steps, 3) + " force evaluations per step");
  // Refused where friction acts: the tangential history is not a state of its ODE.
  bool refused = false;
  try {
    two_spheres("cvode", false, 0.01 * R, 0.0, dt, {}, Material{})->step();  // Table 1: friction 0.5
  } catch (const InputError&) {
    refused = true;
  }
  suite.check_true("integrator.cvode.refuses-friction", refused,
                   "a scene with friction 0.5 and the cvode integrator is refused at its first step with an input error");
}

}  // namespace pendular::verification
