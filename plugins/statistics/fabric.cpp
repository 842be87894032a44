#include "fabric.hpp"

#include <limits>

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
  const Tensor3 Ns = moment_tensor(s.contact), Nw = moment_tensor(s.capillary);
  const Tensor3 Ds = direction_tensor(Ns), Dw = direction_tensor(Nw);
  StatisticsResult r;
  // No contacts, or no bridges: no fabric, an anisotropy undefined (NaN: an empty cell,
  // null in JSON), never 0.
  const double none = std::numeric_limits<double>::quiet_NaN();
  r.scalars = {s.contact.empty() ? none : anisotropy_of(Ds), s.capillary.empty() ? none : anisotropy_of(Dw)};
  r.tensors = {named_tensor("N_s", Ns), named_tensor("N_w", Nw), named_tensor("D_s", Ds), named_tensor("D_w", Dw)};
  append_principal(r, "D_s", principal_axes(Ds));
  append_principal(r, "D_w", principal_axes(Dw));
  return r;
}

}  // namespace pendular::statistics
