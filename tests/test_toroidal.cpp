// The toroidal model against first principles written out independently here:
// the symmetric toroid of Lian et al. (1993) for equal spheres, Eq. (2) and the
// arc geometry for unequal spheres, and the small-bridge limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bridge_helpers.hpp"
#include "pendular/error.hpp"

using namespace pendular;
using test_support::make_bridge;

namespace {

constexpr double T = 0.073, R = 1e-5, PI = std::numbers::pi;

// Suction that the symmetric toroid with filling angle beta holds at gap D.
double symmetric_suction(double beta, double D, double theta) {
  const double r_ext = (R * (1 - std::cos(beta)) + D / 2) / std::cos(beta + theta);
  const double r_int = R * std::sin(beta) - r_ext * (1 - std::sin(beta + theta));
  if (!(r_ext > 0) || !(r_int > 0)) return -std::numeric_limits<double>::infinity();  // no such toroid
  return T * (1 / r_ext - 1 / r_int);
}

// Largest suction any symmetric toroid can hold at gap D (dense scan + golden section).
double max_symmetric_suction(double D, double theta) {
  const double hi = PI / 2 - theta;
  const int n = 4000;
  int best = 1;
  double fbest = -1e300;
  for (int i = 1; i < n; ++i) {
    const double f = symmetric_suction(hi * i / n, D, theta);
    if (std::isfinite(f) && f > fbest) fbest = f, best = i;
  }
  double a = hi * (best - 1) / n, b = hi * (best + 1) / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (symmetric_suction(c, D, theta) > symmetric_suction(d, D, theta)) b = d; else a = c;
  }
  return symmetric_suction(0.5 * (a + b), D, theta);
}

}  // namespace

class ToroidalSymmetric : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(ToroidalSymmetric, SolutionSatisfiesEq2AndTheSymmetricGeometry) {
  const auto [S, theta_deg] = GetParam();
  const double theta = theta_deg * PI / 180;
  auto m = make_bridge("toroidal", {}, S, T, theta_deg);
  const auto pair = m->pair(R, R);
  for (double frac : {0.0, 0.3, 0.7, 0.99}) {
    const double D = frac * pair.rupture_distance;
    const auto s = m->evaluate(pair, D);
    ASSERT_TRUE(s.exists);
    EXPECT_NEAR(symmetric_suction(s.filling_angle_1, D, theta) / S, 1.0, 1e-9) << "D=" << D;
    EXPECT_NEAR(s.filling_angle_2, s.filling_angle_1, 1e-9);
    const double r_ext = (R * (1 - std::cos(s.filling_angle_1)) + D / 2) / std::cos(s.filling_angle_1 + theta);
    EXPECT_NEAR(s.r_ext / r_ext, 1.0, 1e-9);
    EXPECT_NEAR(s.force, PI * s.r_int * s.r_int * S + 2 * PI * s.r_int * T, 1e-15);  // Eq. (3)
    EXPECT_GT(s.volume, 0.0);
  }
}

TEST_P(ToroidalSymmetric, RuptureDistanceIsTheFoldOfTheBranch) {
  const auto [S, theta_deg] = GetParam();
  const double theta = theta_deg * PI / 180;
  auto m = make_bridge("toroidal", {}, S, T, theta_deg);
  const double Dr = m->rupture_distance(R, R);
  // Independently: just below the fold some toroid still holds S, just above none does.
  EXPECT_GT(max_symmetric_suction(Dr * (1 - 1e-8), theta), S);
  EXPECT_LT(max_symmetric_suction(Dr * (1 + 1e-8), theta), S);
  const auto pair = m->pair(R, R);
  EXPECT_TRUE(m->evaluate(pair, Dr * (1 - 1e-9)).exists);
  EXPECT_FALSE(m->evaluate(pair, Dr * (1 + 1e-9)).exists);
  EXPECT_EQ(m->evaluate(pair, Dr * (1 + 1e-9)).force, 0.0);
  // The neck has not pinched off at rupture (the bridge ruptures suddenly, Appendix 1).
  EXPECT_GT(m->evaluate(pair, Dr).r_int, 0.1 * m->evaluate(pair, 0.0).r_int);
}

INSTANTIATE_TEST_SUITE_P(Suctions, ToroidalSymmetric,
                         ::testing::Combine(::testing::Values(20e3, 100e3, 700e3), ::testing::Values(0.0, 30.0, 60.0)));

TEST(Toroidal, ForceDecreasesWithGapAndContactIsEvaluatedAtZeroGap) {
  auto m = make_bridge("toroidal", {}, 50e3);
  const auto pair = m->pair(R, R);
  double prev = 1e300;
  for (int i = 0; i <= 200; ++i) {
    const double f = m->evaluate(pair, pair.rupture_distance * i / 200.0).force;
    EXPECT_LE(f, prev);
    prev = f;
  }
  EXPECT_DOUBLE_EQ(m->evaluate(pair, -1e-7).force, m->evaluate(pair, 0.0).force);
}

TEST(Toroidal, SmallBridgeLimitAtContact) {
  // F -> 2 pi R T cos(theta) as S R / T grows; the deviation shrinks like sqrt(T / (S R)).
  for (double theta_deg : {0.0, 40.0}) {
    double prev = 1.0;
    for (double srt : {1e1, 1e2, 1e3, 1e4}) {
      auto m = make_bridge("toroidal", {}, srt * T / R, T, theta_deg);
      const double f0 = 2 * PI * R * T * std::cos(theta_deg * PI / 180);
      const double dev = std::fabs(m->evaluate_at(R, R, 0.0).force / f0 - 1);
      EXPECT_LT(dev, prev) << srt;
      prev = dev;
    }
    EXPECT_LT(prev, 0.02);
  }
}

TEST(Toroidal, PaperIterationAgreesWithTheRootFinderToItsTolerance) {
  for (double S : {20e3, 300e3}) {
    auto gsl = make_bridge("toroidal", {}, S);
    auto paper = make_bridge("toroidal", {"solver=paper"}, S);
    const auto p = gsl->pair(R, R);
    EXPECT_DOUBLE_EQ(paper->pair(R, R).rupture_distance, p.rupture_distance);
    for (double frac : {0.0, 0.25, 0.5, 0.75}) {
      const auto a = gsl->evaluate(p, frac * p.rupture_distance);
      const auto b = paper->evaluate(p, frac * p.rupture_distance);
      EXPECT_TRUE(b.converged);
      EXPECT_GT(b.iterations, 1);
      EXPECT_NEAR(b.force / a.force, 1.0, 1e-9) << S << " " << frac;
    }
  }
}

// Issue 12: the paper's 0.1 deg rule stopped far from the bridge (4 % in force at
// theta > 0) or ran down the unstable branch (2,000 x): the iteration must end within
// its tolerance of the root finder's filling angle everywhere it answers.
TEST(Toroidal, PaperIterationConvergesOverTheWholeRange) {
  int evaluations = 0;
  double worst_beta = 0, worst_force = 0;
  for (const char* rule : {"effective", "exact"}) {
    for (double srt : {1e-3, 1e-1, 1.0, 1e1, 1e3, 1e4}) {
      for (double theta : {0.0, 10.0, 45.0, 89.0}) {
        for (double ratio : {1.0, 3.0, 100.0}) {
          const double S = srt * T / R, r2 = ratio * R;
          const std::string rr = std::string("radius_rule=") + rule;
          auto gsl = make_bridge("toroidal", {rr}, S, T, theta, R, r2);
          auto paper = make_bridge("toroidal", {rr, "solver=paper"}, S, T, theta, R, r2);
          const auto p = gsl->pair(R, r2);
          for (int i = 0; i <= 16; ++i) {
            const double D = p.rupture_distance * i / 16.0;
            BridgeState a, b;
            try {
              a = gsl->evaluate(p, D);
            } catch (const BridgeError&) {
              EXPECT_THROW(paper->evaluate(p, D), BridgeError);  // below the branch's reach: both refuse
              continue;
            }
            ASSERT_NO_THROW(b = paper->evaluate(p, D)) << rule << " S R/T " << srt << " theta " << theta;
            ++evaluations;
            EXPECT_TRUE(b.converged);
            worst_beta = std::max(worst_beta, std::fabs(b.filling_angle_1 / a.filling_angle_1 - 1));
            worst_force = std::max(worst_force, std::fabs(b.force / a.force - 1));
          }
        }
      }
    }
  }
  EXPECT_GT(evaluations, 2000);
  EXPECT_LT(worst_beta, 2e-12);  // both bracket the same root to 1e-12 relative
  EXPECT_LT(worst_force, 1e-9);
}

TEST(Toroidal, PaperIterationAtTheIssueExample) {
  // pendular bridge --model toroidal --r1 1e-5 --r2 1e-5 --suction 7.3e7 --tension 0.073
  // --theta 45 --gap 0 --set solver=paper: was 'converged: false' with a wrong force.
  auto gsl = make_bridge("toroidal", {}, 7.3e7, T, 45.0);
  auto paper = make_bridge("toroidal", {"solver=paper"}, 7.3e7, T, 45.0);
  const auto a = gsl->evaluate_at(R, R, 0.0), b = paper->evaluate_at(R, R, 0.0);
  EXPECT_TRUE(b.converged);
  EXPECT_LT(b.iterations, 300);
  EXPECT_NEAR(b.force / a.force, 1.0, 1e-10);
}

TEST(Toroidal, TooFewIterationsAreRefusedNotAnsweredUnconverged) {
  for (const char* solver : {"solver=paper", "solver=gsl"}) {
    auto m = make_bridge("toroidal", {solver, "max_iterations=5"}, 100e3);
    EXPECT_THROW(m->pair(R, R), InputError) << solver;
    // The bound pair() checks is met by the default cap.
    auto d = make_bridge("toroidal", {solver}, 100e3);
    EXPECT_NO_THROW(d->pair(R, R));
  }
}

TEST(Toroidal, ExactTwoSphereToroidMeetsTheContactAngleOnBothSpheres) {
  const double theta = 20 * PI / 180, S = 100e3;
  const double r1 = 0.9e-5, r2 = 1.1e-5;
  auto m = make_bridge("toroidal", {"radius_rule=exact"}, S, T, 20.0, r1, r2);
  const auto pair = m->pair(r1, r2);
  for (double frac : {0.0, 0.5, 0.95}) {
    const double D = frac * pair.rupture_distance;
    const auto s = m->evaluate(pair, D);
    // Eq. (2).
    EXPECT_NEAR(T * (1 / s.r_ext - 1 / s.r_int) / S, 1.0, 1e-9);
    // Arc centre from sphere 1's contact point, then Eq. (16): y_c = r_int + r_ext.
    const double b1 = s.filling_angle_1;
    const double xc = r1 * std::cos(b1) + s.r_ext * std::cos(b1 + theta);
    const double yc = r1 * std::sin(b1) + s.r_ext * std::sin(b1 + theta);
    EXPECT_NEAR(yc / (s.r_int + s.r_ext), 1.0, 1e-9);
    // Sphere 2 (centre at r1 + r2 + D) meets the arc at the contact angle theta.
    const double L = r1 + r2 + D;
    const double d2 = (L - xc) * (L - xc) + yc * yc;
    const double cos_t2 = (d2 - s.r_ext * s.r_ext - r2 * r2) / (2 * s.r_ext * r2);
    EXPECT_NEAR(cos_t2, std::cos(theta), 1e-9);
    EXPECT_GT(s.filling_angle_2, 0.0);
  }
  // Swapping the spheres swaps the filling angles and nothing else.
  const auto a = m->evaluate_at(r1, r2, 1e-7), b = m->evaluate_at(r2, r1, 1e-7);
  EXPECT_DOUBLE_EQ(a.force, b.force);
  EXPECT_DOUBLE_EQ(a.filling_angle_1, b.filling_angle_2);
}

TEST(Toroidal, ExactAndEffectiveRulesAgreeForEqualSpheres) {
  auto eff = make_bridge("toroidal", {}, 200e3);
  auto ex = make_bridge("toroidal", {"radius_rule=exact"}, 200e3);
  EXPECT_NEAR(eff->rupture_distance(R, R) / ex->rupture_distance(R, R), 1.0, 1e-12);
  EXPECT_NEAR(eff->evaluate_at(R, R, 1e-8).force / ex->evaluate_at(R, R, 1e-8).force, 1.0, 1e-10);
}

TEST(Toroidal, RefusesConditionsWithoutAConcaveBridge) {
  const auto& reg = Registry::global();
  auto m = reg.create<BridgeModel>("toroidal", parse_parameter_overrides(reg.info("bridge", "toroidal").parameters, {}, "--set"));
  EXPECT_THROW(m->prepare({20e3, T, PI / 2}, {R, R}), BridgeError);
  EXPECT_THROW(m->prepare({0.0, T, 0.0}, {R, R}), BridgeError);
  EXPECT_THROW(m->prepare({20e3, 0.0, 0.0}, {R, R}), BridgeError);
  EXPECT_THROW(m->pair(R, R), std::logic_error);  // not prepared
}

namespace {

// The symmetric toroid's gap at filling angle beta for suction over tension k, in long
// double with 1 - cos(beta) as 2 sin^2(beta / 2): exact to a few ulps at the tiny filling
// angles where the fold lies when k R >> 1 (Eq. (2) solved for r_ext, smaller root).
long double symmetric_gap(long double beta, long double r, long double k, long double theta) {
  const long double a = r * std::sin(beta), c = 1 - std::sin(beta + theta);
  const long double b = 1 + c + k * a;
  const long double r_ext = 2 * a / (b + std::sqrt(b * b - 4 * k * c * a));
  const long double h = std::sin(beta / 2);
  return 2 * (r_ext * std::cos(beta + theta) - 2 * r * h * h);
}

// Its maximum over beta: a scan uniform in ln(beta) down to 1e-30, then golden section.
double symmetric_fold(double r, double k, double theta) {
  const long double hi = PI / 2 - theta;
  const int n = 6000;
  auto at = [&](int i) { return hi * std::pow(10.0L, -30.0L * (n - i) / n); };
  int best = 1;
  for (int i = 1; i < n; ++i)
    if (symmetric_gap(at(i), r, k, theta) > symmetric_gap(at(best), r, k, theta)) best = i;
  long double a = std::log(at(best - 1)), b = std::log(at(best + 1));
  const long double g = (std::sqrt(5.0L) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const long double c = b - g * (b - a), d = a + g * (b - a);
    if (symmetric_gap(std::exp(c), r, k, theta) > symmetric_gap(std::exp(d), r, k, theta)) b = d; else a = c;
  }
  return static_cast<double>(symmetric_gap(std::exp(0.5L * (a + b)), r, k, theta));
}

}  // namespace

// Audit session 23: the fold search started at a fixed 1e-6 x (pi/2 - theta), but for
// S R / T >> 1 the fold lies at beta ~ (S R / T)^(-2/3), below it from S R / T ~ 5e8
// on. Within the allowed inputs (a 1 m sphere at 1 GPa; 0.01 mm at 20 kPa and 1e-12
// N/m) the rupture distance came back 1.6 % and 25 % short, silently, and beyond (T =
// 1e-15 N/m) negative. Now the search reaches the fold, and a fold it cannot reach is
// an error, never the gap at the end of the search.
TEST(Toroidal, RuptureDistanceIsTheFoldAtLargeSuctionTimesRadius) {
  struct Case { double r, s, t, theta_deg; };
  for (const Case& c : {Case{1.0, 1e9, T, 0}, Case{5.0, 1e9, T, 0}, Case{1.0, 1e9, T, 60},
                        Case{R, 20e3, 1e-12, 0}, Case{R, 20e3, 1e-15, 0}, Case{R, 20e3, 1e-15, 60}}) {
    const double theta = c.theta_deg * PI / 180;
    const double ref = symmetric_fold(c.r, c.s / c.t, theta);
    for (const char* solver : {"solver=gsl", "solver=paper"}) {
      auto m = make_bridge("toroidal", {solver}, c.s, c.t, c.theta_deg, c.r, c.r);
      const auto pair = m->pair(c.r, c.r);
      EXPECT_NEAR(pair.rupture_distance / ref, 1.0, 1e-9)
          << solver << " R=" << c.r << " S=" << c.s << " T=" << c.t << " theta=" << c.theta_deg;
      const auto s = m->evaluate(pair, 0.5 * pair.rupture_distance);
      EXPECT_TRUE(s.exists && std::isfinite(s.force) && s.force > 0) << solver;
    }
  }
  // The exact meniscus agrees with the toroid there to its physical difference (~1e-4
  // at these S R / T; it was 1.6 % and 25 % short too, by the same search).
  for (const Case& c : {Case{1.0, 1e9, T, 0}, Case{R, 20e3, 1e-12, 0}}) {
    auto yl = make_bridge("young-laplace", {}, c.s, c.t, c.theta_deg, c.r, c.r);
    EXPECT_NEAR(yl->pair(c.r, c.r).rupture_distance / symmetric_fold(c.r, c.s / c.t, 0.0), 1.0, 1e-3) << c.t;
  }
}

TEST(Toroidal, AFoldBelowWhatTheSearchReachesIsAnErrorNotANumber) {
  // S R / T = 2e29: the fold at beta ~ 1e-20 rad, past the search's zooms.
  auto m = make_bridge("toroidal", {}, 20e3, 1e-30);
  EXPECT_THROW(m->pair(R, R), BridgeError);
}

TEST(NoBridge, IsDryAndNeverAttracts) {
  auto m = make_bridge("none", {}, 20e3);
  EXPECT_FALSE(m->wet());
  EXPECT_EQ(m->rupture_distance(R, R), 0.0);
  EXPECT_FALSE(m->evaluate_at(R, R, 0.0).exists);
}
