// The `young-laplace` bridge model (exact meniscus by CVODE) and the CVODE wrapper.
// References are independent of the code under test: the first integral of the
// Young-Laplace equation written out here, the small-bridge (Derjaguin) limit, an
// independent RK4 integration of the meridian profile (values quoted below), and the
// toroidal model for the size of the toroidal approximation's error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bridge/young_laplace.hpp"
#include "pendular/bridge_model.hpp"
#include "pendular/error.hpp"
#include "pendular/numerics/cvode.hpp"
#include "pendular/registry.hpp"

namespace pendular {
int builtin_plugins_anchor();
}

namespace {

using namespace pendular;
constexpr double PI = std::numbers::pi;
constexpr double T = 0.073;  // N/m
constexpr double R = 1e-5;   // m

[[maybe_unused]] const int anchor = builtin_plugins_anchor();

std::unique_ptr<BridgeModel> make(const std::string& name, double suction, double theta_deg = 0.0,
                                  const std::vector<std::string>& sets = {}, double r_min = R, double r_max = R) {
  const auto& reg = Registry::global();
  const ParameterSet params = parse_parameter_overrides(reg.info("bridge", name).parameters, sets, "--set");
  auto m = reg.create<BridgeModel>(name, params);
  m->prepare({suction, T, theta_deg * PI / 180.0}, {r_min, r_max});
  return m;
}

// The axial force through the contact circle of a sphere of radius a at half-filling
// angle beta: pressure deficit on the disc plus the tension's axial component. A
// Young-Laplace meniscus carries the same force through every section, so this must
// equal the gorge value at the neck, Eq. (3).
double force_through_contact(double S, double a, double beta, double theta) {
  const double y = a * std::sin(beta);
  return PI * y * y * S + 2.0 * PI * y * T * std::sin(beta + theta);
}

// (a) The first integral: the force at both contact circles equals the neck force.
TEST(YoungLaplace, FirstIntegralAtContactsEqualsNeckForce) {
  struct Case {
    double suction, theta_deg, r2_over_r1;
    const char* rule;
  };
  const Case cases[] = {{20e3, 0, 1, "effective"}, {100e3, 0, 1, "effective"}, {700e3, 30, 1, "effective"},
                        {50e3, 30, 3, "exact"},     {200e3, 60, 10, "exact"}};
  for (const Case& c : cases) {
    const double r2 = R * c.r2_over_r1;
    auto m = make("young-laplace", c.suction, c.theta_deg, {std::string("radius_rule=") + c.rule}, R, r2);
    const double theta = c.theta_deg * PI / 180.0;
    const BridgePair p = m->pair(R, r2);
    const double a = R, b = r2;  // the model radii (the effective radius of two equal spheres is R)
    for (double frac : {0.0, 0.3, 0.7, 0.95}) {
      const BridgeState s = m->evaluate(p, frac * p.rupture_distance);
      ASSERT_TRUE(s.exists);
      const double f1 = force_through_contact(c.suction, a, s.filling_angle_1, theta);
      const double f2 = force_through_contact(c.suction, b, s.filling_angle_2, theta);
      EXPECT_NEAR(f1 / s.force, 1.0, 1e-8) << "S " << c.suction << " theta " << c.theta_deg << " R2/R1 "
                                            << c.r2_over_r1 << " D/D_rup " << frac;
      EXPECT_NEAR(f2 / s.force, 1.0, 1e-8) << "S " << c.suction << " theta " << c.theta_deg << " R2/R1 "
                                            << c.r2_over_r1 << " D/D_rup " << frac;
      // Eq. (2) at the neck: 1/r_ext - 1/r_int = S/T.
      EXPECT_NEAR(T * (1.0 / s.r_ext - 1.0 / s.r_int) / c.suction, 1.0, 1e-9);
    }
  }
}

TEST(YoungLaplace, MeniscusReportsTheSameFirstIntegralAtStartNeckAndEnd) {
  auto m = make("young-laplace", 100e3);
  auto* yl = dynamic_cast<const bridge::YoungLaplaceBridge*>(m.get());
  ASSERT_NE(yl, nullptr);
  const BridgePair p = m->pair(R, R);
  for (double frac : {0.0, 0.5, 0.999}) {
    const bridge::YoungLaplaceMeniscus s = yl->meniscus_at(p, frac * p.rupture_distance);
    ASSERT_TRUE(s.found);
    ASSERT_TRUE(s.has_neck);
    EXPECT_NEAR(s.force_start / s.force_neck, 1.0, 1e-8);
    EXPECT_NEAR(s.force_end / s.force_neck, 1.0, 1e-8);
    EXPECT_EQ(s.force, s.force_neck);
  }
}

// An independent integration of the same meridian equation (classical RK4 in arc
// length, h = 1e-4 R and 2e-4 R agreeing to 1e-12, exact sub-step to the events;
// equal spheres, theta = 0, R = 0.01 mm, T = 0.073 N/m). At the default tolerance the
// model agrees to ~5e-10 (rupture) and ~2e-9 (force).
TEST(YoungLaplace, MatchesAnIndependentIntegration) {
  struct Ref {
    double suction, rupture, force0, volume0, r_int0;
  };
  const Ref refs[] = {{20e3, 1.936859093263e-06, 3.615367391314e-06, 9.903382901731e-17, 4.768008026967e-06},
                      {700e3, 1.51382114510e-07, 4.343646107832e-06, 4.819826132742e-19, 1.304988848515e-06}};
  for (const Ref& r : refs) {
    auto m = make("young-laplace", r.suction);
    const BridgePair p = m->pair(R, R);
    EXPECT_NEAR(p.rupture_distance / r.rupture, 1.0, 5e-9) << r.suction;
    const BridgeState s = m->evaluate(p, 0.0);
    EXPECT_NEAR(s.force / r.force0, 1.0, 1e-8) << r.suction;
    EXPECT_NEAR(s.volume / r.volume0, 1.0, 1e-8) << r.suction;
    EXPECT_NEAR(s.r_int / r.r_int0, 1.0, 1e-8) << r.suction;
    EXPECT_NEAR(s.filling_angle_1, s.filling_angle_2, 1e-8);  // symmetric bridge
  }
}

// (b) Small bridges: F -> 2 pi R* T cos(theta), R* = 2 R1 R2 / (R1 + R2) (Derjaguin).
TEST(YoungLaplace, SmallBridgeLimit) {
  double previous = 1.0;
  for (double sr_over_t : {1e2, 1e3, 1e4}) {
    auto m = make("young-laplace", sr_over_t * T / R);
    const double ratio = m->evaluate_at(R, R, 0.0).force / (2 * PI * R * T);
    const double deviation = std::fabs(ratio - 1.0);
    EXPECT_LT(deviation, previous) << "S R/T = " << sr_over_t;
    previous = deviation;
  }
  EXPECT_LT(previous, 0.02);
  // The exact two-sphere geometry, R2 = 100 R1, theta = 60 deg: the same limit.
  const double r2 = 100 * R, r_star = 2 * R * r2 / (R + r2);
  auto m = make("young-laplace", 1e4 * T / R, 60, {"radius_rule=exact"}, R, r2);
  EXPECT_NEAR(m->evaluate_at(R, r2, 0.0).force / (2 * PI * r_star * T * 0.5), 1.0, 0.02);
}

// (c) Against the toroidal approximation (paper Appendix 1). Measured, R = 0.01 mm,
// theta = 0 (YL / toroid - 1): force at contact +2.9 % (20 kPa), +2.4 % (100 kPa),
// +1.3 % (700 kPa); rupture distance +20.8 %, +13.0 %, +6.2 %. The toroid
// underestimates both, more so for the large bridges of low suction.
TEST(YoungLaplace, AgreesWithToroidWithinTheApproximationsError) {
  double previous_force = 1.0, previous_rupture = 1.0;
  for (double S : {20e3, 100e3, 700e3}) {
    auto yl = make("young-laplace", S);
    auto tor = make("toroidal", S);
    const BridgePair py = yl->pair(R, R), pt = tor->pair(R, R);
    const double df = yl->evaluate(py, 0.0).force / tor->evaluate(pt, 0.0).force - 1.0;
    const double dr = py.rupture_distance / pt.rupture_distance - 1.0;
    EXPECT_GT(df, 0.0) << S;
    EXPECT_LT(df, 0.04) << S;
    EXPECT_GT(dr, 0.0) << S;
    EXPECT_LT(dr, 0.25) << S;
    // Smaller bridges are closer to a circular arc.
    EXPECT_LT(df, previous_force) << S;
    EXPECT_LT(dr, previous_rupture) << S;
    previous_force = df;
    previous_rupture = dr;
  }
}

// (d) The rupture distance is the fold of the branch: no meniscus of the family
// reaches farther, the bridge exists just below it and not just above, and it breaks
// with a finite neck.
TEST(YoungLaplace, RuptureDistanceIsTheFold) {
  for (double theta_deg : {0.0, 40.0}) {
    auto m = make("young-laplace", 50e3, theta_deg);
    auto* yl = dynamic_cast<const bridge::YoungLaplaceBridge*>(m.get());
    ASSERT_NE(yl, nullptr);
    const BridgePair p = m->pair(R, R);
    const double D = p.rupture_distance;
    ASSERT_GT(D, 0.0);
    const BridgeState below = m->evaluate(p, 0.999999 * D);
    EXPECT_TRUE(below.exists);
    EXPECT_TRUE(std::isfinite(below.force));
    EXPECT_GT(below.r_int, 0.1 * R);  // not where the neck pinches off
    const BridgeState above = m->evaluate(p, 1.000001 * D);
    EXPECT_FALSE(above.exists);
    EXPECT_EQ(above.force, 0.0);
    // Dense scan of the family gap(beta): its maximum is D.
    const double hi = PI / 2 - theta_deg * PI / 180.0;
    double max_gap = -1.0;
    const int n = 1500;
    for (int i = 1; i < n; ++i) {
      const bridge::YoungLaplaceMeniscus s = yl->meniscus(R, R, hi * i / n);
      if (s.found) max_gap = std::max(max_gap, s.gap);
    }
    EXPECT_LE(max_gap, D * (1 + 1e-9)) << theta_deg;
    EXPECT_GT(max_gap, D * (1 - 1e-4)) << theta_deg;
  }
}

TEST(YoungLaplace, ForceDecreasesWithGap) {
  for (double S : {20e3, 700e3}) {
    auto m = make("young-laplace", S);
    const BridgePair p = m->pair(R, R);
    double previous = m->evaluate(p, 0.0).force;
    for (int i = 1; i < 50; ++i) {
      const double D = p.rupture_distance * i / 49.0;
      const BridgeState s = m->evaluate(p, D);
      ASSERT_TRUE(s.exists) << D;
      EXPECT_LE(s.force, previous) << S << " Pa, D = " << D;
      previous = s.force;
    }
  }
}

// (e) A small sphere beside a 100 times larger one at 60 deg: no throw, finite, both
// radius rules, from low suction (the liquid wraps the small sphere past its equator,
// no neck between the contact circles) to high.
TEST(YoungLaplace, LargeRadiusRatioAndContactAngle) {
  const double r_big = 100 * R;
  for (const char* rule : {"radius_rule=exact", "radius_rule=effective"}) {
    for (double S : {73.0, 7.3e3, 100e3, 700e3}) {
      auto m = make("young-laplace", S, 60, {rule}, R, r_big);
      BridgePair p;
      ASSERT_NO_THROW(p = m->pair(r_big, R)) << rule << " " << S;
      EXPECT_TRUE(std::isfinite(p.rupture_distance) && p.rupture_distance > 0) << rule << " " << S;
      for (double frac : {0.0, 0.5, 0.99}) {
        BridgeState s;
        ASSERT_NO_THROW(s = m->evaluate(p, frac * p.rupture_distance)) << rule << " " << S << " " << frac;
        EXPECT_TRUE(s.exists);
        EXPECT_TRUE(std::isfinite(s.force) && s.force > 0) << rule << " " << S << " " << frac;
        EXPECT_TRUE(std::isfinite(s.volume) && s.volume > 0) << rule << " " << S << " " << frac;
        EXPECT_GT(s.r_int, 0.0);
        if (std::string(rule) == "radius_rule=exact") {
          // Caller's order: sphere 1 is the big one, so it has the smaller angle; the
          // first integral holds through both contact circles.
          EXPECT_LT(s.filling_angle_1, s.filling_angle_2);
          EXPECT_NEAR(force_through_contact(S, r_big, s.filling_angle_1, PI / 3) / s.force, 1.0, 1e-7);
          EXPECT_NEAR(force_through_contact(S, R, s.filling_angle_2, PI / 3) / s.force, 1.0, 1e-7);
        }
      }
    }
  }
}

TEST(YoungLaplace, ContactIsEvaluatedAtZeroGapAndBeyondRuptureThereIsNoBridge) {
  auto m = make("young-laplace", 100e3);
  const BridgePair p = m->pair(R, R);
  EXPECT_DOUBLE_EQ(m->evaluate(p, -1e-7).force, m->evaluate(p, 0.0).force);
  const BridgeState none = m->evaluate(p, 2 * p.rupture_distance);
  EXPECT_FALSE(none.exists);
  EXPECT_EQ(none.force, 0.0);
}

TEST(YoungLaplace, RefusesConditionsWithoutAConcaveMeniscus) {
  const auto& reg = Registry::global();
  const ParameterSet params = parse_parameter_overrides(reg.info("bridge", "young-laplace").parameters, {}, "--set");
  auto m = reg.create<BridgeModel>("young-laplace", params);
  EXPECT_THROW(m->prepare({100e3, T, PI / 2}, {R, R}), BridgeError);
  EXPECT_THROW(m->prepare({0.0, T, 0.0}, {R, R}), BridgeError);
  EXPECT_THROW(m->prepare({100e3, 0.0, 0.0}, {R, R}), BridgeError);
}

TEST(YoungLaplace, DeclaresItsParameters) {
  const PluginInfo& info = Registry::global().info("bridge", "young-laplace");
  std::vector<std::string> names;
  for (const auto& s : info.parameters) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"radius_rule", "tolerance", "scan_points", "max_steps"}));
  EXPECT_THROW(parse_parameter_overrides(info.parameters, {"tolerance=1e-3"}, "--set"), InputError);
  EXPECT_THROW(parse_parameter_overrides(info.parameters, {"scan_points=4"}, "--set"), InputError);
}

// The CVODE wrapper on problems with known solutions.
TEST(CvodeIntegrator, ExponentialDecay) {
  numerics::CvodeOptions o;
  o.rel_tol = 1e-10;
  o.abs_tol = 1e-14;
  numerics::CvodeIntegrator cv(1, [](double, const double* y, double* dy) { dy[0] = -y[0]; }, o);
  const double y0 = 1.0;
  cv.reset(0.0, &y0);
  const auto r = cv.advance(2.0);
  EXPECT_FALSE(r.root_found);
  EXPECT_DOUBLE_EQ(r.t, 2.0);
  EXPECT_NEAR(r.y[0], std::exp(-2.0), 1e-9);
  // reset() starts a new trajectory with the same objects.
  const double y1 = 3.0;
  cv.reset(0.0, &y1);
  EXPECT_NEAR(cv.advance(1.0).y[0], 3.0 * std::exp(-1.0), 1e-9);
}

TEST(CvodeIntegrator, StiffOptionUsesBdfWithDenseNewton) {
  // y' = -k (y - cos t): y follows cos t after a transient of 1/k.
  const double k = 1e5;
  numerics::CvodeOptions o;
  o.rel_tol = 1e-8;
  o.abs_tol = 1e-12;
  o.stiff = true;
  o.max_steps = 5000;  // far too few for an explicit-like method at h ~ 1/k
  numerics::CvodeIntegrator cv(1, [k](double t, const double* y, double* dy) { dy[0] = -k * (y[0] - std::cos(t)); }, o);
  const double y0 = 0.0;
  cv.reset(0.0, &y0);
  const auto r = cv.advance(3.0);
  // Slow manifold: y = cos t + sin t / k + O(1/k^2).
  EXPECT_NEAR(r.y[0], std::cos(3.0) + std::sin(3.0) / k, 1e-7);
  EXPECT_LT(cv.steps(), 2000);
}

TEST(CvodeIntegrator, RootsHonourTheirDirection) {
  // Harmonic oscillator x = cos t: x falls through 0 at pi/2, rises at 3 pi/2.
  numerics::CvodeOptions o;
  o.rel_tol = 1e-10;
  o.abs_tol = 1e-12;
  numerics::CvodeIntegrator cv(
      2, [](double, const double* y, double* dy) { dy[0] = y[1], dy[1] = -y[0]; }, o);
  cv.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0]; }, {+1});
  const double y0[2] = {1.0, 0.0};
  cv.reset(0.0, y0);
  const auto r = cv.advance(12.0);
  ASSERT_TRUE(r.root_found);
  EXPECT_NEAR(r.t, 1.5 * PI, 1e-8);
  EXPECT_EQ(cv.roots()[0], 1);
  // Continue past the root to the next rising crossing.
  const auto r2 = cv.advance(12.0);
  ASSERT_TRUE(r2.root_found);
  EXPECT_NEAR(r2.t, 3.5 * PI, 1e-7);
  const auto r3 = cv.advance(12.0);
  EXPECT_FALSE(r3.root_found);
  EXPECT_DOUBLE_EQ(r3.t, 12.0);
}

TEST(CvodeIntegrator, CallbackExceptionsCrossNoCCode) {
  int throws = 0;
  numerics::CvodeIntegrator cv(1, [&throws](double t, const double*, double* dy) {
    if (t > 0.5) {
      ++throws;
      throw std::domain_error("rhs refused t > 0.5");
    }
    dy[0] = 1.0;
  });
  const double y0 = 0.0;
  cv.reset(0.0, &y0);
  EXPECT_THROW(cv.advance(1.0), std::domain_error);
  // The first exception stops the integration: user code is not called again, and
  // CVODE does not creep on towards t = 0.5 with ever smaller steps.
  EXPECT_EQ(throws, 1);
  EXPECT_LT(cv.steps(), 50);
  // The integrator is usable again after a reset.
  numerics::CvodeIntegrator ok(1, [](double, const double*, double* dy) { dy[0] = 1.0; });
  ok.reset(0.0, &y0);
  EXPECT_NEAR(ok.advance(0.25).y[0], 0.25, 1e-6);
}

TEST(CvodeIntegrator, FailuresAreOneSentenceAndNothingIsPrinted) {
  numerics::CvodeOptions o;
  o.max_steps = 20;
  o.what = "the test oscillator";
  numerics::CvodeIntegrator cv(
      2, [](double, const double* y, double* dy) { dy[0] = y[1], dy[1] = -y[0]; }, o);
  const double y0[2] = {1.0, 0.0};
  cv.reset(0.0, y0);
  testing::internal::CaptureStderr();
  try {
    cv.advance(1e4);
    ADD_FAILURE() << "a 20-step budget cannot reach t = 1e4";
  } catch (const numerics::CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
    EXPECT_NE(what.find("the test oscillator"), std::string::npos) << what;
    EXPECT_LT(cv.steps(), 21);
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  static_assert(std::is_base_of_v<RunError, numerics::CvodeError>);
}

}  // namespace

namespace {

// An independent shooting of the exact two-sphere meniscus, written out here: classical
// RK4 in arc length (units of the smaller radius a), x' = cos psi, y' = sin psi,
// psi' = S a/T + cos(psi)/y, from the contact circle on sphere 1 (filling angle beta,
// psi = beta + theta - pi/2) to the first upward crossing of y = b cos(psi + theta),
// where sphere 2 (radius b, centre x + b sin(psi + theta)) meets the profile with the
// contact angle; the crossing is located by bisection on the length of the last step.
struct Shot {
  double gap = std::numeric_limits<double>::quiet_NaN();  // [a]
};

Shot shoot(double sigma, double b, double theta, double beta, double h) {
  auto rhs = [&](const double* u, double* du) {
    du[0] = std::cos(u[2]);
    du[1] = std::sin(u[2]);
    du[2] = sigma + std::cos(u[2]) / u[1];
  };
  auto step = [&](const double* u, double dt, double* out) {
    double k1[3], k2[3], k3[3], k4[3], t[3];
    rhs(u, k1);
    for (int i = 0; i < 3; ++i) t[i] = u[i] + 0.5 * dt * k1[i];
    rhs(t, k2);
    for (int i = 0; i < 3; ++i) t[i] = u[i] + 0.5 * dt * k2[i];
    rhs(t, k3);
    for (int i = 0; i < 3; ++i) t[i] = u[i] + dt * k3[i];
    rhs(t, k4);
    for (int i = 0; i < 3; ++i) out[i] = u[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  };
  auto g = [&](const double* u) { return u[1] - b * std::cos(u[2] + theta); };
  double u[3] = {std::cos(beta), std::sin(beta), beta + theta - PI / 2};
  Shot s;
  double gprev = g(u);
  for (long n = 0; n < static_cast<long>(20.0 * (1 + b) / h); ++n) {
    double v[3];
    step(u, h, v);
    if (!(v[1] > 1e-9) || std::fabs(v[2]) > PI) return s;  // pinched or turned over: no bridge
    const double gv = g(v);
    if (gprev < 0 && gv >= 0) {
      double lo = 0, hi = h;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        step(u, mid, v);
        (g(v) < 0 ? lo : hi) = mid;
      }
      step(u, hi, v);
      s.gap = v[0] + b * std::sin(v[2] + theta) - 1 - b;
      return s;
    }
    std::copy(v, v + 3, u);
    gprev = gv;
  }
  return s;
}

}  // namespace

// Issue 12: the cross-check's default must be the exact problem for unequal spheres
// (it used the effective radius). Against the shooting above: the gap of the meniscus
// at a given filling angle, the rupture distance (the largest gap of the family) and
// the force at a gap (the first integral on sphere 1 at the filling angle whose gap it
// is), R2 = 3 R1, theta = 20 deg, 100 kPa. Measured: 6e-11 (rupture), 1e-10 a (gap),
// 5e-10 (force).
TEST(YoungLaplace, DefaultIsTheExactTwoSphereMeniscusAgainstAnIndependentShooting) {
  const double r1 = R, r2 = 3 * R, S = 100e3, theta = 20 * PI / 180, sigma = S * r1 / T, b = r2 / r1;
  auto m = make("young-laplace", S, 20, {}, r1, r2);
  auto* yl = dynamic_cast<const bridge::YoungLaplaceBridge*>(m.get());
  ASSERT_NE(yl, nullptr);
  const double h = 2e-4;
  auto gap = [&](double beta) { return shoot(sigma, b, theta, beta, h).gap; };
  // The shooting's own accuracy: halving the step changes the gap by < 1e-10 a.
  EXPECT_NEAR(gap(0.6), shoot(sigma, b, theta, 0.6, h / 2).gap, 1e-10);
  for (double beta : {0.3, 0.6, 0.9}) EXPECT_NEAR(yl->meniscus(r1, r2, beta).gap / r1, gap(beta), 1e-9) << beta;

  // Rupture distance: the fold, by a scan and golden section on the shooting.
  const double top = PI / 2 - theta;
  double best = 0, gbest = -1;
  for (int i = 1; i < 60; ++i) {
    const double gi = gap(top * i / 60);
    if (gi > gbest) gbest = gi, best = top * i / 60;
  }
  double lo = best - top / 60, hi = best + top / 60;
  const double gr = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const double c = hi - gr * (hi - lo), d = lo + gr * (hi - lo);
    (gap(c) > gap(d) ? hi : lo) = (gap(c) > gap(d) ? d : c);
  }
  const double beta_fold = 0.5 * (lo + hi), rupture = gap(beta_fold) * r1;
  const BridgePair p = m->pair(r1, r2);
  EXPECT_NEAR(p.rupture_distance / rupture, 1.0, 1e-8);  // measured 6e-11

  // The force at half the rupture distance: the physical (larger) filling angle.
  const double D = 0.5 * rupture / r1;
  double a = beta_fold, c = top * (1 - 1e-9);
  ASSERT_LT(gap(c), D);
  for (int it = 0; it < 60; ++it) ((gap(0.5 * (a + c)) > D) ? a : c) = 0.5 * (a + c);
  const double beta = 0.5 * (a + c);
  const double force = PI * std::sin(beta) * std::sin(beta) * sigma * T * r1 + 2 * PI * std::sin(beta) * std::sin(beta + theta) * T * r1;
  const BridgeState s = m->evaluate(p, D * r1);
  EXPECT_NEAR(s.force / force, 1.0, 1e-8);  // measured 5e-10
  EXPECT_NEAR(s.filling_angle_1 / beta, 1.0, 1e-8);

  // The paper's effective radius is a different problem: 0.2 % off here.
  auto eff = make("young-laplace", S, 20, {"radius_rule=effective"}, r1, r2);
  EXPECT_GT(std::fabs(eff->rupture_distance(r1, r2) / p.rupture_distance - 1), 1e-4);
  const PluginInfo& info = Registry::global().info("bridge", "young-laplace");
  EXPECT_EQ(parse_parameter_overrides(info.parameters, {}, "--set").choice("radius_rule"), "exact");
}
