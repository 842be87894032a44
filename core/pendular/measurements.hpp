#pragma once
// Macroscopic measures of a simulation state: boundary stress from the walls, void
// ratio, coordination, unbalanced force ratio, and the internal stress split into its
// contact and capillary parts (paper Eq. 4) from the interaction records.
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

// Eq. (4): sigma_ij = (1/V) sum v_i f_j over each interaction and each of its
// particles, v from the point of action to the centre, f the force on that particle;
// particle-wall contacts contribute their particle's term. Not symmetrised.
struct InternalStress {
  Tensor3 contact{};
  Tensor3 capillary{};
};
InternalStress internal_stress(const Particles& p, const std::vector<Interaction>& interactions, double volume);

}  // namespace pendular
