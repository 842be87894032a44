#pragma once
// What the two built-in laws (hertz-mindlin, linear) share: their pair constants (an
// effective radius, mass and moduli, a damping prefactor, a friction coefficient) and
// a typed per-pair interface for tests and verification. The engine does not see this
// type: it keeps each law's constants as the block of doubles the law declares
// (ContactLaw::constants_size()); a law of another shape declares its own struct.
#include "pendular/contact_law.hpp"

namespace pendular::contact {

// Computed once per pair when it first comes into the neighbour list.
struct ElasticPairConstants {
  double r_eff = 0.0;     // R* = Ri Rj / (Ri + Rj); a wall: Ri
  double m_eff = 0.0;     // m* = mi mj / (mi + mj); a wall: mi
  double e_eff = 0.0;     // E* (contact modulus)
  double g_eff = 0.0;     // G* (tangential modulus)
  double damping = 0.0;   // the law's damping prefactor
  double friction = 0.0;  // Coulomb coefficient (0 against smooth walls)
  double damping_ratio_t = 0.0;  // the law's tangential / normal damping ratio
};

// The tangential spring: 3 doubles of history per contact (tangential_history.hpp).
inline constexpr int kTangentialHistory = 3;

class ElasticContactLaw : public ContactLaw {
 public:
  virtual ElasticPairConstants pair_constants(double ri, double rj, double mi, double mj) const = 0;
  // A smooth (frictionless) plane against a particle of radius ri, mass mi.
  virtual ElasticPairConstants wall_constants(double ri, double mi) const = 0;
  virtual void compute(const ElasticPairConstants& pc, const ContactKinematics& k, double* history,
                       ContactForce& out) const = 0;
  // The largest stable time step this law allows for the given pair (e.g. from its
  // stiffness at a representative overlap).
  virtual double critical_time_step(const ElasticPairConstants& pc, double typical_velocity) const = 0;
};

}  // namespace pendular::contact
