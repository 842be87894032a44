#pragma once
// `independence`: the coefficients zeta_cont and zeta_cap of the paper, the ratio of
// the directional integrals of <v.f>|n and <v>|n . <f>|n, the directional averages
// taken over an equal-area partition of the sphere (bands equal in cos(polar angle)
// x equal azimuth sectors). Coarse cells bias the ratio upward (the mean of vectors
// inside a cell is shorter than their mean length): `pendular verify` measures it.
#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class Independence : public StatisticsModule {
 public:
  explicit Independence(const ParameterSet& p);
  static std::string summary() {
    return "statistical independence of forces and vectors: zeta_cont, zeta_cap over an equal-area partition";
  }
  static std::vector<ParameterSpec> parameters();
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;

 private:
  int bands_, sectors_;
};

}  // namespace pendular::statistics
