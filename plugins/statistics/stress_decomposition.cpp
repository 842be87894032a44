#include "stress_decomposition.hpp"

#include <cmath>

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, StressDecomposition, "stress-decomposition")

std::vector<StatisticsColumn> StressDecomposition::columns() const {
  // p, q and the parts already have base columns in timeseries.csv: JSON only here.
  std::vector<StatisticsColumn> c = {{"p", "Pa", false},          {"q", "Pa", false},
                                     {"p_contact", "Pa", false},  {"q_contact", "Pa", false},
                                     {"p_capillary", "Pa", false}, {"q_capillary", "Pa", false},
                                     {"p_internal", "Pa"},        {"q_internal", "Pa"},
                                     {"p_contact_walls", "Pa"},   {"q_contact_walls", "Pa"},
                                     {"p_internal_minus_boundary", "Pa"}, {"q_internal_minus_boundary", "Pa"}};
  // Principal values of Eq. (4)'s total stress (its symmetric part): in timeseries.csv
  // with the angle of the major direction from the loading axis; those of the contact
  // and capillary parts, and the wall share of the capillary part, in the JSON only.
  for (const auto& p : principal_columns("sigma", "Pa", true)) c.push_back(p);
  c.push_back({"sigma_1_angle_z", "deg"});
  for (const auto& p : principal_columns("sigma_contact", "Pa", false)) c.push_back(p);
  for (const auto& p : principal_columns("sigma_capillary", "Pa", false)) c.push_back(p);
  c.push_back({"p_capillary_walls", "Pa", false});
  c.push_back({"q_capillary_walls", "Pa", false});
  return c;
}

StatisticsResult StressDecomposition::compute(const InteractionState& state) const {
  const StressParts s = stress_parts(state);
  const Tensor3 contact = s.contact(), total = s.total();
  const double nan = std::nan("");
  const bool b = state.boundary_stress.has_value();
  const double pb = b ? mean_of(*state.boundary_stress) : nan, qb = b ? deviator_of(*state.boundary_stress) : nan;
  StatisticsResult r;
  // `p` and `q` follow timeseries.csv: the boundary values where the walls are known,
  // the internal ones otherwise (a pair dump from another code).
  r.scalars = {b ? pb : mean_of(total),
               b ? qb : deviator_of(total),
               mean_of(contact),
               deviator_of(contact),
               mean_of(s.capillary),
               deviator_of(s.capillary),
               mean_of(total),
               deviator_of(total),
               mean_of(s.contact_walls),
               deviator_of(s.contact_walls),
               mean_of(total) - pb,
               deviator_of(total) - qb};
  r.tensors = {named_tensor("stress_contact", contact), named_tensor("stress_capillary", s.capillary),
               named_tensor("stress_internal", total), named_tensor("stress_contact_walls", s.contact_walls)};
  if (b) r.tensors.push_back(named_tensor("stress_boundary", *state.boundary_stress));
  const PrincipalAxes axes = principal_axes(total);
  append_principal(r, "sigma", axes);
  r.scalars.push_back(major_angle_from_z_deg(axes));
  append_principal(r, "sigma_contact", principal_axes(contact));
  append_principal(r, "sigma_capillary", principal_axes(s.capillary));
  r.scalars.push_back(mean_of(s.capillary_walls));
  r.scalars.push_back(deviator_of(s.capillary_walls));
  r.tensors.push_back(named_tensor("stress_capillary_walls", s.capillary_walls));
  return r;
}

}  // namespace pendular::statistics
