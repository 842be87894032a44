#include "hertz_mindlin.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pendular/error.hpp"
#include "pendular/numerics/cvode.hpp"
#include "pendular/numerics/gsl_solvers.hpp"
#include "pendular/registry.hpp"

namespace pendular::contact {

PENDULAR_REGISTER_PLUGIN(ContactLaw, HertzMindlin, "hertz-mindlin")

std::string HertzMindlin::summary() {
  return "Hertz normal force, Mindlin tangential spring with history, Coulomb friction, LIGGGHTS-type damping";
}

std::vector<ParameterSpec> HertzMindlin::parameters() {
  return {
      ParameterSpec::choice("damping", {"exact-restitution", "liggghts"})
          .defaults_to("exact-restitution")
          .described("exact-restitution: damping prefactor calibrated (CVODE + Brent) so that a normal impact "
                     "rebounds with the material's restitution at any speed; liggghts: LIGGGHTS' hertz/history "
                     "formula -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) (equal to the calibrated one to 1e-10)"),
  };
}

HertzMindlin::HertzMindlin(const ParameterSet& p) : exact_(p.choice("damping") == "exact-restitution") {}

// --- Calibration of the damping prefactor -------------------------------------------
//
// Normal impact of two spheres (relative coordinate delta, closing speed v at contact):
//   m* delta'' = -K delta^(3/2) - G delta^(1/4) delta',
//   K = (4/3) E* sqrt(R*),  G = A sqrt(2 E* m*) R*^(1/4)     (gamma_n = A sqrt(S_n m*)).
// Scale delta = L u, t = T tau with T = L / v (so u'(0) = 1) and L^(5/2) = m* v^2 / K
// (so that the elastic term has coefficient 1):
//   u'' = -u^(3/2) - c u^(1/4) u',   c = G L^(1/4) T / m* = G L^(5/4) / (m* v).
// Since L^(5/4) = v sqrt(m* / K), v cancels: c = G / sqrt(m* K) = A sqrt(2 / (4/3))
// = A sqrt(3/2), whatever the speed, radii, masses or moduli. The restitution
// e = -u'(tau_end), where u returns to 0, is therefore a function of A alone.
//
// u^(1/4) is singular at u = 0, at both ends of the impact. At the start the series
//   u  = tau - (16/45) c tau^(9/4) + (4/35) ((8/9) c^2 - 1) tau^(7/2) + O(tau^(19/4)),
//   u' = 1 - (4/5) c tau^(5/4) + (2/5) ((8/9) c^2 - 1) tau^(5/2) + O(tau^(15/4))
// gives the state at tau0 = 1e-6 (neglected terms ~1e-22). CVODE stops at u = eps =
// 1e-6 on the way out; there u ~ w (tau_end - tau) with w the exit speed, and over the
// rest u'' ~ c w^(5/4) s^(1/4) - (w s)^(3/2) (s the time left), so
//   u'(end) = u'(eps) + (4/5) c eps^(5/4) - (2/5) eps^(5/2) / w   (+ O(eps^(5/2))).

namespace {

constexpr double kStart = 1e-6;  // tau0 of the start series
constexpr double kStop = 1e-6;   // u at which CVODE stops on the way out
constexpr double kTauMax = 1e3;  // an impact not over by then: restitution 0 (overdamped creep)

}  // namespace

double HertzMindlin::dimensionless_restitution(double c) {
  if (c == 0.0) return 1.0;
  numerics::CvodeOptions opt;
  opt.rel_tol = 1e-12;
  opt.abs_tol = 1e-15;
  opt.max_steps = 2000000;
  opt.what = "the dimensionless damped Hertz impact (hertz-mindlin damping calibration)";
  numerics::CvodeIntegrator ode(
      2,
      [c](double, const double* y, double* yd) {
        const double u = y[0] > 0.0 ? y[0] : 0.0;
        yd[0] = y[1];
        yd[1] = -u * std::sqrt(u) - c * std::sqrt(std::sqrt(u)) * y[1];
      },
      opt);
  ode.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] - kStop; }, {-1});
  const double t0 = kStart;
  const double q = 8.0 / 9.0 * c * c - 1.0;
  const double y0[2] = {t0 - 16.0 / 45.0 * c * std::pow(t0, 2.25) + 4.0 / 35.0 * q * std::pow(t0, 3.5),
                        1.0 - 0.8 * c * std::pow(t0, 1.25) + 0.4 * q * std::pow(t0, 2.5)};
  ode.reset(t0, y0);
  const auto r = ode.advance(kTauMax);
  if (!r.root_found) return 0.0;
  const double w = -r.y[1];
  if (!(w > 0.0)) return 0.0;
  const double end = r.y[1] + 0.8 * c * std::pow(kStop, 1.25) - 0.4 * std::pow(kStop, 2.5) / w;
  return end < 0.0 ? -end : 0.0;
}

double HertzMindlin::calibrate(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw InputError("hertz-mindlin: the restitution must be in (0, 1], got " + std::to_string(e));
  if (e == 1.0) return 0.0;
  auto f = [e](double c) { return dimensionless_restitution(c) - e; };
  // Bracket: e(0) = 1 > e; double c until the restitution falls below e.
  double hi = 0.5;
  while (f(hi) > 0.0) {
    hi *= 2.0;
    if (hi > 64.0)
      throw InputError("hertz-mindlin: exact-restitution cannot reach a restitution of " + std::to_string(e) +
                       " (the damped Hertz impact creeps to rest instead); use a larger restitution");
  }
  const auto root = numerics::find_root_brent(f, 0.0, hi, 0.0, 1e-13, 200);
  const double err = std::fabs(f(root.x));
  if (!root.converged || err > 1e-10)
    throw RunError("hertz-mindlin: the damping calibration for restitution " + std::to_string(e) +
                   " did not converge (restitution error " + std::to_string(err) + ")");
  return root.x;
}

void HertzMindlin::prepare(const Material& m) {
  if (!(m.restitution > 0.0 && m.restitution <= 1.0))
    throw InputError("hertz-mindlin: material.restitution must be in (0, 1], got " + std::to_string(m.restitution));
  material_ = m;
  const double nu = m.poisson_ratio;
  e_star_ = m.youngs_modulus / (2.0 * (1.0 - nu * nu));
  g_star_ = m.shear_modulus() / (2.0 * (2.0 - nu));
  ratio_t_ = 2.0 * std::sqrt(g_star_ / e_star_);
  if (exact_) {
    if (calibrated_for_ != m.restitution) {
      prefactor_ = calibrate(m.restitution) / std::sqrt(1.5);
      calibrated_for_ = m.restitution;
    }
  } else {
    const double le = std::log(m.restitution);
    const double beta = le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
    prefactor_ = -2.0 * std::sqrt(5.0 / 6.0) * beta;
  }
  prepared_ = true;
}

ElasticPairConstants HertzMindlin::constants(double r_eff, double m_eff, double friction) const {
  if (!prepared_) throw std::logic_error("HertzMindlin: pair constants asked for before prepare()");
  ElasticPairConstants pc;
  pc.r_eff = r_eff;
  pc.m_eff = m_eff;
  pc.e_eff = e_star_;
  pc.g_eff = g_star_;
  pc.damping = prefactor_ * std::sqrt(2.0 * e_star_ * m_eff);
  pc.damping_ratio_t = 2.0 * std::sqrt(pc.g_eff / pc.e_eff);
  pc.friction = friction;
  return pc;
}

double HertzMindlin::critical_time_step(const ElasticPairConstants& pc, double v) const {
  if (!(v > 0.0)) throw std::invalid_argument("hertz-mindlin: critical_time_step needs a typical velocity above 0");
  const double dmax = std::pow(15.0 * pc.m_eff * v * v / (16.0 * pc.e_eff * std::sqrt(pc.r_eff)), 0.4);
  return 2.9432 * dmax / v / 20.0;
}

}  // namespace pendular::contact
