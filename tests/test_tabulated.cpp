#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "bridge_helpers.hpp"
#include "pendular/error.hpp"
#include "pendular/numerics/chebyshev.hpp"
#include "bridge/tabulated.hpp"

using namespace pendular;
using test_support::make_bridge;

namespace {
constexpr double R = 1e-5;

double max_error_against_source(int points, double S, int radius_points = 8) {
  // The table's own convergence: evaluated by its stencil.
  auto tab = make_bridge("tabulated", {"points=" + std::to_string(points), "radius_points=" + std::to_string(radius_points),
                                       "evaluation=stencil"},
                         S, 0.073, 0, 0.9 * R, 1.1 * R);
  auto src = make_bridge("toroidal", {}, S, 0.073, 0, 0.9 * R, 1.1 * R);
  double worst = 0;
  for (double r : {0.93 * R, R, 1.07 * R}) {
    const auto pt = tab->pair(r, r), ps = src->pair(r, r);
    for (int i = 0; i < 97; ++i) {
      const double D = ps.rupture_distance * i / 97.0;
      worst = std::max(worst, std::fabs(tab->force(pt, D) / src->evaluate(ps, D).force - 1));
    }
  }
  return worst;
}
}  // namespace

TEST(Tabulated, ErrorShrinksWithResolutionAtFourthOrder) {
  // Both directions refined 4x together.
  const double e16 = max_error_against_source(16, 100e3, 4), e64 = max_error_against_source(64, 100e3, 16);
  EXPECT_LT(e64, 1e-6);
  EXPECT_GT(e16 / e64, 30.0);  // (64/16)^4 = 256 in the smooth limit; well above 2nd order's 16
}

TEST(Tabulated, ReportsTheErrorItMeasuredAndItIsHonest) {
  auto tab = make_bridge("tabulated", {"points=16"}, 100e3, 0.073, 0, 0.9 * R, 1.1 * R);
  auto* t = dynamic_cast<bridge::TabulatedBridge*>(tab.get());
  ASSERT_NE(t, nullptr);
  EXPECT_GT(t->max_force_error(), 0.0);
  EXPECT_NE(tab->preparation_report().find("max relative error"), std::string::npos);
  // The independent probe above must not find errors much larger than the reported one.
  EXPECT_LT(max_error_against_source(16, 100e3), 3 * t->max_force_error());
}

TEST(Tabulated, RuptureDistanceAndBeyond) {
  auto tab = make_bridge("tabulated", {}, 20e3);
  auto src = make_bridge("toroidal", {}, 20e3);
  const double Dr = src->rupture_distance(R, R);
  EXPECT_NEAR(tab->rupture_distance(R, R) / Dr, 1.0, 1e-12);
  EXPECT_EQ(tab->evaluate_at(R, R, 1.0001 * Dr).force, 0.0);
  EXPECT_FALSE(tab->evaluate_at(R, R, 1.0001 * Dr).exists);
}

TEST(Tabulated, RefusesRadiiOutsideItsTableAndUnsupportedSources) {
  auto tab = make_bridge("tabulated", {}, 20e3, 0.073, 0, 0.9 * R, 1.1 * R);
  EXPECT_THROW(tab->pair(2 * R, 2 * R), BridgeError);
  EXPECT_THROW(make_bridge("tabulated", {"source=none"}, 20e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"source=tabulated"}, 20e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"source=toroidal", "source_options=radius_rule=exact"}, 20e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"source_options=solver=newton"}, 20e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"source=nonexistent"}, 20e3), InputError);
}

// Issue 12: a uniform axis in R with 8 nodes over [R, 100 R] left the rupture distance
// of an (R, 100 R) pair 17 % short and logged 2.8e-3. The table's error against its
// source must be <= 1e-6 in rupture distance and force for radius ratios up to 100,
// at every effective radius a pair of the scene can have, and what it logs must not
// hide a larger error.
TEST(Tabulated, PolydisperseTablesMeetTheirSourceToOnePartInAMillion) {
  struct Case {
    double ratio, S;
  };
  for (const Case c : {Case{100, 20e3}, Case{100, 700e3}, Case{10, 100e3}}) {
    const double r_max = c.ratio * R;
    auto tab = make_bridge("tabulated", {}, c.S, 0.073, 0, R, r_max);
    auto src = make_bridge("toroidal", {}, c.S, 0.073, 0, R, r_max);
    const double reported = std::max(dynamic_cast<bridge::TabulatedBridge&>(*tab).max_force_error(),
                                     dynamic_cast<bridge::TabulatedBridge&>(*tab).max_rupture_error());
    double worst_d = 0, worst_f = 0;
    // Pairs (R, r) and (r, r) for 23 radii r across the range: effective radii from R
    // to r_max, among them 2 R r_max / (R + r_max), the pair.
    for (int k = 0; k <= 22; ++k) {
      const double r = R * std::pow(c.ratio, k / 22.0);
      for (const auto& [a, b] : {std::pair{R, r}, std::pair{r, r}}) {
        const auto pt = tab->pair(a, b), ps = src->pair(a, b);
        worst_d = std::max(worst_d, std::fabs(pt.rupture_distance / ps.rupture_distance - 1));
        for (int i = 0; i <= 40; ++i) {
          const double D = 0.99 * ps.rupture_distance * i / 40.0;
          worst_f = std::max(worst_f, std::fabs(tab->force(pt, D) / src->evaluate(ps, D).force - 1));
        }
      }
    }
    EXPECT_LT(worst_d, 1e-6) << "R2/R1 = " << c.ratio << ", S = " << c.S;
    EXPECT_LT(worst_f, 1e-6) << "R2/R1 = " << c.ratio << ", S = " << c.S;
    EXPECT_LT(reported, 1e-6);
    EXPECT_LT(std::max(worst_d, worst_f), 3 * reported) << "the logged error hides a larger one";
  }
}

TEST(Tabulated, RefusesASourceThatCannotConverge) {
  // The source refuses the pair (too few iterations for its tolerance): so does the table.
  EXPECT_THROW(make_bridge("tabulated", {"source_options=solver=paper,max_iterations=5"}, 100e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"points=3"}, 100e3), InputError);
  EXPECT_THROW(make_bridge("tabulated", {"radius_points=2"}, 100e3, 0.073, 0, R, 2 * R), InputError);
}

// Issue 11, item 3: the per-pair Chebyshev series (evaluation: series, the default)
// in place of the two-dimensional stencil.
TEST(ChebyshevSeries, InterpolatesSmoothFunctionsAndDifferentiates) {
  const numerics::ChebyshevFit fit(14);
  double values[14], c[14];
  for (int k = 0; k < 14; ++k) values[k] = std::exp(fit.node(k));
  fit.fit(values, c);
  for (int i = 0; i <= 50; ++i) {
    const double u = i / 50.0;
    EXPECT_NEAR(numerics::chebyshev_value(c, 14, u), std::exp(u), 1e-14 * std::exp(u));
    EXPECT_NEAR(numerics::chebyshev_derivative(c, 14, u), std::exp(u), 1e-11);
  }
  // A cubic is reproduced exactly by 4 terms, and so is its derivative.
  const numerics::ChebyshevFit four(4);
  double v4[4], c4[4];
  auto cubic = [](double u) { return 2.0 - u + 3.0 * u * u * u; };
  for (int k = 0; k < 4; ++k) v4[k] = cubic(four.node(k));
  four.fit(v4, c4);
  EXPECT_NEAR(numerics::chebyshev_value(c4, 4, 0.3), cubic(0.3), 1e-14);
  EXPECT_NEAR(numerics::chebyshev_derivative(c4, 4, 0.3), -1.0 + 9.0 * 0.09, 1e-13);
}

TEST(Tabulated, PerPairSeriesMeetsTheSourceAsTheStencilDoes) {
  for (double S : {20e3, 700e3}) {
    auto series = make_bridge("tabulated", {}, S, 0.073, 0, 0.9 * R, 1.1 * R);
    auto stencil = make_bridge("tabulated", {"evaluation=stencil"}, S, 0.073, 0, 0.9 * R, 1.1 * R);
    auto src = make_bridge("toroidal", {}, S, 0.073, 0, 0.9 * R, 1.1 * R);
    const auto& ts = dynamic_cast<const bridge::TabulatedBridge&>(*series);
    const auto& tt = dynamic_cast<const bridge::TabulatedBridge&>(*stencil);
    EXPECT_GE(ts.series_terms(), 6);
    EXPECT_LE(ts.series_terms(), BridgePair::series_capacity);
    EXPECT_EQ(tt.series_terms(), 0);
    EXPECT_NE(series->preparation_report().find("Chebyshev series"), std::string::npos);
    // The same table under both: the stencil's error as the series model measured it.
    EXPECT_DOUBLE_EQ(ts.stencil_force_error(), tt.max_force_error());
    EXPECT_LE(ts.max_force_error(), std::max(1e-7, 1.1 * tt.max_force_error()));
    // An independent probe (other radii, other gaps) finds no larger error than logged.
    double worst = 0;
    for (double r1 : {0.91 * R, 0.97 * R, 1.08 * R})
      for (double r2 : {0.95 * R, 1.09 * R}) {
        const auto pt = series->pair(r1, r2), ps = src->pair(r1, r2);
        EXPECT_EQ(pt.series_terms, ts.series_terms());
        for (int i = 0; i < 89; ++i) {
          const double D = 0.99 * ps.rupture_distance * i / 89.0;
          worst = std::max(worst, std::fabs(series->force(pt, D) / src->evaluate(ps, D).force - 1));
        }
      }
    EXPECT_LT(worst, 3 * std::max(ts.max_force_error(), 1e-9)) << "S = " << S;
  }
}

TEST(Tabulated, SeriesBatchIsTheScalarForceBitForBit) {
  auto tab = make_bridge("tabulated", {}, 100e3, 0.073, 0, 0.9 * R, 1.1 * R);
  std::vector<BridgePair> pairs;
  std::vector<double> gaps;
  for (int k = 0; k < 150; ++k) {
    pairs.push_back(tab->pair(0.9 * R + 0.2 * R * (k % 7) / 6.0, 0.9 * R + 0.2 * R * (k % 5) / 4.0));
    // From inside contact (D < 0: the force at D = 0) to beyond rupture (0).
    gaps.push_back(pairs.back().rupture_distance * (-0.1 + 1.2 * k / 149.0));
  }
  std::vector<const BridgePair*> ptrs;
  for (const auto& p : pairs) ptrs.push_back(&p);
  std::vector<double> out(pairs.size());
  tab->force_batch(ptrs.data(), gaps.data(), out.data(), static_cast<int>(pairs.size()));
  for (size_t k = 0; k < pairs.size(); ++k) EXPECT_EQ(out[k], tab->force(pairs[k], gaps[k])) << k;
  EXPECT_EQ(tab->force(pairs[0], -1e-7), tab->force(pairs[0], 0.0));
  EXPECT_EQ(tab->force(pairs[0], 1.0001 * pairs[0].rupture_distance), 0.0);
  EXPECT_GT(tab->force(pairs[0], pairs[0].rupture_distance), 0.0);
}

TEST(Tabulated, StencilServesWhereSixteenTermsCannotMeetTheTarget) {
  // max_error 1e-12 with a fine table: the series, limited by the table's own
  // noise-free interpolant plus 16 terms, cannot reach it at S R / T ~ 1e4; the
  // stencil serves (and the log says so) rather than a curve worse than the table.
  auto tab = make_bridge("tabulated", {"points=1024", "max_error=1e-12"}, 700e3, 0.073, 0, 1e-3, 1e-3);
  const auto& t = dynamic_cast<const bridge::TabulatedBridge&>(*tab);
  EXPECT_EQ(t.series_terms(), 0);
  EXPECT_NE(tab->preparation_report().find("4 x 4 stencil"), std::string::npos);
  EXPECT_EQ(tab->pair(1e-3, 1e-3).series_terms, 0);
}
