#pragma once
// `tabulated`: force and rupture distance precomputed from another bridge model (the
// source) for the effective radii and the suction of a scene, then interpolated.
//
// The force of the physical branch has a square-root singularity at the fold
// (beta - beta_fold ~ sqrt(D_rupture - D)), which defeats interpolation in D. The
// table is therefore built on u = sqrt(1 - D / D_rupture) in [0, 1], in which the
// force is smooth, with `points` nodes (by default, `points: 0`, doubled from 64
// until the error measured at the radius nodes is at most `max_error`: the force
// near the fold needs more nodes as S R / T grows, 9e-7 with 64 at S R / T ~ 1e4).
//
// Across radii the table is uniform in ln R over the scene's radius range: the
// effective radius 2 R1 R2 / (R1 + R2) of a pair lies anywhere in [r_min, r_max] (a
// pair of two large spheres has r_max), and the bridge varies with the scale S R / T,
// which is smooth in ln R over any ratio, where a uniform axis in R put all its
// nodes among the large radii and missed the small ones (17 % short rupture distance
// at R2/R1 = 100 with 8 nodes). Stored: ln D_rupture and F / R, both slowly varying.
// By default (`radius_points: 0`) the radius axis is refined (nodes doubled) until
// the error measured against the source is at most `max_error`.
//
// Both directions are interpolated with local cubic (4-point Lagrange) stencils.
//
// Per pair (`evaluation: series`, the default): when a pair enters the neighbour
// list, pair() interpolates the table at the pair's radius once and fits a Chebyshev
// series in u to it (BridgePair::series, 6 to 16 terms); each step then costs one
// square root and a Clenshaw recurrence, where the two-dimensional 4 x 4 stencil
// costs two sets of weights and 20 products (a quarter of a wet step's time). The
// number of terms is chosen in prepare(): the fewest whose error against the source,
// measured on the same probes as the table's, is within max(max_error, 1.1 x the
// stencil's own error); if 16 terms do not reach it (S R / T far above 1e4), the
// stencil serves, and the log says so. `evaluation: stencil` keeps the stencil.
//
// prepare() measures the error against the source over the whole radius range it was
// given (every u node and cell centre at every radius cell centre, the end cells also
// at their quarter points, and every u cell centre at every radius node; the force at
// the source's gap, where an error of the rupture distance counts too, except within
// 1 % of rupture, at the same u) and reports it (log and preparation_report()); it
// warns if the error exceeds max_error.
#include <memory>
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/numerics/chebyshev.hpp"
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
  // The series batch in vector registers (tabulated_vector.cpp, Highway, dispatched at
  // run time): the scalar loop's operations in its order, so the same bits. Where the
  // series serves (6 to 16 terms) and simd asks (automatic: AVX2 and AVX-512).
  bool vector_force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count,
                          SimdMode simd) const override;
  // Whether the vector path is faster than the scalar loop on the instruction set the
  // dispatcher picks here (what simd: auto follows).
  static bool series_vector_pays();
  std::string preparation_report() const override { return report_; }
  double measured_force_error() const override { return max_force_error_; }

  // Measured against the source in prepare(): largest relative error of the force
  // and of the rupture distance over the probes described above.
  double max_force_error() const { return max_force_error_; }
  double max_rupture_error() const { return max_rupture_error_; }
  int radius_nodes() const { return n_r_; }
  int points() const { return points_; }
  // Terms of the per-pair series in use (0: the stencil serves) and the error the
  // stencil alone had on the same probes.
  int series_terms() const { return series_terms_; }
  // The series reads the rupture distance and its terms (the stencil all of the record).
  int record_bytes_per_evaluation() const override;
  double stencil_force_error() const { return stencil_force_error_; }

 private:
  struct Node {
    double radius = 0.0;
    BridgePair pair;               // the source's
    double log_rupture = 0.0;      // ln D_rupture
    std::vector<double> force;     // F / R at the u nodes
  };
  Node compute_node(double radius) const;
  void refine_node(Node& node, int count) const;
  void install(const std::vector<Node>& nodes);
  void measure();
  void choose_series_terms();
  double table_force(int k0, double t, double u) const;

  // The source's answers at the probes of measure(), kept while the table's layout
  // (radius nodes x points) is unchanged: choosing the series' terms re-measures
  // without re-solving the source.
  struct ProbeRadius {
    double radius = 0.0;
    bool at_node = false;
    BridgePair source_pair;
    std::vector<double> u, gap, force;
  };
  std::vector<ProbeRadius> probes_;
  int probes_n_r_ = -1, probes_points_ = -1;

  std::string source_name_;
  std::string source_options_;
  int requested_points_ = 0;  // 0: refined until max_error
  int points_ = 64;           // u nodes in use (after prepare())
  int radius_points_ = 0;  // 0: refined until max_error
  double max_error_ = 1e-7;
  bool series_wanted_ = true;  // evaluation: series
  int series_terms_ = 0;       // in use; 0: the stencil
  numerics::ChebyshevFit series_fit_;  // of series_terms_ terms
  double stencil_force_error_ = 0.0;
  std::unique_ptr<BridgeModel> source_;
  double r_min_ = 0.0, r_max_ = 0.0;
  double log_span_ = 0.0;           // ln(r_max / r_min)
  int n_r_ = 1;                     // radius nodes in use
  std::vector<double> log_rupture_; // per radius node
  std::vector<double> force_;       // [radius node][u node], F / R
  double max_force_error_ = 0.0, max_rupture_error_ = 0.0;
  double node_force_error_ = 0.0;   // at the radius nodes: the error of the u axis alone
  double worst_u_ = 0.0, worst_r_ = 0.0;
  std::string report_;
};

}  // namespace pendular::bridge
