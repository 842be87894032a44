// summary.json's check of an early peak: a peak in the first 0.1 % of shearing after a
// start at the full rate is flagged (peak_warning: it may be the start's stress wave);
// after a ramped start it is the sample's own and the summary keeps no warning; a later
// peak is never flagged.
#include <gtest/gtest.h>

#include "anchor.hpp"
#include "cluster_scene.hpp"
#include "pendular/run_summary.hpp"

using namespace pendular;

namespace {

// A shearing curve to 2 % axial strain whose q peaks at `peak_at`.
std::vector<CurvePoint> curve_peaking_at(double peak_at) {
  std::vector<CurvePoint> c;
  for (double e = 0.0; e <= 0.02 + 1e-12; e += 1e-4) {
    const double q = 30e3 - 1e7 * std::abs(e - peak_at);  // a sharp peak, lower on both sides
    c.push_back({e, q, 0.7});
  }
  return c;
}

}  // namespace

TEST(RunSummary, AnEarlyPeakIsFlaggedOnlyAfterAStartAtTheFullRate) {
  const auto sim = test_support::make_cluster(0, 1, "none");
  RunSummaryInputs in;
  in.curve = curve_peaking_at(5e-4);
  const nlohmann::json sudden = run_summary(*sim, in);
  EXPECT_NEAR(sudden["axial_strain_at_peak"].get<double>(), 5e-4, 1e-9);
  ASSERT_TRUE(sudden.contains("peak_warning"));
  EXPECT_NE(sudden["peak_warning"].get<std::string>().find("ramp_strain"), std::string::npos);
  // The same curve after a ramped start: the same peak, no warning.
  in.shear_ramp_strain = 0.005;
  const nlohmann::json ramped = run_summary(*sim, in);
  EXPECT_EQ(ramped["peak_q"], sudden["peak_q"]);
  EXPECT_FALSE(ramped.contains("peak_warning"));
  // A peak beyond the first 0.1 %: no warning either way.
  in.shear_ramp_strain = 0.0;
  in.curve = curve_peaking_at(0.004);
  EXPECT_FALSE(run_summary(*sim, in).contains("peak_warning"));
}
