// The engine through small scenes whose answers are known independently.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>

#include "pendular/error.hpp"
#include "sim_helpers.hpp"

using namespace pendular;
using namespace test_support;

namespace {
constexpr double R = 1e-5, RHO = 2500.0;

double dt_for(const Material& m, double frac = 0.05) { return frac * rayleigh_time_step(m, R); }

// A cloud of non-overlapping spheres with random velocities and spins.
Particles cloud(int n, double spacing, unsigned seed, double speed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int side = static_cast<int>(std::ceil(std::cbrt(n)));
  for (int k = 0; k < n; ++k) {
    const int a = k % side, b = (k / side) % side, c = k / (side * side);
    p.add(a * spacing + 0.1 * R * u(rng), b * spacing + 0.1 * R * u(rng), c * spacing + 0.1 * R * u(rng),
          R * (0.9 + 0.2 * (u(rng) + 1) / 2), RHO);
    p.velocity.x[k] = speed * u(rng);
    p.velocity.y[k] = speed * u(rng);
    p.velocity.z[k] = speed * u(rng);
    p.angular_velocity.x[k] = speed / R * u(rng);
  }
  return p;
}

double momentum(const Particles& p, int axis) {
  const auto& v = axis == 0 ? p.velocity.x : axis == 1 ? p.velocity.y : p.velocity.z;
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) s += p.mass[i] * v[i];
  return s;
}

}  // namespace

TEST(Simulation, HeadOnImpactReboundsWithTheRestitution) {
  SceneSpec s;
  s.options.time_step = dt_for(s.material);
  for (double v : {0.01, 1.0}) {
    Particles p;
    p.add(-R - 1e-8, 0, 0, R, RHO);
    p.add(R + 1e-8, 0, 0, R, RHO);
    p.velocity.x = {v / 2, -v / 2};
    auto sim = make_simulation(p, s);
    bool touched = false;
    for (int k = 0; k < 2000000; ++k) {
      sim->step();
      touched = touched || sim->counts().contacts > 0;
      if (touched && sim->counts().contacts == 0) break;
    }
    const auto& q = sim->particles();
    EXPECT_NEAR((q.velocity.x[1] - q.velocity.x[0]) / v, 0.2, 0.2 * 0.01) << v;
    EXPECT_NEAR(momentum(q, 0), 0.0, 1e-12 * q.mass[0] * v);
  }
}

TEST(Simulation, MomentumIsConservedInAFreeCloud) {
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  auto sim = make_simulation(cloud(64, 2.05 * R, 3, 0.5), s);
  double p0[3];
  for (int a = 0; a < 3; ++a) p0[a] = momentum(sim->particles(), a);
  sim->run(3000);
  EXPECT_GT(sim->neighbor_list().builds(), 1);
  const double scale = sim->particles().mass[0] * 0.5 * 64;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(momentum(sim->particles(), a), p0[a], 1e-13 * scale);
}

TEST(Simulation, ContactHistorySurvivesNeighbourListRebuilds) {
  // The same frictional cloud with a tiny skin (many rebuilds) and a huge one (one
  // build): identical trajectories, so history is carried across rebuilds.
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  s.options.threads = 1;
  auto a = (s.options.skin = 0.02 * R, make_simulation(cloud(27, 2.02 * R, 5, 0.3), s));
  auto b = (s.options.skin = 20 * R, make_simulation(cloud(27, 2.02 * R, 5, 0.3), s));
  a->run(4000);
  b->run(4000);
  EXPECT_GT(a->neighbor_list().builds(), 20);
  EXPECT_LT(b->neighbor_list().builds() * 3, a->neighbor_list().builds());
  for (size_t i = 0; i < 27; ++i) {
    EXPECT_NEAR(a->particles().position.x[i], b->particles().position.x[i], 1e-15);
    EXPECT_NEAR(a->particles().angular_velocity.z[i], b->particles().angular_velocity.z[i],
                1e-9 * std::fabs(b->particles().angular_velocity.z[i]) + 1e-6);
  }
}

TEST(Simulation, RunsAreIdenticalForAFixedThreadCount) {
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  s.options.threads = 2;
  auto a = make_simulation(cloud(125, 2.02 * R, 7, 0.3), s);
  auto b = make_simulation(cloud(125, 2.02 * R, 7, 0.3), s);
  a->run(2000);
  b->run(2000);
  for (size_t i = 0; i < 125; ++i) {
    EXPECT_EQ(a->particles().position.x[i], b->particles().position.x[i]);
    EXPECT_EQ(a->particles().velocity.z[i], b->particles().velocity.z[i]);
  }
  s.options.threads = 1;
  auto c = make_simulation(cloud(125, 2.02 * R, 7, 0.3), s);
  c->run(2000);
  // By id: the engine orders its particles as it likes (at two threads each part's
  // ghosts first), one thread and two need not agree on it.
  std::map<std::int64_t, size_t> in_c;
  for (size_t k = 0; k < 125; ++k) in_c[c->particles().id[k]] = k;
  for (size_t i = 0; i < 125; ++i) {
    const auto it = in_c.find(a->particles().id[i]);
    ASSERT_NE(it, in_c.end());
    EXPECT_NEAR(a->particles().position.x[i], c->particles().position.x[it->second], 1e-6 * R);
  }
}

TEST(Simulation, AReSortAtTwoThreadsLeavesTheListABuildMakes) {
  // At two threads a re-sort also gathers each part's ghosts at the front of its rows,
  // and renumbers the list it just built instead of building it again: the list must
  // be, entry for entry, the one a build at the same positions makes.
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  s.options.threads = 2;
  s.options.resort_interval = 40;
  s.options.resort_disorder = 0.0;  // at every interval
  auto sim = make_simulation(cloud(343, 2.02 * R, 7, 0.3), s);
  sim->run(81);  // the re-sorts at steps 40 and 80, the last the step's last work
  ASSERT_EQ(sim->resorts(), 2);
  ASSERT_EQ(sim->threads(), 2);
  NeighborList fresh;
  fresh.configure(sim->neighbor_list().interaction_range(), sim->neighbor_list().skin());
  fresh.build(sim->particles());
  EXPECT_EQ(fresh.offsets(), sim->neighbor_list().offsets());
  EXPECT_EQ(fresh.neighbors(), sim->neighbor_list().neighbors());
  EXPECT_FALSE(sim->neighbor_list().needs_rebuild(sim->particles()));
}

TEST(Simulation, TwoThreadForceSumsAreTheirPairsThroughReSortsAndSplitChanges) {
  // The threads' buffers are zeroed in pieces (the reduction zeroes the rows of its own
  // buffer it reads; a step zeroes the rows another thread read the step before), so a
  // row left from an earlier split, ghost list or particle order would add a stale sum.
  // At every step each particle's force must be the sum of its pairs' forces as the
  // step's interaction records give them, with re-sorts every third step and the split
  // moved up and down between them (as a restored checkpoint's may be).
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  s.options.threads = 2;
  s.options.resort_interval = 3;
  s.options.resort_disorder = 0.0;  // at every interval
  s.options.skin = 0.005 * R;
  const size_t n = 343;
  auto sim = make_simulation(cloud(static_cast<int>(n), 1.98 * R, 11, 1.0), s);
  ASSERT_EQ(sim->threads(), 2);
  long contacts = 0;
  for (int k = 0; k < 120; ++k) {
    if (k % 4 == 2) {
      ASSERT_TRUE(sim->adopt_force_split({0, k % 8 == 2 ? size_t{110} : size_t{230}, n}));
    }
    sim->request_interactions();
    sim->step();
    const Particles& p = sim->particles();
    std::vector<double> f(3 * n, 0.0);
    for (const Interaction& it : sim->interactions()) {
      for (int a = 0; a < 3; ++a) {
        const double fi = it.contact_force[a] + it.capillary_force[a];
        f[3 * static_cast<size_t>(it.i) + a] += fi;
        if (it.j >= 0) f[3 * static_cast<size_t>(it.j) + a] -= fi;
      }
      contacts += it.contact;
    }
    double fmax = 0.0;
    for (double v : f) fmax = std::max(fmax, std::fabs(v));
    ASSERT_GT(fmax, 0.0) << "step " << k;
    for (size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(p.force.x[i], f[3 * i], 1e-12 * fmax) << "step " << k << " particle " << i;
      ASSERT_NEAR(p.force.y[i], f[3 * i + 1], 1e-12 * fmax) << "step " << k << " particle " << i;
      ASSERT_NEAR(p.force.z[i], f[3 * i + 2], 1e-12 * fmax) << "step " << k << " particle " << i;
    }
  }
  EXPECT_GE(sim->resorts(), 39);
  EXPECT_GT(sim->neighbor_list().builds(), 60);
  EXPECT_GT(contacts, 120 * 60);
}

// 125 spheres in a cloud on two threads, without re-sorts, after 5 steps: the phase
// timing tests' scene.
std::unique_ptr<Simulation> two_thread_cloud() {
  SceneSpec s;
  s.options.time_step = dt_for(s.material, 0.2);
  s.options.threads = 2;
  s.options.resort_interval = 0;
  auto sim = make_simulation(cloud(125, 2.02 * R, 7, 0.3), s);
  sim->run(5);
  return sim;
}

TEST(Simulation, PhaseTimesCountTheFusedStepsOfEachThread) {
  auto sim = two_thread_cloud();
  EXPECT_TRUE(sim->phase_times().empty());  // off by default
  sim->time_phases(true);
  const long builds = sim->neighbor_list().builds();
  sim->run(40);
  ASSERT_EQ(sim->phase_times().size(), 2u);
  for (const auto& pt : sim->phase_times()) {
    // Every step ran the fused pass but those a rebuild interrupted (each interrupted
    // pass is one build).
    EXPECT_EQ(pt.steps, 40 - (sim->neighbor_list().builds() - builds));
    EXPECT_GT(pt.pairs, 0.0);
    EXPECT_GE(pt.first_half, 0.0);
    EXPECT_GE(pt.wait_first, 0.0);
    EXPECT_GE(pt.wait_pairs, 0.0);
    EXPECT_GT(pt.sums, 0.0);
  }
  for (const auto& pt : sim->phase_times()) EXPECT_TRUE(pt.per_step.empty());  // not asked for
  sim->time_phases(false);
  sim->run(5);
  EXPECT_EQ(sim->phase_times()[0].steps, 0);  // cleared, and no longer counted
}

TEST(Simulation, PhaseTimesPerStepAddUpToTheSumsWithinWhatWasReserved) {
  auto sim = two_thread_cloud();
  sim->time_phases(true, 25);  // room for 25 steps, then no more records
  sim->run(40);
  for (const auto& pt : sim->phase_times()) {
    ASSERT_GT(pt.steps, 25);
    ASSERT_EQ(pt.per_step.size(), 3u * 25u);
    // The first 25 steps' records: each phase's time of that step, so their sums stay
    // within each phase's total over all the steps.
    double first = 0, pairs = 0, sums = 0;
    for (size_t k = 0; k < 25; ++k) {
      EXPECT_GE(pt.per_step[3 * k], 0.0f);
      EXPECT_GT(pt.per_step[3 * k + 1], 0.0f);
      EXPECT_GT(pt.per_step[3 * k + 2], 0.0f);
      first += pt.per_step[3 * k];
      pairs += pt.per_step[3 * k + 1];
      sums += pt.per_step[3 * k + 2];
    }
    EXPECT_LE(first, pt.first_half * 1.0001 + 1e-3);
    EXPECT_LE(pairs, pt.pairs * 1.0001 + 1e-3);
    EXPECT_LE(sums, pt.sums * 1.0001 + 1e-3);
    EXPECT_GT(pairs, 0.25 * pt.pairs);  // 25 of the ~40 steps
  }
}

TEST(Simulation, WetSpheresComeToRestAtTheHertzCapillaryEquilibrium) {
  SceneSpec s;
  s.bridge = "toroidal";
  s.capillary = {20e3, 0.073, 0.0};
  s.options.time_step = dt_for(s.material, 0.1);
  Particles p;
  p.add(-R - 0.4e-6, 0, 0, R, RHO);  // gap 0.8 um, inside the 1.6 um rupture distance
  p.add(R + 0.4e-6, 0, 0, R, RHO);
  auto sim = make_simulation(p, s);
  ASSERT_TRUE(sim->wet());
  EXPECT_GT(sim->neighbor_list().interaction_range(), 1.5e-6);
  sim->run(400000);
  const auto& q = sim->particles();
  const double overlap = 2 * R - (q.position.x[1] - q.position.x[0]);
  // (4/3) E* sqrt(R*) delta^(3/2) = F_cap(D = 0), E* = E / (2 (1 - nu^2)), R* = R/2.
  const double f_cap = sim->bridge_model()->evaluate_at(R, R, 0.0).force;
  const double e_star = s.material.youngs_modulus / (2 * (1 - s.material.poisson_ratio * s.material.poisson_ratio));
  const double expected = std::pow(f_cap / (4.0 / 3.0 * e_star * std::sqrt(R / 2)), 2.0 / 3.0);
  EXPECT_NEAR(overlap / expected, 1.0, 1e-3);
  EXPECT_LT(std::fabs(q.velocity.x[0]), 1e-6);
  EXPECT_EQ(sim->counts().bridges, 1);
  EXPECT_EQ(sim->counts().contacts, 1);
}

TEST(Simulation, DryScenesNeverReachTheBridgeModel) {
  SceneSpec s;
  s.options.time_step = dt_for(s.material);
  auto sim = make_simulation(cloud(8, 2.1 * R, 1, 0.1), s);
  EXPECT_FALSE(sim->wet());
  EXPECT_EQ(sim->neighbor_list().interaction_range(), 0.0);
  EXPECT_EQ(sim->bridge_model(), nullptr);
}

TEST(Simulation, WallForceBalancesAParticlePressedOnIt) {
  SceneSpec s;
  s.walls = true;
  s.lo[2] = 0.0;
  s.options.time_step = dt_for(s.material, 0.1);
  s.options.gravity[2] = -1e4;  // a body force pressing the sphere on the lower z wall
  Particles p;
  p.add(0, 0, R, R, RHO);
  auto sim = make_simulation(p, s);
  sim->run(200000);
  const double weight = sim->particles().mass[0] * 1e4;
  EXPECT_NEAR(sim->walls().lower(2).force[2] / -weight, 1.0, 1e-4);
  EXPECT_NEAR(sim->particles().velocity.z[0], 0.0, 1e-6);
}

// Smooth walls visit only the particles near a wall (issue 11), a list made with the
// neighbour list and again when a wall has moved: a wall closing on a resting sphere
// from ten skins away, and a sphere flying at a fixed wall, touch exactly when the gap
// turns negative.
TEST(Simulation, WallsTouchFromManySkinsAwayExactlyWhenTheGapTurnsNegative) {
  for (const bool wall_moves : {true, false}) {
    SceneSpec s;
    s.walls = true;
    s.options.time_step = dt_for(s.material, 0.1);
    Particles p;
    p.add(0, 0, 0, R, RHO);
    auto sim = make_simulation(p, s);
    const double skin = sim->neighbor_list().skin();
    ASSERT_GT(skin, 0.0);
    const double speed = 10 * skin / (300 * s.options.time_step);  // ten skins in 300 steps
    Wall& top = sim->walls().upper(2);
    top.position = R + 10 * skin;
    if (wall_moves)
      top.velocity = -speed;
    else
      sim->particles().velocity.z[0] = speed;
    int touching_steps = 0;
    for (int k = 0; k < 400 && touching_steps < 20; ++k) {
      sim->step();
      const double gap = top.position - sim->particles().position.z[0] - R;
      const bool pushed = top.force[2] != 0.0;
      ASSERT_EQ(pushed, gap < 0.0) << (wall_moves ? "wall" : "sphere") << " moving, step " << k << ", gap " << gap;
      touching_steps += pushed;
    }
    EXPECT_EQ(touching_steps, 20) << (wall_moves ? "wall" : "sphere") << " moving";
  }
}

TEST(Simulation, InteractionRecordsCarryForcesAndPoints) {
  SceneSpec s;
  s.bridge = "toroidal";
  s.options.time_step = dt_for(s.material);
  Particles p;
  p.add(0, 0, 0, R, RHO);
  p.add(2 * R - 1e-8, 0, 0, R, RHO);  // overlapping: contact and bridge
  p.add(0, 2 * R + 0.5e-6, 0, R, RHO);  // 0.5 um gap: bridge only
  auto sim = make_simulation(p, s);
  sim->request_interactions();
  sim->evaluate_forces();
  const auto& rec = sim->interactions();
  ASSERT_EQ(rec.size(), 2u);
  for (const auto& r : rec) {
    EXPECT_TRUE(r.bridge);
    EXPECT_EQ(r.contact, r.gap < 0);
    // Point of action r_i + D/2 from centre i.
    EXPECT_NEAR(std::hypot(r.point[0], r.point[1]), R + r.gap / 2, 1e-15);
    // Capillary force on i points toward j (attractive), contact force away from j.
    EXPECT_GT(r.capillary_force[0] * r.normal[0] + r.capillary_force[1] * r.normal[1], 0.0);
    if (r.contact) {
      EXPECT_LT(r.contact_force[0] * r.normal[0], 0.0);
    }
  }
  // Without a request there are no records.
  sim->evaluate_forces();
  EXPECT_TRUE(sim->interactions().empty());
}

// The pair loop sorts pairs into contacts and bridges only by their squared distance
// and lets the gap decide where rounding might (issue 11): pairs exactly touching and
// one ulp either side, and one whose squared distance says touching while its gap
// says not, are what the gap says, wet and dry.
TEST(Simulation, PairsAtTouchingAreContactsExactlyWhenTheGapIsNegative) {
  for (const std::string bridge : {"none", "toroidal"}) {
    SceneSpec s;
    s.bridge = bridge;
    s.options.time_step = dt_for(s.material);
    Particles p;
    const double touching = 2 * R;
    const double apart[3] = {touching, std::nextafter(touching, 1.0), std::nextafter(touching, 0.0)};
    for (int k = 0; k < 3; ++k) {
      p.add(0, 10 * R * k, 0, R, RHO);
      p.add(apart[k], 10 * R * k, 0, R, RHO);
    }
    // And a pair whose squared distance is below (2R)^2 while its distance rounds to
    // 2R (gap 0: not a contact), found by trying offsets across the line of centres.
    double dy = 0.0;
    for (int k = 1; k < 100000 && dy == 0.0; ++k) {
      const double t = k * 1e-13, d2 = apart[2] * apart[2] + t * t + 0.0 * 0.0;
      if (d2 < touching * touching && std::sqrt(d2) - touching >= 0.0) dy = t;
    }
    ASSERT_GT(dy, 0.0);
    p.add(0, 30 * R, 0, R, RHO);
    p.add(apart[2], 30 * R + dy, 0, R, RHO);
    auto sim = make_simulation(p, s);
    sim->request_interactions();
    sim->evaluate_forces();
    int contacts = 0, bridges = 0;
    for (const auto& r : sim->interactions()) {
      EXPECT_EQ(r.contact, r.gap < 0) << bridge << " gap " << r.gap;
      contacts += r.contact;
      bridges += r.bridge;
    }
    EXPECT_EQ(contacts, 1) << bridge;
    EXPECT_EQ(bridges, bridge == "none" ? 0 : 4) << bridge;
    EXPECT_EQ(sim->interactions().size(), bridge == "none" ? 1u : 4u) << bridge;
  }
}

// Likewise at the rupture distance: the pair loop tests each entry's squared distance
// against thresholds made with its bridge (issue 11), and a pair has a bridge exactly
// when its gap, as the loop computes it, is within the rupture distance: pairs at the
// rupture distance and a few ulps either side, and pairs across the line of centres
// whose squared distance lies on the other side of (r_i + r_j + D_rupture)^2 from what
// their gap says (where a test on the squared distance alone is wrong).
TEST(Simulation, PairsAtTheRuptureDistanceHaveBridgesExactlyWhenTheGapIsWithinIt) {
  SceneSpec s;
  s.bridge = "toroidal";
  s.capillary = {20e3, 0.073, 0.0};
  s.options.time_step = dt_for(s.material);
  Particles probe;
  probe.add(0, 0, 0, R, RHO);
  probe.add(3 * R, 0, 0, 1.1 * R, RHO);
  auto model = make_simulation(probe, s);
  // Each pair in a plane of its own (z), i (radius R) at the origin of it, j (radius
  // r_j) at (dx, dy): the engine's separation is (dx, dy, 0) exactly. Radii r_j near R
  // are tried until the squared distance and the gap disagree for some pairs (they can
  // only where r_i + r_j + D_rupture rounds far enough from its exact value).
  double r_j = R, sum_r = 0, rupture = 0, reach = 0;
  auto d2_of = [](double dx, double dy) { return dx * dx + dy * dy + 0.0 * 0.0; };
  auto within = [&](double dx, double dy) { return std::sqrt(d2_of(dx, dy)) - sum_r <= rupture; };
  auto disagree = [&](double dx, double dy) { return (d2_of(dx, dy) < reach * reach) != within(dx, dy); };
  std::vector<std::pair<double, double>> pairs;
  int disagreeing = 0;
  for (int m = 0; m < 64 && disagreeing == 0; ++m) {
    r_j = R * (1.0 + m * 1e-7);
    rupture = model->bridge_model()->rupture_distance(R, r_j);
    ASSERT_GT(rupture, 1e-6);
    sum_r = R + r_j;
    reach = sum_r + rupture;
    pairs.clear();
    double x = reach;
    for (int k = 0; k < 4; ++k) x = std::nextafter(x, 0.0);
    for (int k = 0; k < 9; ++k, x = std::nextafter(x, 1.0)) pairs.push_back({x, 0.0});
    for (const auto& [dx, dy] : pairs) disagreeing += disagree(dx, dy);
    for (int k = 1; k < 20000 && disagreeing < 4; ++k) {
      const double t = k * 1e-14;
      double dx = reach - 0.5 * t * t / reach;  // about the same distance
      for (int q = 0; q < 3; ++q) dx = std::nextafter(dx, 0.0);
      for (int q = 0; q < 7 && disagreeing < 4; ++q, dx = std::nextafter(dx, 1.0))
        if (disagree(dx, t)) {
          pairs.push_back({dx, t});
          ++disagreeing;
        }
    }
  }
  ASSERT_GT(disagreeing, 0) << "no pair where the squared distance and the gap disagree";
  Particles p;
  for (size_t k = 0; k < pairs.size(); ++k) {
    p.add(0, 0, 10 * R * k, R, RHO);
    p.add(pairs[k].first, pairs[k].second, 10 * R * k, r_j, RHO);
  }
  auto sim = make_simulation(p, s);
  sim->request_interactions();
  sim->evaluate_forces();
  std::map<int, int> bridged;  // by pair
  for (const auto& r : sim->interactions()) {
    EXPECT_FALSE(r.contact);
    EXPECT_TRUE(r.bridge);
    EXPECT_LE(r.gap, rupture);
    EXPECT_GT(std::sqrt(r.capillary_force[0] * r.capillary_force[0] + r.capillary_force[1] * r.capillary_force[1]),
              0.0);
    ++bridged[std::min(r.i, r.j) / 2];
  }
  int expected = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const bool w = within(pairs[k].first, pairs[k].second);
    expected += w;
    EXPECT_EQ(bridged[static_cast<int>(k)], w ? 1 : 0)
        << "pair " << k << (disagree(pairs[k].first, pairs[k].second) ? " (d2 and the gap disagree)" : "")
        << ": gap - rupture " << std::sqrt(d2_of(pairs[k].first, pairs[k].second)) - sum_r - rupture;
  }
  EXPECT_GT(expected, 0);
  EXPECT_LT(expected, static_cast<int>(pairs.size()));
  EXPECT_EQ(static_cast<int>(sim->interactions().size()), expected);
}

// A bridge model (a plugin loaded at run time, say) that gives a pair a rupture
// distance that is not a length: the scene refuses it in one sentence naming the
// radii and the value, not a neighbour test against NaN that no pair passes.
TEST(Simulation, ABridgeModelsRuptureDistanceThatIsNotALengthIsRefused) {
  class BadRupture : public BridgeModel {
   public:
    explicit BadRupture(double rupture) : rupture_(rupture) {}
    void prepare(const CapillaryConditions&, const RadiusRange&) override {}
    BridgePair pair(double r1, double r2) const override {
      BridgePair p;
      p.rupture_distance = rupture_;
      p.r1 = r1;
      p.r2 = r2;
      return p;
    }
    BridgeState evaluate(const BridgePair&, double gap) const override {
      BridgeState st;
      st.exists = true;
      st.gap = gap;
      st.force = 1e-9;
      return st;
    }

   private:
    double rupture_;
  };
  for (double bad : {std::nan(""), -1e-7, std::numeric_limits<double>::infinity()}) {
    SceneSpec s;
    SimulationModels m;
    m.contact = make_plugin<ContactLaw>(s.contact);
    m.bridge = std::make_unique<BadRupture>(bad);
    m.integrator = make_plugin<Integrator>("velocity-verlet");
    Particles p;
    p.add(0, 0, 0, R, RHO);
    p.add(2.05 * R, 0, 0, R, RHO);
    WallBox w = WallBox::cube(s.lo, s.hi);
    w.enabled = false;
    SimulationOptions o;
    o.time_step = dt_for(s.material);
    try {
      Simulation sim(std::move(p), w, s.material, std::move(m), s.capillary, o);
      ADD_FAILURE() << "rupture distance " << bad << " accepted";
    } catch (const BridgeError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("rupture distance"), std::string::npos) << what;
      EXPECT_NE(what.find("finite length >= 0"), std::string::npos) << what;
    } catch (const std::exception& e) {
      // The neighbour cutoff (from the scene's largest rupture distance) is made first,
      // and refuses one that is not finite itself.
      EXPECT_TRUE(std::isinf(bad)) << e.what();
      EXPECT_NE(std::string(e.what()).find("bridge model"), std::string::npos) << e.what();
    }
  }
}

TEST(Simulation, BlowUpStopsTheRunNamingStepAndParticle) {
  SceneSpec s;
  s.options.time_step = dt_for(s.material);
  s.options.health_interval = 10;
  Particles p;
  p.add(0, 0, 0, R, RHO, 42);
  p.velocity.x[0] = 1e9;
  auto sim = make_simulation(p, s);
  try {
    sim->run(100);
    FAIL();
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 10"), std::string::npos) << m;
    EXPECT_NE(m.find("particle 42"), std::string::npos) << m;
  }
}
