#include "pendular/material.hpp"

#include <cmath>
#include <numbers>

namespace pendular {

std::vector<ParameterSpec> material_parameters() {
  return {
      // Physical ranges (from light foams to osmium, from soft gels to diamond): a value
      // outside them is a typo or an overflow, and would give a time step that is not
      // a usable number (E = 1e-300 Pa gives 4.9e146 s).
      ParameterSpec::real("density", "kg/m^3").defaults_to(2500.0).at_least(1).at_most(1e5).described(
          "particle density (Table 1)"),
      ParameterSpec::real("youngs_modulus", "Pa").defaults_to(70e9).at_least(1e3).at_most(1e13).described(
          "Young's modulus (Table 1)"),
      ParameterSpec::real("poisson_ratio", "1").defaults_to(0.25).above(-1).below(0.5).described("Poisson's ratio (Table 1)"),
      ParameterSpec::real("restitution", "1").defaults_to(0.2).above(0).at_most(1).described(
          "coefficient of restitution of a normal impact (Table 1)"),
      ParameterSpec::real("friction", "1").defaults_to(0.5).at_least(0).at_most(10).described(
          "particle-particle Coulomb friction coefficient (Table 1: 0.5 for shearing)"),
  };
}

Material material_from(const ParameterSet& p) {
  Material m;
  m.density = p.real("density");
  m.youngs_modulus = p.real("youngs_modulus");
  m.poisson_ratio = p.real("poisson_ratio");
  m.restitution = p.real("restitution");
  m.friction = p.real("friction");
  return m;
}

double rayleigh_time_step(const Material& m, double min_radius) {
  return std::numbers::pi * min_radius * std::sqrt(m.density / m.shear_modulus()) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace pendular
