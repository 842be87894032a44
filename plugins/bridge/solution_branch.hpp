#pragma once
// The physical solution branch of a constant-suction bridge.
//
// At fixed suction S, tension T and contact angle theta, the meniscus that leaves
// sphere 1 (the smaller one) at half-filling angle beta is fixed; there is at most
// one centre distance at which sphere 2 meets it with the contact angle. So the
// bridges of a pair form a one-parameter family gap(beta). As beta grows from 0,
// gap(beta) rises to a maximum and falls again. The maximum is the fold of the
// solution branch: the rupture distance (no bridge exists at a larger gap). For a gap
// below it there are two bridges; the one with the larger filling angle is the
// physical one: it is the branch that continues to the bridge at contact (D = 0, the
// only solution there), it carries the larger volume and neck, and it is the stable
// one at constant pressure, while the small-angle branch ends with the neck pinched
// off (r_int -> 0) and is unstable. Both the toroidal and the Young-Laplace models
// use this construction; only gap(beta) differs.
#include <cstdio>
#include <functional>
#include <string>

#include "pendular/numerics/gsl_solvers.hpp"

namespace pendular::bridge {

// A number for an error sentence, in its own scale ("1e-12", "3.2e-07"), where
// std::to_string prints "0.000000".
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The radii a bridge is built on: the paper's effective radius 2 R1 R2 / (R1 + R2) for
// both spheres, or the real pair with sphere 1 the smaller (the meniscus is shot from it).
inline void bridge_radii(bool effective_rule, double r1, double r2, double& a, double& b) {
  if (effective_rule) {
    a = b = 2.0 * r1 * r2 / (r1 + r2);
  } else {
    a = r1 < r2 ? r1 : r2;
    b = r1 < r2 ? r2 : r1;
  }
}

struct SolutionBranch {
  double beta_fold = 0.0;         // filling angle at the fold [rad]
  double rupture_distance = 0.0;  // gap at the fold [m]
  double beta_end = 0.0;          // largest filling angle searched, gap(beta_end) <= 0 if reachable
  double gap_end = 0.0;           // gap(beta_end)
  int evaluations = 0;            // gap(beta) evaluations spent
};

using GapOfFillingAngle = std::function<double(double)>;  // NaN where no meniscus exists

// The lower end of the fold search for a pair with larger radius r_max, filling angles
// up to hi = pi/2 - theta and k = S / T. For k R >> 1 the toroid expanded in small beta
// has gap ~ 2 cos(theta) / k - 2 (1 + c) cos(theta) / (k^2 R beta) - R beta^2, whose
// maximum, the fold, lies at beta ~ ((1 + c) cos(theta))^(1/3) (k R)^(-2/3): below a
// fixed 1e-6 hi once k R exceeds ~5e8 (a 1 m sphere at 36 MPa and 0.073 N/m, or 0.01 mm
// at 20 kPa and 1e-9 N/m), where a search from 1e-6 hi returned the gap at its lower
// end as the rupture distance (1.6 % short at 1 m and 1 GPa, 25 % at k R = 2e11, then
// negative). So the search starts 1e-3 below that estimate where it is smaller.
double smallest_filling_angle(double hi, double suction_over_tension, double r_max);

// The conditions of a pair for an error sentence: "radii 1e-05 m and 1e-05 m, S = 20000
// Pa, T = 1e-30 N/m, theta = 0 deg (S R / T = 2e+31 with R the larger radius)".
std::string pair_conditions(double ra, double rb, double suction, double tension, double theta_rad);

// Finds the fold (the rupture distance, to about 1e-12 relative) and the far end of
// the physical branch on (beta_lo, beta_hi). Throws BridgeError if no meniscus
// exists anywhere on the interval, the branch has no interior maximum, or its
// largest gap lies at beta_lo (the fold below the interval: no rupture distance).
// The fold is searched on (beta_lo, beta_hi); the far end, past the fold, up to
// end_limit >= beta_hi: a bridge near contact may wrap past the smaller sphere's
// equator (beta + theta > pi/2) when the other sphere is much larger and the suction
// low, while the fold itself always lies below it.
SolutionBranch locate_branch(const GapOfFillingAngle& gap, double beta_lo, double beta_hi, int scan_points,
                             double end_limit = 0.0);

// The filling angle on the physical branch at which gap(beta) == D, for
// 0 <= D <= rupture_distance. Throws BridgeError if D is below the branch's reach.
numerics::RootResult solve_on_branch(const GapOfFillingAngle& gap, const SolutionBranch& branch, double D,
                                     double rel_tol, int max_iterations);

}  // namespace pendular::bridge
