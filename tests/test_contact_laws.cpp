// The contact laws (hertz-mindlin, linear) and the velocity-verlet integrator against
// formulas written out independently here: Hertz and Mindlin stiffnesses, the
// tangential spring and its Coulomb limit, the history's rotation, wall constants,
// and the restitution of a normal impact integrated in the test itself (RK4 with
// tiny steps on m* delta'' = -F_n(delta, delta'), forces from the law's compute()).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "anchor.hpp"
#include "contact/elastic_contact_law.hpp"
#include "pendular/contact_law.hpp"
#include "pendular/error.hpp"
#include "pendular/integrator.hpp"
#include "pendular/material.hpp"
#include "pendular/particles.hpp"
#include "pendular/registry.hpp"

using namespace pendular;

namespace {

constexpr double PI = std::numbers::pi;
constexpr double R = 1e-5;  // m, paper particles
const double MASS = 2500.0 * 4.0 / 3.0 * PI * R * R * R;

// Table 1 material, moduli written out here.
const double E_STAR = 70e9 / (2.0 * (1.0 - 0.25 * 0.25));
const double G_STAR = 70e9 / (2.0 * 1.25) / (2.0 * (2.0 - 0.25));

template <class Interface>
std::unique_ptr<Interface> create(const std::string& name, const std::vector<std::string>& sets = {}) {
  const auto& reg = Registry::global();
  const auto& info = reg.info(Interface::kind, name);
  return reg.create<Interface>(name, parse_parameter_overrides(info.parameters, sets, "--set"));
}

// The built-in laws' typed interface (their pair constants as a struct).
std::unique_ptr<contact::ElasticContactLaw> elastic(std::unique_ptr<ContactLaw> law) {
  auto* typed = dynamic_cast<contact::ElasticContactLaw*>(law.get());
  if (!typed) throw std::logic_error("not one of the built-in elastic contact laws");
  law.release();
  return std::unique_ptr<contact::ElasticContactLaw>(typed);
}

std::unique_ptr<contact::ElasticContactLaw> make_law(const std::string& name, double restitution = 0.2,
                                     const std::vector<std::string>& sets = {}, double friction = 0.5) {
  auto law = elastic(create<ContactLaw>(name, sets));
  Material m;
  m.restitution = restitution;
  m.friction = friction;
  law->prepare(m);
  return law;
}

double liggghts_beta(double e) {
  const double le = std::log(e);
  return le / std::sqrt(le * le + PI * PI);
}

ContactKinematics kinematics(double overlap, const double n[3], const double v[3], double dt) {
  ContactKinematics k;
  k.overlap = overlap;
  for (int a = 0; a < 3; ++a) {
    k.n[a] = n[a];
    k.v_rel[a] = v[a];
  }
  k.dt = dt;
  return k;
}

double norm(const double* x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); }
double dot(const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }

// Restitution of a head-on impact at closing speed v: classic RK4 on
// m* delta'' = -F_n(delta, delta') with fixed step h (the force from compute(); zero once
// the overlap is negative), stopped where delta returns to 0. The linear law's force
// jumps at both ends (gamma_n v at zero overlap): the start is evaluated at overlap 0,
// and the step that would cross 0 is halved down to 1e-7 h, then the speed is
// interpolated at the crossing.
double rk4_restitution(const contact::ElasticContactLaw& law, const contact::ElasticPairConstants& pc, double v, double h) {
  const double n[3] = {1, 0, 0};
  auto accel = [&](double d, double w) {
    if (d < 0.0) return 0.0;
    const double vr[3] = {w, 0, 0};
    double hist[3] = {0, 0, 0};
    ContactForce f;
    law.compute(pc, kinematics(d, n, vr, 0.0), hist, f);
    return -f.fn / pc.m_eff;
  };
  double d = 0.0, w = v, step = h;
  for (long s = 0; s < 100000000; ++s) {
    const double k1d = w, k1w = accel(d, w);
    const double k2d = w + 0.5 * step * k1w, k2w = accel(d + 0.5 * step * k1d, w + 0.5 * step * k1w);
    const double k3d = w + 0.5 * step * k2w, k3w = accel(d + 0.5 * step * k2d, w + 0.5 * step * k2w);
    const double k4d = w + step * k3w, k4w = accel(d + step * k3d, w + step * k3w);
    const double dn = d + step / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double wn = w + step / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (s > 0 && dn <= 0.0) {
      if (step > 1e-7 * h) {
        step *= 0.5;  // retry the crossing step at half the size
        continue;
      }
      const double f = d / (d - dn);  // where delta crossed 0 within the step
      return -(w + f * (wn - w)) / v;
    }
    d = dn;
    w = wn;
  }
  return -1.0;
}

// A step of ~1e-6 of the undamped Hertz contact duration at speed v.
double hertz_rk4_step(const contact::ElasticPairConstants& pc, double v) {
  const double dmax = std::pow(15.0 * pc.m_eff * v * v / (16.0 * pc.e_eff * std::sqrt(pc.r_eff)), 0.4);
  return 2.9432 * dmax / v / 1e6;
}

}  // namespace

TEST(ContactLaws, AreRegisteredWithDocumentedParameters) {
  const auto& reg = Registry::global();
  for (const char* name : {"hertz-mindlin", "linear"}) {
    ASSERT_TRUE(reg.contains("contact", name)) << name;
    for (const auto& p : reg.info("contact", name).parameters) EXPECT_FALSE(p.help.empty()) << name << "." << p.name;
  }
  EXPECT_TRUE(reg.contains("integrator", "velocity-verlet"));
  EXPECT_THROW(create<ContactLaw>("hertz-mindlin", {"damping=viscous"}), InputError);
  EXPECT_THROW(create<ContactLaw>("linear", {"kn=-1"}), InputError);
  EXPECT_THROW(make_law("hertz-mindlin", 0.0), InputError);
}

TEST(HertzMindlin, PairConstantsFollowTheSameMaterialFormulas) {
  auto law = make_law("hertz-mindlin");
  const double r2 = 1.3 * R, m2 = MASS * 1.3 * 1.3 * 1.3;
  const auto pc = law->pair_constants(R, r2, MASS, m2);
  EXPECT_NEAR(pc.r_eff, R * r2 / (R + r2), 1e-15 * R);
  EXPECT_NEAR(pc.m_eff / (MASS * m2 / (MASS + m2)), 1.0, 1e-14);
  EXPECT_NEAR(pc.e_eff / E_STAR, 1.0, 1e-14);
  EXPECT_NEAR(pc.g_eff / G_STAR, 1.0, 1e-14);
  EXPECT_EQ(pc.friction, 0.5);
}

TEST(HertzMindlin, StaticOverlapGivesTheHertzForce) {
  auto law = make_law("hertz-mindlin");
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double l = std::sqrt(14.0);
  const double n[3] = {1 / l, 2 / l, 3 / l}, v0[3] = {0, 0, 0};
  for (double d : {1e-10, 1e-9, 1e-8, 1e-7}) {
    double hist[3] = {0, 0, 0};
    ContactForce f;
    law->compute(pc, kinematics(d, n, v0, 1e-9), hist, f);
    const double expected = 4.0 / 3.0 * E_STAR * std::sqrt(R / 2) * std::pow(d, 1.5);
    EXPECT_NEAR(f.fn / expected, 1.0, 1e-13) << "delta = " << d;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.f[a], -expected * n[a], 1e-13 * expected);  // repulsive on i
    EXPECT_EQ(norm(hist), 0.0);
  }
}

TEST(HertzMindlin, NormalDampingFollowsLiggghts) {
  auto law = make_law("hertz-mindlin", 0.2, {"damping=liggghts"});
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double n[3] = {0, 0, 1}, v[3] = {0, 0, 0.3};  // closing at 0.3 m/s
  const double d = 5e-9;
  double hist[3] = {0, 0, 0};
  ContactForce f;
  law->compute(pc, kinematics(d, n, v, 1e-9), hist, f);
  const double sn = 2 * E_STAR * std::sqrt(R / 2 * d);
  const double gamma_n = -2 * std::sqrt(5.0 / 6.0) * liggghts_beta(0.2) * std::sqrt(sn * MASS / 2);
  const double expected = 4.0 / 3.0 * E_STAR * std::sqrt(R / 2) * std::pow(d, 1.5) + gamma_n * 0.3;
  EXPECT_NEAR(f.fn / expected, 1.0, 1e-13);
}

TEST(HertzMindlin, TangentialSpringIsMinusKtTimesTheSumOfVtDt) {
  // Undamped (e = 1) to isolate the spring; then damped (liggghts mode), where the
  // viscous part -gamma_t v_t adds to it.
  for (bool damped : {false, true}) {
    auto law = damped ? make_law("hertz-mindlin", 0.2, {"damping=liggghts"}) : make_law("hertz-mindlin", 1.0);
    const auto pc = law->pair_constants(R, R, MASS, MASS);
    const double d = 2e-8, dt = 5e-10;
    const double n[3] = {0, 0, 1};
    const double kt = 8 * G_STAR * std::sqrt(R / 2 * d);
    const double gamma_t = damped ? -2 * std::sqrt(5.0 / 6.0) * liggghts_beta(0.2) * std::sqrt(kt * MASS / 2) : 0.0;
    double hist[3] = {0, 0, 0}, sum[3] = {0, 0, 0};
    for (int s = 0; s < 40; ++s) {
      // Tangential velocity changing direction, plus a normal component (must not count).
      const double vt[3] = {1e-3 * std::cos(0.1 * s), 2e-3 * std::sin(0.07 * s), 0.0};
      const double v[3] = {vt[0], vt[1], 0.0};
      for (int a = 0; a < 3; ++a) sum[a] += vt[a] * dt;
      ContactForce f;
      law->compute(pc, kinematics(d, n, v, dt), hist, f);
      for (int a = 0; a < 2; ++a) {
        const double expected = -kt * sum[a] - gamma_t * vt[a];
        EXPECT_NEAR(f.f[a], expected, 1e-12 * std::fabs(f.fn)) << "step " << s << " axis " << a;
        EXPECT_NEAR(hist[a], sum[a], 1e-12 * norm(sum) + 1e-30);
      }
      ASSERT_LT(std::hypot(f.f[0], f.f[1]), 0.5 * std::fabs(f.fn)) << "must not slide in this test";
    }
  }
  // A normal velocity component changes the normal force only.
  auto law = make_law("hertz-mindlin", 1.0);
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double n[3] = {0, 0, 1}, v1[3] = {1e-3, 0, 0}, v2[3] = {1e-3, 0, 0.5};
  double h1[3] = {0, 0, 0}, h2[3] = {0, 0, 0};
  ContactForce f1, f2;
  law->compute(pc, kinematics(2e-8, n, v1, 1e-9), h1, f1);
  law->compute(pc, kinematics(2e-8, n, v2, 1e-9), h2, f2);
  EXPECT_DOUBLE_EQ(f1.f[0], f2.f[0]);
  EXPECT_DOUBLE_EQ(h1[0], h2[0]);
  EXPECT_EQ(h2[2], 0.0);
}

TEST(HertzMindlin, CoulombLimitHoldsAndTheHistoryIsRescaled) {
  auto law = make_law("hertz-mindlin", 0.2, {"damping=liggghts"});
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  // Sliding at 0.05 m/s with a long step: the trial spring force exceeds mu F_n at
  // once, the viscous part alone (gamma_t v_t) does not.
  const double d = 2e-8, dt = 2e-7, speed = 0.05;
  const double n[3] = {0, 0, 1};
  const double kt = 8 * G_STAR * std::sqrt(R / 2 * d);
  const double gamma_t = -2 * std::sqrt(5.0 / 6.0) * liggghts_beta(0.2) * std::sqrt(kt * MASS / 2);
  double hist[3] = {0, 0, 0};
  const double v[3] = {0.6 * speed, -0.8 * speed, 0.0};
  double trial_xi = 0.0;
  for (int s = 0; s < 5; ++s) {
    trial_xi = norm(hist) + speed * dt;  // |xi + v_t dt| (collinear here)
    ContactForce f;
    law->compute(pc, kinematics(d, n, v, dt), hist, f);
    const double ft = std::hypot(f.f[0], f.f[1]);
    EXPECT_NEAR(ft, 0.5 * std::fabs(f.fn), 1e-12 * f.fn) << "step " << s;
    // Opposes the sliding.
    EXPECT_LT(f.f[0] * v[0] + f.f[1] * v[1], 0.0);
    // While sliding the spring carries the whole limited force (tangential_history.hpp).
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(-kt * hist[a], f.f[a], 1e-12 * f.fn);
    (void)gamma_t;
    EXPECT_LT(norm(hist), trial_xi);
  }
  // Sliding stops: the spring continues from the rescaled history.
  const double v0[3] = {0, 0, 0};
  const double xi[3] = {hist[0], hist[1], hist[2]};
  ContactForce f;
  law->compute(pc, kinematics(d, n, v0, dt), hist, f);
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(f.f[a], -kt * xi[a], 1e-12 * f.fn);
  EXPECT_LE(std::hypot(f.f[0], f.f[1]), 0.5 * f.fn * (1 + 1e-12));
}

TEST(HertzMindlin, HistoryIsRotatedIntoTheNewTangentPlane) {
  auto law = make_law("hertz-mindlin", 1.0);
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double d = 2e-8;
  const double kt = 8 * G_STAR * std::sqrt(R / 2 * d);
  const double v0[3] = {0, 0, 0};
  for (double angle : {0.01, 0.2, 1.0}) {
    double hist[3] = {1e-9, 0.0, 0.0};  // in the plane normal to z
    // The normal turned about y by `angle`: n = (sin, 0, cos).
    const double n[3] = {std::sin(angle), 0.0, std::cos(angle)};
    ContactForce f;
    law->compute(pc, kinematics(d, n, v0, 1e-9), hist, f);
    EXPECT_NEAR(dot(hist, n), 0.0, 1e-24);
    EXPECT_NEAR(norm(hist), 1e-9, 1e-22);
    EXPECT_NEAR(hist[0], 1e-9 * std::cos(angle), 1e-22);
    EXPECT_NEAR(hist[2], -1e-9 * std::sin(angle), 1e-22);
    // The force: the normal part plus -kt xi.
    const double fn = 4.0 / 3.0 * E_STAR * std::sqrt(R / 2) * std::pow(d, 1.5);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.f[a], -fn * n[a] - kt * hist[a], 1e-12 * fn);
  }
}

TEST(HertzMindlin, WallConstantsUseTheParticleAndTheSameMaterial) {
  for (const char* name : {"hertz-mindlin", "linear"}) {
    auto law = make_law(name);
    const auto w = law->wall_constants(R, MASS);
    const auto p = law->pair_constants(R, R, MASS, MASS);
    EXPECT_DOUBLE_EQ(w.r_eff, R) << name;
    EXPECT_DOUBLE_EQ(w.m_eff, MASS) << name;
    EXPECT_NEAR(w.e_eff / E_STAR, 1.0, 1e-14) << name;
    EXPECT_NEAR(w.g_eff / G_STAR, 1.0, 1e-14) << name;
    EXPECT_EQ(w.friction, 0.0) << name;  // smooth walls
    EXPECT_GT(w.damping, p.damping) << name;
    // The impact of a particle on the wall rebounds with e as well.
    EXPECT_NEAR(rk4_restitution(*law, w, 1.0, hertz_rk4_step(w, 1.0)), 0.2, 1e-6) << name;
  }
}

class HertzRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HertzRestitution, CalibratedDampingGivesTheRestitutionAtAnySpeed) {
  const double e = GetParam();
  auto law = make_law("hertz-mindlin", e);
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  for (double v : {0.01, 1.0, 10.0}) EXPECT_NEAR(rk4_restitution(*law, pc, v, hertz_rk4_step(pc, v)), e, 1e-6) << v;
  // Unequal spheres: the restitution depends on nothing but the prefactor.
  const auto pc2 = law->pair_constants(0.9 * R, 1.1 * R, MASS * 0.729, MASS * 1.331);
  EXPECT_NEAR(rk4_restitution(*law, pc2, 0.3, hertz_rk4_step(pc2, 0.3)), e, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(E, HertzRestitution, ::testing::Values(0.1, 0.2, 0.5, 0.9));

// The brief expected LIGGGHTS' formula (from the linear spring-dashpot) to miss e for
// the Hertz law. Measured: it does not, to 1e-9 (RK4 here, CVODE in the verification):
// for damping proportional to delta^(1/4) v the formula is exact (Antypov and Elliott,
// EPL 94 (2011) 50004). Only clipping the tensile end of F_n (LIGGGHTS' limitForce)
// changes the restitution: to 0.3249 at e = 0.2 (RK4, converged).
TEST(HertzMindlin, LiggghtsFormulaIsExactForHertzDamping) {
  auto lig = make_law("hertz-mindlin", 0.2, {"damping=liggghts"});
  auto cal = make_law("hertz-mindlin", 0.2);
  const auto pl = lig->pair_constants(R, R, MASS, MASS), pc = cal->pair_constants(R, R, MASS, MASS);
  EXPECT_NEAR(pl.damping / pc.damping, 1.0, 1e-8);
  const double measured = rk4_restitution(*lig, pl, 1.0, hertz_rk4_step(pl, 1.0));
  EXPECT_NEAR(measured, 0.2, 1e-6);
  char text[32];
  std::snprintf(text, sizeof text, "%.12f", measured);
  RecordProperty("liggghts_restitution_at_e_0_2", text);
}

TEST(HertzMindlin, CriticalTimeStepIsAFractionOfTheHertzContactDuration) {
  auto law = make_law("hertz-mindlin");
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double dmax = std::pow(15.0 * (MASS / 2) / (16.0 * E_STAR * std::sqrt(R / 2)), 0.4);  // v = 1
  EXPECT_NEAR(law->critical_time_step(pc, 1.0) / (2.9432 * dmax / 20), 1.0, 1e-12);
  EXPECT_NEAR(law->critical_time_step(pc, 32.0) / law->critical_time_step(pc, 1.0), 0.5, 1e-12);  // v^(-1/5)
  EXPECT_THROW(law->critical_time_step(pc, 0.0), std::invalid_argument);
}

class LinearRestitution : public ::testing::TestWithParam<double> {};

TEST_P(LinearRestitution, ClosedFormDampingGivesTheRestitution) {
  const double e = GetParam();
  for (const std::vector<std::string>& sets : {std::vector<std::string>{}, std::vector<std::string>{"kn=2e4"}}) {
    auto law = make_law("linear", e, sets);
    const auto pc = law->pair_constants(R, R, MASS, MASS);
    const double kn = sets.empty() ? 4.0 / 3.0 * E_STAR * (R / 2) * std::sqrt(1e-3) : 2e4;
    const double h = PI * std::sqrt(pc.m_eff / kn) / 1e5;
    EXPECT_NEAR(rk4_restitution(*law, pc, 1.0, h), e, 1e-6);
    // Stiffness: static force kn delta.
    const double n[3] = {1, 0, 0}, v0[3] = {0, 0, 0};
    double hist[3] = {0, 0, 0};
    ContactForce f;
    law->compute(pc, kinematics(1e-8, n, v0, 1e-9), hist, f);
    EXPECT_NEAR(f.fn / (kn * 1e-8), 1.0, 1e-13);
  }
}

INSTANTIATE_TEST_SUITE_P(E, LinearRestitution, ::testing::Values(0.1, 0.2, 0.5, 0.9));

TEST(Linear, TangentialSpringAndCoulombLimit) {
  auto law = make_law("linear", 1.0, {"kn=1e4"});
  const auto pc = law->pair_constants(R, R, MASS, MASS);
  const double kt = 2.0 / 7.0 * 1e4, d = 1e-8, dt = 1e-9;
  const double n[3] = {0, 1, 0}, v[3] = {1e-2, 0, 0};
  double hist[3] = {0, 0, 0};
  ContactForce f;
  law->compute(pc, kinematics(d, n, v, dt), hist, f);
  EXPECT_NEAR(f.f[0], -kt * 1e-2 * dt, 1e-12 * std::fabs(f.f[0]));
  EXPECT_NEAR(f.f[1], -1e4 * d, 1e-12 * 1e4 * d);
  const double fast[3] = {100.0, 0, 0};
  law->compute(pc, kinematics(d, n, fast, dt), hist, f);
  EXPECT_NEAR(std::fabs(f.f[0]), 0.5 * f.fn, 1e-12 * f.fn);
  EXPECT_NEAR(-kt * hist[0], f.f[0], 1e-12 * f.fn);  // undamped: spring = limited force
}

TEST(VelocityVerlet, HalfStepsFollowTheScheme) {
  auto integ = create<Integrator>("velocity-verlet");
  Particles p;
  p.add(0, 0, 0, R, 2500.0);
  p.add(1, 2, 3, 2 * R, 2500.0);
  for (size_t i = 0; i < 2; ++i) {
    p.velocity.x[i] = 1.0 + i;
    p.velocity.y[i] = -2.0;
    p.velocity.z[i] = 0.5;
    p.angular_velocity.z[i] = 10.0 * (i + 1);
    p.force.x[i] = 1e-6 * (i + 1);
    p.force.y[i] = 0.0;
    p.force.z[i] = -1e-6;
    p.torque.x[i] = 1e-12;
  }
  const Particles before = p;
  const double dt = 1e-3;
  integ->first_half(p, dt);
  for (size_t i = 0; i < 2; ++i) {
    const double vx = before.velocity.x[i] + before.force.x[i] / before.mass[i] * dt / 2;
    const double vz = before.velocity.z[i] + before.force.z[i] / before.mass[i] * dt / 2;
    EXPECT_DOUBLE_EQ(p.velocity.x[i], vx);
    EXPECT_DOUBLE_EQ(p.velocity.z[i], vz);
    EXPECT_DOUBLE_EQ(p.position.x[i], before.position.x[i] + vx * dt);
    EXPECT_DOUBLE_EQ(p.position.y[i], before.position.y[i] - 2.0 * dt);
    EXPECT_DOUBLE_EQ(p.position.z[i], before.position.z[i] + vz * dt);
    EXPECT_DOUBLE_EQ(p.angular_velocity.x[i], before.torque.x[i] / before.inertia[i] * dt / 2);
    EXPECT_DOUBLE_EQ(p.angular_velocity.z[i], before.angular_velocity.z[i]);
  }
  p.force.x[0] = 3e-6;
  integ->second_half(p, dt);
  EXPECT_DOUBLE_EQ(p.velocity.x[0], before.velocity.x[0] + (1e-6 + 3e-6) / before.mass[0] * dt / 2);
  EXPECT_DOUBLE_EQ(p.angular_velocity.x[1], 2 * before.torque.x[1] / before.inertia[1] * dt / 2);
}

TEST(VelocityVerlet, HarmonicOscillatorIsSecondOrder) {
  // x'' = -x with the integrator: the error after one period falls 4x per halving of dt.
  auto integ = create<Integrator>("velocity-verlet");
  auto error = [&](int steps) {
    Particles p;
    p.add(1.0, 0, 0, 0.1, 1.0 / (4.0 / 3.0 * PI * 1e-3));  // mass 1
    const double dt = 2 * PI / steps;
    p.force.x[0] = -p.position.x[0] * p.mass[0];
    for (int s = 0; s < steps; ++s) {
      integ->first_half(p, dt);
      p.force.x[0] = -p.position.x[0] * p.mass[0];
      integ->second_half(p, dt);
    }
    return std::hypot(p.position.x[0] - 1.0, p.velocity.x[0]);
  };
  const double e1 = error(100), e2 = error(200);
  EXPECT_NEAR(e1 / e2, 4.0, 0.1);
}
