// The engine's batch interface to the contact slot: a law that implements only the
// per-pair compute_pair() (as a plugin loaded at run time may) goes through the
// default batch loop and gives the built-in law's trajectory bit for bit; a law of
// another shape (its own constants, no history) runs without touching the engine.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "sim_helpers.hpp"

using namespace pendular;
using namespace test_support;

namespace {
constexpr double R = 1e-5, RHO = 2500.0;

// hertz-mindlin behind the per-pair interface only (no compute_batch override).
class PerPairOnly : public ContactLaw {
 public:
  PerPairOnly() : inner_(make_plugin<ContactLaw>("hertz-mindlin")) {}
  void prepare(const Material& m) override { inner_->prepare(m); }
  int constants_size() const override { return inner_->constants_size(); }
  int history_size() const override { return inner_->history_size(); }
  void write_pair_constants(double ri, double rj, double mi, double mj, double* out) const override {
    inner_->write_pair_constants(ri, rj, mi, mj, out);
  }
  void write_wall_constants(double ri, double mi, double friction, double* out) const override {
    inner_->write_wall_constants(ri, mi, friction, out);
  }
  void compute_pair(const double* c, const ContactKinematics& k, double* h, ContactForce& out) const override {
    inner_->compute_pair(c, k, h, out);
  }

 private:
  std::unique_ptr<ContactLaw> inner_;
};

// A frictionless linear spring, F_n = k delta: one constant (k), no history.
class NormalSpring : public ContactLaw {
 public:
  explicit NormalSpring(double k) : k_(k) {}
  void prepare(const Material&) override {}
  int constants_size() const override { return 1; }
  int history_size() const override { return 0; }
  void write_pair_constants(double, double, double, double, double* out) const override { out[0] = k_; }
  void write_wall_constants(double, double, double, double* out) const override { out[0] = k_; }
  void compute_pair(const double* c, const ContactKinematics& k, double*, ContactForce& out) const override {
    out.fn = c[0] * k.overlap;
    for (int a = 0; a < 3; ++a) out.f[a] = -out.fn * k.n[a];
  }

 private:
  double k_;
};

Particles cloud(unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 125; ++k) {
    p.add((k % 5) * 2.02 * R + 0.1 * R * u(rng), ((k / 5) % 5) * 2.02 * R + 0.1 * R * u(rng),
          (k / 25) * 2.02 * R + 0.1 * R * u(rng), R * (0.9 + 0.1 * (u(rng) + 1)), RHO);
    p.velocity.x[k] = 0.3 * u(rng);
    p.velocity.y[k] = 0.3 * u(rng);
    p.velocity.z[k] = 0.3 * u(rng);
    p.angular_velocity.x[k] = 0.3 / R * u(rng);
  }
  return p;
}

std::unique_ptr<Simulation> sim_with(std::unique_ptr<ContactLaw> law, Particles p, double wall_friction) {
  Material mat;
  SimulationModels m;
  m.contact = std::move(law);
  m.integrator = make_plugin<Integrator>("velocity-verlet");
  const double lo[3] = {-0.95 * R, -0.95 * R, -0.95 * R}, hi[3] = {9.0 * R, 9.0 * R, 9.0 * R};
  WallBox w = WallBox::cube(lo, hi);
  SimulationOptions opt;
  opt.time_step = 0.2 * rayleigh_time_step(mat, R);
  opt.threads = 1;
  opt.wall_friction = wall_friction;
  return std::make_unique<Simulation>(std::move(p), w, mat, std::move(m), CapillaryConditions{}, opt);
}

}  // namespace

TEST(BatchedLaws, TheDefaultPerPairLoopGivesTheBuiltInTrajectoryBitForBit) {
  for (double wall_friction : {0.0, 0.3}) {
    auto a = sim_with(make_plugin<ContactLaw>("hertz-mindlin"), cloud(3), wall_friction);
    auto b = sim_with(std::make_unique<PerPairOnly>(), cloud(3), wall_friction);
    a->run(1500);
    b->run(1500);
    EXPECT_GT(a->counts().contacts + a->counts().wall_contacts, 0);
    EXPECT_GT(a->counts().wall_contacts, 0);
    for (size_t i = 0; i < 125; ++i) {
      EXPECT_EQ(a->particles().position.x[i], b->particles().position.x[i]) << i;
      EXPECT_EQ(a->particles().angular_velocity.y[i], b->particles().angular_velocity.y[i]) << i;
    }
    for (int w = 0; w < 6; ++w) EXPECT_EQ(a->walls().walls[w].force[0], b->walls().walls[w].force[0]);
  }
}

TEST(BatchedLaws, ALawWithItsOwnConstantsAndNoHistoryRunsInTheEngine) {
  // Head-on, elastic: the spheres rebound with their approach speed (symplectic
  // Verlet: to O(dt^2)) and never spin.
  Particles p;
  p.add(-1.05 * R, 0, 0, R, RHO);
  p.add(1.05 * R, 0, 0, R, RHO);
  p.velocity.x[0] = 0.1;
  p.velocity.x[1] = -0.1;
  const double m = p.mass[0], k = 1e3;
  Material mat;
  SimulationModels models;
  models.contact = std::make_unique<NormalSpring>(k);
  models.integrator = make_plugin<Integrator>("velocity-verlet");
  WallBox w = WallBox::cube(std::array<double, 3>{-1, -1, -1}.data(), std::array<double, 3>{1, 1, 1}.data());
  w.enabled = false;
  SimulationOptions opt;
  // 200 steps per contact duration pi sqrt(m* / k), m* = m / 2.
  opt.time_step = std::numbers::pi * std::sqrt(0.5 * m / k) / 200.0;
  Simulation sim(std::move(p), w, mat, std::move(models), CapillaryConditions{}, opt);
  sim.run(static_cast<long>(2.0 * 0.1 * R / 0.1 / opt.time_step) + 400);
  EXPECT_NEAR(sim.particles().velocity.x[0], -0.1, 1e-4);
  EXPECT_NEAR(sim.particles().velocity.x[1], 0.1, 1e-4);
  EXPECT_EQ(sim.particles().angular_velocity.z[0], 0.0);
}
