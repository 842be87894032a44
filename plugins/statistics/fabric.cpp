#include "fabric.hpp"

#include <utility>
#include <vector>

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, Fabric, "fabric")

std::vector<StatisticsColumn> Fabric::columns() const {
  std::vector<StatisticsColumn> c = {{"D_s_aniso", ""}, {"D_w_aniso", "", true, true}};
  // Principal values of D^s and D^w (symmetric by Eq. 18, 20): JSON only.
  for (const auto& p : principal_columns("D_s", "", false)) c.push_back(p);
  for (auto p : principal_columns("D_w", "", false)) {
    p.capillary = true;
    c.push_back(p);
  }
  return c;
}

StatisticsResult Fabric::compute(const InteractionState& state) const {
  const SampleSets& s = directional_samples(state);
  // No contacts, or no bridges: no fabric. Its tensors, their principal values and
  // directions and the anisotropy are undefined (NaN: an empty cell, null in JSON),
  // never the zero tensor that direction_tensor keeps internally for no samples.
  auto fabric = [](const std::vector<DirectionalSample>& samples) {
    const Tensor3 N = moment_tensor(samples);
    return samples.empty() ? std::pair{undefined_tensor(), undefined_tensor()} : std::pair{N, direction_tensor(N)};
  };
  const auto [Ns, Ds] = fabric(s.contact);
  const auto [Nw, Dw] = fabric(s.capillary);
  StatisticsResult r;
  r.scalars = {anisotropy_of(Ds), anisotropy_of(Dw)};
  r.tensors = {named_tensor("N_s", Ns), named_tensor("N_w", Nw), named_tensor("D_s", Ds), named_tensor("D_w", Dw)};
  append_principal(r, "D_s", principal_axes_where_defined(Ds));
  append_principal(r, "D_w", principal_axes_where_defined(Dw));
  return r;
}

}  // namespace pendular::statistics
