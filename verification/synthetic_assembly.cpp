// Synthetic assemblies for the statistics checks (see the header).
#include "synthetic_assembly.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "pendular/statistics_set.hpp"

namespace pendular::verification {
namespace {

Vec3 directional_force(const DirectionalModel& m, const Vec3& n) {
  Vec3 f{};
  for (int j = 0; j < 3; ++j) {
    f[j] = n[j];
    for (int i = 0; i < 3; ++i) f[j] += m.G[j][i] * n[i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) f[j] += m.G3[idx4(j, a, b, c)] * n[a] * n[b] * n[c];
    f[j] *= m.f0;
  }
  return f;
}

double quad(const Tensor3& D, const Vec3& n) {
  double s = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s += D[a][b] * n[a] * n[b];
  return s;
}

Vec3 draw_direction(const Tensor3& D, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double top = 1.0;
  for (int a = 0; a < 3; ++a) top += std::fabs(D[a][0]) + std::fabs(D[a][1]) + std::fabs(D[a][2]);
  for (;;) {
    Vec3 n{g(rng), g(rng), g(rng)};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c /= len;
    if (u(rng) * top <= 1.0 + quad(D, n)) return n;  // rejection from the uniform density
  }
}

// Adds `pairs` particle pairs of one kind (contacts or bridges) to a state. Particle
// i's sample has direction n (from the point of action to its centre) and force f;
// particle j, at the other side, -n and -f, as F(-n) = -F(n) requires.
void add_pairs(InteractionState& s, const DirectionalModel& m, long pairs, bool contact, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (long k = 0; k < pairs; ++k) {
    const Vec3 n = draw_direction(m.D, rng);
    Vec3 f = directional_force(m, n);
    const double xi = g(rng);
    for (int c = 0; c < 3; ++c) f[c] += std::fabs(m.f0) * (m.noise * g(rng) + m.shared_noise * xi * n[c]);
    InteractionRecord r;
    r.i = s.particle_count++;
    r.j = s.particle_count++;
    r.ri = m.radius * (1.0 + m.radius_spread * u(rng)) * std::max(0.1, 1.0 + m.correlation * xi);
    r.rj = r.ri;
    const double gap = m.gap;
    r.xi = {0.0, 0.0, 0.0};
    const double d = r.ri + r.rj + gap;
    r.xj = {-d * n[0], -d * n[1], -d * n[2]};
    r.point = pair_point_of_action(r.xi, r.xj, r.ri, r.rj);
    r.in_contact = contact;
    r.bridge = !contact;
    (contact ? r.fc : r.fw) = f;
    s.records.push_back(r);
  }
}

}  // namespace

Tensor3 Report::t3(const std::string& name) const {
  Tensor3 t{};
  const auto& v = tensor.at(name);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) t[a][b] = v[a * 3 + b];
  return t;
}

Report analyse(const InteractionState& s, int bands, int sectors) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const std::string n : {"stress-decomposition", "coordination", "fabric", "force-fabric", "sff"}) list.push_back(n);
  YAML::Node ind(YAML::NodeType::Map);
  ind["type"] = "independence";
  ind["bands"] = bands;
  ind["sectors"] = sectors;
  list.push_back(ind);
  const StatisticsSet set = make_statistics_set(list, "(verification)", nullptr);
  const auto results = set.compute(s);
  Report r;
  for (size_t k = 0; k < set.modules.size(); ++k) {
    const auto cols = set.modules[k]->columns();
    for (size_t c = 0; c < cols.size(); ++c) r.scalar[cols[c].name] = results[k].scalars[c];
    for (const auto& t : results[k].tensors) r.tensor[t.name] = t.values;
  }
  return r;
}


Tensor3 axial_D(double a) {  // D11 - D33 = a along z, traceless
  Tensor3 D{};
  D[2][2] = 2.0 * a / 3.0;
  D[0][0] = D[1][1] = -a / 3.0;
  return D;
}

// A deviatoric force tensor with an antisymmetric part.
Tensor3 test_G() {
  Tensor3 G{};
  G[2][2] = 0.30;
  G[0][0] = -0.10;
  G[1][1] = -0.20;
  G[0][2] = 0.12;   // G_xz != G_zx: antisymmetric part 0.08
  G[2][0] = -0.04;
  G[1][0] = 0.05;
  return G;
}

// A 3rd-rank tensor symmetric and traceless in its last three indices (Eq. 9):
// g e_j x H(e), H the harmonic part of e x e x e, for the axis e = z.
T4 test_G3(double g, int j_axis) {
  T4 t{};
  auto d = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const double e3 = d(a, 2) * d(b, 2) * d(c, 2);
        const double tr = (d(a, b) * d(c, 2) + d(a, c) * d(b, 2) + d(b, c) * d(a, 2)) / 5.0;
        t[idx4(j_axis, a, b, c)] = g * (e3 - tr);
      }
  return t;
}

InteractionState synthetic(const DirectionalModel& contact, long contact_pairs, const DirectionalModel* capillary,
                           long bridge_pairs, unsigned seed) {
  std::mt19937_64 rng(seed);
  InteractionState s;
  s.volume = 1e-9;
  s.source = "synthetic";
  add_pairs(s, contact, contact_pairs, true, rng);
  if (capillary) add_pairs(s, *capillary, bridge_pairs, false, rng);
  return s;
}

// Standard errors of an estimator by batches: the state's pairs split into `batches`
// groups, the estimate on each; sigma(full) ~ std(batch estimates) / sqrt(batches).
std::vector<double> batch_standard_error(const InteractionState& s, int batches,
                                         const std::function<std::vector<double>(const InteractionState&)>& estimate) {
  std::vector<std::vector<double>> est;
  for (int b = 0; b < batches; ++b) {
    // Every batch-th record, so that each batch holds the same mix of contacts and
    // bridges as the whole state.
    InteractionState part;
    part.volume = s.volume;
    part.particle_count = s.particle_count / batches;
    for (size_t k = b; k < s.records.size(); k += batches) part.records.push_back(s.records[k]);
    est.push_back(estimate(part));
  }
  std::vector<double> se(est[0].size(), 0.0);
  for (size_t c = 0; c < se.size(); ++c) {
    double m = 0, v = 0;
    for (const auto& e : est) m += e[c];
    m /= batches;
    for (const auto& e : est) v += (e[c] - m) * (e[c] - m);
    se[c] = std::sqrt(v / (batches - 1)) / std::sqrt(static_cast<double>(batches));
  }
  return se;
}

// max_c |estimate_c - truth_c| / se_c
double max_normalised_error(const std::vector<double>& est, const std::vector<double>& truth, const std::vector<double>& se) {
  double worst = 0;
  for (size_t c = 0; c < est.size(); ++c)
    if (se[c] > 0) worst = std::max(worst, std::fabs(est[c] - truth[c]) / se[c]);
  return worst;
}

std::vector<double> flat(const Tensor3& t) {
  std::vector<double> v;
  for (const auto& r : t)
    for (double x : r) v.push_back(x);
  return v;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}


}  // namespace pendular::verification
