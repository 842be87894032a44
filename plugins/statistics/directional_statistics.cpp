#include "directional_statistics.hpp"

#include <algorithm>
#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace pendular::statistics {
namespace {

void add_sample(std::vector<DirectionalSample>& out, const Vec3& centre, const Vec3& point, const Vec3& force) {
  DirectionalSample s;
  Vec3 v{centre[0] - point[0], centre[1] - point[1], centre[2] - point[2]};
  s.length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(s.length > 0)) return;  // a centre on its own point of action has no direction
  for (int a = 0; a < 3; ++a) s.n[a] = v[a] / s.length;
  s.force = force;
  out.push_back(s);
}

}  // namespace

// The value under `key` in the state's shared results, made by `make` the first time.
template <class T, class Make>
const T& shared_result(const InteractionState& state, const std::string& key, Make make) {
  auto it = state.shared.find(key);
  if (it == state.shared.end()) it = state.shared.emplace(key, std::any(make())).first;
  return std::any_cast<const T&>(it->second);
}

const SampleSets& directional_samples(const InteractionState& state) {
  return shared_result<SampleSets>(state, "directional_samples", [&state] {
    SampleSets s;
    size_t contacts = 0, bridges = 0;
    for (const auto& r : state.records)
      if (!r.wall()) contacts += r.in_contact, bridges += r.bridge;
    s.contact.reserve(2 * contacts);
    s.capillary.reserve(2 * bridges);
    for (const auto& r : state.records) {
      if (r.wall()) continue;
      if (r.in_contact) {
        add_sample(s.contact, r.xi, r.point, r.fc);
        add_sample(s.contact, r.xj, r.point, negated(r.fc));
      }
      if (r.bridge) {
        add_sample(s.capillary, r.xi, r.point, r.fw);
        add_sample(s.capillary, r.xj, r.point, negated(r.fw));
      }
    }
    return s;
  });
}

Tensor3 moment_tensor(const std::vector<DirectionalSample>& samples) {
  Tensor3 N{};
  for (const auto& s : samples) N = sum(N, outer(s.n, s.n));
  return samples.empty() ? N : scaled(N, 1.0 / static_cast<double>(samples.size()));
}

Tensor3 direction_tensor(const Tensor3& moment) {
  Tensor3 D{};
  double tr = moment[0][0] + moment[1][1] + moment[2][2];
  if (tr == 0.0) return D;  // no samples: isotropic by convention
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) D[a][b] = 7.5 * (moment[a][b] - (a == b ? 1.0 / 3.0 : 0.0));
  return D;
}

double inverse_density(const Tensor3& D, const Vec3& n) {
  return 1.0 / std::max(1.0 + quadratic_form(D, n), kMinimumDensity);
}

double density_minimum(const Tensor3& D) { return 1.0 + principal_axes(D).values[2]; }

Tensor3 undefined_tensor() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{{nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}}};
}

PrincipalAxes principal_axes_where_defined(const Tensor3& t) {
  for (const auto& row : t)
    for (double v : row)
      if (!std::isfinite(v)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {{nan, nan, nan}, undefined_tensor()};
      }
  return principal_axes(t);
}

DirectionalFit directional_fit(const std::vector<DirectionalSample>& samples, const Tensor3& D, Quantity q) {
  DirectionalFit fit;
  fit.samples = static_cast<long>(samples.size());
  if (samples.empty()) return fit;
  for (const auto& s : samples) {
    if (1.0 + quadratic_form(D, s.n) < kMinimumDensity) ++fit.capped;
    const double w = inverse_density(D, s.n);
    Vec3 f = s.force;
    if (q == Quantity::vector) f = {s.length * s.n[0], s.length * s.n[1], s.length * s.n[2]};
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 3; ++a) {
        const double fja = w * f[j] * s.n[a];
        fit.K[j][a] += fja;
        for (int b = 0; b < 3; ++b) {
          const double fjab = fja * s.n[b];
          for (int c = 0; c < 3; ++c) fit.K3[index4(j, a, b, c)] += fjab * s.n[c];
        }
      }
  }
  const double inv = 1.0 / static_cast<double>(samples.size());
  fit.K = scaled(fit.K, inv);
  for (double& v : fit.K3) v *= inv;
  fit.mean = fit.K[0][0] + fit.K[1][1] + fit.K[2][2];  // Eq. (22)
  if (fit.mean == 0.0) return fit;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) fit.G[j][i] = 3.0 * fit.K[j][i] / fit.mean - (i == j ? 1.0 : 0.0);  // Eq. (23)
  // Eq. (25), with delta_(k i1 delta_i2 i3) the symmetrisation over the four indices.
  auto d = [](int x, int y) { return x == y ? 1.0 : 0.0; };
  for (int j = 0; j < 3; ++j)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          const double gd_a = fit.G[j][a] + d(j, a), gd_b = fit.G[j][b] + d(j, b), gd_c = fit.G[j][c] + d(j, c);
          const double sym = (gd_a * d(b, c) + gd_b * d(a, c) + gd_c * d(a, b)) / 3.0;
          fit.G3[index4(j, a, b, c)] = 17.5 * (fit.K3[index4(j, a, b, c)] / fit.mean - 0.2 * sym);
        }
  return fit;
}

std::vector<StatisticsColumn> principal_columns(const std::string& name, const std::string& unit, bool timeseries) {
  return {{name + "_1", unit, timeseries}, {name + "_2", unit, timeseries}, {name + "_3", unit, timeseries}};
}

void append_principal(StatisticsResult& r, const std::string& name, const PrincipalAxes& axes) {
  r.scalars.insert(r.scalars.end(), axes.values.begin(), axes.values.end());
  r.tensors.push_back(named_tensor(name + "_principal_directions", axes.directions));
}

double frobenius(const Tensor4& t) {
  double s = 0.0;
  for (double v : t) s += v * v;
  return std::sqrt(s);
}

int SpherePartition::cell(const Vec3& n) const {
  const double c = std::clamp(n[2], -1.0, 1.0);
  int band = static_cast<int>((c + 1.0) * 0.5 * bands_);
  band = std::clamp(band, 0, bands_ - 1);
  double phi = std::atan2(n[1], n[0]) + std::numbers::pi;  // [0, 2 pi]
  int sector = static_cast<int>(phi / (2.0 * std::numbers::pi) * sectors_);
  sector = std::clamp(sector, 0, sectors_ - 1);
  return band * sectors_ + sector;
}

double independence_coefficient(const std::vector<DirectionalSample>& samples, const SpherePartition& partition) {
  struct Cell {
    long n = 0;
    double vf = 0.0;
    Vec3 v{}, f{};
  };
  std::vector<Cell> cells(partition.size());
  for (const auto& s : samples) {
    Cell& c = cells[partition.cell(s.n)];
    ++c.n;
    for (int a = 0; a < 3; ++a) {
      const double va = s.length * s.n[a];
      c.vf += va * s.force[a];
      c.v[a] += va;
      c.f[a] += s.force[a];
    }
  }
  double num = 0.0, den = 0.0;
  for (const Cell& c : cells) {
    if (c.n == 0) continue;
    const double inv = 1.0 / static_cast<double>(c.n);
    num += c.vf * inv;
    for (int a = 0; a < 3; ++a) den += c.v[a] * inv * c.f[a] * inv;
  }
  return den != 0.0 ? num / den : std::nan("");
}

Coordination coordination(const InteractionState& state) {
  Coordination c;
  const long n = state.particle_count;
  if (n <= 0) return c;
  std::vector<int> contacts(static_cast<size_t>(n), 0);
  for (const auto& r : state.records) {
    if (r.wall()) continue;
    if (r.in_contact) {
      ++c.contacts;
      if (r.i < n) ++contacts[r.i];
      if (r.j < n) ++contacts[r.j];
    }
    if (r.bridge) ++c.bridges;
  }
  c.omega_s = 2.0 * static_cast<double>(c.contacts) / static_cast<double>(n);
  c.omega_w = 2.0 * static_cast<double>(c.bridges) / static_cast<double>(n);
  // Rattlers (DESIGN.md): fewer than 2 particle-particle contacts. One pass: the
  // coordination of the others counts only their pairs with each other.
  long rattlers = 0;
  for (int k : contacts) rattlers += k < 2 ? 1 : 0;
  auto active = [&](long k) { return k < n && contacts[k] >= 2; };
  long s_pairs = 0, w_pairs = 0;
  for (const auto& r : state.records) {
    if (r.wall() || !active(r.i) || !active(r.j)) continue;
    s_pairs += r.in_contact ? 1 : 0;
    w_pairs += r.bridge ? 1 : 0;
  }
  const long kept = n - rattlers;
  c.rattler_fraction = static_cast<double>(rattlers) / static_cast<double>(n);
  // Every particle a rattler: a mean over no particles (0/0), undefined, not 0.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.omega_s_nonrattler = kept > 0 ? 2.0 * static_cast<double>(s_pairs) / static_cast<double>(kept) : nan;
  c.omega_w_nonrattler = kept > 0 ? 2.0 * static_cast<double>(w_pairs) / static_cast<double>(kept) : nan;
  return c;
}

namespace {
const Tensor3 kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
}  // namespace

Tensor3 SffPrediction::total() const { return sum(contact, capillary); }

SffPrediction sff_prediction(const SffInputs& in, bool capillary_force_anisotropy) {
  SffPrediction out;
  const double pref_s = in.volume > 0 ? in.contact_samples * in.v_cont0 * in.f_cont0 / (3.0 * in.volume) : 0.0;
  const double pref_w = in.volume > 0 ? in.capillary_samples * in.v_cap0 * in.f_cap0 / (3.0 * in.volume) : 0.0;
  // The directional integral of Eq. (5) under Eqs. (6)-(10): see the header.
  // d_ij + G_ji + 2/5 (D_ij + D_im G_jm)
  auto part = [](const Tensor3& D, const Tensor3& G) {
    return sum(sum(kIdentity, transposed(G)), scaled(sum(D, times_transposed(D, G)), 0.4));
  };
  out.contact = scaled(part(in.D_s, in.G_sf), pref_s);
  out.capillary = scaled(part(in.D_w, capillary_force_anisotropy ? in.G_wf : Tensor3{}), pref_w);
  out.p_cont = pref_s;  // Eq. (12), higher-rank products dropped
  out.p_cap = pref_w;   // Eq. (13)
  out.q_cont = pref_s * (anisotropy_of(in.G_sf) + 0.4 * anisotropy_of(in.D_s));  // Eq. (14)
  out.q_cap = pref_w * (0.4 * anisotropy_of(in.D_w) + (capillary_force_anisotropy ? anisotropy_of(in.G_wf) : 0.0));  // Eq. (15)
  return out;
}

namespace {
// The 15 pairings of six index slots: (1/4pi) int n_1 ... n_6 = (1/105) sum of their deltas.
const std::vector<std::array<int, 6>>& pairings6() {
  static const std::vector<std::array<int, 6>> all = [] {
    std::vector<std::array<int, 6>> out;
    for (int b = 1; b < 6; ++b) {
      std::vector<int> rest;
      for (int k = 1; k < 6; ++k)
        if (k != b) rest.push_back(k);
      for (int d = 1; d < 4; ++d) {
        std::vector<int> last;
        for (int k = 1; k < 4; ++k)
          if (k != d) last.push_back(rest[k]);
        out.push_back({0, b, rest[0], rest[d], last[0], last[1]});
      }
    }
    return out;
  }();
  return all;
}
}  // namespace

Tensor3 third_rank_stress(const Tensor3& D, const Tensor4& G3, double contact_samples, double v_cont0, double f_cont0,
                          double volume) {
  Tensor3 I{};
  const auto& pairs = pairings6();
  int x[6];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c) {
            const double g = G3[index4(j, a, b, c)];
            if (g == 0.0) continue;
            // The isotropic part: (1/15)(d_ia d_bc + d_ib d_ac + d_ic d_ab).
            sum += g * (((i == a) && (b == c)) + ((i == b) && (a == c)) + ((i == c) && (a == b))) / 15.0;
            for (int k = 0; k < 3; ++k)
              for (int l = 0; l < 3; ++l) {
                if (D[k][l] == 0.0) continue;
                x[0] = k, x[1] = l, x[2] = i, x[3] = a, x[4] = b, x[5] = c;
                int matches = 0;
                for (const auto& p : pairs) matches += x[p[0]] == x[p[1]] && x[p[2]] == x[p[3]] && x[p[4]] == x[p[5]];
                sum += g * D[k][l] * matches / 105.0;
              }
          }
      I[i][j] = sum;
    }
  return scaled(I, volume > 0 ? contact_samples * v_cont0 * f_cont0 / volume : 0.0);
}

const DirectionalSummary& directional_summary(const InteractionState& state) {
  return shared_result<DirectionalSummary>(state, "directional_summary", [&state] {
    const SampleSets& s = directional_samples(state);
    DirectionalSummary d;
    d.contact_samples = s.contact.size();
    d.capillary_samples = s.capillary.size();
    d.D_s = direction_tensor(moment_tensor(s.contact));
    d.D_w = direction_tensor(moment_tensor(s.capillary));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    d.E_s_min = s.contact.empty() ? nan : density_minimum(d.D_s);
    d.E_w_min = s.capillary.empty() ? nan : density_minimum(d.D_w);
    d.sf = directional_fit(s.contact, d.D_s, Quantity::force);
    d.sv = directional_fit(s.contact, d.D_s, Quantity::vector);
    d.wf = directional_fit(s.capillary, d.D_w, Quantity::force);
    d.wv = directional_fit(s.capillary, d.D_w, Quantity::vector);
    return d;
  });
}

bool warn_if_density_capped(const InteractionState& state, std::atomic<bool>& said) {
  const DirectionalSummary& d = directional_summary(state);
  // E_min < 0 is false for NaN (no samples): nothing to say then.
  const bool contacts = d.sf.capped > 0 || d.E_s_min < 0, bridges = d.wf.capped > 0 || d.E_w_min < 0;
  if (!contacts && !bridges) return false;
  if (!state.shared.emplace("density_cap_warned", true).second || said.exchange(true)) return false;
  std::string why, keys;
  auto part = [&](const char* what, const char* eq, const char* s_or_w, double e_min, const DirectionalFit& fit) {
    why += fmt::format("{}the {} density 1 + D:nn of Eq. ({}) has its minimum E_{}_min = {:.4g}{} and {} of {} samples "
                       "of K^{}f and K^{}v (Eqs. 21, 24) are weighted 1/{:g} instead of 1/(1 + D:nn)",
                       why.empty() ? "" : "; ", what, eq, s_or_w, e_min, e_min < 0 ? " (negative there)" : "",
                       fit.capped, fit.samples, s_or_w, s_or_w, kMinimumDensity);
    keys += fmt::format("{}E_{}_min and K_{}f_capped_samples", keys.empty() ? "" : ", ", s_or_w, s_or_w);
  };
  if (contacts) part("contact", "6", "s", d.E_s_min, d.sf);
  if (bridges) part("capillary", "7", "w", d.E_w_min, d.wf);
  spdlog::warn("{}: {}: a 2nd-rank density cannot describe so few or so aligned directions, so the directional means, "
               "the G tensors and the SFF prediction of this state are not the paper's ({} in the statistics JSON; "
               "later states are not said again).",
               state.source.empty() ? "a sampled state of the run" : state.source, why, keys);
  return true;
}

SffInputs sff_inputs(const InteractionState& state) {
  const DirectionalSummary& d = directional_summary(state);
  SffInputs in;
  in.volume = state.volume;
  in.contact_samples = static_cast<double>(d.contact_samples);
  in.capillary_samples = static_cast<double>(d.capillary_samples);
  in.D_s = d.D_s;
  in.D_w = d.D_w;
  in.f_cont0 = d.sf.mean;
  in.v_cont0 = d.sv.mean;
  in.f_cap0 = d.wf.mean;
  in.v_cap0 = d.wv.mean;
  in.G_sf = d.sf.G;
  in.G_wf = d.wf.G;
  in.G3_sf = d.sf.G3;
  return in;
}

}  // namespace pendular::statistics
