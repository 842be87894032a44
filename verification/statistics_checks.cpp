// Verification of the statistics modules and of the SFF relationship.
//
// Synthetic assemblies: pair directions drawn from a known density
// E(n) = (1 + D:nn) / 4 pi and forces from a known directional function
// F(n) = f0 (n + G n + G3 nnn) plus zero-mean noise; the modules (through the
// registry, as a scene uses them) must recover D, G, G3 and f0 within their sampling
// error, and that error must shrink as 1/sqrt(N). For data that meet the paper's
// assumptions, Eq. (11) must reproduce Eq. (4); with a G that has an antisymmetric
// part, the index order printed in the paper must not. A small DEM sample, run
// through `pendular run`'s stages, gives the decomposition identity, internal
// against boundary stress in equilibrium, and the SFF error of a sheared state.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "checks.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/runner.hpp"
#include "pendular/statistics_set.hpp"
#include "synthetic_assembly.hpp"

namespace fs = std::filesystem;

namespace pendular::verification {
namespace {

void fabric_checks(Suite& suite) {
  const long pairs = suite.quick() ? 20000 : 100000;
  DirectionalModel m;
  m.D = axial_D(0.6);
  m.D[0][1] = m.D[1][0] = 0.1;
  const InteractionState s = synthetic(m, pairs, nullptr, 0, 11);
  auto est = [](const InteractionState& st) { return flat(analyse(st).t3("D_s")); };
  const auto se = batch_standard_error(s, 40, est);
  const double err = max_normalised_error(est(s), flat(m.D), se);
  suite.check_below("statistics.fabric.synthetic-recovery", err, 4.0, "standard errors",
                    "max over components of |D^s estimated - D| / its standard error (40 batches), " +
                        std::to_string(pairs) + " pairs drawn from E(n) = (1 + D:nn)/4pi with D11 - D33 = 0.6, D12 = 0.1");
  // 1/sqrt(N): RMS error over independent draws at N and 16 N pairs.
  const int draws = suite.quick() ? 12 : 24;
  auto rms = [&](long n, unsigned base) {
    double s2 = 0;
    int k = 0;
    for (int d = 0; d < draws; ++d) {
      const auto e = est(synthetic(m, n, nullptr, 0, base + d));
      for (size_t c = 0; c < e.size(); ++c) {
        s2 += (e[c] - flat(m.D)[c]) * (e[c] - flat(m.D)[c]);
        ++k;
      }
    }
    return std::sqrt(s2 / k);
  };
  const long n0 = 500;
  const double r1 = rms(n0, 100), r16 = rms(16 * n0, 200);
  suite.check_close("statistics.fabric.sampling-error-scaling", r1 / r16, 4.0, 0.8, "ratio",
                    "RMS error of D^s at " + std::to_string(n0) + " pairs / at " + std::to_string(16 * n0) + " pairs (" +
                        std::to_string(draws) + " draws each: " + fmt(r1) + " / " + fmt(r16) + "); 1/sqrt(N) gives 4");
}

void force_fabric_checks(Suite& suite) {
  const long pairs = suite.quick() ? 40000 : 200000;
  DirectionalModel m;
  m.D = axial_D(0.5);
  m.f0 = 2.0;
  m.G = test_G();
  m.G3 = test_G3(0.15, 2);
  DirectionalModel w;
  w.D = axial_D(0.2);
  w.f0 = -0.7;
  w.gap = 2e-7;
  const InteractionState s = synthetic(m, pairs, &w, pairs / 2, 21);
  auto est = [](const InteractionState& st) {
    const Report r = analyse(st);
    std::vector<double> v = flat(r.t3("G_sf"));
    v.push_back(r.scalar.at("f_cont0"));
    v.push_back(r.scalar.at("f_cap0"));
    const auto& g3 = r.tensor.at("G_sf3");
    v.insert(v.end(), g3.begin(), g3.end());
    return v;
  };
  const auto se = batch_standard_error(s, 40, est);
  const auto e = est(s);
  std::vector<double> truth = flat(m.G);
  truth.push_back(m.f0);
  truth.push_back(w.f0);
  truth.insert(truth.end(), m.G3.begin(), m.G3.end());
  auto part = [](const std::vector<double>& v, size_t a, size_t b) { return std::vector<double>(v.begin() + a, v.begin() + b); };
  suite.check_below("statistics.force-fabric.synthetic-recovery", max_normalised_error(part(e, 0, 9), part(truth, 0, 9), part(se, 0, 9)),
                    4.0, "standard errors",
                    "max |G^sf estimated - G| / standard error; G deviatoric with an antisymmetric part (G_xz = 0.12, "
                    "G_zx = -0.04), D11 - D33 = 0.5, " + std::to_string(pairs) + " contacts");
  suite.check_below("statistics.force-fabric.f0-recovery", max_normalised_error(part(e, 9, 11), part(truth, 9, 11), part(se, 9, 11)),
                    4.0, "standard errors",
                    "f_cont0 = " + fmt(e[9]) + " (true 2), f_cap0 = " + fmt(e[10]) + " (true -0.7): max error / standard error");
  suite.check_below("statistics.force-fabric.third-rank-recovery",
                    max_normalised_error(part(e, 11, 92), part(truth, 11, 92), part(se, 11, 92)), 4.5, "standard errors",
                    "max over the 81 components of |G^sf (3rd rank) - G3| / standard error, G3 = 0.15 e_z (x) H(e_z)");
}

void independence_checks(Suite& suite) {
  const long pairs = suite.quick() ? 40000 : 200000;
  DirectionalModel m;
  m.D = axial_D(0.5);
  m.G = test_G();
  m.radius_spread = 0.1;
  const InteractionState s = synthetic(m, pairs, nullptr, 0, 31);
  // Independent vectors and forces: zeta = 1 but for the binning bias, which falls
  // with the cell size (the mean of the vectors in a cell is shorter than their
  // mean length).
  std::vector<std::vector<double>> rows;
  double bias_coarse = 0, bias_default = 0, bias_fine = 0;
  for (auto [b, sct] : {std::pair{2, 4}, {4, 8}, {6, 12}, {10, 20}, {20, 40}, {30, 60}}) {
    const double z = analyse(s, b, sct).scalar.at("zeta_cont");
    rows.push_back({static_cast<double>(b * sct), 4.0 * std::numbers::pi / (b * sct), z - 1.0});
    if (b == 4) bias_coarse = z - 1.0;
    if (b == 20) bias_default = z - 1.0;
    if (b == 30) bias_fine = z - 1.0;
  }
  suite.write_csv("independence_binning_bias.csv", {"cells", "cell_solid_angle_sr", "zeta_minus_1"}, rows);
  suite.check_below("statistics.independence.binning-bias", std::fabs(bias_default), 0.005, "1",
                    "|zeta_cont - 1| at the default partition (20 bands x 40 sectors) for independent vectors and "
                    "forces; 4 x 8 cells: " + fmt(bias_coarse) + ", 30 x 60: " + fmt(bias_fine) +
                        " (about 0.2 x the cell's solid angle in sr)");
  suite.check_true("statistics.independence.bias-falls-with-resolution", bias_coarse > bias_default && bias_coarse > 0,
                   "zeta - 1 at 4 x 8 cells (" + fmt(bias_coarse) + ") above that at 20 x 40 (" + fmt(bias_default) + ")");
  // Dependent data: |v| = r (1 + c xi) + D/2 and f = f0 (1 + s xi) n + noise share xi,
  // so <v.f>|n = <v>|n . <f>|n + f0 r c s: zeta = 1 + c s r / (r + D/2). Its twin
  // without the shared factor (c = 0) has the same binning bias, which the ratio removes.
  DirectionalModel dep = m;
  dep.radius_spread = 0.0;
  dep.G = Tensor3{};
  dep.shared_noise = 0.3;
  dep.noise = 0.1;
  DirectionalModel twin = dep;
  dep.correlation = 0.2;
  const double z_dep = analyse(synthetic(dep, pairs, nullptr, 0, 41)).scalar.at("zeta_cont");
  const double z_twin = analyse(synthetic(twin, pairs, nullptr, 0, 41)).scalar.at("zeta_cont");
  const double expected = 1.0 + dep.correlation * dep.shared_noise * dep.radius / (dep.radius + 0.5 * dep.gap);
  suite.check_close("statistics.independence.correlated-data", z_dep / z_twin, expected, 0.005, "1",
                    "zeta_cont when contact vector lengths and force magnitudes share a factor, over its twin without: "
                    "1 + c s = " + fmt(expected) + " exactly (c = 0.2, s = 0.3); zeta itself " + fmt(z_dep) +
                        " at the default partition");
  suite.plot("independence_binning_bias.png", R"PY(
d = load('independence_binning_bias.csv')
plt.figure(figsize=(5, 3.5))
plt.loglog(d['cells'], [abs(v) for v in d['zeta_minus_1']], 'o-')
plt.xlabel('cells of the equal-area partition')
plt.ylabel('|zeta_cont - 1|, independent data')
plt.title('Binning bias of the independence coefficient')
plt.grid(True, which='both', alpha=.3)
)PY");
}

}  // namespace

void statistics_checks(Suite& suite) {
  fabric_checks(suite);
  force_fabric_checks(suite);
  independence_checks(suite);
}

}  // namespace pendular::verification
