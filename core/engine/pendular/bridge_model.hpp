#pragma once
// The capillary bridge slot. A bridge model answers, for a pair of spheres at
// constant suction: the rupture distance (the largest gap at which a bridge exists)
// and the bridge at a gap D >= 0 (force by the gorge method, neck radius, volume,
// filling angles). Pairs in contact are evaluated at D = 0 (paper, after Eq. 3).
#include <string>

#include "pendular/plugin.hpp"
#include "pendular/simd.hpp"

namespace pendular {

// Constant-suction conditions of a scene, SI units, angle in radians.
struct CapillaryConditions {
  double suction = 0.0;          // S = u_a - u_w [Pa], > 0
  double surface_tension = 0.0;  // T [N/m], > 0
  double contact_angle = 0.0;    // theta [rad], in [0, pi/2)
};

// The radii a scene contains, so that a model can precompute (tables) once.
struct RadiusRange {
  double min = 0.0;  // [m]
  double max = 0.0;  // [m]
};

struct BridgeState {
  bool exists = false;     // false beyond the rupture distance
  double gap = 0.0;        // D at which the bridge was evaluated [m]
  double force = 0.0;      // attractive magnitude [N], Eq. (3)
  double r_int = 0.0;      // neck radius [m]
  double r_ext = 0.0;      // meridian radius at the neck [m] (toroid: the arc radius)
  double volume = 0.0;     // liquid volume [m^3]
  double filling_angle_1 = 0.0;  // half-filling angle on sphere 1 [rad]
  double filling_angle_2 = 0.0;  // half-filling angle on sphere 2 [rad]
  int iterations = 0;      // solver iterations (function evaluations for root finders)
  bool converged = true;   // false if an iterative solver stopped at its iteration cap
  // false: the model gives the force only (a table of forces); r_int, r_ext, volume
  // and the filling angles are not set (`pendular bridge` writes them as null).
  bool has_geometry = true;
};

// Constants of one pair, computed once per pair (not per step): the rupture distance
// and whatever the model needs to evaluate the pair quickly (aux), e.g. the ends of
// the physical solution branch.
// Laid out for the per-step evaluation by a series: the rupture distance and the first
// seven series terms share the first cache line, the next eight the second; aux, the
// term count and the radii (read when a pair is made or inspected) come after.
struct alignas(64) BridgePair {
  double rupture_distance = 0.0;  // [m]
  // A per-pair one-dimensional curve a model may make in pair(), once, so that the
  // per-step evaluation needs no two-dimensional table and no root search (issue 11):
  // Chebyshev coefficients in u = sqrt(1 - D / D_rupture) on [0, 1]
  // (pendular/numerics/chebyshev.hpp); what they represent is the model's business
  // (tabulated: the force; toroidal: the filling angle, as the start of its solve).
  // series_terms = 0: no curve.
  static constexpr int series_capacity = 16;
  double series[series_capacity] = {};
  double aux[4] = {0.0, 0.0, 0.0, 0.0};
  int series_terms = 0;
  double r1 = 0.0;
  double r2 = 0.0;
};

class BridgeModel : public Plugin {
 public:
  static constexpr const char* kind = "bridge";

  // Called once before any query: the scene's suction, tension, contact angle and
  // radius range. Tabulated models build their tables here.
  virtual void prepare(const CapillaryConditions& conditions, const RadiusRange& radii) = 0;

  // False for `none`: the scene is dry, no bridge query is ever made and the
  // neighbour cutoff stays the contact distance.
  virtual bool wet() const { return true; }

  // The pair constants of radii r1, r2 [m]; throws BridgeError if the model has no
  // bridge for them.
  virtual BridgePair pair(double r1, double r2) const = 0;

  // The bridge at gap D (D < 0 is evaluated at D = 0: the engine relies on it, and
  // evaluates a pair's force in contact once, when the pair is made, not at every
  // step of the contact). Beyond the rupture distance
  // the state has exists = false and force 0. Throws BridgeError when the model has
  // no answer for these inputs.
  virtual BridgeState evaluate(const BridgePair& pair, double gap) const = 0;

  // Attractive force magnitude only (one pair).
  virtual double force(const BridgePair& pair, double gap) const { return evaluate(pair, gap).force; }

  // The hot path in a scene: a chunk of bridges, out[k] = force(*pairs[k], gaps[k]),
  // one virtual call per chunk. The default loops over force(); a fast model
  // overrides it with a loop that inlines its own force.
  virtual void force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count) const {
    for (int k = 0; k < count; ++k) out[k] = force(*pairs[k], gaps[k]);
  }

  // The same chunk in vector registers, where the model has such a kernel and the
  // engine's kernels setting (`simd`, SimulationOptions::simd) asks for it: it must
  // give force_batch()'s values to a few ulp. Returns false, having written nothing,
  // where it does not apply (no kernel, simd off, or automatic on an instruction set
  // where the kernel was not measured faster); the engine then calls force_batch().
  virtual bool vector_force_batch(const BridgePair* const* /*pairs*/, const double* /*gaps*/, double* /*out*/,
                                  int /*count*/, SimdMode /*simd*/) const {
    return false;
  }

  // How many leading bytes of a pair's record (BridgePair) force_batch() reads per
  // evaluation: the engine fetches that many ahead of the batch. The default: all of it.
  virtual int record_bytes_per_evaluation() const { return static_cast<int>(sizeof(BridgePair)); }

  // A line for the log about what prepare() did (table sizes, measured errors).
  virtual std::string preparation_report() const { return ""; }

  // For approximations of another model (tables): the largest relative force error
  // against that model, measured in prepare(). 0 for a model that is its own reference.
  virtual double measured_force_error() const { return 0.0; }

  // Conveniences for one-off queries (CLI, verification).
  double rupture_distance(double r1, double r2) const { return pair(r1, r2).rupture_distance; }
  BridgeState evaluate_at(double r1, double r2, double gap) const { return evaluate(pair(r1, r2), gap); }
};

}  // namespace pendular
