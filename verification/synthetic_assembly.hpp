#pragma once
// Synthetic assemblies for the statistics checks: particle pairs whose directions
// follow a known density E(n) = (1 + D:nn) / 4 pi and whose forces follow a known
// directional function F(n) = f0 (n + G n + G3 nnn) plus zero-mean noise, and the
// statistics modules' report of a state (through the registry, as a scene uses them).
#include <array>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "pendular/interaction_state.hpp"

namespace pendular::verification {

using T4 = std::array<double, 81>;
inline int idx4(int j, int a, int b, int c) { return ((j * 3 + a) * 3 + b) * 3 + c; }

// Everything the modules report for a state, by name.
struct Report {
  std::map<std::string, double> scalar;
  std::map<std::string, std::vector<double>> tensor;
  Tensor3 t3(const std::string& name) const;
};
Report analyse(const InteractionState& s, int bands = 20, int sectors = 40);

struct DirectionalModel {
  Tensor3 D{};        // density E(n) = (1 + D:nn)/4 pi, D traceless
  double f0 = 1.0;    // F(n) = f0 (n + G n + G3 nnn)
  Tensor3 G{};        // G[j][i]: force component j, direction i
  T4 G3{};
  double noise = 0.3;        // isotropic Gaussian force noise, in units of |f0|
  double shared_noise = 0.0; // force noise f0 s xi n along n, xi shared with the radius
  double radius = 1e-5, gap = -1e-7;  // equal spheres; |v| = radius + gap/2
  double radius_spread = 0.0;         // radii uniform in radius (1 +- spread) ...
  double correlation = 0.0;           // ... times (1 + correlation xi)
};

// `contact_pairs` pairs in contact following `contact` and, if given, `bridge_pairs`
// bridged pairs (not touching) following `capillary`. No walls; V = 1e-9 m^3.
InteractionState synthetic(const DirectionalModel& contact, long contact_pairs, const DirectionalModel* capillary,
                           long bridge_pairs, unsigned seed);

Tensor3 axial_D(double anisotropy);  // D11 - D33 = anisotropy along z, traceless
Tensor3 test_G();                    // deviatoric, with an antisymmetric part
T4 test_G3(double g, int j_axis);    // g e_j (x) H(e_z): symmetric, traceless in a, b, c

// Standard errors by batches: the records dealt into `batches` groups, the estimate
// on each; sigma(full) ~ std(batch estimates) / sqrt(batches).
std::vector<double> batch_standard_error(const InteractionState& s, int batches,
                                         const std::function<std::vector<double>(const InteractionState&)>& estimate);
// max_c |estimate_c - truth_c| / se_c
double max_normalised_error(const std::vector<double>& est, const std::vector<double>& truth, const std::vector<double>& se);
std::vector<double> flat(const Tensor3& t);
std::string fmt(double v);

}  // namespace pendular::verification
