// Verification of the SFF relationship, Eq. (11), and of the stress decomposition.
//
// Synthetic closure: for data that meet the paper's assumptions (Eqs. 6-10) exactly,
// the prediction must equal Eq. (4) within the sampling error, and with a G that has
// an antisymmetric part the index order printed in the paper (G_ij) must fail. With
// a 3rd-rank force term, which Eq. (11) drops, the difference must be that term,
// integrated here by quadrature. A small DEM sample run through the stages of
// `pendular run` gives the decomposition identity, internal against boundary stress
// in equilibrium, and the SFF error of a sheared state.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "checks.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/error.hpp"
#include "pendular/runner.hpp"
#include "synthetic_assembly.hpp"

namespace fs = std::filesystem;

namespace pendular::verification {
namespace {

// sigma_sff - sigma_Eq4 (both over particle pairs), over the measured p, 9 components.
std::vector<double> closure_residual(const Report& r, bool printed_order) {
  Tensor3 sff = r.t3("sff_stress");
  const Tensor3 eq4 = r.t3("stress_internal");
  if (printed_order) {
    // Eq. (11) as printed: G_ij in place of G_ji in the contact part.
    const Tensor3 G = r.t3("G_sf");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) sff[i][j] += r.scalar.at("sff_p_cont") * (G[i][j] - G[j][i]);
  }
  const double p = (eq4[0][0] + eq4[1][1] + eq4[2][2]) / 3.0;
  std::vector<double> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.push_back((sff[i][j] - eq4[i][j]) / p);
  return v;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1 - z * z) * dp * dp);
  }
}

// (1/4 pi) int (1 + D:nn) n_i G3_jabc n_a n_b n_c dOmega: Gauss-Legendre in cos(theta)
// and the trapezoidal rule in phi, both exact for this polynomial of degree 6.
Tensor3 third_rank_term(const Tensor3& D, const T4& G3) {
  Tensor3 I{};
  std::vector<double> cx, cw;
  gauss_legendre(8, cx, cw);
  const int np = 16;
  for (size_t a = 0; a < cx.size(); ++a) {
    const double c = cx[a], s = std::sqrt(1 - c * c);
    for (int b = 0; b < np; ++b) {
      const double ph = b * 2.0 * std::numbers::pi / np;
      const Vec3 n{s * std::cos(ph), s * std::sin(ph), c};
      double e = 1.0;
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) e += D[x][y] * n[x] * n[y];
      const double w = e * cw[a] * (2.0 * std::numbers::pi / np) / (4.0 * std::numbers::pi);
      for (int j = 0; j < 3; ++j) {
        double g = 0;
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q)
            for (int r = 0; r < 3; ++r) g += G3[idx4(j, p, q, r)] * n[p] * n[q] * n[r];
        for (int i = 0; i < 3; ++i) I[i][j] += w * n[i] * g;
      }
    }
  }
  return I;
}

void synthetic_closure(Suite& suite) {
  const long pairs = suite.quick() ? 40000 : 200000;
  DirectionalModel c;
  c.D = axial_D(0.5);
  c.D[0][2] = c.D[2][0] = 0.08;
  c.f0 = 2.0;
  c.G = test_G();
  DirectionalModel w;
  w.D = axial_D(0.25);
  w.f0 = -0.7;
  w.gap = 2e-7;
  w.noise = 0.1;
  const InteractionState s = synthetic(c, pairs, &w, pairs, 51);
  const Report r = analyse(s);
  auto residual = [](const InteractionState& st) { return closure_residual(analyse(st), false); };
  const auto se = batch_standard_error(s, 40, residual);
  const auto res = closure_residual(r, false);
  const std::vector<double> zero(9, 0.0);
  const double worst = max_normalised_error(res, zero, se);
  suite.check_below("sff.closure.tensor", worst, 4.0, "standard errors",
                    "Eq. (11) against Eq. (4), every component, for data meeting Eqs. (6)-(10) with a non-symmetric G "
                    "(G_xz - G_zx = 0.16): max |residual| / its standard error; max |residual| / p = " + fmt(max_abs(res)));
  suite.check_below("sff.closure.p", std::fabs(r.scalar.at("sff_p_error_pairs")), 4.0 * std::max(se[0], std::max(se[4], se[8])),
                    "1", "relative error of the SFF mean stress against Eq. (4); bound: 4 standard errors");
  suite.check_below("sff.closure.q", std::fabs(r.scalar.at("sff_q_error_pairs")),
                    4.0 * (se[8] + 0.5 * (se[0] + se[4])) * std::fabs(r.scalar.at("p_internal") / r.scalar.at("q_internal")), "1",
                    "relative error of the SFF deviator q against Eq. (4); bound: 4 standard errors");
  const auto printed = closure_residual(r, true);
  const double printed_worst = max_normalised_error(printed, zero, se);
  suite.check_true("sff.closure.printed-index-order-fails", printed_worst > 10.0,
                   "with G_ij as printed in Eq. (11) the residual reaches " + fmt(printed_worst) +
                       " standard errors (max |residual| / p = " + fmt(max_abs(printed)) + "): the derived G_ji is the one "
                       "that closes");

  // The neglected 3rd-rank term.
  DirectionalModel c3 = c;
  c3.G3 = test_G3(0.3, 2);
  c3.D = axial_D(0.6);
  const InteractionState s3 = synthetic(c3, pairs, nullptr, 0, 61);
  const Report r3 = analyse(s3);
  const Tensor3 I = third_rank_term(c3.D, c3.G3);
  const Tensor3 eq4 = r3.t3("stress_internal"), sff = r3.t3("sff_stress");
  const double p = (eq4[0][0] + eq4[1][1] + eq4[2][2]) / 3.0, pref = r3.scalar.at("sff_p_cont");
  std::vector<double> res3, pred3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      res3.push_back((eq4[i][j] - sff[i][j]) / p);
      pred3.push_back(3.0 * pref * I[i][j] / p);
    }
  // The module's exact contraction of the same term against the quadrature here.
  const Tensor3 term = r3.t3("sff_stress_third_rank");
  double term_err = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) term_err = std::max(term_err, std::fabs(term[i][j] - 3.0 * pref * I[i][j]) / p);
  // The quadrature uses the true D and G3; the module its estimates: compare with the
  // estimates' own term by quadrature.
  const Tensor3 I_est = third_rank_term(r3.t3("D_s"), [&] {
    T4 g{};
    const auto& v = r3.tensor.at("G_sf3");
    std::copy(v.begin(), v.end(), g.begin());
    return g;
  }());
  double exact_err = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) exact_err = std::max(exact_err, std::fabs(term[i][j] - 3.0 * pref * I_est[i][j]) / p);
  suite.check_below("sff.third-rank-term.contraction-vs-quadrature", exact_err, 1e-12, "1",
                    "the module's 3rd-rank term (isotropic 4th and 6th moments of the sphere) against an exact (Gauss-"
                    "Legendre 8 x 16) quadrature of the same D and G3, max component / p; against the true D, G3: " + fmt(term_err));
  auto residual3 = [](const InteractionState& st) {
    const Report rr = analyse(st);
    const Tensor3 a = rr.t3("stress_internal"), b = rr.t3("sff_stress");
    const double pp = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    std::vector<double> v;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) v.push_back((a[i][j] - b[i][j]) / pp);
    return v;
  };
  const auto se3 = batch_standard_error(s3, 40, residual3);
  suite.check_below("sff.closure.neglected-third-rank-term", max_normalised_error(res3, pred3, se3), 4.0, "standard errors",
                    "with G3 = 0.3 e_z (x) H(e_z) and D11 - D33 = 0.6, Eq. (4) - Eq. (11) equals the dropped term "
                    "N/(V) w_s v0 f0 (1/4pi) int E n_i G3_jabc n_a n_b n_c (quadrature): zz part " + fmt(res3[8]) +
                        " of p measured, " + fmt(pred3[8]) + " predicted");
}

std::string dem_scene(bool quick) {
  std::ostringstream s;
  s << "# A small wet sample for the statistics checks of `pendular verify`.\n"
       "particles:\n  generate: {count: "
    << (quick ? 500 : 1500)
    << ", solid_fraction: 0.45, initial_scale: 0.6, seed: 7}\n"
       "bridge: {model: tabulated, points: 48}\n"
       "capillary: {suction: 20 kPa}\n"
       "threads: 1\n"
       "statistics: [stress-decomposition, coordination, fabric, force-fabric, independence, sff]\n"
       "stages:\n"
       "  - {type: radius-expansion, friction: 0.0, growth_steps: 6000, relax_steps: 2000}\n"
       "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 1000, friction_after: 0.5,\n"
       "     stress_tolerance: 0.01, unbalanced_force_tolerance: 0.01, kinetic_energy_tolerance: 1e-5,\n"
       "     check_interval: 500, hold_samples: 3, max_steps: 200000}\n"
       "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 100, max_axial_strain: "
    << (quick ? 0.03 : 0.05)
    << "}\n"
       "output: {sample_interval: 1000, checkpoint_seconds: 0}\n";
  return s.str();
}

// Eq. (4) in the branch-vector form, independent of the modules: particle pairs give
// (x_i - x_j) (x) f_i, particle-wall contacts (x_i - point) (x) f_i.
Tensor3 branch_vector_stress(const InteractionState& s) {
  Tensor3 t{};
  for (const auto& r : s.records) {
    Vec3 f, l;
    for (int a = 0; a < 3; ++a) {
      f[a] = r.fc[a] + r.fw[a];
      l[a] = r.wall() ? r.xi[a] - r.point[a] : r.xi[a] - r.xj[a];
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) t[a][b] += l[a] * f[b] / s.volume;
  }
  return t;
}

void dem_checks(Suite& suite) {
  const fs::path dir = fs::path(suite.out_dir()) / "data" / "sff-dem";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "scene.yaml") << dem_scene(suite.quick());
  }
  RunOptions o;
  o.config = (dir / "scene.yaml").string();
  o.out_dir = (dir / "run").string();
  o.force = true;  // a verification run replaces the one an earlier `verify` left there
  run_scene(o);
  auto state_of = [&](const std::string& stage) {
    for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "snapshots")) {
      const std::string n = e.path().filename().string();
      if (n.rfind(stage + "_", 0) == 0 && n.size() > 17 && n.substr(n.size() - 17) == "_interactions.csv")
        return read_interactions_csv(e.path().string());
    }
    throw RunError("verification: no snapshot of stage " + stage + " in " + o.out_dir);
  };
  const InteractionState iso = state_of("isotropic-compression");
  const Report ri = analyse(iso);
  // Decomposition identity.
  const Tensor3 branch = branch_vector_stress(iso);
  const Tensor3 internal = ri.t3("stress_internal"), contact = ri.t3("stress_contact"), cap = ri.t3("stress_capillary");
  double worst = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      worst = std::max(worst, std::fabs(contact[a][b] + cap[a][b] - internal[a][b]));
      worst = std::max(worst, std::fabs(internal[a][b] - branch[a][b]));
    }
  const double p_int = ri.scalar.at("p_internal");
  suite.check_below("statistics.stress-decomposition.identity", worst / p_int, 1e-12, "1",
                    "max |contact + capillary - total| and |total - branch-vector form of Eq. (4)| over p, at the end "
                    "of isotropic compression of a wet DEM sample");
  const double p_b = ri.scalar.at("p");
  suite.check_below("statistics.stress-decomposition.internal-vs-boundary", std::fabs(p_int - p_b) / p_b, 0.01, "1",
                    "|p internal (Eq. 4, walls included) - p boundary| / p boundary in equilibrium (unbalanced force "
                    "ratio < 0.01); internal " + fmt(p_int) + " Pa, boundary " + fmt(p_b) + " Pa");
  // The SFF along shearing (particle pairs: what the statistics see).
  std::ifstream in(fs::path(o.out_dir) / "timeseries.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> h;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) h.push_back(c);
  }
  auto col = [&](const std::string& name) {
    for (size_t k = 0; k < h.size(); ++k)
      if (h[k] == name) return k;
    throw RunError("verification: timeseries.csv lacks " + name);
  };
  const size_t cs = col("stage"), cp = col("sff_p_error_pairs"), cq = col("sff_q_error_pairs"), ce = col("axial_strain"),
               cpb = col("sff_p_error_boundary"), cqb = col("sff_q_error_boundary"), cp3 = col("sff3_p_error_pairs"),
               cq3 = col("sff3_q_error_pairs");
  double max_p = 0, max_q = 0, mean_pb = 0, mean_qb = 0, max_p3 = 0, max_q3 = 0;
  int n = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c[cs] != "triaxial-compression") continue;
    const double ea = std::stod(c[ce]);
    rows.push_back({ea, std::stod(c[cp]), std::stod(c[cq]), std::stod(c[cpb]), std::stod(c[cqb]), std::stod(c[cp3]),
                    std::stod(c[cq3])});
    if (ea < 0.01) continue;  // q passes through zero at the start of loading
    max_p = std::max(max_p, std::fabs(rows.back()[1]));
    max_q = std::max(max_q, std::fabs(rows.back()[2]));
    max_p3 = std::max(max_p3, std::fabs(rows.back()[5]));
    max_q3 = std::max(max_q3, std::fabs(rows.back()[6]));
    mean_pb += rows.back()[3];
    mean_qb += rows.back()[4];
    ++n;
  }
  suite.write_csv("sff_dem_errors.csv", {"axial_strain", "sff_p_error_pairs", "sff_q_error_pairs", "sff_p_error_boundary",
                                         "sff_q_error_boundary", "sff3_p_error_pairs", "sff3_q_error_pairs"}, rows);
  suite.check_below("sff.closure.dem-p", max_p, 0.08, "1",
                    "max |SFF p / Eq. (4) p - 1| (particle pairs) along triaxial shearing of the wet DEM sample, axial "
                    "strain >= 1 %; against the boundary stress the mean error is " + fmt(n ? mean_pb / n : 0.0) +
                        " (wall terms, which the pair statistics do not hold)");
  suite.check_below("sff.closure.dem-q", max_q, 0.08, "1",
                    "max |SFF q / Eq. (4) q - 1| (particle pairs) along shearing, axial strain >= 1 %; against the "
                    "boundary stress the mean error is " + fmt(n ? mean_qb / n : 0.0));
  suite.check_below("sff.closure.dem-p-with-third-rank", max_p3, 0.02, "1",
                    "the same with the 3rd-rank force term that Eq. (11) drops put back: the underestimate of p is "
                    "that term (max |error| " + fmt(max_p3) + " against " + fmt(max_p) + " without)");
  suite.check_below("sff.closure.dem-q-with-third-rank", max_q3, 0.05, "1",
                    "q with the 3rd-rank term put back (max |error| " + fmt(max_q3) + " against " + fmt(max_q) + " without)");
}

}  // namespace

void sff_checks(Suite& suite) {
  synthetic_closure(suite);
  dem_checks(suite);
}

}  // namespace pendular::verification
