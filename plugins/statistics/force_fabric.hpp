#pragma once
// `force-fabric`: the directional distribution of contact forces (K^sf, G^sf and the
// 3rd-rank G^sf, Eqs. 21-25, f_cont0), and the same construction for capillary
// forces (G^wf, f_cap0) and for the contact and capillary vectors (G^sv, G^wv,
// v_cont0, v_cap0), each weighted by its own fitted density (D^s or D^w); the
// principal values and directions of the symmetric part of G^sf (G_sf_sym); and how
// far the fits stand from the paper's weights (E_s_min, E_w_min, K_sf_capped_samples,
// K_wf_capped_samples: see kMinimumDensity in directional_statistics.hpp).
#include <atomic>

#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class ForceFabric : public StatisticsModule {
 public:
  explicit ForceFabric(const ParameterSet&) {}
  static std::string summary() {
    return "force and vector direction tensors G^sf (2nd, 3rd rank), G^wf, G^sv, G^wv and f_cont0, f_cap0, "
           "v_cont0, v_cap0, Eqs. (21)-(25)";
  }
  static std::vector<ParameterSpec> parameters() { return {}; }
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;

 private:
  mutable std::atomic<bool> density_warned_{false};  // warn_if_density_capped: once per run
};

}  // namespace pendular::statistics
