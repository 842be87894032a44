#pragma once
// Particle material (paper Table 1) and the quantities derived from it.
#include <vector>

#include "pendular/parameters.hpp"

namespace pendular {

struct Material {
  double density = 2500.0;           // kg/m^3
  double youngs_modulus = 70e9;      // Pa
  double poisson_ratio = 0.25;       // -
  double restitution = 0.2;          // coefficient of restitution, normal impact
  double friction = 0.5;             // Coulomb coefficient, particle-particle
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

// `material:` in a scene; defaults are the paper's Table 1.
std::vector<ParameterSpec> material_parameters();
Material material_from(const ParameterSet& p);

// Rayleigh time step of the smallest particle: pi r sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleigh_time_step(const Material& m, double min_radius);

}  // namespace pendular
