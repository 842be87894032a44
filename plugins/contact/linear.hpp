#pragma once
// `linear`: the linear spring-dashpot (Hooke) contact, for comparison studies.
//   F_n = kn delta + gamma_n v_n                     (v_n = closing rate)
//   F_t = -kt xi - gamma_t v_t, |F_t| <= mu |F_n|    (tangential_history.hpp)
// gamma_n = -2 ln(e) sqrt(m* kn) / sqrt(ln^2 e + pi^2): the linear oscillator's closed
// form, so a normal impact rebounds with exactly e (the overlap returns to 0 after
// pi / omega_d; F_n is not clipped at zero, as in the hertz-mindlin law).
// gamma_t = gamma_n sqrt(kt / kn): the same damping ratio in the tangential direction.
// kn: a given stiffness, or (kn = 0, the default) the Hertz-equivalent stiffness of each
// pair, the secant stiffness of the Hertz law at the reference overlap delta_ref =
// reference_overlap x R*:  kn = (4/3) E* sqrt(R* delta_ref) (same E*, R* as hertz-mindlin),
// so that both laws give the same force at delta_ref. kt = kt_ratio x kn (2/7 default).
#include <cmath>
#include <vector>

#include "elastic_contact_law.hpp"
#include "pendular/parameters.hpp"
#include "tangential_history.hpp"

namespace pendular::contact {

class LinearSpringDashpot final
    : public ContactLawOf<LinearSpringDashpot, ElasticPairConstants, kTangentialHistory, ElasticContactLaw> {
 public:
  explicit LinearSpringDashpot(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void prepare(const Material& material) override;
  // pc.damping = gamma_n of the pair (kg/s).
  ElasticPairConstants pair_constants(double ri, double rj, double mi, double mj) const override {
    return make_pair(ri, rj, mi, mj);
  }
  // A wall carries the particles' material (E*, G* as for two spheres), R* = ri,
  // m* = mi, no friction.
  ElasticPairConstants wall_constants(double ri, double mi) const override { return make_wall(ri, mi, 0.0); }
  void compute(const ElasticPairConstants& pc, const ContactKinematics& k, double* history,
               ContactForce& out) const override {
    force(pc, k, history, out);
  }
  // sqrt(kn / m*) of two like particles (kn given, or Hertz-equivalent at the
  // reference overlap): the scene's check of its time step against this spring.
  double contact_frequency(double r, double m) const override {
    const ElasticPairConstants pc = make_pair(r, r, m, m);
    return std::sqrt(normal_stiffness(pc) / pc.m_eff);
  }
  // The damped contact duration pi / omega_d over 20 (independent of the velocity).
  double critical_time_step(const ElasticPairConstants& pc, double typical_velocity) const override;

  // ContactLawOf's hooks (the engine's path); a wall's friction is the engine's.
  ElasticPairConstants make_pair(double ri, double rj, double mi, double mj) const;
  ElasticPairConstants make_wall(double ri, double mi, double friction) const { return constants(ri, mi, friction); }
  void force(const ElasticPairConstants& pc, const ContactKinematics& k, double* history, ContactForce& out) const {
    const double kn = normal_stiffness(pc);
    const double vn = k.v_rel[0] * k.n[0] + k.v_rel[1] * k.n[1] + k.v_rel[2] * k.n[2];
    const double fn = kn * k.overlap + pc.damping * vn;
    double ft[3];
    tangential_with_history(k, vn, kt_ratio_ * kn, pc.damping * sqrt_kt_ratio_, pc.friction, fn, history, ft);
    out.fn = fn;
    for (int a = 0; a < 3; ++a) out.f[a] = -fn * k.n[a] + ft[a];
  }

  // The normal stiffness of a pair with these constants.
  double normal_stiffness(const ElasticPairConstants& pc) const {
    return kn_given_ > 0.0 ? kn_given_ : secant_factor_ * pc.e_eff * pc.r_eff;
  }

 private:
  ElasticPairConstants constants(double r_eff, double m_eff, double friction) const;

  double kn_given_ = 0.0;      // N/m; 0: Hertz-equivalent per pair
  double kt_ratio_ = 2.0 / 7.0;
  double secant_factor_ = 0.0;  // (4/3) sqrt(reference_overlap)
  double sqrt_kt_ratio_ = 0.0;
  Material material_;
  double e_star_ = 0.0, g_star_ = 0.0;
  double damping_factor_ = 0.0;  // -2 ln e / sqrt(ln^2 e + pi^2)
  bool prepared_ = false;
};

}  // namespace pendular::contact
