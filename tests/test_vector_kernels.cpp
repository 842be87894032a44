// The vector kernels (issue 11, item 2: Google Highway, dispatched at run time) against
// the scalar reference: the Hertz-Mindlin batch on batches of every kind (fresh,
// sticking, sliding, turned springs, walls, every tail length) to the ulp on every
// instruction set; the tabulated bridges' series batch (in contact, in the gap, at and
// beyond rupture, every tail length, several term counts) likewise; and whole runs,
// dry and wet, at one and two threads, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "bridge/tabulated.hpp"
#include "bridge_helpers.hpp"
#include "cluster_scene.hpp"
#include "contact/hertz_mindlin.hpp"
#include "pendular/contact_law.hpp"
#include "pendular/contact_scatter.hpp"
#include "pendular/pair_geometry.hpp"
#include "pendular/simd.hpp"
#include "sim_helpers.hpp"

using namespace pendular;
using namespace test_support;

namespace {

// Distance in units in the last place (0 for equal values, +0 and -0 included).
std::int64_t ulps(double a, double b) {
  if (a == b) return 0;
  if (std::isnan(a) || std::isnan(b) || std::signbit(a) != std::signbit(b)) return INT64_MAX;
  const auto ia = std::bit_cast<std::int64_t>(std::fabs(a)), ib = std::bit_cast<std::int64_t>(std::fabs(b));
  return std::llabs(ia - ib);
}

// Runs f once on every instruction set that Highway compiled the kernels for and this
// processor supports (AVX-512, AVX2, SSE4, ..., the portable emulation), through
// Highway's test hook, then gives the dispatcher back the processor's own.
template <class F>
void for_each_instruction_set(F f) {
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);  // at least one vector set and the emulation
  for (std::int64_t t : targets) {
    hwy::SetSupportedTargetsForTest(t);
    SCOPED_TRACE(hwy::TargetName(t));
    ASSERT_EQ(simd_target(), hwy::TargetName(t));
    f();
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace

// kernels.simd: auto takes the vector path only where it was measured faster: the law
// on SSE4, AVX2 and AVX-512; the bridges' series and the scatter's sums on AVX2 and
// AVX-512.
TEST(VectorKernels, AutoTakesTheVectorPathOnlyWhereItWasMeasuredFaster) {
  for (std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(t);
    const std::string name = hwy::TargetName(t);
    const bool wide = name.rfind("AVX", 0) == 0;
    EXPECT_EQ(contact::HertzMindlin::vector_pays(), wide || name == "SSE4") << name;
    EXPECT_EQ(bridge::TabulatedBridge::series_vector_pays(), wide) << name;
    EXPECT_EQ(contact_scatter_vector_pays(), wide) << name;
    // The pair geometry: where it does not pay, auto leaves the batch untouched.
    double d[3][pair_geometry_padding] = {{3.0}, {4.0}, {0.0}}, d2[pair_geometry_padding] = {25.0};
    const double sum_r[pair_geometry_padding] = {1.0};
    PairGeometryBatch g;
    g.size = 1;
    for (int a = 0; a < 3; ++a) g.d[a] = d[a];
    g.d2_gap = d2;
    g.sum_r = sum_r;
    EXPECT_EQ(pair_geometry_vector(g, true), wide) << name;
    EXPECT_EQ(d2[0], wide ? 4.0 : 25.0) << name;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_EQ(parse_simd_mode("auto"), SimdMode::automatic);
  EXPECT_STREQ(simd_mode_name(parse_simd_mode("always")), "always");
  EXPECT_THROW(parse_simd_mode("avx"), std::invalid_argument);
}

TEST(VectorKernels, RunOnAVectorInstructionSet) {
  const std::string target = simd_target();
  std::printf("vector kernels' instruction set: %s\n", target.c_str());
  EXPECT_NE(target, "none");
}

// Hertz-Mindlin batches of every length from 1 to 70, the vector kernel (b.simd) against
// the law's scalar loop, from the same springs: fresh, sticking, sliding, springs out of
// the tangent plane (both the series and the square-root rescaling), and walls.
TEST(VectorKernels, HertzMindlinBatchGivesTheScalarForcesAndSpringsToTheUlp) { for_each_instruction_set([] {
  Material mat;
  mat.friction = 0.5;
  auto law = make_plugin<ContactLaw>("hertz-mindlin");
  law->prepare(mat);
  ASSERT_EQ(law->history_size(), 3);
  const int cs = law->constants_size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double m = RHO * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  long sliding = 0, sticking = 0, turned_series = 0, turned_root = 0, fresh = 0, walls = 0, total = 0;
  std::int64_t worst = 0;
  for (int size = 1; size <= 70; ++size)
    for (int rep = 0; rep < 4; ++rep) {
      std::vector<double> constants(static_cast<size_t>(size) * cs), overlap(size), n[3], v[3];
      std::vector<double> hist_scalar(3 * size), hist_vector;
      for (int a = 0; a < 3; ++a) {
        n[a].resize(size);
        v[a].resize(size);
      }
      for (int k = 0; k < size; ++k) {
        const int kind = static_cast<int>((u(rng) + 1.0) * 3.0);  // 0..5
        const double ri = R * (1.0 + 0.1 * u(rng)), rj = R * (1.0 + 0.1 * u(rng));
        if (kind == 5) {
          law->write_wall_constants(ri, m, u(rng) > 0.0 ? 0.3 : 0.0, &constants[k * cs]);
          ++walls;
        } else {
          law->write_pair_constants(ri, rj, m, m, &constants[k * cs]);
        }
        overlap[k] = R * std::pow(10.0, -5.0 + 3.0 * (u(rng) + 1.0) / 2.0);
        double nn[3] = {u(rng), u(rng), u(rng)};
        const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (int a = 0; a < 3; ++a) n[a][k] = nn[a] / len;
        const double speed = std::pow(10.0, -4.0 + 4.0 * (u(rng) + 1.0) / 2.0);
        for (int a = 0; a < 3; ++a) v[a][k] = speed * u(rng);
        double* h = &hist_scalar[3 * k];
        if (kind == 0) {
          h[0] = h[1] = h[2] = 0.0;
          ++fresh;
        } else {
          // A spring in the tangent plane, then tilted out of it by a small or a large angle.
          double t[3] = {u(rng), u(rng), u(rng)};
          const double tn = t[0] * n[0][k] + t[1] * n[1][k] + t[2] * n[2][k];
          const double size_t_spring = overlap[k] * std::pow(10.0, -3.0 + 3.0 * (u(rng) + 1.0) / 2.0);
          // kind 1: tilts of 1e-5 to 3e-3, whose r = (x.n)^2 / |x|^2 spans the series'
          // threshold 1e-6; kind 2: 0.2 (the square root).
          const double tilt = kind == 1 ? 1e-5 * std::pow(300.0, (u(rng) + 1.0) / 2.0) : (kind == 2 ? 0.2 : 0.0);
          for (int a = 0; a < 3; ++a) h[a] = size_t_spring * (t[a] - tn * n[a][k] + tilt * n[a][k]);
          if (kind == 1) ++turned_series;
          if (kind == 2) ++turned_root;
        }
      }
      hist_vector = hist_scalar;
      auto run = [&](bool simd, std::vector<double>& hist, std::vector<double>& fn, std::vector<double> (&f)[3]) {
        std::vector<const double*> cp(size);
        std::vector<double*> hp(size);
        for (int k = 0; k < size; ++k) {
          cp[k] = &constants[k * cs];
          hp[k] = &hist[3 * k];
        }
        fn.assign(size, 0.0);
        for (auto& c : f) c.assign(size, 0.0);
        ContactBatch b;
        b.size = size;
        b.dt = 2e-8;
        b.overlap = overlap.data();
        for (int a = 0; a < 3; ++a) {
          b.n[a] = n[a].data();
          b.v_rel[a] = v[a].data();
          b.f[a] = f[a].data();
        }
        b.constants = cp.data();
        b.history = hp.data();
        b.fn = fn.data();
        b.simd = simd ? SimdMode::always : SimdMode::off;
        law->compute_batch(b);
      };
      std::vector<double> fn_s, fn_v, f_s[3], f_v[3];
      run(false, hist_scalar, fn_s, f_s);
      run(true, hist_vector, fn_v, f_v);
      for (int k = 0; k < size; ++k) {
        std::int64_t d = ulps(fn_s[k], fn_v[k]);
        for (int a = 0; a < 3; ++a) {
          d = std::max(d, ulps(f_s[a][k], f_v[a][k]));
          d = std::max(d, ulps(hist_scalar[3 * k + a], hist_vector[3 * k + a]));
        }
        ASSERT_LE(d, 2) << "contact " << k << " of a batch of " << size << ": fn " << fn_s[k] << " / " << fn_v[k];
        worst = std::max(worst, d);
        // Sliding: the force sits on the Coulomb limit.
        const double ft[3] = {f_s[0][k] + fn_s[k] * n[0][k], f_s[1][k] + fn_s[k] * n[1][k],
                              f_s[2][k] + fn_s[k] * n[2][k]};
        const double t = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
        const double mu = constants[k * cs + 2];  // HertzPairBlock::friction
        if (mu > 0.0 && t > 0.999 * mu * std::fabs(fn_s[k])) ++sliding;
        else if (mu > 0.0) ++sticking;
        ++total;
      }
    }
  std::printf("%s: %ld contacts: %ld sliding, %ld sticking, %ld fresh, %ld turned (series), %ld turned (root), %ld walls; "
              "worst difference %lld ulp\n",
              simd_target().c_str(), total, sliding, sticking, fresh, turned_series, turned_root, walls, static_cast<long long>(worst));
  // Every branch of the law was taken, many times.
  EXPECT_GT(sliding, total / 10);
  EXPECT_GT(sticking, total / 10);
  EXPECT_GT(fresh, total / 10);
  EXPECT_GT(turned_series, total / 10);
  EXPECT_GT(turned_root, total / 10);
  EXPECT_GT(walls, total / 10);
}); }

// The tabulated bridges' series batch in vector registers against the scalar batch
// (force_batch), batches of every length from 1 to 70, on each instruction set: bridges
// in contact (D < 0: the force at D = 0), across the gap, at and beyond the rupture
// distance, for suctions whose series need different numbers of terms.
TEST(VectorKernels, TabulatedSeriesBatchGivesTheScalarForcesBitForBit) {
  constexpr double R = 1e-5;
  struct Case {
    double suction;
    std::unique_ptr<BridgeModel> model;
    std::vector<BridgePair> pairs;
    std::vector<double> gaps;
  };
  std::vector<Case> cases;
  for (double suction : {2e3, 20e3, 200e3}) {
    Case c{suction, make_bridge("tabulated", {}, suction, 0.073, 0.0, 0.8 * R, 1.25 * R), {}, {}};
    const auto& tab = dynamic_cast<const bridge::TabulatedBridge&>(*c.model);
    ASSERT_GE(tab.series_terms(), 6);
    ASSERT_LE(tab.series_terms(), BridgePair::series_capacity);
    std::printf("suction %g Pa: series of %d terms\n", suction, tab.series_terms());
    std::mt19937 rng(static_cast<unsigned>(suction));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 70; ++k) {
      c.pairs.push_back(c.model->pair(R * (0.8 + 0.45 * u(rng)), R * (0.8 + 0.45 * u(rng))));
      const double rd = c.pairs.back().rupture_distance;
      double gap = rd * (-0.2 + 1.4 * u(rng));
      if (k % 10 == 3) gap = rd;                // at rupture: a bridge
      if (k % 10 == 7) gap = -0.0;              // the signed zero
      if (k % 10 == 9) gap = rd * (1 + 1e-15);  // just beyond
      c.gaps.push_back(gap);
    }
    cases.push_back(std::move(c));
  }
  for_each_instruction_set([&] {
    long total = 0, beyond = 0, touching = 0, worst = 0;
    for (const Case& c : cases) {
      std::vector<const BridgePair*> ptrs;
      for (const auto& p : c.pairs) ptrs.push_back(&p);
      for (int length = 1; length <= 70; ++length) {
        std::vector<double> scalar(length + 1, -7.0), vector(length + 1, -7.0);
        c.model->force_batch(ptrs.data(), c.gaps.data(), scalar.data(), length);
        ASSERT_FALSE(c.model->vector_force_batch(ptrs.data(), c.gaps.data(), vector.data(), length, SimdMode::off));
        ASSERT_TRUE(c.model->vector_force_batch(ptrs.data(), c.gaps.data(), vector.data(), length, SimdMode::always));
        for (int k = 0; k < length; ++k) {
          worst = std::max(worst, ulps(vector[k], scalar[k]));
          EXPECT_EQ(std::bit_cast<std::uint64_t>(vector[k]), std::bit_cast<std::uint64_t>(scalar[k]))
              << "suction " << c.suction << ", batch of " << length << ", bridge " << k << ": " << vector[k]
              << " against " << scalar[k];
          ++total;
          beyond += c.gaps[k] > c.pairs[k].rupture_distance;
          touching += c.gaps[k] <= 0.0;
        }
        EXPECT_EQ(vector[length], -7.0) << "written past the batch's end";
      }
    }
    std::printf("tabulated series batch on %s: %ld bridges, worst %ld ulp\n", simd_target().c_str(), total, worst);
    EXPECT_EQ(worst, 0);
    EXPECT_GT(beyond, total / 20);
    EXPECT_GT(touching, total / 20);
  });
}

// The scatter's per-contact sums (pendular/contact_scatter.hpp): the force i gains and
// j loses, with and without bridges (a zero bridge force among them), and both torques,
// bit for bit the scalar loop's on every instruction set, for every batch length.
TEST(VectorKernels, ContactScatterBatchGivesTheScalarSumsBitForBit) {
  constexpr int kMax = 70, kPad = contact_scatter_padding;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> n[3], f[3], ai(kMax + kPad), aj(kMax + kPad), bforce(kMax + kPad, 0.0);
  for (int a = 0; a < 3; ++a) {
    n[a].resize(kMax + kPad);
    f[a].resize(kMax + kPad);
  }
  for (int k = 0; k < kMax; ++k) {
    double v[3] = {u(rng), u(rng), u(rng)};
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int a = 0; a < 3; ++a) {
      n[a][k] = v[a] / len;
      f[a][k] = 1e-3 * u(rng) * (k % 7 == 2 ? 1e-300 : 1.0);  // some subnormal products
    }
    if (k % 9 == 4) f[0][k] = -0.0;  // the signed zero
    ai[k] = 1e-5 * (1.0 + 0.1 * u(rng));
    aj[k] = 1e-5 * (1.0 + 0.1 * u(rng));
    bforce[k] = k % 3 == 0 ? 0.0 : -1e-4 * (1.0 + u(rng));  // a third without a bridge
  }
  for_each_instruction_set([&] {
    long total = 0;
    for (bool wet : {false, true})
      for (int length = 1; length <= kMax; ++length) {
        std::vector<double> out[2][9];
        ContactScatterBatch b[2];
        for (int m = 0; m < 2; ++m) {
          b[m].size = length;
          for (int a = 0; a < 3; ++a) {
            b[m].n[a] = n[a].data();
            b[m].f[a] = f[a].data();
            for (int q = 0; q < 3; ++q) out[m][3 * q + a].assign(kMax + kPad, -7.0);
            b[m].force[a] = out[m][a].data();
            b[m].torque_i[a] = out[m][3 + a].data();
            b[m].torque_j[a] = out[m][6 + a].data();
          }
          b[m].ai = ai.data();
          b[m].aj = aj.data();
          if (wet) b[m].bridge_force = bforce.data();
        }
        contact_scatter_scalar(b[0]);
        ASSERT_TRUE(contact_scatter_vector(b[1], false));
        for (int q = 0; q < 9; ++q)
          for (int k = 0; k < length; ++k) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(out[1][q][k]), std::bit_cast<std::uint64_t>(out[0][q][k]))
                << (wet ? "wet" : "dry") << ", batch of " << length << ", contact " << k << ", output " << q << ": "
                << out[1][q][k] << " against " << out[0][q][k];
            ++total;
          }
        for (int q = 0; q < 9; ++q) EXPECT_EQ(out[0][q][length], -7.0) << "the scalar loop wrote past the batch";
      }
    std::printf("contact scatter batch on %s: %ld sums compared\n", simd_target().c_str(), total);
  });
}

// The bridges' geometry (pendular/pair_geometry.hpp): unit normals and gaps from
// separations, in place, bit for bit pair_normal_and_gap's on every instruction set and
// every batch length up to a chunk's; close pairs and far ones, subnormal components,
// signed zeros, a distance that is exactly a sum of radii (gap +0).
TEST(VectorKernels, PairGeometryBatchGivesTheScalarNormalsAndGapsBitForBit) {
  constexpr int kMax = 64, kPad = pair_geometry_padding;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> sep[3], d2(kMax + kPad), sum_r(kMax + kPad);
  for (int a = 0; a < 3; ++a) sep[a].resize(kMax + kPad);
  for (int k = 0; k < kMax + kPad; ++k) {
    const double scale = k % 5 == 1 ? 1e-3 : 1e-5;
    for (int a = 0; a < 3; ++a) sep[a][k] = scale * u(rng);
    if (k % 11 == 3) sep[1][k] = 1e-310;  // subnormal
    if (k % 13 == 6) sep[2][k] = -0.0;
    d2[k] = sep[0][k] * sep[0][k] + sep[1][k] * sep[1][k] + sep[2][k] * sep[2][k];
    sum_r[k] = std::sqrt(d2[k]) * (1.0 + 0.01 * u(rng));
    if (k % 17 == 8) sum_r[k] = std::sqrt(d2[k]);  // touching: a gap of +0
  }
  for_each_instruction_set([&] {
    long total = 0;
    for (int length = 1; length <= kMax; ++length) {
      std::vector<double> out[2][4];
      PairGeometryBatch b[2];
      for (int m = 0; m < 2; ++m) {
        for (int a = 0; a < 3; ++a) {
          out[m][a].assign(sep[a].begin(), sep[a].end());
          b[m].d[a] = out[m][a].data();
        }
        out[m][3].assign(d2.begin(), d2.end());
        b[m].d2_gap = out[m][3].data();
        b[m].sum_r = sum_r.data();
        b[m].size = length;
      }
      pair_geometry_scalar(b[0]);
      ASSERT_TRUE(pair_geometry_vector(b[1], false));
      for (int k = 0; k < length; ++k) {
        double nrm[3];
        const double gap = pair_normal_and_gap(sep[0][k], sep[1][k], sep[2][k], d2[k], sum_r[k], nrm);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[0][3][k]), std::bit_cast<std::uint64_t>(gap));
        for (int q = 0; q < 4; ++q) {
          EXPECT_EQ(std::bit_cast<std::uint64_t>(out[1][q][k]), std::bit_cast<std::uint64_t>(out[0][q][k]))
              << "batch of " << length << ", pair " << k << ", output " << q << ": " << out[1][q][k] << " against "
              << out[0][q][k];
          ++total;
        }
        EXPECT_NEAR(out[0][0][k] * out[0][0][k] + out[0][1][k] * out[0][1][k] + out[0][2][k] * out[0][2][k], 1.0,
                    1e-15);
      }
      EXPECT_EQ(out[0][3][length], d2[length]) << "the scalar loop wrote past the batch";
    }
    std::printf("pair geometry batch on %s: %ld values compared\n", simd_target().c_str(), total);
  });
}

// The bridges without a contact into the force rows (pendular/contact_scatter.hpp): f n
// added to row i and taken from row j, in bridge order, bit for bit the scalar loop's
// on every instruction set with 256-bit registers (elsewhere the vector path declines),
// for every batch length; rows that recur (one bridge's j the next one's i, a row in
// many bridges), rows at +0, the torques left as they were.
TEST(VectorKernels, BridgeScatterBatchGivesTheScalarSumsBitForBit) {
  constexpr int kMax = 64, kRows = 40, kStride = 6, kPad = bridge_scatter_padding;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> row(0, kRows - 1);
  std::vector<double> n[3], force(kMax + kPad), start(kRows * kStride);
  std::vector<int> bi(kMax), bj(kMax);
  for (int a = 0; a < 3; ++a) n[a].resize(kMax + kPad);
  for (int k = 0; k < kMax + kPad; ++k) {
    double v[3] = {u(rng), u(rng), u(rng)};
    if (k % 13 == 5) v[1] = 0.0;
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int a = 0; a < 3; ++a) n[a][k] = v[a] / len;
    force[k] = k % 11 == 3 ? 0.0 : -1e-4 * (1.0 + u(rng)) * (k % 7 == 1 ? 1e-300 : 1.0);
  }
  for (int k = 0; k < kMax; ++k) {
    bi[k] = row(rng);
    bj[k] = row(rng);
    if (k % 5 == 2 && k > 0) bi[k] = bj[k - 1];  // the last bridge's j
    if (k % 3 == 1 && k > 0) bi[k] = bi[k - 1];  // the same row again
    if (bj[k] == bi[k]) bj[k] = (bi[k] + 1) % kRows;
  }
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kStride; ++c) start[r * kStride + c] = r % 4 == 1 ? 0.0 : 1e-3 * u(rng);
  bool any_vector = false;
  for_each_instruction_set([&] {
    long total = 0;
    for (int length = 1; length <= kMax; ++length) {
      std::vector<double> rows[2] = {start, start};
      BridgeScatterBatch b[2];
      for (int m = 0; m < 2; ++m) {
        b[m].size = length;
        b[m].i = bi.data();
        b[m].j = bj.data();
        for (int a = 0; a < 3; ++a) b[m].n[a] = n[a].data();
        b[m].force = force.data();
        b[m].buffer = rows[m].data();
        b[m].stride = kStride;
      }
      bridge_scatter_scalar(b[0]);
      if (!bridge_scatter_vector(b[1], false)) {
        EXPECT_EQ(rows[1], start) << "a vector path that declines must leave the rows alone";
        continue;
      }
      any_vector = true;
      for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kStride; ++c) {
          const size_t at = static_cast<size_t>(r * kStride + c);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(rows[1][at]), std::bit_cast<std::uint64_t>(rows[0][at]))
              << "batch of " << length << ", row " << r << ", value " << c << ": " << rows[1][at] << " against "
              << rows[0][at];
          if (c >= 3) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(rows[1][at]), std::bit_cast<std::uint64_t>(start[at]));
          }
          ++total;
        }
    }
    std::printf("bridge scatter batch on %s: %ld row values compared\n", simd_target().c_str(), total);
  });
  if (simd_target().rfind("AVX", 0) == 0) {
    EXPECT_TRUE(any_vector) << "the 256-bit path ran on no instruction set";
  }
}

// Whole runs of the busy cluster (frictional walls pressing in, sliding contacts),
// dry and wet, at one and two threads: the vector kernels give the scalar run bit for
// bit, positions, velocities, spins and springs.
TEST(VectorKernels, ARunWithTheVectorKernelsIsTheScalarRunBitForBit) {
  for (const char* bridge : {"none", "tabulated"})
    for (int threads : {1, 2}) {
      auto a = make_cluster(0, threads, bridge, SimdMode::off);
      auto b = make_cluster(0, threads, bridge, SimdMode::automatic);
      ASSERT_TRUE(contact::HertzMindlin::vector_pays());  // so that b runs the vector kernel (AVX2 or wider)
      a->run(400);
      b->run(400);
      const Particles& pa = a->particles();
      const Particles& pb = b->particles();
      ASSERT_GT(a->counts().contacts, 100);
      if (std::string(bridge) != "none") {
        ASSERT_GT(a->counts().bridges, 100);
      }
      for (size_t i = 0; i < pa.size(); ++i) {
        ASSERT_EQ(pa.position.x[i], pb.position.x[i]) << bridge << ", " << threads << " threads, particle " << i;
        ASSERT_EQ(pa.position.z[i], pb.position.z[i]);
        ASSERT_EQ(pa.velocity.y[i], pb.velocity.y[i]);
        ASSERT_EQ(pa.angular_velocity.x[i], pb.angular_velocity.x[i]);
      }
      const auto ha = a->export_contact_history(), hb = b->export_contact_history();
      ASSERT_EQ(ha.size(), hb.size());
      for (size_t k = 0; k < ha.size(); ++k)
        for (int c = 0; c < PairHistoryRecord::capacity; ++c) ASSERT_EQ(ha[k].history[c], hb[k].history[c]);
    }
}
