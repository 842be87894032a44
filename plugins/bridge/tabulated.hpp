#pragma once
// `tabulated`: force and rupture distance precomputed from another bridge model (the
// source) for the effective radii and the suction of a scene, then interpolated.
//
// The force of the physical branch has a square-root singularity at the fold
// (beta - beta_fold ~ sqrt(D_rupture - D)), which defeats interpolation in D. The
// table is therefore built on u = sqrt(1 - D / D_rupture) in [0, 1], in which the
// force is smooth, with `points` nodes, and on `radius_points` effective radii
// spanning the scene's radius range; both directions are interpolated with local
// cubic (4-point Lagrange) stencils. prepare() measures the error against the source
// at every cell centre and reports it (log and preparation_report()).
#include <memory>
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/parameters.hpp"

namespace pendular::bridge {

class TabulatedBridge : public BridgeModel {
 public:
  explicit TabulatedBridge(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void prepare(const CapillaryConditions& conditions, const RadiusRange& radii) override;
  BridgePair pair(double r1, double r2) const override;
  BridgeState evaluate(const BridgePair& pair, double gap) const override;
  double force(const BridgePair& pair, double gap) const override;
  void force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count) const override;
  std::string preparation_report() const override { return report_; }
  double measured_force_error() const override { return max_force_error_; }

  // Measured against the source in prepare(): largest relative error of the force
  // (cell centres in u and in radius) and of the rupture distance.
  double max_force_error() const { return max_force_error_; }
  double max_rupture_error() const { return max_rupture_error_; }

 private:
  double rupture_at(double radius_index_base, double t) const;
  double table_force(int k0, double t, double u) const;

  std::string source_name_;
  std::string source_options_;
  int points_ = 64;
  int radius_points_ = 8;
  std::unique_ptr<BridgeModel> source_;
  double r_min_ = 0.0, r_max_ = 0.0;
  int n_r_ = 1;                     // radius nodes actually used
  std::vector<double> rupture_;     // per radius node
  std::vector<double> force_;       // [radius node][u node]
  double max_force_error_ = 0.0, max_rupture_error_ = 0.0;
  std::string report_;
};

}  // namespace pendular::bridge
