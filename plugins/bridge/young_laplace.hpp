#pragma once
// `young-laplace`: the exact axisymmetric meniscus at constant suction, the
// cross-check of the toroidal model. By default (`radius_rule: exact`) it solves the
// exact problem, the meniscus between the two real spheres; `radius_rule: effective`
// replaces both by the paper's 2 R1 R2 / (R1 + R2) (measured at 100 kPa: 0.01 %
// off in rupture distance for the paper's widest pair 0.009/0.011 mm, 0.4 % and 1 %
// in contact force at R2/R1 = 10). The meridian profile solves the Young-Laplace
// equation S = T (psi' - cos(psi)/y) (Eq. (2) with both curvatures exact instead of
// a circular arc), integrated in arc length by CVODE from the contact circle on the
// smaller sphere until a sphere of the other radius, centred on the axis, meets it
// with the contact angle. The force is the gorge value, Eq. (3), at the neck.
// Structure as in `toroidal`: gap(beta) on the physical solution branch
// (solution_branch.hpp), its fold is the rupture distance (to ~1e-9 relative at the
// default tolerance).
//
// Where the profile has no neck between the contact circles (psi > 0 from sphere 1
// on: the liquid wraps the small sphere past its equator, R2 >> R1 at low suction or
// large contact angles), r_int is the smaller contact-circle radius, r_ext the
// meridian radius of curvature there, and the force the first integral there (the
// exact axial force; Eq. (3) assumes psi = 0). On that part of the branch the force
// can rise with the gap before it falls.
//
// Cost (R = 0.01 mm, 20-700 kPa): pair() ~30-50 ms (~250 profiles), evaluate() ~2 ms
// (~12 profiles of ~100-300 CVODE steps). A reference, not a per-step model: scenes
// should use a table built from it.
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/parameters.hpp"

namespace pendular::bridge {

// One member of the family of menisci of a pair: the exact profile leaving sphere 1
// (radius ra, the smaller) at half-filling angle beta with the contact angle, closed
// by sphere 2 (radius rb). SI units.
struct YoungLaplaceMeniscus {
  bool found = false;         // false: the profile pinches on the axis, turns over or runs away
  double gap = 0.0;           // D at which sphere 2 meets the profile with the contact angle [m]
  double beta1 = 0.0;         // half-filling angle on sphere 1 [rad]
  double beta2 = 0.0;         // half-filling angle on sphere 2 [rad]
  bool has_neck = false;      // psi = 0 somewhere between the contact circles
  double r_int = 0.0;         // neck radius (or the smaller contact radius without a neck) [m]
  double r_ext = 0.0;         // meridian radius of curvature there [m]
  double volume = 0.0;        // liquid volume [m^3]
  double force = 0.0;         // reported force [N]: Eq. (3) at the neck, else the first integral at r_int
  double force_start = 0.0;   // first integral pi y^2 S + 2 pi y T cos(psi) on sphere 1 [N]
  double force_neck = 0.0;    // the same at the neck (Eq. (3)); NaN without a neck
  double force_end = 0.0;     // the same on sphere 2 [N]
  long steps = 0;             // CVODE steps of this profile
  int iterations = 0;         // meniscus_at: profiles integrated by the branch solver
  bool converged = true;      // meniscus_at: false if the branch solver hit its cap
};

class YoungLaplaceBridge : public BridgeModel {
 public:
  explicit YoungLaplaceBridge(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void prepare(const CapillaryConditions& conditions, const RadiusRange& radii) override;
  BridgePair pair(double r1, double r2) const override;
  BridgeState evaluate(const BridgePair& pair, double gap) const override;

  // The meniscus at filling angle beta on the smaller model sphere of the pair
  // (diagnostics, tests, verification). Throws BridgeError if CVODE fails.
  YoungLaplaceMeniscus meniscus(double r1, double r2, double beta) const;
  // The meniscus of the physical branch at gap D (what evaluate() reports), with its
  // first integrals.
  YoungLaplaceMeniscus meniscus_at(const BridgePair& pair, double gap) const;

 private:
  void model_radii(double r1, double r2, double& a, double& b) const;
  void require_prepared(const char* what) const;

  bool effective_rule_ = false;
  double rel_tol_ = 1e-10;
  int scan_points_ = 48;
  long max_steps_ = 100000;
  CapillaryConditions c_;
  bool prepared_ = false;
};

}  // namespace pendular::bridge
