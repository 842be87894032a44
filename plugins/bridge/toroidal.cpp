#include "toroidal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pendular/error.hpp"
#include "pendular/numerics/chebyshev.hpp"
#include "pendular/registry.hpp"
#include "solution_branch.hpp"
#include "toroidal_geometry.hpp"

namespace pendular::bridge {

PENDULAR_REGISTER_PLUGIN(BridgeModel, ToroidalBridge, "toroidal")

std::string ToroidalBridge::summary() {
  return "toroidal bridge (circular meridian), gorge-method force Eq. (3); GSL or the paper's iteration";
}

std::vector<ParameterSpec> ToroidalBridge::parameters() {
  return {
      ParameterSpec::choice("solver", {"gsl", "paper"})
          .defaults_to("gsl")
          .described("gsl: Brent root of the gap equation on the physical branch; paper: the "
                     "half-filling-angle iteration of Appendix 1, kept inside the bracket of the physical bridge"),
      ParameterSpec::choice("radius_rule", {"effective", "exact"})
          .defaults_to("effective")
          .described("effective (default): both spheres of radius 2 R1 R2/(R1+R2), the paper's rule; exact: the "
                     "two-sphere toroid"),
      ParameterSpec::real("tolerance", "1")
          .defaults_to(1e-12)
          .at_least(1e-14)
          .at_most(1e-3)
          .described("either solver: stop when the filling angle is bracketed to this relative width (the "
                     "paper's 0.1 deg contact-angle rule is no bound on the error and is not used)"),
      ParameterSpec::choice("start", {"series", "bracket"})
          .defaults_to("series")
          .described("gsl solver: series (default): Newton's method from a per-pair Chebyshev series of the filling "
                     "angle made when the pair is made, falling back to the bracket; bracket: the bracketed root "
                     "every time"),
      ParameterSpec::integer("max_iterations")
          .defaults_to(10000.0)
          .at_least(1)
          .at_most(1e7)
          .described("iteration cap of either solver; a pair whose bridges could need more is refused, and a "
                     "bridge not converged within it is an error, never a value"),
  };
}

ToroidalBridge::ToroidalBridge(const ParameterSet& p)
    : paper_solver_(p.choice("solver") == "paper"),
      effective_rule_(p.choice("radius_rule") == "effective"),
      series_start_(p.choice("start") == "series"),
      rel_tol_(p.real("tolerance")),
      max_iterations_(p.integer("max_iterations")) {}

void ToroidalBridge::prepare(const CapillaryConditions& c, const RadiusRange&) {
  if (!(c.suction > 0.0)) throw BridgeError("the toroidal bridge needs a suction above 0 Pa");
  if (!(c.surface_tension > 0.0)) throw BridgeError("the toroidal bridge needs a surface tension above 0 N/m");
  if (!(c.contact_angle >= 0.0 && c.contact_angle < std::numbers::pi / 2))
    throw BridgeError("the toroidal bridge has no concave meniscus at a contact angle of 90 deg or more");
  c_ = c;
  s_over_t_ = c.suction / c.surface_tension;
  prepared_ = true;
}

void ToroidalBridge::model_radii(double r1, double r2, double& a, double& b) const {
  bridge_radii(effective_rule_, r1, r2, a, b);
}

BridgePair ToroidalBridge::pair(double r1, double r2) const {
  if (!prepared_) throw std::logic_error("ToroidalBridge::pair called before prepare()");
  double ra, rb;
  model_radii(r1, r2, ra, rb);
  const double theta = c_.contact_angle;
  auto gap = [&](double beta) { return toroidal_gap(ra, rb, beta, theta, s_over_t_); };
  // The fold lies where the arc still turns toward the neck (beta + theta < pi/2);
  // near contact, a small sphere beside a much larger one can be wrapped past its
  // equator, so the branch's far end is followed up to beta + theta = pi.
  const double hi = std::numbers::pi / 2 - theta;
  SolutionBranch br;
  try {
    br = locate_branch(gap, smallest_filling_angle(hi, s_over_t_, std::max(ra, rb)), hi * (1 - 1e-9), 48,
                       effective_rule_ ? hi * (1 - 1e-9) : (std::numbers::pi - theta) * (1 - 1e-9));
  } catch (const BridgeError& e) {
    throw BridgeError("toroidal bridge: " + std::string(e.what()) + ", for " +
                      pair_conditions(ra, rb, c_.suction, c_.surface_tension, theta));
  }
  BridgePair p;
  p.r1 = r1;
  p.r2 = r2;
  p.rupture_distance = br.rupture_distance;
  p.aux[0] = br.beta_fold;
  p.aux[1] = br.beta_end;
  p.aux[2] = br.gap_end;
  // Refuse a pair whose bridges the solver could fail to converge on, here (once per
  // pair, outside the force loop) rather than with an error at some later step.
  const long long need = iterations_needed(br.beta_fold, br.beta_end);
  if (max_iterations_ < need)
    // Bad input (exit 2): the configured bound cannot reach the configured tolerance.
    throw InputError("the toroidal bridge's max_iterations = " + std::to_string(max_iterations_) +
                      " is too few for the " + (paper_solver_ ? "paper iteration" : "root finder") +
                      " to reach tolerance " + num(rel_tol_) + " for radii " + num(r1) +
                      " m and " + num(r2) + " m; allowed: max_iterations >= " + std::to_string(need));
  if (series_start_ && !paper_solver_) {
    // The cached per-pair solution: the filling angle at the Chebyshev nodes in u,
    // each by the bracketed root (once per pair, not per step).
    static const numerics::ChebyshevFit fit(kSeriesTerms);
    double beta[kSeriesTerms];
    for (int k = 0; k < kSeriesTerms; ++k) {
      const double u = fit.node(k);
      const auto root = solve_on_branch(gap, br, br.rupture_distance * (1.0 - u * u), rel_tol_,
                                        static_cast<int>(max_iterations_));
      if (!root.converged) return p;  // no series: every evaluation brackets (and reports)
      beta[k] = root.x;
    }
    fit.fit(beta, p.series);
    p.series_terms = kSeriesTerms;
  }
  return p;
}

bool ToroidalBridge::solve_from_series(const BridgePair& p, double ra, double rb, double gap, double& beta,
                                       int& evals) const {
  const double inv = 1.0 / p.rupture_distance;
  const double u_target = std::sqrt(std::max(0.0, 1.0 - gap * inv));
  if (u_target < 1e-2) return false;  // within 1e-4 of rupture: u(beta) folds there
  beta = numerics::chebyshev_value(p.series, p.series_terms, u_target);
  const double slope = numerics::chebyshev_derivative(p.series, p.series_terms, u_target);  // d beta / d u
  if (!(slope > 0.0) || !std::isfinite(beta)) return false;
  for (int it = 0; it < 4; ++it) {
    if (!(beta > p.aux[0] && beta < p.aux[1])) return false;
    const double g = toroidal_gap(ra, rb, beta, c_.contact_angle, s_over_t_);
    ++evals;
    if (!std::isfinite(g)) return false;
    const double u = std::sqrt(std::max(0.0, 1.0 - g * inv));
    const double step = (u_target - u) * slope;
    beta += step;
    if (std::fabs(step) <= rel_tol_ * beta) return beta > p.aux[0] && beta < p.aux[1];
  }
  return false;
}

// A bound on the iterations either solver may need on the bracket [beta_fold,
// beta_end] to narrow it to tolerance x beta (beta >= beta_fold): the paper iteration
// halves the bracket at least every third iteration (see solve_paper); Brent's method
// needs at most the square of the bisections (Brent 1973, ch. 4).
long long ToroidalBridge::iterations_needed(double beta_fold, double beta_end) const {
  const double halvings = std::ceil(std::log2(std::max(1.0, (beta_end - beta_fold) / (rel_tol_ * beta_fold))));
  const long long k = static_cast<long long>(halvings) + 1;
  return paper_solver_ ? 3 + 3 * k : k * k;
}

BridgeState ToroidalBridge::state_at(double ra, double rb, double beta, double gap, double theta2) const {
  const ToroidalArc arc = arc_from_sphere1(ra, beta, c_.contact_angle, s_over_t_);
  const double L = ra + rb + gap;
  BridgeState s;
  s.exists = true;
  s.gap = gap;
  s.r_int = arc.r_int;
  s.r_ext = arc.r_ext;
  // Eq. (3): the gorge method, pressure deficit on the neck plus tension around it.
  s.force = c_.suction * std::numbers::pi * arc.r_int * arc.r_int + c_.surface_tension * 2.0 * std::numbers::pi * arc.r_int;
  s.filling_angle_1 = beta;
  s.filling_angle_2 = filling_angle_on_sphere2(arc, L, theta2);
  s.volume = toroidal_volume(arc, ra, beta, rb, s.filling_angle_2, L);
  return s;
}

BridgeState ToroidalBridge::evaluate(const BridgePair& p, double gap) const {
  gap = std::max(gap, 0.0);  // in contact: the bridge at D = 0 (paper, after Eq. 3)
  if (gap > p.rupture_distance) {
    BridgeState none;
    none.gap = gap;
    return none;
  }
  double ra, rb;
  model_radii(p.r1, p.r2, ra, rb);
  BridgeState s;
  if (paper_solver_) {
    s = solve_paper(p, ra, rb, gap);
  } else {
    SolutionBranch br;
    br.beta_fold = p.aux[0];
    br.beta_end = p.aux[1];
    br.gap_end = p.aux[2];
    br.rupture_distance = p.rupture_distance;
    int evals = 0;
    auto g = [&](double beta) {
      ++evals;
      return toroidal_gap(ra, rb, beta, c_.contact_angle, s_over_t_);
    };
    double beta = 0.0;
    if (!(p.series_terms > 0 && gap < p.rupture_distance && solve_from_series(p, ra, rb, gap, beta, evals))) {
      const auto root = solve_on_branch(g, br, gap, rel_tol_, static_cast<int>(max_iterations_));
      if (!root.converged)
        throw BridgeError("the toroidal bridge's root finder did not converge in max_iterations = " +
                          std::to_string(max_iterations_) + " at gap " + num(gap) +
                          " m; allowed: a larger max_iterations");
      beta = root.x;
    }
    s = state_at(ra, rb, beta, gap, c_.contact_angle);
    s.iterations = evals;
  }
  // Report filling angles in the caller's order (sphere 1 = r1).
  if (!effective_rule_ && p.r1 > p.r2) std::swap(s.filling_angle_1, s.filling_angle_2);
  return s;
}

// Appendix 1: start at beta = pi/2 on the smaller sphere; the arc through that point
// with the given suction is fixed by Eqs. (2) and (16); compare the contact angle it
// makes with sphere 2 against theta: no intersection or theta_2 < theta -> beta -=
// beta / (2 (n + 1)); theta_2 > theta -> beta += beta / (2 (n + 1)). n counts
// iterations from 1.
//
// The paper stops when |theta_2 - theta| < 0.1 deg. That rule does not bound the
// error of the answer: near the fold theta_2 hardly changes with beta, and the steps
// beta / (2 (n + 1)) shrink like 1/n, so the iteration either stops far from the
// bridge (4 % off in force at the paper's conditions, theta > 0) or, stepping past the
// fold onto the unstable branch, where every test says "decrease", runs away to
// beta -> 0 (forces off by up to 2,000 x). Kept here: the start, the test and the
// step; added, so that the result is the bridge to a stated tolerance:
// - every test is remembered as a bracket [lo, hi] of the physical bridge, begun at
//   the branch ends found by pair() (the fold, where the test says "increase" for any
//   D up to rupture, and the far end, where it says "decrease");
// - a step that would leave the bracket, or one taken while the bracket has not
//   halved over the last two iterations, is replaced by the bracket's midpoint, so the
//   bracket halves at least every third iteration;
// - it stops when the bracket is narrower than `tolerance` x beta (the same relative
//   tolerance on the filling angle as the root finder), and throws if max_iterations
//   comes first: an unconverged bridge is never returned.
BridgeState ToroidalBridge::solve_paper(const BridgePair& p, double ra, double rb, double gap) const {
  const double theta = c_.contact_angle, cos_theta = std::cos(theta);
  double lo = p.aux[0], hi = p.aux[1];
  const double gap_end = p.aux[2];
  if (gap >= p.rupture_distance) {
    BridgeState s = state_at(ra, rb, lo, gap, theta);
    s.iterations = 0;
    return s;
  }
  if (gap < gap_end)
    throw BridgeError("no bridge on the physical branch reaches gap " + num(gap) +
                      " m (the branch ends at " + num(gap_end) + " m)");
  // "increase" when the arc from sphere 1 at beta meets sphere 2 with a contact angle
  // above theta (cos below cos theta); "decrease" when it meets it below theta or
  // misses it. Compared as cosines: acos loses half the digits near theta = 0.
  auto increase = [&](double beta) {
    return cos_contact_angle_on_sphere2(arc_from_sphere1(ra, beta, theta, s_over_t_), rb, gap) < cos_theta;
  };
  double beta = std::numbers::pi / 2;
  // Bracket widths after the last three iterations (w[0] the latest).
  const double inf = std::numeric_limits<double>::infinity();
  double w[3] = {hi - lo, inf, inf};
  bool converged = false;
  long long n = 1;
  for (; n <= max_iterations_; ++n) {
    // The paper's start is tested where it is; later points are kept in the bracket.
    if (n > 1 && (!(beta > lo && beta < hi) || w[0] > 0.5 * w[2])) beta = 0.5 * (lo + hi);
    const bool up = increase(beta);
    if (beta > lo && beta < hi) (up ? lo : hi) = beta;
    w[2] = w[1];
    w[1] = w[0];
    w[0] = hi - lo;
    if (hi - lo <= rel_tol_ * hi) {
      converged = true;
      break;
    }
    const double step = beta / (2.0 * static_cast<double>(n + 1));
    beta += up ? step : -step;
  }
  if (!converged)
    throw BridgeError("the toroidal bridge's paper iteration did not converge in max_iterations = " +
                      std::to_string(max_iterations_) + " at gap " + num(gap) +
                      " m (filling angle known to [" + num(lo) + ", " + num(hi) +
                      "] rad, tolerance " + num(rel_tol_) + "); allowed: a larger max_iterations");
  BridgeState s = state_at(ra, rb, 0.5 * (lo + hi), gap, theta);
  s.iterations = static_cast<int>(n);
  return s;
}

}  // namespace pendular::bridge
