// Stability of every bridge model and solver at the extremes: S R/T from 1e-3 to
// 1e4, theta from 0 to 89 deg, R2/R1 from 1 to 100, D from 0 to just past rupture.
// Requirements: no NaN, bounded work (every call returns), a clear BridgeError where
// a model has no answer (counted and listed), force continuous and non-increasing in
// D, rupture distance decreasing in S.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "bridge_support.hpp"
#include "checks.hpp"
#include "pendular/error.hpp"

namespace pendular::verification {
namespace {

struct Variant {
  std::string label;  // "toroidal.gsl"
  std::string model;
  std::vector<std::string> sets;
  bool exact_rule_too;  // also sweep the exact two-sphere rule
  std::vector<std::string> reference_sets = {};  // non-empty: compare with the same model so set up
};

struct SweepStats {
  int pairs = 0, evaluations = 0, nan = 0, errors = 0, increasing = 0, jumps = 0, rupture_not_decreasing = 0;
  int unconverged = 0;
  int compared = 0;                           // evaluations compared with the reference
  double worst_angle = 0, worst_force = 0;    // relative, filling angle 1 and force, against it
  int wrapped = 0, wrapped_increasing = 0;  // bridges wrapping the small sphere at contact
  double seconds = 0;
  std::vector<std::string> error_cases;
};

void sweep(const Variant& v, bool quick, SweepStats& st) {
  const double T = 0.073, r1 = 1e-5;
  const std::vector<double> srt = quick ? std::vector<double>{1e-3, 1e-1, 1e1, 1e3, 1e4}
                                        : std::vector<double>{1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4};
  const std::vector<double> thetas = {0, 30, 60, 89};
  const std::vector<double> ratios = {1, 2, 10, 100};
  const int n_gaps = quick ? 12 : 30;
  std::vector<std::string> rules = {"effective"};
  if (v.exact_rule_too) rules.push_back("exact");
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& rule : rules) {
    for (double theta : thetas) {
      for (double ratio : ratios) {
        const double r2 = ratio * r1;
        double prev_rupture = std::numeric_limits<double>::infinity();
        for (double x : srt) {
          const double S = x * T / r1;
          std::ostringstream where;
          where << rule << " rule, S R/T = " << x << ", theta = " << theta << " deg, R2/R1 = " << ratio;
          std::vector<std::string> sets = v.sets;
          if (v.model != "tabulated") sets.push_back("radius_rule=" + rule);
          try {
            auto m = make_bridge(v.model, sets, S, T, theta, r1, r2);
            const BridgePair p = m->pair(r1, r2);
            std::unique_ptr<BridgeModel> ref;
            if (!v.reference_sets.empty()) {
              std::vector<std::string> rs = v.reference_sets;
              rs.push_back("radius_rule=" + rule);
              ref = make_bridge(v.model, rs, S, T, theta, r1, r2);
            }
            ++st.pairs;
            if (!std::isfinite(p.rupture_distance) || p.rupture_distance <= 0) ++st.nan;
            if (!(p.rupture_distance < prev_rupture)) ++st.rupture_not_decreasing;
            prev_rupture = p.rupture_distance;
            double prev = std::numeric_limits<double>::infinity(), f0 = 0;
            // A bridge that wraps the smaller sphere past its equator at contact
            // (beta_1 + theta > pi/2: a much larger sphere at low suction) carries its
            // force through the contact circle, which first grows as the gap opens (the
            // filling angle falls toward pi/2 - theta): a rising force there is physics,
            // counted apart.
            const bool wraps = m->evaluate(p, 0.0).filling_angle_1 + theta * std::numbers::pi / 180 > std::numbers::pi / 2;
            st.wrapped += wraps ? 1 : 0;
            for (int i = 0; i <= n_gaps; ++i) {
              const double D = 1.05 * p.rupture_distance * i / n_gaps;
              const BridgeState s = m->evaluate(p, D);
              ++st.evaluations;
              if (!s.converged) ++st.unconverged;
              if (ref && s.exists) {
                const BridgeState r = ref->evaluate(p, D);
                ++st.compared;
                st.worst_angle = std::max(st.worst_angle, std::fabs(s.filling_angle_1 / r.filling_angle_1 - 1));
                st.worst_force = std::max(st.worst_force, std::fabs(s.force / r.force - 1));
              }
              if (!std::isfinite(s.force) || s.force < 0) ++st.nan;
              if (i == 0) f0 = s.force;
              if (D <= p.rupture_distance) {
                if (s.force > prev * (1 + 1e-9)) ++(wraps ? st.wrapped_increasing : st.increasing);
                // Continuity below rupture: no jump larger than a quarter of the contact force
                // between neighbouring samples (a branch switch would show as a jump).
                if (i > 0 && std::fabs(prev - s.force) > 0.25 * f0) ++st.jumps;
              } else if (s.exists || s.force != 0) {
                ++st.nan;  // beyond rupture there must be no bridge
              }
              prev = s.force;
            }
          } catch (const BridgeError& e) {
            ++st.errors;
            if (st.error_cases.size() < 12) st.error_cases.push_back(where.str() + ": " + e.what());
          }
        }
      }
    }
  }
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void bridge_stability_checks(Suite& suite) {
  const std::vector<Variant> variants = {
      {"toroidal.gsl", "toroidal", {}, true},
      {"toroidal.paper", "toroidal", {"solver=paper"}, true, {"solver=gsl"}},
      {"young-laplace", "young-laplace", {}, true},
      {"tabulated", "tabulated", {}, false},
  };
  std::ostringstream md;
  md << "Grid: S R/T in " << (suite.quick() ? "{1e-3, 1e-1, 10, 1e3, 1e4}" : "{1e-3, 1e-2, ..., 1e4}")
     << ", theta in {0, 30, 60, 89} deg, R2/R1 in {1, 2, 10, 100}, gaps 0 to 1.05 D_rup. "
     << "Errors are BridgeError sentences (the model has no answer), not crashes.\n\n"
     << "| variant | pairs | evaluations | NaN/invalid | errors | increasing | jumps | rupture not decreasing in S "
        "| unconverged | wrapped bridges (increasing samples) | time [s] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& v : variants) {
    SweepStats st;
    sweep(v, suite.quick(), st);
    md << "| " << v.label << " | " << st.pairs << " | " << st.evaluations << " | " << st.nan << " | " << st.errors
       << " | " << st.increasing << " | " << st.jumps << " | " << st.rupture_not_decreasing << " | " << st.unconverged
       << " | " << st.wrapped << " (" << st.wrapped_increasing << ") | " << st.seconds << " |\n";
    const std::string id = "bridge." + v.label + ".stability";
    suite.check_below(id + ".nan", st.nan, 0, "count", "NaN, negative or beyond-rupture forces over the sweep");
    suite.check_below(id + ".force-increasing-in-gap", st.increasing, 0, "count",
                      "samples where the force grows with the gap (bridges not wrapping the smaller sphere; " +
                          std::to_string(st.wrapped_increasing) + " rising samples in " + std::to_string(st.wrapped) +
                          " wrapped bridges are reported apart)");
    suite.check_below(id + ".force-jumps", st.jumps, 0, "count", "jumps > F(0)/4 between neighbouring gaps");
    suite.check_below(id + ".rupture-not-decreasing-in-suction", st.rupture_not_decreasing, 0, "count",
                      "pairs whose rupture distance does not fall as suction rises");
    suite.check_below(id + ".unconverged", st.unconverged, 0, "count",
                      "evaluations answered with converged = false (a model must converge or refuse)");
    if (!v.reference_sets.empty()) {
      // Both solvers bracket the filling angle to the default tolerance, 1e-12 relative.
      suite.check_below(id + ".vs-root-finder", st.worst_angle, 2e-12, "relative",
                        "largest filling-angle difference to the gsl root finder over " + std::to_string(st.compared) +
                            " bridges of the sweep (both solvers at tolerance 1e-12)");
      suite.check_below(id + ".force-vs-root-finder", st.worst_force, 1e-9, "relative",
                        "largest force difference to the gsl root finder, same bridges");
    }
    suite.check_below(id + ".errors", st.errors, 0, "count",
                      "conditions where the model gave a BridgeError instead of a bridge" +
                          (st.error_cases.empty() ? std::string() : "; first: " + st.error_cases.front()));
    for (const auto& e : st.error_cases) md << "\n- " << v.label << ": " << e;
    if (!st.error_cases.empty()) md << "\n\n";
  }
  suite.section("Stability at the extremes", md.str());
}

}  // namespace pendular::verification
