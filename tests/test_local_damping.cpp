// The `local-damping` integrator (Cundall's non-viscous local damping) against the
// formula written out here, step by step, and its use per stage in a run: one particle
// pushed by a constant force, the damped kicks computed by hand; damping 0 is velocity
// Verlet bit for bit; a stage's `integrator:` is taken (and refused with a sentence
// when wrong); a shearing stage with it gets a warning.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "anchor.hpp"
#include "cli_runner.hpp"
#include "file_helpers.hpp"
#include "pendular/error.hpp"
#include "pendular/integrator.hpp"
#include "pendular/parameters.hpp"
#include "pendular/particles.hpp"
#include "pendular/registry.hpp"

using namespace pendular;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Integrator> create(const std::string& name, const std::vector<std::string>& sets = {}) {
  const auto& reg = Registry::global();
  return reg.create<Integrator>(name,
                                parse_parameter_overrides(reg.info(Integrator::kind, name).parameters, sets, "--set"));
}

double sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

}  // namespace

TEST(LocalDamping, EachKickRemovesOrAddsAlphaTimesTheForceAgainstTheMotion) {
  const double alpha = 0.3, dt = 1e-8;
  auto integ = create("local-damping", {"damping=0.3"});
  EXPECT_FALSE(integ->physical());
  Particles p;
  p.add(0, 0, 0, 1e-5, 2500.0);
  const double im = p.inv_mass[0], ii = p.inv_inertia[0];
  // x: force along the motion (damped down); y: force against it (raised); z: at rest.
  p.velocity.x[0] = 1e-3;
  p.velocity.y[0] = 1e-3;
  p.force.x[0] = 2e-9;
  p.force.y[0] = -2e-9;
  p.force.z[0] = 5e-10;
  p.angular_velocity.x[0] = -2.0;
  p.torque.x[0] = 1e-15;
  double vx = 1e-3, vy = 1e-3, vz = 0.0, wx = -2.0, x = 0.0;
  integ->first_half(p, dt);
  vx += 0.5 * dt * (2e-9 - alpha * 2e-9 * sgn(1e-3)) * im;
  vy += 0.5 * dt * (-2e-9 - alpha * 2e-9 * sgn(1e-3)) * im;
  vz += 0.5 * dt * 5e-10 * im;  // at rest: sign 0, undamped
  wx += 0.5 * dt * (1e-15 - alpha * 1e-15 * sgn(-2.0)) * ii;
  x += vx * dt;
  EXPECT_DOUBLE_EQ(p.velocity.x[0], vx);
  EXPECT_DOUBLE_EQ(p.velocity.y[0], vy);
  EXPECT_DOUBLE_EQ(p.velocity.z[0], vz);
  EXPECT_DOUBLE_EQ(p.angular_velocity.x[0], wx);
  EXPECT_DOUBLE_EQ(p.position.x[0], x);
  // The second kick damps against the full-step estimate v + F/m dt/2: make the force
  // large enough to reverse x's velocity within the half step.
  const double f2 = -4.0 * vx / (dt * im);
  p.force.x[0] = f2;
  integ->second_half(p, dt);
  const double estimate = vx + 0.5 * dt * f2 * im;
  ASSERT_LT(estimate, 0.0);
  vx += 0.5 * dt * (f2 - alpha * std::fabs(f2) * sgn(estimate)) * im;
  EXPECT_DOUBLE_EQ(p.velocity.x[0], vx);
}

TEST(LocalDamping, DampingZeroIsVelocityVerletBitForBit) {
  auto a = create("local-damping", {"damping=0"});
  auto b = create("velocity-verlet");
  Particles p, q;
  for (int k = 0; k < 50; ++k) {
    p.add(1e-5 * k, 0, 0, 1e-5, 2500.0);
    p.velocity.x[k] = 1e-3 * std::sin(k);
    p.velocity.y[k] = -1e-3 * std::cos(k);
    p.angular_velocity.z[k] = 0.1 * k - 2;
  }
  q = p;
  for (int s = 0; s < 100; ++s) {
    for (size_t k = 0; k < p.size(); ++k) {
      p.force.x[k] = q.force.x[k] = -1e3 * p.position.x[k] + 1e-9 * std::cos(s + k);
      p.torque.z[k] = q.torque.z[k] = 1e-16 * std::sin(3.0 * s - k);
    }
    a->first_half(p, 1e-9);
    b->first_half(q, 1e-9);
    a->second_half(p, 1e-9);
    b->second_half(q, 1e-9);
  }
  EXPECT_EQ(p.position.x, q.position.x);
  EXPECT_EQ(p.velocity.x, q.velocity.x);
  EXPECT_EQ(p.velocity.y, q.velocity.y);
  EXPECT_EQ(p.angular_velocity.z, q.angular_velocity.z);
}

TEST(LocalDamping, AnOscillatorLosesTheClosedFormAmplitudeEachHalfPeriod) {
  const double alpha = 0.2, k = 1e3;
  auto integ = create("local-damping", {"damping=0.2"});
  Particles p;
  p.add(0, 0, 0, 1e-5, 2500.0);
  const double period = 2 * M_PI * std::sqrt(1.0 / (p.inv_mass[0] * k)), dt = period / 2000;
  p.position.x[0] = 1e-7;
  p.force.x[0] = -k * p.position.x[0];
  std::vector<double> turning{1e-7};
  double last_v = 0, last_x = 1e-7;
  for (int s = 0; s < 4 * 2000; ++s) {
    integ->first_half(p, dt);
    p.force.x[0] = -k * p.position.x[0];
    integ->second_half(p, dt);
    const double v = p.velocity.x[0], x = p.position.x[0];
    if (last_v != 0 && (v > 0) != (last_v > 0)) turning.push_back(std::max(std::fabs(x), std::fabs(last_x)));
    last_v = v;
    last_x = x;
  }
  ASSERT_GE(turning.size(), 6u);
  for (size_t n = 1; n < 6; ++n)
    EXPECT_NEAR(turning[n] / turning[n - 1], std::sqrt((1 - alpha) / (1 + alpha)), 2e-3) << n;
}

TEST(LocalDamping, DampingOutsideZeroToOneIsRefused) {
  EXPECT_THROW(create("local-damping", {"damping=1"}), InputError);
  EXPECT_THROW(create("local-damping", {"damping=-0.1"}), InputError);
}

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_local_damping");

std::string scene(const std::string& first_stage_extra, const std::string& shear_extra = "") {
  return "particles:\n  generate: {count: 200, solid_fraction: 0.45, initial_scale: 0.6, seed: 5}\n"
         "bridge: none\nthreads: 1\n"
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 1000, relax_steps: 500" +
         first_stage_extra +
         "}\n"
         "  - {type: triaxial-compression, lateral_stress: 1 kPa, strain_rate: 500, max_axial_strain: 0.002" +
         shear_extra +
         "}\n"
         "output: {sample_interval: 250, checkpoint_seconds: 0}\n";
}

std::string write(const std::string& name, const std::string& text) {
  return test_support::write_file_in(dir, name, text);
}

using test_support::slurp;

}  // namespace

// A stage's `integrator:` is used for that stage only, recorded in the resolved
// config, logged; a shearing stage with a non-physical integrator warns.
TEST(LocalDamping, AStageIntegratesWithItsOwnIntegrator) {
  const std::string cfg =
      write("staged.yaml", scene(", integrator: {model: local-damping, damping: 0.7}", ", integrator: local-damping"));
  const fs::path out = dir / "staged";
  const auto r = test_support::run_pendular("run '" + cfg + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stage radius-expansion integrates with local-damping (damping 0.7) (stages[0].integrator)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("stage triaxial-compression shears with local-damping (damping 0.2), which is not the "
                       "equations of motion"),
            std::string::npos)
      << r.err;
  // summary.json: each stage's own steps and the run's cost at its end.
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["stages"][0]["steps"].get<long>(), 1500);  // growth_steps + relax_steps
  EXPECT_EQ(summary["stages"][0]["steps"].get<long>() + summary["stages"][1]["steps"].get<long>(),
            summary["steps"].get<long>());
  EXPECT_GT(summary["stages"][0]["elapsed_cpu_s"].get<double>(), 0.0);
  EXPECT_GE(summary["stages"][1]["elapsed_wall_s"].get<double>(), summary["stages"][0]["elapsed_wall_s"].get<double>());
  EXPECT_LE(summary["stages"][1]["elapsed_wall_s"].get<double>(), summary["wall_time_s"].get<double>());
  const std::string resolved = slurp(out / "config.resolved.yaml");
  EXPECT_NE(resolved.find("model: local-damping"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("damping: 0.7"), std::string::npos) << resolved;
  // The same scene without the stage integrators follows another trajectory.
  const std::string plain = write("plain.yaml", scene(""));
  const auto p = test_support::run_pendular("run '" + plain + "' --out '" + (dir / "plain").string() + "'");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.err.find("integrates with"), std::string::npos) << p.err;
  EXPECT_NE(slurp(out / "timeseries.csv"), slurp(dir / "plain" / "timeseries.csv"));
}

TEST(LocalDamping, ABadStageIntegratorIsRefusedWithItsPath) {
  const std::string cfg = write("bad.yaml", scene(", integrator: {model: local-damping, damping: 1.5}"));
  const auto r = test_support::run_pendular("run '" + cfg + "' --out '" + (dir / "bad").string() + "' --check");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("stages[0].integrator.damping"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1.5"), std::string::npos) << r.err;
  const std::string unknown = write("unknown.yaml", scene(", integrator: {model: leapfrog}"));
  const auto u = test_support::run_pendular("run '" + unknown + "' --out '" + (dir / "unknown").string() + "' --check");
  EXPECT_EQ(u.exit_code, 2) << u.err;
  EXPECT_NE(u.err.find("leapfrog"), std::string::npos) << u.err;
  EXPECT_NE(u.err.find("local-damping"), std::string::npos) << u.err;  // the allowed names
}
