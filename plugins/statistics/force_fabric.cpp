#include "force_fabric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, ForceFabric, "force-fabric")

namespace {
double antisymmetric_norm(const Tensor3& G) {
  double s = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s += 0.25 * (G[a][b] - G[b][a]) * (G[a][b] - G[b][a]);
  return std::sqrt(s);
}
}  // namespace

std::vector<StatisticsColumn> ForceFabric::columns() const {
  std::vector<StatisticsColumn> c = {
      {"f_cont0", "N"},    {"f_cap0", "N", true, true},    {"v_cont0", "m"},    {"v_cap0", "m", true, true},
      {"G_sf_aniso", ""},  {"G_wf_aniso", "", true, true}, {"G_sv_aniso", ""},  {"G_wv_aniso", "", true, true},
      {"DG_s_aniso", ""},  {"DG_w_aniso", "", true, true}, {"G_sf3_norm", ""},  {"G_sf_antisymmetric_norm", ""}};
  // Principal values of the symmetric part of G^sf (G^sf itself is not symmetric:
  // G_sf_antisymmetric_norm says by how much): JSON only.
  for (const auto& p : principal_columns("G_sf_sym", "", false)) c.push_back(p);
  // The fits' distance from the paper's weights (kMinimumDensity): JSON only.
  c.push_back({"E_s_min", "", false});
  c.push_back({"E_w_min", "", false, true});
  c.push_back({"K_sf_capped_samples", "", false});
  c.push_back({"K_wf_capped_samples", "", false, true});
  return c;
}

StatisticsResult ForceFabric::compute(const InteractionState& state) const {
  warn_if_density_capped(state, density_warned_);
  const DirectionalSummary& d = directional_summary(state);
  const Tensor3 &Ds = d.D_s, &Dw = d.D_w;
  const DirectionalFit &sf = d.sf, &sv = d.sv, &wf = d.wf, &wv = d.wv;
  // A mean or a fit over no samples (no contacts, or no bridges: a dry state, the
  // radius expansion) is undefined: NaN, an empty cell and null in JSON, never 0;
  // its tensors likewise (NaN components, one null in JSON), never a zero tensor.
  const double none = std::numeric_limits<double>::quiet_NaN();
  const bool contacts = d.contact_samples > 0, bridges = d.capillary_samples > 0;
  auto defined = [](bool samples, const Tensor3& t) { return samples ? t : undefined_tensor(); };
  // The joint tensors D_im G_jm of Eq. (11).
  const Tensor3 DGs = defined(contacts, times_transposed(Ds, sf.G)), DGw = defined(bridges, times_transposed(Dw, wf.G));
  const Tensor3 Gsf_sym = defined(contacts, symmetric_part(sf.G));
  StatisticsResult r;
  r.scalars = {contacts ? sf.mean : none,
               bridges ? wf.mean : none,
               contacts ? sv.mean : none,
               bridges ? wv.mean : none,
               contacts ? anisotropy_of(sf.G) : none,
               bridges ? anisotropy_of(wf.G) : none,
               contacts ? anisotropy_of(sv.G) : none,
               bridges ? anisotropy_of(wv.G) : none,
               contacts ? anisotropy_of(DGs) : none,
               bridges ? anisotropy_of(DGw) : none,
               contacts ? frobenius(sf.G3) : none,
               contacts ? antisymmetric_norm(sf.G) : none};
  r.tensors = {named_tensor("K_sf", defined(contacts, sf.K)), named_tensor("G_sf", defined(contacts, sf.G)),
               named_tensor("G_wf", defined(bridges, wf.G)),    named_tensor("G_sv", defined(contacts, sv.G)),
               named_tensor("G_wv", defined(bridges, wv.G)),    named_tensor("DG_s", DGs),
               named_tensor("DG_w", DGw)};
  r.tensors.push_back({"G_sf3", {3, 3, 3, 3}, std::vector<double>(sf.G3.begin(), sf.G3.end())});
  if (!contacts) std::fill(r.tensors.back().values.begin(), r.tensors.back().values.end(), none);
  r.tensors.push_back(named_tensor("G_sf_sym", Gsf_sym));
  append_principal(r, "G_sf_sym", principal_axes_where_defined(Gsf_sym));
  r.scalars.insert(r.scalars.end(), {d.E_s_min, d.E_w_min, static_cast<double>(sf.capped), static_cast<double>(wf.capped)});
  return r;
}

}  // namespace pendular::statistics
