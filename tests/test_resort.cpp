// Re-sorting the particles along the space-filling curve during a run (issue 11, item
// 4): every per-particle and per-pair state follows its particle or pair, so that a
// re-sorted run is the same run, up to the rounding of a changed summation order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "pendular/neighbor_list.hpp"
#include "pendular/particles.hpp"
#include "pendular/simulation.hpp"
#include "pendular/thread_team.hpp"
#include "cluster_scene.hpp"
#include "sim_helpers.hpp"

using namespace pendular;
using namespace test_support;

namespace {
struct ById {
  std::map<std::int64_t, size_t> index;
  explicit ById(const Particles& p) {
    for (size_t i = 0; i < p.size(); ++i) index[p.id[i]] = i;
  }
};

// Contact history by (lower id, higher id), in that orientation.
std::map<std::pair<std::int64_t, std::int64_t>, std::vector<double>> history_by_id(const Simulation& sim) {
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<double>> out;
  for (const auto& r : sim.export_contact_history()) {
    std::vector<double> h(r.history, r.history + PairHistoryRecord::capacity);
    std::pair<std::int64_t, std::int64_t> key{r.id_i, r.id_j};
    if (r.id_j >= 0 && r.id_j < r.id_i) {
      std::swap(key.first, key.second);
      for (double& v : h) v = -v;
    }
    out[key] = h;
  }
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

TEST(Resort, NeighborListRenumberingKeepsEveryPairAndSortsTheRows) {
  Particles p = shuffled_cluster();
  NeighborList list;
  list.configure(0.0, 0.05 * R);
  list.build(p);
  std::vector<std::pair<int, int>> before;
  for (size_t i = 0; i + 1 < list.offsets().size(); ++i)
    for (auto e = list.offsets()[i]; e < list.offsets()[i + 1]; ++e) before.emplace_back(int(i), list.neighbors()[e]);
  ASSERT_GT(before.size(), 500u);
  const std::vector<size_t> order = spatial_order(p);
  std::vector<int> new_index(order.size());
  for (size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<int>(k);
  const auto r = list.renumber(new_index);
  ASSERT_EQ(r.from.size(), before.size());
  long flipped = 0;
  std::vector<unsigned char> seen(before.size(), 0);
  for (size_t i = 0; i + 1 < list.offsets().size(); ++i) {
    for (auto e = list.offsets()[i]; e < list.offsets()[i + 1]; ++e) {
      const int j = list.neighbors()[e];
      EXPECT_GT(j, static_cast<int>(i));
      if (e > list.offsets()[i]) {
        EXPECT_LT(list.neighbors()[e - 1], j) << "row " << i << " is not sorted";
      }
      const auto [a, b] = before[static_cast<size_t>(r.from[e])];
      seen[static_cast<size_t>(r.from[e])] = 1;
      const int na = new_index[a], nb = new_index[b];
      EXPECT_EQ(std::min(na, nb), static_cast<int>(i));
      EXPECT_EQ(std::max(na, nb), j);
      EXPECT_EQ(r.flipped[e] != 0, na > nb);
      flipped += r.flipped[e];
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(before.size()));
  EXPECT_GT(flipped, 50);  // the shuffled order flips many pairs: the negation is exercised
}

// The curve's halves are half-boxes: the engine's threads split the particles along
// it, so two parts meet at a plane across the longest side (session 17: with cells of
// one diameter counted from the lowest centre, dense10k's halves met at a staircase
// with twice the particles across). Random centres in a box whose longest side is
// `longest`, at any offset; the first half of the order lies below the mid-plane of
// that side, up to the cells the half-box boundary cuts.
TEST(Resort, TheSpatialOrdersHalvesAreHalfBoxesAcrossTheLongestSide) {
  for (int longest = 0; longest < 3; ++longest) {
    std::mt19937_64 rng(17 + longest);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles p;
    const double r = 0.5e-5, offset[3] = {-3.2e-4, 1.7e-3, 5.0e-5};
    for (int k = 0; k < 4000; ++k) {
      double c[3];
      for (int a = 0; a < 3; ++a) c[a] = offset[a] + (a == longest ? 4.0e-4 : 2.5e-4) * u(rng);
      p.add(c[0], c[1], c[2], r * (0.9 + 0.2 * u(rng)), 2500.0, k + 1);
    }
    const std::vector<size_t> order = spatial_order(p);
    const std::vector<double>& along = longest == 0 ? p.position.x : longest == 1 ? p.position.y : p.position.z;
    double lo = 1e300, hi = -1e300;
    for (double v : along) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const double mid = 0.5 * (lo + hi);
    long below_in_first = 0, below = 0;
    for (size_t k = 0; k < order.size(); ++k) {
      const bool is_below = along[order[k]] < mid;
      below += is_below;
      if (k < order.size() / 2) below_in_first += is_below;
    }
    // All the particles below the mid-plane come before all those above it.
    for (size_t k = 0; k < order.size(); ++k)
      ASSERT_EQ(along[order[k]] < mid, static_cast<long>(k) < below)
          << "longest side " << longest << ": particle " << k << " of the order is on the wrong side";
    EXPECT_NEAR(static_cast<double>(below_in_first), 2000.0, 100.0);
  }
}

// The list built and renumbered on a team of threads (each a range of rows) is the one
// built and renumbered alone, entry for entry, with the same map to the old entries.
TEST(Resort, TheNeighborListOnATeamIsTheListAlone) {
  Particles p = shuffled_cluster();
  for (int threads : {2, 3}) {
    ThreadTeam team(threads, WaitPolicy::passive);
    NeighborList alone, on_team;
    alone.configure(0.0, 0.05 * R);
    on_team.configure(0.0, 0.05 * R);
    alone.build(p);
    on_team.build(p, -1, &team);
    ASSERT_GT(alone.entries(), 500u);
    EXPECT_EQ(alone.offsets(), on_team.offsets());
    EXPECT_EQ(alone.neighbors(), on_team.neighbors());
    // A second build at moved positions: the map to the first list's entries.
    Particles moved = p;
    for (size_t i = 0; i < moved.size(); ++i) {
      moved.position.x[i] += (i % 7 == 0 ? 0.8 : 0.0) * R;
      moved.position.y[i] -= (i % 5 == 0 ? 0.6 : 0.0) * R;
    }
    const auto from_alone = alone.build(moved);
    const auto from_team = on_team.build(moved, -1, &team);
    EXPECT_EQ(from_alone, from_team);
    EXPECT_EQ(alone.neighbors(), on_team.neighbors());
    EXPECT_GT(std::count(from_alone.begin(), from_alone.end(), -1), 0);  // new pairs: some
    EXPECT_GT(std::count_if(from_alone.begin(), from_alone.end(), [](std::int64_t o) { return o >= 0; }), 200);  // kept: many
    // Renumbered along the curve.
    const std::vector<size_t> order = spatial_order(moved);
    std::vector<int> new_index(order.size());
    for (size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<int>(k);
    const auto r_alone = alone.renumber(new_index);
    const auto r_team = on_team.renumber(new_index, &team);
    EXPECT_EQ(r_alone.from, r_team.from);
    EXPECT_EQ(r_alone.flipped, r_team.flipped);
    EXPECT_EQ(alone.offsets(), on_team.offsets());
    EXPECT_EQ(alone.neighbors(), on_team.neighbors());
  }
}

TEST(Resort, AReSortedRunIsTheSameRunUpToSummationRounding) {
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    auto a = make_cluster(0, threads, "tabulated");
    auto b = make_cluster(1, threads, "tabulated");  // re-sorted before every step after the first
    a->run(400);
    b->run(1);
    EXPECT_EQ(b->resorts(), 0);
    b->run(399);
    EXPECT_EQ(b->resorts(), 399);
    EXPECT_EQ(a->resorts(), 0);
    // The order did change: B holds its particles in another order than A.
    long moved = 0;
    for (size_t i = 0; i < a->particles().size(); ++i) moved += a->particles().id[i] != b->particles().id[i];
    EXPECT_GT(moved, 150);
    // The same pairs touch, bridge and press on the walls.
    EXPECT_EQ(a->counts().contacts, b->counts().contacts);
    EXPECT_EQ(a->counts().bridges, b->counts().bridges);
    EXPECT_EQ(a->counts().wall_contacts, b->counts().wall_contacts);
    EXPECT_GT(a->counts().contacts, 300);
    EXPECT_GT(a->counts().bridges, a->counts().contacts);
    // Every particle where A has it, to the rounding of another summation order over
    // 400 steps of a dense frictional packing.
    const Particles& pa = a->particles();
    const Particles& pb = b->particles();
    const ById ib(pb);
    double dx = 0, dv = 0, dw = 0, vmax = 0, wmax = 0;
    for (size_t i = 0; i < pa.size(); ++i) {
      const size_t k = ib.index.at(pa.id[i]);
      EXPECT_EQ(pa.radius[i], pb.radius[k]);
      EXPECT_EQ(pa.mass[i], pb.mass[k]);
      EXPECT_EQ(pb.full_radius[k], 1.25 * pb.radius[k]) << "full_radius did not follow its particle";
      dx = std::max({dx, std::fabs(pa.position.x[i] - pb.position.x[k]), std::fabs(pa.position.y[i] - pb.position.y[k]),
                     std::fabs(pa.position.z[i] - pb.position.z[k])});
      dv = std::max({dv, std::fabs(pa.velocity.x[i] - pb.velocity.x[k]), std::fabs(pa.velocity.y[i] - pb.velocity.y[k]),
                     std::fabs(pa.velocity.z[i] - pb.velocity.z[k])});
      dw = std::max({dw, std::fabs(pa.angular_velocity.x[i] - pb.angular_velocity.x[k]),
                     std::fabs(pa.angular_velocity.y[i] - pb.angular_velocity.y[k]),
                     std::fabs(pa.angular_velocity.z[i] - pb.angular_velocity.z[k])});
      vmax = std::max({vmax, std::fabs(pa.velocity.x[i]), std::fabs(pa.velocity.y[i]), std::fabs(pa.velocity.z[i])});
      wmax = std::max({wmax, std::fabs(pa.angular_velocity.x[i]), std::fabs(pa.angular_velocity.y[i]),
                       std::fabs(pa.angular_velocity.z[i])});
    }
    EXPECT_LT(dx, 1e-12 * R);
    EXPECT_LT(dv, 1e-9 * vmax);
    EXPECT_LT(dw, 1e-9 * wmax);
    // The tangential springs, particle pairs and frictional walls, by id: a history that
    // had not followed its pair (or kept its sign through a flip) would differ by its
    // own size.
    const auto ha = history_by_id(*a), hb = history_by_id(*b);
    ASSERT_EQ(ha.size(), hb.size());
    double hmax = 0, dh = 0;
    long walls = 0;
    for (const auto& [key, h] : ha) {
      const auto it = hb.find(key);
      ASSERT_NE(it, hb.end()) << key.first << "-" << key.second;
      hmax = std::max(hmax, max_abs(h));
      for (size_t q = 0; q < h.size(); ++q) dh = std::max(dh, std::fabs(h[q] - it->second[q]));
      walls += key.second < 0;
    }
    EXPECT_GT(hmax, 0.0);
    EXPECT_GT(walls, 10);
    EXPECT_LT(dh, 1e-9 * hmax);
  }
}

TEST(Resort, TheSameResortedRunTwiceIsBitForBit) {
  auto a = make_cluster(50, 2, "toroidal");
  auto b = make_cluster(50, 2, "toroidal");
  a->run(300);
  b->run(300);
  EXPECT_EQ(a->resorts(), 5);
  for (size_t i = 0; i < a->particles().size(); ++i) {
    ASSERT_EQ(a->particles().id[i], b->particles().id[i]);
    EXPECT_EQ(a->particles().position.x[i], b->particles().position.x[i]);
    EXPECT_EQ(a->particles().velocity.z[i], b->particles().velocity.z[i]);
    EXPECT_EQ(a->particles().angular_velocity.y[i], b->particles().angular_velocity.y[i]);
  }
}

// The per-step sums the engine's threads take for the run's measures are those of the
// state: kinetic energy, net force and solid volume, to the rounding of the sums'
// order, for the threaded path (velocity Verlet) at 1 and 2 threads.
TEST(ParticleSums, TheThreadsSumsAreThoseOfTheState) {
  for (const int threads : {1, 2}) {
    auto sim = make_cluster(0, threads, "tabulated");
    EXPECT_EQ(sim->particle_sums().step, -1);
    sim->run(5);
    EXPECT_EQ(sim->particle_sums().step, -1);  // not kept unless asked for
    sim->keep_particle_sums(true);
    sim->run(45);
    const ParticleSums& s = sim->particle_sums();
    ASSERT_EQ(s.step, 50);
    const Particles& p = sim->particles();
    double net = 0.0, solid = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
      net += std::sqrt(p.force.x[i] * p.force.x[i] + p.force.y[i] * p.force.y[i] + p.force.z[i] * p.force.z[i]);
      solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
    }
    EXPECT_GT(s.kinetic_energy, 0.0);
    EXPECT_NEAR(s.kinetic_energy, sim->kinetic_energy(), 1e-12 * sim->kinetic_energy());
    EXPECT_NEAR(s.net_force, net, 1e-12 * net);
    EXPECT_NEAR(s.solid_volume, solid, 1e-12 * solid);
    sim->refresh_particles();
    EXPECT_EQ(sim->particle_sums().step, -1);  // radii may have changed: not the state's
  }
}

// The order's disorder (spatial_descents) is measured on the grid of the last sort: 0
// for the curve's own order, one or two for a particle put out of place, and hardly
// any where the sample deforms so that its longest extent changes axis (on the grid
// of now every key changes: a cube's re-sort rule would re-sort at every chance).
TEST(Resort, TheOrdersDisorderIsCountedOnTheGridOfItsSort) {
  Particles p = shuffled_cluster();
  ASSERT_GT(p.size(), 200u);
  const SpatialGrid shuffled_grid = spatial_grid(p);
  EXPECT_GT(spatial_descents(p, shuffled_grid), p.size() / 5);  // a shuffled order: far from the curve's
  p.permute(spatial_order(p));
  const SpatialGrid g = spatial_grid(p);
  EXPECT_EQ(spatial_descents(p, g), 0u);
  // Two particles far apart on the curve trade places in memory.
  Particles swapped = p;
  const size_t a = 3, b = p.size() - 4;
  Particles::each_array(swapped, swapped, [&](auto& v, auto&) {
    if (!v.empty()) std::swap(v[a], v[b]);
  });
  const size_t d = spatial_descents(swapped, g);
  EXPECT_GE(d, 1u);
  EXPECT_LE(d, 4u);
  // Stretched along its shortest axis by 3 % beyond the longest: the grid of now takes
  // another axis for the top bit, the grid of the sort still sees the order it made.
  Particles stretched = p;
  const int shortest = g.axis[0];
  std::vector<double>& xs = shortest == 0 ? stretched.position.x : shortest == 1 ? stretched.position.y : stretched.position.z;
  double lo = 1e300, hi = -1e300, longest = 0.0;
  for (double v : xs) lo = std::min(lo, v), hi = std::max(hi, v);
  for (int ax = 0; ax < 3; ++ax) {
    const std::vector<double>& c = ax == 0 ? p.position.x : ax == 1 ? p.position.y : p.position.z;
    longest = std::max(longest, *std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end()));
  }
  const double scale = 1.03 * longest / (hi - lo);
  for (double& v : xs) v = lo + (v - lo) * scale;
  const SpatialGrid now = spatial_grid(stretched);
  EXPECT_EQ(now.axis[2], shortest);
  EXPECT_GT(spatial_descents(stretched, now), p.size() / 10);
  EXPECT_LT(spatial_descents(stretched, g), spatial_descents(stretched, now) / 4);
}

// A due re-sort is made where the order has fallen behind the curve (the shuffled
// cluster's first), not where it has not (the same cluster after it, whose particles
// hardly leave their cells); resort_disorder 0 re-sorts at every interval.
TEST(Resort, ADueReSortIsMadeOnlyWhereTheOrderHasFallenBehind) {
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    auto sim = make_cluster(50, threads, "tabulated", SimdMode::automatic, 0.005);
    EXPECT_GT(sim->order_disorder(), 0.2);
    sim->run(51);
    EXPECT_EQ(sim->resorts(), 1);
    EXPECT_EQ(sim->resorts_skipped(), 0);
    EXPECT_LT(sim->order_disorder(), 0.005);
    sim->run(250);
    EXPECT_EQ(sim->resorts(), 1);
    EXPECT_EQ(sim->resorts_skipped(), 5);
    auto every = make_cluster(50, threads, "tabulated", SimdMode::automatic, 0.0);
    every->run(301);
    EXPECT_EQ(every->resorts(), 6);
    EXPECT_EQ(every->resorts_skipped(), 0);
    // The same pairs touch and bridge: the order is the engine's business, not the run's.
    EXPECT_EQ(sim->counts().contacts, every->counts().contacts);
    EXPECT_EQ(sim->counts().bridges, every->counts().bridges);
  }
}
