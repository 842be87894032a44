#pragma once
// `sff`: the stress-force-fabric prediction of the stress, Eq. (11) (in the index
// order derived from Eqs. 5-10 and 23, see directional_statistics.hpp), its parts
// p_cont, p_cap, q_cont, q_cap (Eqs. 12-15), and their relative errors against the
// measured internal stress (Eq. 4: in total, and over particle pairs only, which is
// what the SFF statistics see) and against the boundary stress. Beyond the paper: the
// 3rd-rank force term that Eq. (11) drops (sff_p_third_rank, sff_q_third_rank), and
// the errors of the prediction that keeps it (sff3_*).
#include <atomic>

#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class Sff : public StatisticsModule {
 public:
  explicit Sff(const ParameterSet& p) : capillary_force_anisotropy_(p.boolean("capillary_force_anisotropy")) {}
  static std::string summary() { return "stress-force-fabric prediction of the stress, Eqs. (11)-(15), and its errors"; }
  static std::vector<ParameterSpec> parameters();
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;

 private:
  bool capillary_force_anisotropy_;
  mutable std::atomic<bool> density_warned_{false};  // warn_if_density_capped: once per run
};

}  // namespace pendular::statistics
