#include "young_laplace.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "pendular/error.hpp"
#include "pendular/numerics/cvode.hpp"
#include "pendular/registry.hpp"
#include "solution_branch.hpp"

namespace pendular::bridge {

PENDULAR_REGISTER_PLUGIN(BridgeModel, YoungLaplaceBridge, "young-laplace")

namespace {

constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// 1 - cos(u) and 1 - sin(u) without cancellation (small filling angles, gaps that
// are small differences of large lengths when R2 >> R1).
double one_minus_cos(double u) {
  const double s = std::sin(0.5 * u);
  return 2.0 * s * s;
}
double one_minus_sin(double u) { return one_minus_cos(0.5 * pi - u); }

// Volume of the cap of a sphere of radius R cut at half-filling angle beta.
double cap_volume(double R, double beta) {
  const double h = one_minus_cos(beta);
  return pi * R * R * R * h * h * (3.0 - h) / 3.0;  // (1-c)^2 (2+c) with c = 1-h
}

// The axial force carried through any cross-section of an exact meniscus: the pressure
// deficit on the disc of radius y plus the tension's axial component around it. Its
// derivative along a Young-Laplace profile vanishes identically (the first integral);
// at the neck (psi = 0) it is the gorge formula, Eq. (3). In units of T a.
double first_integral(double sigma, double y, double cos_psi) { return pi * y * y * sigma + 2.0 * pi * y * cos_psi; }

// A meniscus in units of the smaller sphere's radius a.
struct ScaledMeniscus {
  bool found = false;
  double gap = nan, beta2 = nan;
  bool has_neck = false;
  double r_int = nan, r_ext = nan, volume = nan;
  double force = nan, force_start = nan, force_neck = nan, force_end = nan;
  long steps = 0;
};

// The meridian profile in arc length s (lengths / a): x' = cos psi, y' = sin psi,
// psi' = S a/T + cos(psi)/y (Young-Laplace: meridian curvature psi' less the
// azimuthal one cos(psi)/y equals S/T; at the neck psi' = S/T + 1/r_int = 1/r_ext,
// Eq. (2)), and the volume quadrature V' = y^2 x'. Integrated from the contact circle
// on sphere 1 until sphere 2 fits (root 0); the neck is root 1; roots 2-4 end a
// profile that has no meniscus to offer (pinched on the axis, turned over).
class ProfileSolver {
 public:
  enum Root { kSphere2 = 0, kNeck, kPinch, kPsiHigh, kPsiLow, kRoots };
  static constexpr double pinch_y = 1e-9;  // y at which the profile counts as pinched [a]

  ProfileSolver(double sigma, double b, double theta, double rel_tol, long max_steps)
      : sigma_(sigma), b_(b), theta_(theta),
        cv_(4,
            [this](double, const double* y, double* dy) {
              const double c = std::cos(y[2]);
              // The floor keeps a trial step that overshoots the axis finite; CVODE's
              // error test rejects it and the pinch root ends the profile.
              const double r = std::max(y[1], 1e-300);
              dy[0] = c;
              dy[1] = std::sin(y[2]);
              dy[2] = sigma_ + c / r;
              dy[3] = y[1] * y[1] * c;
            },
            options(rel_tol, max_steps)) {
    cv_.set_roots(
        kRoots,
        [this](double, const double* y, double* g) {
          // Sphere 2 of radius b meets the profile at (x, y, psi) with contact angle
          // theta when y = b cos(psi + theta) (its centre is then on the axis at
          // x + b sin(psi + theta)). With b >= a and a concave start (beta + theta <
          // pi/2) g is negative at the start (zero for b = a, theta = 0: sphere 1
          // itself, which CVODE ignores), falls, then rises through zero past the
          // neck: only the upward crossing closes a bridge.
          g[kSphere2] = y[1] - b_ * std::cos(y[2] + theta_);
          g[kNeck] = y[2];
          g[kPinch] = y[1] - pinch_y;
          g[kPsiHigh] = y[2] - pi;
          g[kPsiLow] = y[2] + pi;
        },
        {+1, +1, -1, +1, -1});
  }

  ScaledMeniscus solve(double beta) {
    ScaledMeniscus m;
    const double psi0 = beta + theta_ - 0.5 * pi;  // leaves sphere 1 at angle theta, towards the neck
    const double y_start[4] = {std::cos(beta), std::sin(beta), psi0, 0.0};
    cv_.reset(0.0, y_start);
    // A meniscus is far shorter than this; a profile that has not met sphere 2 by
    // then (e.g. an unduloid running along the axis) is not a bridge.
    const double s_max = 20.0 * (1.0 + b_);
    double y_neck = std::numeric_limits<double>::infinity();
    // Every root return is a neck (at most a few) or ends the loop: bounded work.
    for (int events = 0; events < 16; ++events) {
      const auto r = cv_.advance(s_max);
      m.steps = cv_.steps();
      if (!r.root_found) return m;
      const auto& hit = cv_.roots();
      if (hit[kPinch] || hit[kPsiHigh] || hit[kPsiLow]) return m;
      const double* y = r.y;
      if (hit[kNeck] && y[1] < y_neck) {
        y_neck = y[1];
        m.has_neck = true;
      }
      if (!hit[kSphere2]) continue;
      // Sphere 2 closes the bridge here.
      const double x2 = y[0], y2 = y[1], psi2 = y[2];
      const double u = psi2 + theta_;
      m.found = true;
      // gap = L - a - b with L = x2 + b sin(psi2 + theta), written without the
      // cancellation of two lengths of order b.
      m.gap = (x2 - 1.0) - b_ * one_minus_sin(u);
      // Angle between the -x axis and P2 - C2.
      m.beta2 = std::atan2(y2, b_ * std::sin(u));
      m.volume = pi * y[3] - cap_volume(1.0, beta) - cap_volume(b_, m.beta2);
      m.force_start = first_integral(sigma_, std::sin(beta), std::sin(beta + theta_));
      m.force_end = first_integral(sigma_, y2, std::cos(psi2));
      if (m.has_neck) {
        m.r_int = y_neck;
        m.r_ext = 1.0 / (sigma_ + 1.0 / y_neck);
        m.force_neck = first_integral(sigma_, y_neck, 1.0);  // Eq. (3)
        m.force = m.force_neck;
      } else {
        // No neck between the contact circles (psi > 0 all along, e.g. at large
        // filling angles or contact angles): the narrowest section is a contact
        // circle; the force is the first integral there (Eq. (3) does not apply with
        // psi != 0), r_ext the meridian radius of curvature there.
        const bool at_start = std::sin(beta) <= y2;
        const double yr = at_start ? std::sin(beta) : y2;
        const double cr = at_start ? std::sin(beta + theta_) : std::cos(psi2);
        m.r_int = yr;
        m.r_ext = 1.0 / (sigma_ + cr / yr);
        m.force = at_start ? m.force_start : m.force_end;
      }
      return m;
    }
    return m;
  }

 private:
  static numerics::CvodeOptions options(double rel_tol, long max_steps) {
    numerics::CvodeOptions o;
    o.rel_tol = rel_tol;
    o.abs_tol = rel_tol * 1e-4;  // states are O(1) in units of a; y near a pinch far below
    o.max_steps = max_steps;
    o.what = "the Young-Laplace meniscus profile";
    return o;
  }

  double sigma_, b_, theta_;
  numerics::CvodeIntegrator cv_;
};

// The integrator for one pair (model radii a <= b), SI in and out.
class PairProfiles {
 public:
  PairProfiles(const CapillaryConditions& c, double a, double b, double rel_tol, long max_steps)
      : a_(a), c_(c), solver_(c.suction * a / c.surface_tension, b / a, c.contact_angle, rel_tol, max_steps) {}

  ScaledMeniscus scaled(double beta) {
    try {
      return solver_.solve(beta);
    } catch (const numerics::CvodeError& e) {
      throw BridgeError("the young-laplace bridge could not integrate the meniscus at filling angle " +
                        std::to_string(beta * 180.0 / pi) + " deg (S R/T = " +
                        std::to_string(c_.suction * a_ / c_.surface_tension) + "): " + e.what());
    }
  }
  double gap(double beta) {
    const ScaledMeniscus m = scaled(beta);
    return m.found ? m.gap * a_ : nan;
  }
  YoungLaplaceMeniscus si(double beta) {
    const ScaledMeniscus m = scaled(beta);
    YoungLaplaceMeniscus out;
    out.found = m.found;
    out.beta1 = beta;
    out.steps = m.steps;
    if (!m.found) return out;
    const double T = c_.surface_tension, f = T * a_;
    out.gap = m.gap * a_;
    out.beta2 = m.beta2;
    out.has_neck = m.has_neck;
    out.r_int = m.r_int * a_;
    out.r_ext = m.r_ext * a_;
    out.volume = m.volume * a_ * a_ * a_;
    out.force = m.force * f;
    out.force_start = m.force_start * f;
    out.force_neck = m.force_neck * f;
    out.force_end = m.force_end * f;
    return out;
  }

 private:
  double a_;
  CapillaryConditions c_;
  ProfileSolver solver_;
};

// Follows the branch beyond the end locate_branch searched (beta_end, gap_end > 0)
// towards beta_max until the gap reaches 0: steps of a fraction of the concave domain
// (at most 256), and where the profiles stop existing (NaN) a bisection for the last
// one that does. Leaves br as it is if the branch never reaches contact.
void extend_branch_end(const GapOfFillingAngle& gap, SolutionBranch& br, double concave_width, double beta_max) {
  const double span = beta_max - br.beta_end;
  if (!(span > 0.0)) return;
  const double h = std::max(std::min(concave_width / 8.0, pi / 64.0), span / 256.0);
  const double start = br.beta_end;
  double lo = start;
  for (int k = 1; lo < beta_max; ++k) {
    const double beta = std::min(start + k * h, beta_max * (1.0 - 1e-12));
    const double g = gap(beta);
    if (!std::isfinite(g)) {
      // The profiles cease between lo and beta: find how far they go.
      double hi = beta;
      for (int i = 0; i < 48 && hi - lo > 1e-12 * beta_max; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double gm = gap(mid);
        if (!std::isfinite(gm)) {
          hi = mid;
          continue;
        }
        lo = mid;
        br.beta_end = mid;
        br.gap_end = gm;
        if (gm <= 0.0) return;
      }
      return;
    }
    lo = beta;
    br.beta_end = beta;
    br.gap_end = g;
    if (g <= 0.0 || beta >= beta_max * (1.0 - 1e-12)) return;
  }
}

}  // namespace

std::string YoungLaplaceBridge::summary() {
  return "exact axisymmetric meniscus between the two real spheres by default (Young-Laplace profile by CVODE), "
         "gorge-method force Eq. (3)";
}

std::vector<ParameterSpec> YoungLaplaceBridge::parameters() {
  return {
      ParameterSpec::choice("radius_rule", {"exact", "effective"})
          .defaults_to("exact")
          .described("exact (default): the meniscus between the two real spheres, the cross-check's exact problem; "
                     "effective: both spheres of radius 2 R1 R2/(R1+R2), the paper's simplification"),
      ParameterSpec::real("tolerance", "1")
          .defaults_to(1e-10)
          .above(0)
          .at_most(1e-4)
          .described("CVODE relative tolerance of the meniscus profile"),
      ParameterSpec::integer("scan_points")
          .defaults_to(48.0)
          .at_least(8)
          .at_most(1000)
          .described("filling angles sampled to bracket the fold (rupture) of the solution branch"),
      ParameterSpec::integer("max_steps")
          .defaults_to(100000.0)
          .at_least(100)
          .at_most(1e8)
          .described("CVODE step budget of one meniscus profile"),
  };
}

YoungLaplaceBridge::YoungLaplaceBridge(const ParameterSet& p)
    : effective_rule_(p.choice("radius_rule") == "effective"),
      rel_tol_(p.real("tolerance")),
      scan_points_(static_cast<int>(p.integer("scan_points"))),
      max_steps_(static_cast<long>(p.integer("max_steps"))) {}

void YoungLaplaceBridge::prepare(const CapillaryConditions& c, const RadiusRange&) {
  if (!(c.suction > 0.0)) throw BridgeError("the young-laplace bridge needs a suction above 0 Pa");
  if (!(c.surface_tension > 0.0)) throw BridgeError("the young-laplace bridge needs a surface tension above 0 N/m");
  if (!(c.contact_angle >= 0.0 && c.contact_angle < pi / 2))
    throw BridgeError("the young-laplace bridge has no concave meniscus at a contact angle of 90 deg or more");
  c_ = c;
  prepared_ = true;
}

void YoungLaplaceBridge::require_prepared(const char* what) const {
  if (!prepared_) throw std::logic_error(std::string("YoungLaplaceBridge::") + what + " called before prepare()");
}

void YoungLaplaceBridge::model_radii(double r1, double r2, double& a, double& b) const {
  if (!(r1 > 0.0 && r2 > 0.0 && std::isfinite(r1) && std::isfinite(r2)))
    throw BridgeError("the young-laplace bridge needs finite sphere radii above 0 m");
  bridge_radii(effective_rule_, r1, r2, a, b);
}

YoungLaplaceMeniscus YoungLaplaceBridge::meniscus(double r1, double r2, double beta) const {
  require_prepared("meniscus");
  double a, b;
  model_radii(r1, r2, a, b);
  PairProfiles prof(c_, a, b, rel_tol_, max_steps_);
  return prof.si(beta);
}

BridgePair YoungLaplaceBridge::pair(double r1, double r2) const {
  require_prepared("pair");
  double a, b;
  model_radii(r1, r2, a, b);
  PairProfiles prof(c_, a, b, rel_tol_, max_steps_);
  auto gap = [&](double beta) { return prof.gap(beta); };
  const double theta = c_.contact_angle;
  // The fold lies where the toroid has it, among menisci with a concave neck
  // (beta + theta < pi/2: the profile leaves sphere 1 heading towards the axis).
  const double hi = 0.5 * pi - theta;
  SolutionBranch br;
  try {
    br = locate_branch(gap, smallest_filling_angle(hi, c_.suction / c_.surface_tension, std::max(a, b)),
                       hi * (1 - 1e-9), scan_points_);
  } catch (const BridgeError& e) {
    throw BridgeError("young-laplace bridge: " + std::string(e.what()) + ", for " +
                      pair_conditions(a, b, c_.suction, c_.surface_tension, theta));
  }
  // Unlike the toroid, the exact branch can go on past beta + theta = pi/2: the neck
  // then merges into the contact circle on sphere 1 and the profile rises all the way
  // to sphere 2. With R2 >> R1 at low suction or large contact angles the bridge at
  // contact lies there (the liquid wraps the small sphere), so follow the branch on
  // until it reaches contact.
  if (br.gap_end > 0.0) extend_branch_end(gap, br, hi, pi - theta);
  BridgePair p;
  p.r1 = r1;
  p.r2 = r2;
  p.rupture_distance = br.rupture_distance;
  p.aux[0] = br.beta_fold;
  p.aux[1] = br.beta_end;
  p.aux[2] = br.gap_end;
  return p;
}

YoungLaplaceMeniscus YoungLaplaceBridge::meniscus_at(const BridgePair& p, double gap) const {
  require_prepared("meniscus_at");
  double a, b;
  model_radii(p.r1, p.r2, a, b);
  PairProfiles prof(c_, a, b, rel_tol_, max_steps_);
  SolutionBranch br;
  br.beta_fold = p.aux[0];
  br.beta_end = p.aux[1];
  br.gap_end = p.aux[2];
  br.rupture_distance = p.rupture_distance;
  int evals = 0;
  auto g = [&](double beta) {
    ++evals;
    return prof.gap(beta);
  };
  const auto root = solve_on_branch(g, br, gap, std::max(1e-13, 0.01 * rel_tol_), 200);
  YoungLaplaceMeniscus m = prof.si(root.x);
  if (!m.found)
    throw BridgeError("the young-laplace bridge found no meniscus at gap " + std::to_string(gap) +
                      " m on the physical branch (filling angle " + std::to_string(root.x * 180.0 / pi) + " deg)");
  m.iterations = evals;
  m.converged = root.converged;
  return m;
}

BridgeState YoungLaplaceBridge::evaluate(const BridgePair& p, double gap) const {
  gap = std::max(gap, 0.0);  // in contact: the bridge at D = 0 (paper, after Eq. 3)
  if (gap > p.rupture_distance) {
    BridgeState none;
    none.gap = gap;
    return none;
  }
  const YoungLaplaceMeniscus m = meniscus_at(p, gap);
  if (!m.converged)
    throw BridgeError("the young-laplace bridge's root finder did not converge at gap " + num(gap) +
                      " m in 200 profiles; an unconverged bridge is never returned");
  // Accuracy of the integration: the first integral must be the same at both ends
  // and at the neck of an exact profile.
  const double ref = m.has_neck ? m.force_neck : m.force;
  const double drift = std::max(std::fabs(m.force_start - ref), std::fabs(m.force_end - ref)) / std::fabs(ref);
  spdlog::debug("young-laplace: gap {:.6g} m, force {:.10g} N, first-integral drift {:.2e} (start {:.12g}, end {:.12g})",
                gap, m.force, drift, m.force_start, m.force_end);
  BridgeState s;
  s.exists = true;
  s.gap = gap;
  s.force = m.force;
  s.r_int = m.r_int;
  s.r_ext = m.r_ext;
  s.volume = m.volume;
  s.filling_angle_1 = m.beta1;
  s.filling_angle_2 = m.beta2;
  s.iterations = m.iterations;
  s.converged = m.converged;
  // Report filling angles in the caller's order (sphere 1 = r1).
  if (!effective_rule_ && p.r1 > p.r2) std::swap(s.filling_angle_1, s.filling_angle_2);
  return s;
}

}  // namespace pendular::bridge
