#pragma once
// `toroidal`: the paper's toroidal bridge (circular-arc meridian), force by the
// gorge method, Eq. (3). Solvers: `gsl` (Brent root of the gap equation on the
// physical branch, ~1e-12 relative) and `paper` (the half-filling-angle iteration of
// Appendix 1, kept inside the bracket of the physical bridge and stopped at the same
// relative tolerance on the filling angle: see solve_paper). Neither returns an
// unconverged bridge: a pair that could need more than max_iterations is refused by
// pair(), and evaluate() throws rather than answer with a capped iteration.
// Radius rules: `effective` (both spheres replaced by 2 R1 R2 / (R1 + R2), as in the
// paper) or `exact` (the two-sphere toroid, filling angles on both spheres, contact
// angle met on both).
//
// `start: series` (the default, gsl solver): pair() also solves the filling angle at
// the Chebyshev nodes in u = sqrt(1 - D / D_rupture) and keeps its series in the pair
// (BridgePair::series), a cached per-pair solution; evaluate() then starts Newton's
// method on u(beta) there, with the series' derivative as the slope, and stops when a
// step is within `tolerance` x beta: typically two gap evaluations where the bracketed
// root finder needs about ten. A start that does not converge in four steps, leaves
// the branch, or lies within 1e-4 of the rupture distance (where u(beta) folds) falls
// back to the bracketed root. `start: bracket` always brackets.
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/parameters.hpp"

namespace pendular::bridge {

class ToroidalBridge : public BridgeModel {
 public:
  explicit ToroidalBridge(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void prepare(const CapillaryConditions& conditions, const RadiusRange& radii) override;
  BridgePair pair(double r1, double r2) const override;
  BridgeState evaluate(const BridgePair& pair, double gap) const override;

 private:
  // The radii the toroid is built on (after the radius rule), sphere 1 the smaller.
  void model_radii(double r1, double r2, double& a, double& b) const;
  BridgeState state_at(double ra, double rb, double beta, double gap, double theta2) const;
  long long iterations_needed(double beta_fold, double beta_end) const;
  BridgeState solve_paper(const BridgePair& pair, double ra, double rb, double gap) const;
  // Newton from the pair's series; false: no converged answer, use the bracket.
  bool solve_from_series(const BridgePair& pair, double ra, double rb, double gap, double& beta, int& evals) const;

  static constexpr int kSeriesTerms = 10;

  bool paper_solver_ = false;
  bool effective_rule_ = true;
  bool series_start_ = true;
  double rel_tol_ = 1e-12;
  long long max_iterations_ = 10000;
  CapillaryConditions c_;
  double s_over_t_ = 0.0;
  bool prepared_ = false;
};

}  // namespace pendular::bridge
