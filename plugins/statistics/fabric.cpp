#include "fabric.hpp"

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, Fabric, "fabric")

std::vector<StatisticsColumn> Fabric::columns() const { return {{"D_s_aniso", ""}, {"D_w_aniso", "", true, true}}; }

StatisticsResult Fabric::compute(const InteractionState& state) const {
  const SampleSets s = directional_samples(state);
  const Tensor3 Ns = moment_tensor(s.contact), Nw = moment_tensor(s.capillary);
  const Tensor3 Ds = direction_tensor(Ns), Dw = direction_tensor(Nw);
  StatisticsResult r;
  r.scalars = {anisotropy_of(Ds), anisotropy_of(Dw)};
  r.tensors = {named_tensor("N_s", Ns), named_tensor("N_w", Nw), named_tensor("D_s", Ds), named_tensor("D_w", Dw)};
  return r;
}

}  // namespace pendular::statistics
