#include "linear.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pendular/error.hpp"
#include "pendular/registry.hpp"

namespace pendular::contact {

PENDULAR_REGISTER_PLUGIN(ContactLaw, LinearSpringDashpot, "linear")

std::string LinearSpringDashpot::summary() {
  return "linear spring-dashpot (Hooke) with exact restitution, tangential spring with history, Coulomb friction";
}

std::vector<ParameterSpec> LinearSpringDashpot::parameters() {
  return {
      ParameterSpec::real("kn", "N/m")
          .defaults_to(0.0)
          .at_least(0)
          .described("normal stiffness; 0: per pair the Hertz secant stiffness (4/3) E* sqrt(R* delta_ref) at "
                     "delta_ref = reference_overlap x R*"),
      ParameterSpec::real("kt_ratio", "1")
          .defaults_to(2.0 / 7.0)
          .at_least(0)
          .described("tangential stiffness kt = kt_ratio x kn (2/7: equal normal and tangential oscillation periods)"),
      ParameterSpec::real("reference_overlap", "1")
          .defaults_to(1e-3)
          .above(0)
          .below(1)
          .described("overlap / R* at which the derived kn equals the Hertz secant stiffness (used when kn = 0)"),
  };
}

LinearSpringDashpot::LinearSpringDashpot(const ParameterSet& p)
    : kn_given_(p.real("kn")),
      kt_ratio_(p.real("kt_ratio")),
      secant_factor_(4.0 / 3.0 * std::sqrt(p.real("reference_overlap"))),
      sqrt_kt_ratio_(std::sqrt(kt_ratio_)) {}

void LinearSpringDashpot::prepare(const Material& m) {
  if (!(m.restitution > 0.0 && m.restitution <= 1.0))
    throw InputError("linear: material.restitution must be in (0, 1], got " + std::to_string(m.restitution));
  material_ = m;
  const double nu = m.poisson_ratio;
  e_star_ = m.youngs_modulus / (2.0 * (1.0 - nu * nu));
  g_star_ = m.shear_modulus() / (2.0 * (2.0 - nu));
  const double le = std::log(m.restitution);
  damping_factor_ = -2.0 * le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
  prepared_ = true;
}

ElasticPairConstants LinearSpringDashpot::constants(double r_eff, double m_eff, double friction) const {
  if (!prepared_) throw std::logic_error("LinearSpringDashpot: pair constants asked for before prepare()");
  ElasticPairConstants pc;
  pc.r_eff = r_eff;
  pc.m_eff = m_eff;
  pc.e_eff = e_star_;
  pc.g_eff = g_star_;
  pc.friction = friction;
  pc.damping = damping_factor_ * std::sqrt(m_eff * normal_stiffness(pc));
  return pc;
}

ElasticPairConstants LinearSpringDashpot::make_pair(double ri, double rj, double mi, double mj) const {
  return constants(ri * rj / (ri + rj), mi * mj / (mi + mj), material_.friction);
}

double LinearSpringDashpot::critical_time_step(const ElasticPairConstants& pc, double) const {
  const double w0sq = normal_stiffness(pc) / pc.m_eff;
  const double zeta_w = pc.damping / (2.0 * pc.m_eff);
  return std::numbers::pi / std::sqrt(w0sq - zeta_w * zeta_w) / 20.0;
}

}  // namespace pendular::contact
