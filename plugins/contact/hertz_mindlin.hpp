#pragma once
// `hertz-mindlin`: Hertz normal force, Mindlin tangential stiffness with a tangential
// displacement history and Coulomb friction, viscous damping of LIGGGHTS' pair gran
// hertz/history form. Per contact:
//   F_n = (4/3) E* sqrt(R*) delta^(3/2) + gamma_n v_n        (v_n = closing rate)
//   gamma_n = A sqrt(S_n m*),  gamma_t = A sqrt(S_t m*),
//   S_n = 2 E* sqrt(R* delta), S_t = kt = 8 G* sqrt(R* delta),
//   F_t = -kt xi - gamma_t v_t, |F_t| <= mu |F_n|            (tangential_history.hpp)
// with E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)) for two spheres of one material.
// The damping prefactor A (dimensionless) is
//   liggghts:           A = -2 sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2), as
//                       LIGGGHTS writes it (kept verbatim for side-by-side runs);
//   exact-restitution:  A calibrated once in prepare() so that a normal impact
//                       rebounds with exactly e, at any speed (see the .cpp).
// Measured: the two agree to 1e-10 (e = 0.1 ... 0.9). Although LIGGGHTS took the
// formula over from the linear spring-dashpot, it is exact for damping proportional
// to delta^(1/4) v (Antypov and Elliott, EPL 94 (2011) 50004, derived it
// analytically); the calibration confirms that independently.
// F_n is not clipped at zero (LIGGGHTS' default, limitForce off): late in a damped
// rebound it turns tensile, and the impact ends when the overlap, not the force,
// returns to 0. (Clipping it would raise the restitution at e = 0.2 to 0.325.)
#include <vector>

#include <cmath>

#include "elastic_contact_law.hpp"
#include "pendular/parameters.hpp"
#include "tangential_history.hpp"

namespace pendular::contact {

// The engine's block of constants per pair: what varies from pair to pair. The moduli
// and the tangential damping ratio are the material's (one material for every
// particle and the walls) and live in the law. Three doubles, not the seven of
// ElasticPairConstants: the force loop reads the block of every contact at every step,
// and loading the 56-byte block was measured at ~40 % of the law's time on the dense
// packing (cache misses, not arithmetic).
struct HertzPairBlock {
  double r_eff = 0.0;    // R*
  double damping = 0.0;  // A sqrt(2 E* m*)
  double friction = 0.0;
};

class HertzMindlin final : public ContactLawOf<HertzMindlin, HertzPairBlock, kTangentialHistory, ElasticContactLaw> {
 public:
  explicit HertzMindlin(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void prepare(const Material& material) override;
  // pc.damping = A sqrt(2 E* m*), so that gamma_n = pc.damping (R* delta)^(1/4).
  ElasticPairConstants pair_constants(double ri, double rj, double mi, double mj) const override {
    return constants(ri * rj / (ri + rj), mi * mj / (mi + mj), material_.friction);
  }
  // A wall carries the particles' material (as LIGGGHTS' walls do, for comparisons):
  // the same-material E* = E/(2(1-nu^2)) and G* = G/(2(2-nu)), with R* = ri, m* = mi,
  // and no friction (smooth walls).
  ElasticPairConstants wall_constants(double ri, double mi) const override { return constants(ri, mi, 0.0); }
  void compute(const ElasticPairConstants& pc, const ContactKinematics& k, double* history,
               ContactForce& out) const override {
    force_with(pc.r_eff, pc.e_eff, pc.g_eff, pc.damping, pc.damping_ratio_t, pc.friction, k, history, out);
  }
  // The undamped Hertz contact duration t_c = 2.9432 delta_max / v, with
  // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), divided by 20 (about 20 steps
  // per impact at `typical_velocity`; damping lengthens the contact, so this is on
  // the safe side). typical_velocity must be > 0. This is a stability bound, not an
  // accuracy target: with velocity Verlet, ~25 steps per impact miss the restitution
  // by ~5 % (e = 0.2); 1 % needs ~150 steps (verification, integrator group).
  double critical_time_step(const ElasticPairConstants& pc, double typical_velocity) const override;

  // ContactLawOf's hooks (the engine's path). A wall's friction is the engine's
  // wall_friction (0: smooth).
  HertzPairBlock make_pair(double ri, double rj, double mi, double mj) const { return block(pair_constants(ri, rj, mi, mj)); }
  HertzPairBlock make_wall(double ri, double mi, double friction) const { return block(constants(ri, mi, friction)); }
  // Inline: the batch loop calls it per contact. The material's values are the ones
  // constants() writes into ElasticPairConstants, so both paths give the same bits.
  void force(const HertzPairBlock& c, const ContactKinematics& k, double* history, ContactForce& out) const {
    force_with(c.r_eff, e_star_, g_star_, c.damping, ratio_t_, c.friction, k, history, out);
  }
  static void force_with(double r_eff, double e_eff, double g_eff, double damping, double damping_ratio_t,
                         double friction, const ContactKinematics& k, double* history, ContactForce& out) {
    const double d = k.overlap;
    const double sq = std::sqrt(r_eff * d);  // sqrt(R* delta)
    const double q = std::sqrt(sq);          // (R* delta)^(1/4)
    const double kn = 4.0 / 3.0 * e_eff * sq;
    const double kt = 8.0 * g_eff * sq;
    const double gamma_n = damping * q;
    // sqrt(S_t / S_n) = 2 sqrt(G* / E*): the material's, so the ratio is taken once
    // rather than per step (a sqrt and a division per contact).
    const double gamma_t = gamma_n * damping_ratio_t;
    const double vn = k.v_rel[0] * k.n[0] + k.v_rel[1] * k.n[1] + k.v_rel[2] * k.n[2];
    const double fn = kn * d + gamma_n * vn;
    double ft[3];
    tangential_with_history(k, vn, kt, gamma_t, friction, fn, history, ft);
    out.fn = fn;
    for (int a = 0; a < 3; ++a) out.f[a] = -fn * k.n[a] + ft[a];
  }

  // force() for a batch, several contacts at a time in vector registers (Highway,
  // dispatched to the best instruction set present; hertz_mindlin_vector.cpp): the
  // same operations in the same order, without fused multiply-adds, so the same bits.
  // Returns false (the scalar loop runs) where b.simd is automatic and vector_pays() is not.
  bool vector_batch(const ContactBatch& b) const;
  // Whether the vector path is faster than the scalar loop on the instruction set the
  // dispatcher picks here: SSE4, AVX2 and AVX-512 (measured 1.3x, 2.2x and 3.2x per
  // contact); not SSSE3 or the one-lane fallback (0.7x).
  static bool vector_pays();

  // The dimensionless prefactor A in use (after prepare()).
  double damping_prefactor() const { return prefactor_; }

  // Restitution of the dimensionless damped Hertz impact u'' = -u^(3/2) - c u^(1/4) u',
  // u(0) = 0, u'(0) = 1 (CVODE, rtol 1e-12); c = A sqrt(3/2).
  static double dimensionless_restitution(double c);
  // The c for which that impact rebounds with restitution e (Brent, |e(c) - e| <= 1e-10).
  static double calibrate(double e);

 private:
  ElasticPairConstants constants(double r_eff, double m_eff, double friction) const;
  static HertzPairBlock block(const ElasticPairConstants& pc) { return {pc.r_eff, pc.damping, pc.friction}; }

  bool exact_ = true;
  Material material_;
  double e_star_ = 0.0, g_star_ = 0.0;
  double ratio_t_ = 0.0;  // 2 sqrt(G* / E*), as constants() writes damping_ratio_t
  double prefactor_ = 0.0;
  double calibrated_for_ = -1.0;  // the restitution prefactor_ was calibrated for
  bool prepared_ = false;
};

}  // namespace pendular::contact
