#pragma once
// Macroscopic measures of a simulation state: boundary stress from the walls, void
// ratio, coordination, unbalanced force ratio. The internal stress (Eq. 4) is in
// internal_stress.hpp.
#include <array>
#include <vector>

#include "pendular/interaction.hpp"
#include "pendular/simulation.hpp"
#include "pendular/tensor.hpp"

namespace pendular {

struct StateMeasures {
  double volume = 0.0;        // enclosed by the walls [m^3]
  double solid_volume = 0.0;  // [m^3]
  double void_ratio = 0.0;    // (V - V_s) / V_s
  double sigma[3] = {0, 0, 0};  // boundary normal stresses on x, y, z [Pa], compression > 0
  double sigma_a = 0.0, sigma_r = 0.0;  // axial (z) and mean lateral
  double p = 0.0, q = 0.0;    // (sigma_a + 2 sigma_r)/3, sigma_a - sigma_r
  double kinetic_energy = 0.0;
  double unbalanced_force_ratio = 0.0;  // mean |net force| / mean |contact force|
  double omega_s = 0.0;       // 2 x particle-particle contacts / N
  double omega_w = 0.0;       // 2 x bridges / N
  long contacts = 0, bridges = 0;
};

StateMeasures measure_state(const Simulation& sim);

// Eq. (4), the internal stress: pendular/internal_stress.hpp.

}  // namespace pendular
