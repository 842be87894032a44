// The `cvode` reference integrator (issue 11, item 6) through the engine.
#include <gtest/gtest.h>

#include <cmath>

#include "pendular/error.hpp"
#include "sim_helpers.hpp"

using namespace pendular;
using test_support::make_plugin;

namespace {

std::unique_ptr<Simulation> falling_spheres(const std::string& integrator, double friction) {
  Particles p;
  p.add(0, 0, 0, 1e-5, 2500);
  p.add(1e-4, 0, 0, 1e-5, 2500);  // apart: no contact, gravity alone
  p.velocity.x[1] = 0.3;
  p.angular_velocity.z[0] = 5.0;
  SimulationModels m;
  m.contact = make_plugin<ContactLaw>("hertz-mindlin");
  m.bridge = make_plugin<BridgeModel>("none");
  m.integrator = make_plugin<Integrator>(integrator);
  const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
  WallBox w = WallBox::cube(lo, hi);
  w.enabled = false;
  SimulationOptions o;
  o.time_step = 1e-6;
  o.threads = 1;
  o.gravity[2] = -9.81;
  Material mat;
  mat.friction = friction;
  return std::make_unique<Simulation>(std::move(p), w, mat, std::move(m), CapillaryConditions{}, o);
}

}  // namespace

TEST(CvodeIntegrator, FreeFlightIsExactAndSpinIsKept) {
  auto sim = falling_spheres("cvode", 0.0);
  EXPECT_TRUE(sim->integrator().whole_step());
  sim->run(200);
  const double t = sim->time();
  const Particles& p = sim->particles();
  // To the tolerance on the scaled states (x / R, v dt / R), accumulated over 200
  // steps: 1e-9 of the displacement here (5e-12 of a radius).
  EXPECT_NEAR(p.position.z[0], -0.5 * 9.81 * t * t, 1e-9 * 0.5 * 9.81 * t * t);
  EXPECT_NEAR(p.velocity.z[0], -9.81 * t, 1e-9 * 9.81 * t);
  EXPECT_NEAR(p.position.x[1], 1e-4 + 0.3 * t, 1e-9 * 0.3 * t);
  EXPECT_DOUBLE_EQ(p.angular_velocity.z[0], 5.0);
  // The forces after a step are the end state's, as with velocity Verlet.
  EXPECT_DOUBLE_EQ(p.force.z[0], -9.81 * p.mass[0]);
}

TEST(CvodeIntegrator, AgreesWithVelocityVerletWhereVerletIsExact) {
  // Constant forces: velocity Verlet is exact too, so the two agree to CVODE's tolerance.
  auto a = falling_spheres("cvode", 0.0), b = falling_spheres("velocity-verlet", 0.0);
  a->run(50);
  b->run(50);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(a->particles().position.z[i], b->particles().position.z[i], 1e-9 * std::fabs(b->particles().position.z[i]));
    EXPECT_NEAR(a->particles().velocity.z[i], b->particles().velocity.z[i], 1e-9 * std::fabs(b->particles().velocity.z[i]));
  }
}

TEST(CvodeIntegrator, FrictionIsRefusedWithASentence) {
  auto sim = falling_spheres("cvode", 0.5);
  try {
    sim->step();
    FAIL() << "a frictional scene was integrated by cvode";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("frictionless"), std::string::npos) << what;
    EXPECT_NE(what.find("material.friction = 0.5"), std::string::npos) << what;
  }
  EXPECT_THROW(make_plugin<Integrator>("cvode", {"rel_tol=0"}), InputError);
  EXPECT_THROW(make_plugin<Integrator>("cvode", {"method=rk4"}), InputError);
}
