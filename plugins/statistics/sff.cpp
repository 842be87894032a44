#include "sff.hpp"

#include <cmath>

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, Sff, "sff")

std::vector<ParameterSpec> Sff::parameters() {
  return {ParameterSpec::boolean("capillary_force_anisotropy").defaults_to(false).described(
      "keep the capillary force tensor G^wf in the capillary part (the paper assumes it zero, Eq. 10)")};
}

std::vector<StatisticsColumn> Sff::columns() const {
  return {{"sff_p", "Pa"},           {"sff_q", "Pa"},
          {"sff_p_cont", "Pa"},      {"sff_q_cont", "Pa"},
          {"sff_p_cap", "Pa", true, true},       {"sff_q_cap", "Pa", true, true},
          {"sff_p_error", ""},       {"sff_q_error", ""},
          {"sff_p_error_pairs", ""}, {"sff_q_error_pairs", ""},
          {"sff_p_error_boundary", ""}, {"sff_q_error_boundary", ""},
          {"sff_p_cont_error", ""},  {"sff_q_cont_error", ""},
          {"sff_p_cap_error", "", true, true},   {"sff_q_cap_error", "", true, true},
          {"sff_p_third_rank", "Pa"}, {"sff_q_third_rank", "Pa"},
          {"sff3_p_error_pairs", ""}, {"sff3_q_error_pairs", ""}};
}

namespace {
// (predicted - measured) / |measured|; NaN where the measured value is zero.
double relative_error(double predicted, double measured) {
  return measured != 0.0 && std::isfinite(measured) ? (predicted - measured) / std::fabs(measured) : std::nan("");
}
}  // namespace

StatisticsResult Sff::compute(const InteractionState& state) const {
  // Eq. (11) takes f_cont0, G^sf, ... from the capped fits where the density is not
  // positive: said on the log, as force-fabric does (once between them).
  warn_if_density_capped(state, density_warned_);
  const SffInputs in = sff_inputs(state);
  const SffPrediction sff = sff_prediction(in, capillary_force_anisotropy_);
  // Beyond Eq. (11): the 3rd-rank force term it drops, and the prediction with it.
  const Tensor3 third = third_rank_stress(in.D_s, in.G3_sf, in.contact_samples, in.v_cont0, in.f_cont0, in.volume);
  const Tensor3 with_third = sum(sff.total(), third);
  const StressParts m = stress_parts(state);
  const Tensor3 total = sff.total(), measured = m.total(), pairs = m.pairs();
  const double nan = std::nan("");
  const bool b = state.boundary_stress.has_value();
  const double sp = mean_of(total), sq = deviator_of(total);
  StatisticsResult r;
  r.scalars = {sp,
               sq,
               sff.p_cont,
               sff.q_cont,
               sff.p_cap,
               sff.q_cap,
               relative_error(sp, mean_of(measured)),
               relative_error(sq, deviator_of(measured)),
               relative_error(sp, mean_of(pairs)),
               relative_error(sq, deviator_of(pairs)),
               b ? relative_error(sp, mean_of(*state.boundary_stress)) : nan,
               b ? relative_error(sq, deviator_of(*state.boundary_stress)) : nan,
               relative_error(sff.p_cont, mean_of(m.contact_pairs)),
               relative_error(sff.q_cont, deviator_of(m.contact_pairs)),
               relative_error(sff.p_cap, mean_of(m.capillary_pairs)),
               relative_error(sff.q_cap, deviator_of(m.capillary_pairs)),
               mean_of(third),
               deviator_of(third),
               relative_error(mean_of(with_third), mean_of(pairs)),
               relative_error(deviator_of(with_third), deviator_of(pairs))};
  r.tensors = {named_tensor("sff_stress", total), named_tensor("sff_stress_contact", sff.contact),
               named_tensor("sff_stress_capillary", sff.capillary), named_tensor("sff_stress_third_rank", third)};
  return r;
}

}  // namespace pendular::statistics
