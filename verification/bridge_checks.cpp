// Verification of the bridge models (issue: foundation and capillary bridges):
// the small-bridge limit, toroidal against the exact Young-Laplace meniscus, the
// paper's Fig. 3, the paper iteration against the root finder, the radius rule,
// the tabulated model's error, and stability at the extremes.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "bridge_support.hpp"
#include "checks.hpp"
#include "pendular/error.hpp"

namespace pendular::verification {
namespace {

constexpr double PI = std::numbers::pi;
constexpr double T = 0.073;     // N/m, paper Table 1
constexpr double R = 1e-5;      // m, paper Fig. 3
const std::vector<double> paper_suctions = {20e3, 50e3, 100e3, 200e3, 300e3, 700e3};

std::string sci(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

std::string pct(double x) {
  std::ostringstream os;
  os.precision(3);
  os << 100 * x << " %";
  return os.str();
}

void small_bridge_limit(Suite& suite) {
  std::ostringstream md;
  md << "F(D = 0) / (2 pi R T cos theta) for equal spheres as S R / T grows (R = 0.01 mm).\n\n"
     << "| model | theta | S R/T = 10 | 100 | 1000 | 10000 |\n|---|---|---|---|---|---|\n";
  for (const char* model : {"toroidal", "young-laplace"}) {
    for (double theta : {0.0, 30.0, 60.0}) {
      md << "| " << model << " | " << theta << " deg |";
      double prev = 1e9, last = 0;
      bool monotone = true;
      for (double srt : {1e1, 1e2, 1e3, 1e4}) {
        auto m = make_bridge(model, {}, srt * T / R, T, theta, R, R);
        const double ratio = m->evaluate_at(R, R, 0.0).force / (2 * PI * R * T * std::cos(theta * PI / 180));
        md << " " << ratio << " |";
        monotone = monotone && std::fabs(ratio - 1) < prev;
        prev = std::fabs(ratio - 1);
        last = ratio;
      }
      md << "\n";
      const std::string id = std::string("bridge.") + model + ".small-bridge-limit.theta" + std::to_string(int(theta));
      suite.check_close(id, last, 1.0, 0.02, "F/(2 pi R T cos theta)",
                        std::string("at S R/T = 1e4; deviation shrinks monotonically from 1e1: ") +
                            (monotone ? "yes" : "NO"));
      if (!monotone) suite.check_true(id + ".monotone", false, "deviation from the limit does not shrink with S R/T");
    }
  }
  suite.section("Small-bridge limit", md.str());
}

void toroidal_vs_young_laplace(Suite& suite) {
  std::ostringstream md;
  md << "Equal spheres R = 0.01 mm, T = 0.073 N/m, theta = 0 (the paper's Fig. 3 conditions). "
     << "Force differences: largest over 20 gaps from 0 to half, and to 0.95 x, the toroidal rupture distance.\n\n"
     << "| S [kPa] | D_rupture toroidal [um] | D_rupture Young-Laplace [um] | difference | F(0) toroidal [uN] | "
        "F(0) Young-Laplace [uN] | difference | max force difference to 0.5 D_rup | to 0.95 D_rup |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  double worst_rupture = 0, worst_f0 = 0, worst_half = 0, worst_full = 0;
  for (double S : paper_suctions) {
    auto tor = make_bridge("toroidal", {}, S, T, 0, R, R);
    auto ex = make_bridge("young-laplace", {}, S, T, 0, R, R);
    const auto pt = tor->pair(R, R), py = ex->pair(R, R);
    const double dr = pt.rupture_distance / py.rupture_distance - 1;
    const double f0t = tor->evaluate(pt, 0).force, f0y = ex->evaluate(py, 0).force;
    double half = 0, full = 0;
    for (int i = 0; i < 20; ++i) {
      const double x = i / 19.0;
      const double dh = 0.5 * pt.rupture_distance * x, df = 0.95 * pt.rupture_distance * x;
      half = std::max(half, std::fabs(tor->evaluate(pt, dh).force / ex->evaluate(py, dh).force - 1));
      full = std::max(full, std::fabs(tor->evaluate(pt, df).force / ex->evaluate(py, df).force - 1));
    }
    worst_rupture = std::max(worst_rupture, std::fabs(dr));
    worst_f0 = std::max(worst_f0, std::fabs(f0t / f0y - 1));
    worst_half = std::max(worst_half, half);
    worst_full = std::max(worst_full, full);
    md << "| " << S / 1e3 << " | " << pt.rupture_distance * 1e6 << " | " << py.rupture_distance * 1e6 << " | "
       << pct(dr) << " | " << f0t * 1e6 << " | " << f0y * 1e6 << " | " << pct(f0t / f0y - 1) << " | " << pct(half)
       << " | " << pct(full) << " |\n";
  }
  md << "\nThe circular meridian is close to the exact profile near contact, where the bridge is short, so the "
        "gorge-method forces agree to a few per cent there; it is poorest near rupture, and the toroid's fold (its "
        "rupture distance) comes well before the exact one. The force curves therefore part near the toroid's "
        "rupture, where its force falls steeply to the fold while the exact bridge is still far from its own.\n";
  // Bounds: a few per cent at contact is the toroid's known quality (Gras et al. 2011 at
  // constant suction); the rupture distance and the curve near rupture are reported, with
  // bounds that flag a regression, not a tuned agreement.
  suite.check_below("bridge.toroidal.contact-force-vs-young-laplace", worst_f0, 0.05, "relative",
                    "largest |F_toroidal(0) / F_YL(0) - 1| over 20-700 kPa");
  suite.check_below("bridge.toroidal.force-vs-young-laplace", worst_half, 0.10, "relative",
                    "largest |F_toroidal / F_YL - 1| over 20-700 kPa, 0-0.5 D_rup,toroidal; to 0.95 D_rup: " +
                        pct(worst_full));
  suite.check_below("bridge.toroidal.rupture-vs-young-laplace", worst_rupture, 0.25, "relative",
                    "largest |D_rup,toroidal / D_rup,YL - 1| over 20-700 kPa (the toroid ruptures early)");
  suite.section("Toroidal against Young-Laplace", md.str());
}

// The toroid written out independently of the model's own solution, parameterised by
// its neck radius r_int rather than by the filling angle the model solves for (audit
// 22: a toroid with its tension term 2 % too large passed every other bridge check, the
// Young-Laplace bounds being a few per cent wide). Eq. (2) gives the meridian radius
// r_ext = 1 / (S/T + 1/r_int); the meridian circle's centre is at r_int + r_ext from the
// axis; a sphere of radius R_i meeting that circle at contact angle theta has its centre
// at rho_i^2 = R_i^2 + r_ext^2 + 2 R_i r_ext cos(theta) from the circle's centre (the
// law of cosines at the contact point), so at L_i = sqrt(rho_i^2 - (r_int + r_ext)^2)
// from the neck plane: D(r_int) = L_1 + L_2 - R_1 - R_2, explicit. Eq. (3) gives the
// force at the neck. D(r_int) rises from 0 (r_int -> 0) to its maximum, the rupture
// distance (the toroid's fold), and falls to 0 again at the touching bridge; the model's
// bridges are the larger-neck branch.
struct ClosedFormToroid {
  double S, theta, r1, r2;
  double gap(double r_int) const {
    const double r_ext = 1.0 / (S / T + 1.0 / r_int), yc = r_int + r_ext, c = std::cos(theta);
    auto L = [&](double r) { return std::sqrt(r * r + r_ext * r_ext + 2.0 * r * r_ext * c - yc * yc); };
    return L(r1) + L(r2) - r1 - r2;
  }
  double force(double r_int) const { return S * PI * r_int * r_int + T * 2.0 * PI * r_int; }
  // The neck of the touching bridge (D = 0 on the larger-neck branch) and of the fold.
  double touching_neck() const {
    double lo = 1e-3 * std::min(r1, r2), hi = std::min(r1, r2);
    while (gap(hi) >= 0 || std::isnan(gap(hi))) hi *= 0.999;  // hi: past D = 0
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > 0 ? lo : hi) = mid;
    }
    return lo;
  }
  double fold_neck(double r0) const {
    double a = 1e-6 * r0, b = r0;  // golden section: D(r_int) is unimodal on (0, r0)
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 200; ++i) {
      const double x1 = b - g * (b - a), x2 = a + g * (b - a);
      (gap(x1) < gap(x2) ? a : b) = gap(x1) < gap(x2) ? x1 : x2;
    }
    return 0.5 * (a + b);
  }
};

void toroidal_closed_form(Suite& suite) {
  double worst_f = 0, worst_d = 0;
  int bridges = 0;
  const struct {
    double r1, r2;
    std::vector<std::string> sets;
  } pairs[] = {{R, R, {}}, {R, R, {"solver=paper"}}, {0.9e-5, 1.1e-5, {"radius_rule=exact"}}};
  for (double S : paper_suctions)
    for (double theta_deg : {0.0, 30.0})
      for (const auto& pr : pairs) {
        const ClosedFormToroid cf{S, theta_deg * PI / 180.0, pr.r1, pr.r2};
        auto m = make_bridge("toroidal", pr.sets, S, T, theta_deg, std::min(pr.r1, pr.r2), std::max(pr.r1, pr.r2));
        const auto p = m->pair(pr.r1, pr.r2);
        const double r0 = cf.touching_neck(), rf = cf.fold_neck(r0);
        worst_d = std::max(worst_d, std::fabs(p.rupture_distance / cf.gap(rf) - 1));
        // From 0.99 of the rupture distance (the fold's own ill-conditioning aside) to contact.
        for (int k = 1; k <= 20; ++k) {
          const double r_int = rf + (r0 - rf) * (0.05 + 0.95 * k / 20.0);
          const double D = std::max(0.0, cf.gap(r_int));
          worst_f = std::max(worst_f, std::fabs(m->evaluate(p, D).force / cf.force(r_int) - 1));
          ++bridges;
        }
      }
  const std::string where = std::to_string(bridges) +
                            " bridges: 20-700 kPa, theta 0 and 30 deg, R1 = R2 = 0.01 mm (gsl and the paper iteration) "
                            "and 0.009/0.011 mm (radius_rule=exact), from ~0.99 D_rup to contact";
  suite.check_below("bridge.toroidal.force-vs-closed-form", worst_f, 1e-9, "relative",
                    "largest |F / F_closed - 1| against the toroid parameterised by its neck radius (Eqs. 2-3, "
                    "the geometry written out), " + where);
  suite.check_below("bridge.toroidal.rupture-vs-closed-form", worst_d, 1e-9, "relative",
                    "largest |D_rup / max_r D(r_int) - 1|, the same pairs");
}

void paper_figure3(Suite& suite) {
  const int n = suite.quick() ? 25 : 60;
  std::vector<std::vector<double>> rows;
  for (double S : paper_suctions) {
    for (const char* model : {"toroidal", "young-laplace"}) {
      auto m = make_bridge(model, {}, S, T, 0, R, R);
      const auto p = m->pair(R, R);
      for (int i = 0; i <= n; ++i) {
        // Denser toward rupture, where the force falls steeply to the fold.
        const double x = 1.0 - static_cast<double>(i) / n;
        const double D = i == n ? p.rupture_distance : p.rupture_distance * (1.0 - x * x);
        rows.push_back({S, model[0] == 't' ? 0.0 : 1.0, D, m->evaluate(p, D).force});
      }
    }
  }
  suite.write_csv("fig3a_force_vs_gap.csv", {"suction", "model", "gap", "force"}, rows);
  rows.clear();
  const int ns = suite.quick() ? 12 : 30;
  double prev_t = 1e9, prev_y = 1e9;
  bool decreasing = true;
  for (int i = 0; i <= ns; ++i) {
    const double S = 10e3 * std::pow(100.0, static_cast<double>(i) / ns);  // 10 kPa .. 1 MPa
    const double dt = make_bridge("toroidal", {}, S, T, 0, R, R)->rupture_distance(R, R);
    const double dy = make_bridge("young-laplace", {}, S, T, 0, R, R)->rupture_distance(R, R);
    decreasing = decreasing && dt < prev_t && dy < prev_y;
    prev_t = dt;
    prev_y = dy;
    rows.push_back({S, dt, dy});
  }
  suite.write_csv("fig3b_rupture_vs_suction.csv", {"suction", "toroidal", "young_laplace"}, rows);
  suite.check_true("bridge.figure3.rupture-decreases-with-suction", decreasing,
                   "rupture distance strictly decreasing over 10 kPa-1 MPa for toroidal and Young-Laplace");
  suite.plot("fig3a_force_vs_gap.png", R"PY(
d = load('fig3a_force_vs_gap.csv')
fig, ax = plt.subplots(figsize=(6.5, 4.5))
cols = plt.rcParams['axes.prop_cycle'].by_key()['color']
for k, S in enumerate(sorted(set(d['suction']))):
    for model, ls in ((0.0, '-'), (1.0, '--')):
        idx = [i for i in range(len(d['gap'])) if d['suction'][i] == S and d['model'][i] == model]
        ax.plot([d['gap'][i] * 1e6 for i in idx], [d['force'][i] * 1e6 for i in idx], ls, color=cols[k % len(cols)],
                label=('%g kPa' % (S / 1e3)) if model == 0.0 else None)
ax.set_xlabel('separation distance D [um]'); ax.set_ylabel('capillary force [uN]')
ax.set_title('Fig. 3(a): R1 = R2 = 0.01 mm, T = 0.073 N/m, theta = 0\nsolid: toroidal, dashed: Young-Laplace')
ax.legend(); ax.grid(alpha=0.3)
)PY");
  suite.plot("fig3b_rupture_vs_suction.png", R"PY(
d = load('fig3b_rupture_vs_suction.csv')
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.semilogx([s / 1e3 for s in d['suction']], [x * 1e6 for x in d['toroidal']], 'o-', label='toroidal')
ax.semilogx([s / 1e3 for s in d['suction']], [x * 1e6 for x in d['young_laplace']], 's--', label='Young-Laplace')
ax.set_xlabel('suction S [kPa]'); ax.set_ylabel('rupture distance [um]')
ax.set_title('Fig. 3(b): rupture distance, R1 = R2 = 0.01 mm'); ax.legend(); ax.grid(alpha=0.3, which='both')
)PY");
}

void paper_iteration(Suite& suite) {
  // The paper's conditions (20-700 kPa, diameters 0.018-0.022 mm) at contact angles
  // from 0 to 75 deg, 40 gaps from contact to rupture: the paper iteration must answer
  // everywhere, converged, and find the root finder's bridge to its tolerance. The
  // last gap is 0.999 D_rup: within a few ulps of the fold the gap equation fixes the
  // filling angle only to sqrt(eps) ~ 1e-8 for any solver.
  double worst_angle = 0, worst_force = 0;
  int evals = 0, refused = 0, max_it = 0;
  for (double S : paper_suctions) {
    for (double theta : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0}) {
      for (const auto& [r1, r2] : {std::pair{R, R}, std::pair{0.9e-5, 1.1e-5}}) {
        auto gsl = make_bridge("toroidal", {}, S, T, theta, r1, r2);
        auto paper = make_bridge("toroidal", {"solver=paper"}, S, T, theta, r1, r2);
        const auto p = gsl->pair(r1, r2);
        for (int i = 0; i < 40; ++i) {
          const double D = 0.999 * p.rupture_distance * i / 39.0;
          ++evals;
          try {
            const auto a = gsl->evaluate(p, D), b = paper->evaluate(p, D);
            if (!b.converged) ++refused;
            max_it = std::max(max_it, b.iterations);
            worst_angle = std::max(worst_angle, std::fabs(b.filling_angle_1 / a.filling_angle_1 - 1));
            worst_force = std::max(worst_force, std::fabs(b.force / a.force - 1));
          } catch (const BridgeError&) {
            ++refused;
          }
        }
      }
    }
  }
  const std::string where = std::to_string(evals) + " bridges: 20-700 kPa, theta 0-75 deg, R1 = R2 = 0.01 mm and "
                            "0.009/0.011 mm, 40 gaps from 0 to 0.999 D_rup";
  suite.check_below("bridge.toroidal.paper-iteration-refused", refused, 0, "count",
                    "bridges the paper iteration did not answer converged, of " + where);
  suite.check_below("bridge.toroidal.paper-iteration-vs-gsl", worst_angle, 2e-12, "relative",
                    "largest filling-angle difference to the root finder (both at tolerance 1e-12), " + where +
                        ", most iterations " + std::to_string(max_it));
  suite.check_below("bridge.toroidal.paper-iteration-force-vs-gsl", worst_force, 1e-9, "relative",
                    "largest force difference to the root finder, same bridges");
}

void radius_rule(Suite& suite) {
  // The paper's narrowest and widest pair: diameters 0.018 and 0.022 mm.
  const double r1 = 0.9e-5, r2 = 1.1e-5;
  double worst_f = 0, worst_d = 0;
  for (double S : paper_suctions) {
    auto eff = make_bridge("toroidal", {}, S, T, 0, r1, r2);
    auto ex = make_bridge("toroidal", {"radius_rule=exact"}, S, T, 0, r1, r2);
    const auto pe = eff->pair(r1, r2), px = ex->pair(r1, r2);
    worst_d = std::max(worst_d, std::fabs(pe.rupture_distance / px.rupture_distance - 1));
    for (int i = 0; i < 10; ++i) {
      const double D = 0.95 * std::min(pe.rupture_distance, px.rupture_distance) * i / 9.0;
      worst_f = std::max(worst_f, std::fabs(eff->evaluate(pe, D).force / ex->evaluate(px, D).force - 1));
    }
  }
  suite.check_below("bridge.toroidal.effective-radius-force-error", worst_f, 0.01, "relative",
                    "R1 = 0.009 mm, R2 = 0.011 mm, 20-700 kPa: effective-radius rule against the exact two-sphere "
                    "toroid (the paper calls the error negligible)");
  suite.check_below("bridge.toroidal.effective-radius-rupture-error", worst_d, 0.01, "relative",
                    "same pair: rupture distance");
}

void tabulated_error(Suite& suite) {
  double worst = 0, reported = 0;
  for (double S : paper_suctions) {
    auto tab = make_bridge("tabulated", {}, S, T, 0, 0.9e-5, 1.1e-5);
    auto src = make_bridge("toroidal", {}, S, T, 0, 0.9e-5, 1.1e-5);
    reported = std::max(reported, tab->measured_force_error());
    for (double r : {0.9e-5, 0.93e-5, 1.0e-5, 1.04e-5, 1.1e-5}) {
      const auto pt = tab->pair(r, r), ps = src->pair(r, r);
      for (int i = 0; i < 101; ++i) {
        const double D = ps.rupture_distance * i / 101.0;
        worst = std::max(worst, std::fabs(tab->force(pt, D) / src->evaluate(ps, D).force - 1));
      }
    }
  }
  suite.check_below("bridge.tabulated.max-error-vs-source", worst, 1e-6, "relative",
                    "default resolution (refined to max_error 1e-7) over 0.009-0.011 mm, 20-700 kPa, 101 gaps per "
                    "radius; largest error reported by the table itself: " + sci(reported));

  // A polydisperse scene: radii R to 100 R. Pairs (R, r) and (r, r) cover effective
  // radii from R to 100 R (the (R, 100 R) pair's is 1.98 R).
  const double ratio = 100;
  double worst_d = 0, worst_f = 0, logged = 0;
  for (double S : {20e3, 100e3, 700e3}) {
    auto tab = make_bridge("tabulated", {}, S, T, 0, R, ratio * R);
    auto src = make_bridge("toroidal", {}, S, T, 0, R, ratio * R);
    logged = std::max(logged, tab->measured_force_error());
    const int nr = suite.quick() ? 12 : 40;
    for (int k = 0; k <= nr; ++k) {
      const double r = R * std::pow(ratio, static_cast<double>(k) / nr);
      for (const auto& [a, b] : {std::pair{R, r}, std::pair{r, r}}) {
        const auto pt = tab->pair(a, b), ps = src->pair(a, b);
        worst_d = std::max(worst_d, std::fabs(pt.rupture_distance / ps.rupture_distance - 1));
        for (int i = 0; i <= 50; ++i) {
          const double D = 0.99 * ps.rupture_distance * i / 50.0;
          worst_f = std::max(worst_f, std::fabs(tab->force(pt, D) / src->evaluate(ps, D).force - 1));
        }
      }
    }
  }
  suite.check_below("bridge.tabulated.polydisperse-rupture-vs-source", worst_d, 1e-6, "relative",
                    "radii 0.01-1 mm (R2/R1 = 100), 20, 100, 700 kPa, default resolution: rupture distance of pairs "
                    "(R, r) and (r, r) across the range");
  suite.check_below("bridge.tabulated.polydisperse-force-vs-source", worst_f, 1e-6, "relative",
                    "same pairs, 51 gaps from 0 to 0.99 D_rup; largest force error the tables logged: " +
                        sci(logged));
}

// Issue 11, item 3: the per-pair representations against what they replace, the
// same model evaluated the old way: the toroid's Newton start from its per-pair
// series against the bracketed root (both to the solver's 1e-12 tolerance), and the
// table's per-pair Chebyshev series against its two-dimensional stencil.
void per_pair_representations(Suite& suite) {
  double worst_start = 0, worst_series = 0;
  int newton_evals = 0, bracket_evals = 0, n = 0;
  for (double S : paper_suctions) {
    auto series = make_bridge("toroidal", {}, S, T, 0, 0.9e-5, 1.1e-5);
    auto bracket = make_bridge("toroidal", {"start=bracket"}, S, T, 0, 0.9e-5, 1.1e-5);
    auto exact = make_bridge("toroidal", {"radius_rule=exact"}, S, T, 0, 0.9e-5, 1.1e-5);
    auto exact_bracket = make_bridge("toroidal", {"radius_rule=exact", "start=bracket"}, S, T, 0, 0.9e-5, 1.1e-5);
    auto tab = make_bridge("tabulated", {}, S, T, 0, 0.9e-5, 1.1e-5);
    auto stencil = make_bridge("tabulated", {"evaluation=stencil"}, S, T, 0, 0.9e-5, 1.1e-5);
    for (const auto& [a, b] : {std::pair{0.9e-5, 0.9e-5}, std::pair{0.93e-5, 1.07e-5}, std::pair{1.1e-5, 0.95e-5}}) {
      const auto ps = series->pair(a, b), pb = bracket->pair(a, b);
      const auto pe = exact->pair(a, b), peb = exact_bracket->pair(a, b);
      const auto pt = tab->pair(a, b), pst = stencil->pair(a, b);
      for (int i = 0; i <= 100; ++i) {
        const double D = ps.rupture_distance * i / 100.0;
        const BridgeState s1 = series->evaluate(ps, D), s2 = bracket->evaluate(pb, D);
        worst_start = std::max(worst_start, std::fabs(s1.force / s2.force - 1));
        newton_evals += s1.iterations;
        bracket_evals += s2.iterations;
        ++n;
        const double De = pe.rupture_distance * i / 100.0;
        worst_start = std::max(worst_start, std::fabs(exact->evaluate(pe, De).force / exact_bracket->evaluate(peb, De).force - 1));
        const double Dt = pt.rupture_distance * i / 100.0;
        worst_series = std::max(worst_series, std::fabs(tab->force(pt, Dt) / stencil->force(pst, Dt) - 1));
      }
    }
  }
  suite.check_below("bridge.toroidal.series-start-vs-bracket", worst_start, 1e-10, "relative",
                    "force, 20-700 kPa, three pairs in 0.009-0.011 mm, effective and exact radius rules, 101 gaps to "
                    "rupture; gap evaluations per bridge: " + sci(static_cast<double>(newton_evals) / n) +
                        " (series start) against " + sci(static_cast<double>(bracket_evals) / n) + " (bracket)");
  suite.check_below("bridge.tabulated.series-vs-stencil", worst_series, 2e-7, "relative",
                    "the same table evaluated by its per-pair Chebyshev series and by its 4 x 4 stencil, same pairs "
                    "and gaps (each is within max_error 1e-7 of the source)");
}

}  // namespace

void bridge_checks(Suite& suite) {
  small_bridge_limit(suite);
  toroidal_vs_young_laplace(suite);
  toroidal_closed_form(suite);
  paper_figure3(suite);
  paper_iteration(suite);
  radius_rule(suite);
  tabulated_error(suite);
  per_pair_representations(suite);
  bridge_stability_checks(suite);
}

}  // namespace pendular::verification
