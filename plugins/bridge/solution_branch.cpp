#include "solution_branch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pendular/error.hpp"

namespace pendular::bridge {

double smallest_filling_angle(double hi, double suction_over_tension, double r_max) {
  const double kr = suction_over_tension * r_max;
  const double estimate = std::cbrt(std::sin(hi)) * std::pow(kr, -2.0 / 3.0);
  const double lo = std::min(hi * 1e-6, 1e-3 * estimate);
  return lo > 0.0 ? lo : std::numeric_limits<double>::min();
}

std::string pair_conditions(double ra, double rb, double suction, double tension, double theta_rad) {
  return "radii " + num(ra) + " m and " + num(rb) + " m, S = " + num(suction) + " Pa, T = " + num(tension) +
         " N/m, theta = " + num(theta_rad * 180.0 / M_PI) + " deg (S R / T = " + num(suction * std::max(ra, rb) / tension) +
         " with R the larger radius)";
}

SolutionBranch locate_branch(const GapOfFillingAngle& gap, double beta_lo, double beta_hi, int scan_points,
                             double end_limit) {
  end_limit = std::max(end_limit, beta_hi);
  SolutionBranch b;
  int evals = 0;
  auto g = [&](double beta) {
    ++evals;
    return gap(beta);
  };
  // Coarse scan, then zoom on the best sample until it has finite neighbours on
  // both sides that are lower (a bracketing triple for Brent's minimiser).
  double a = beta_lo, c = beta_hi;
  double x0 = 0, x1 = 0, x2 = 0, g1 = -std::numeric_limits<double>::infinity();
  bool bracketed = false;
  bool at_lower_end = false;  // the best sample is the first one above beta_lo
  std::vector<double> xs, gs;
  for (int zoom = 0; zoom < 12 && !bracketed; ++zoom) {
    xs.assign(scan_points, 0.0);
    gs.assign(scan_points, 0.0);
    int best = -1;
    for (int i = 0; i < scan_points; ++i) {
      xs[i] = a + (c - a) * (i + 0.5) / scan_points;
      gs[i] = g(xs[i]);
      if (std::isfinite(gs[i]) && (best < 0 || gs[i] > gs[best])) best = i;
    }
    if (best < 0) {
      if (zoom == 0)
        throw BridgeError("no meniscus exists for any filling angle in (" + std::to_string(beta_lo) + ", " +
                          std::to_string(beta_hi) + ") rad at these conditions");
      break;
    }
    const bool left_ok = best > 0 && std::isfinite(gs[best - 1]) && gs[best - 1] <= gs[best];
    const bool right_ok = best + 1 < scan_points && std::isfinite(gs[best + 1]) && gs[best + 1] <= gs[best];
    x1 = xs[best];
    g1 = gs[best];
    at_lower_end = best == 0 && a == beta_lo;
    if (left_ok && right_ok) {
      x0 = xs[best - 1];
      x2 = xs[best + 1];
      bracketed = true;
    } else {
      a = best > 0 ? xs[best - 1] : a;
      c = best + 1 < scan_points ? xs[best + 1] : c;
      if (best + 1 == scan_points && zoom == 0 && !right_ok) {
        // Maximum at the upper end of the domain: the branch has no fold inside it.
        const double ge = g(beta_hi - 1e-9 * (beta_hi - beta_lo));
        if (std::isfinite(ge) && ge >= g1)
          throw BridgeError("the bridge solution branch has no fold below the largest filling angle");
      }
    }
  }
  if (!bracketed && at_lower_end)
    throw BridgeError("the bridge solution branch's largest gap lies at the smallest filling angle searched (" +
                      num(beta_lo) + " rad): its fold, the rupture distance, is below it at these conditions");
  if (bracketed && !(g1 > std::max(gap(x0), gap(x2)))) {
    // Flat to round-off: the best sample is the fold.
    bracketed = false;
    evals += 2;
  }
  if (bracketed) {
    const auto m = numerics::minimize_brent([&](double beta) { return -g(beta); }, x0, x1, x2, 1e-13, 1e-15, 200);
    b.beta_fold = m.x;
    b.rupture_distance = -m.fx;
  } else {
    b.beta_fold = x1;
    b.rupture_distance = g1;
  }
  // The far end: the first point past the fold where the gap is <= 0 (the bridge at
  // contact is then inside the bracket), else the upper end of the domain.
  b.beta_end = end_limit;
  b.gap_end = std::numeric_limits<double>::quiet_NaN();
  const int n = 64;
  for (int i = 1; i <= n; ++i) {
    const double beta = i == n ? end_limit - 1e-12 * (end_limit - beta_lo)
                               : b.beta_fold + (end_limit - b.beta_fold) * (static_cast<double>(i) / n);
    const double ge = g(beta);
    if (!std::isfinite(ge)) break;
    b.beta_end = beta;
    b.gap_end = ge;
    if (ge <= 0.0) break;
  }
  if (!std::isfinite(b.gap_end)) {
    b.beta_end = b.beta_fold;
    b.gap_end = b.rupture_distance;
  }
  b.evaluations = evals;
  return b;
}

numerics::RootResult solve_on_branch(const GapOfFillingAngle& gap, const SolutionBranch& branch, double D,
                                     double rel_tol, int max_iterations) {
  if (D >= branch.rupture_distance) return {branch.beta_fold, 0, true};
  if (D < branch.gap_end)
    throw BridgeError("no bridge on the physical branch reaches gap " + num(D) + " m (the branch ends at " +
                      num(branch.gap_end) + " m)");
  if (D == branch.gap_end) return {branch.beta_end, 0, true};
  return numerics::find_root_brent([&](double beta) { return gap(beta) - D; }, branch.beta_fold, branch.beta_end,
                                   rel_tol, 1e-15, max_iterations);
}

}  // namespace pendular::bridge
