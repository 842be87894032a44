#include "tabulated.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pendular/error.hpp"
#include "pendular/registry.hpp"

namespace pendular::bridge {

PENDULAR_REGISTER_PLUGIN(BridgeModel, TabulatedBridge, "tabulated")

namespace {

// Weights of the 4-point Lagrange stencil at nodes -1, 0, 1, 2 for 0 <= t <= 1.
inline void cubic_weights(double t, double w[4]) {
  const double tm1 = t - 1.0, tm2 = t - 2.0, tp1 = t + 1.0;
  w[0] = -t * tm1 * tm2 / 6.0;
  w[1] = tp1 * tm1 * tm2 / 2.0;
  w[2] = -tp1 * t * tm2 / 2.0;
  w[3] = tp1 * t * tm1 / 6.0;
}

// Stencil base and offset for position x (in node units) on n nodes: base in
// [0, n-4] so that all four nodes exist; t = x - (base + 1) may lie in [-1, 2] at
// the ends, where the stencil extrapolates one cell (still 4th order).
inline void stencil(double x, int n, int& base, double& t) {
  int i = static_cast<int>(std::floor(x));
  base = std::clamp(i - 1, 0, n - 4);
  t = x - (base + 1);
}

}  // namespace

std::string TabulatedBridge::summary() {
  return "force and rupture distance tabulated from a source model on sqrt(1 - D/D_rupture), cubic interpolation";
}

std::vector<ParameterSpec> TabulatedBridge::parameters() {
  return {
      ParameterSpec::text("source").defaults_to("toroidal").described(
          "bridge model the table is computed from (one that uses the effective radius)"),
      ParameterSpec::text("source_options")
          .defaults_to("")
          .described("parameters of the source, comma-separated key=value (e.g. solver=gsl)"),
      ParameterSpec::integer("points").defaults_to(64.0).at_least(4).at_most(1e6).described(
          "table nodes from the fold to contact, uniform in sqrt(1 - D/D_rupture)"),
      ParameterSpec::integer("radius_points")
          .defaults_to(8.0)
          .at_least(4)
          .at_most(10000)
          .described("table nodes across the scene's effective-radius range (one node if it is a single radius)"),
  };
}

TabulatedBridge::TabulatedBridge(const ParameterSet& p)
    : source_name_(p.text("source")),
      source_options_(p.text("source_options")),
      points_(static_cast<int>(p.integer("points"))),
      radius_points_(static_cast<int>(p.integer("radius_points"))) {
  if (source_name_ == "tabulated" || source_name_ == "none")
    throw InputError("tabulated: source '" + source_name_ + "' is refused; allowed: a bridge model that computes "
                     "bridges (toroidal, young-laplace, or a loaded one).");
  const Registry& reg = Registry::global();
  const PluginInfo& info = reg.info("bridge", source_name_);
  std::vector<std::string> sets;
  std::stringstream ss(source_options_);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) sets.push_back(item);
  const ParameterSet sp = parse_parameter_overrides(info.parameters, sets, "tabulated source_options");
  if (sp.has("radius_rule") && sp.choice("radius_rule") != "effective")
    throw InputError("tabulated source_options radius_rule=" + sp.choice("radius_rule") +
                     " is refused; allowed: effective (the table is indexed by the effective radius).");
  source_ = reg.create<BridgeModel>(source_name_, sp);
}

void TabulatedBridge::prepare(const CapillaryConditions& c, const RadiusRange& radii) {
  if (!(radii.min > 0.0) || radii.max < radii.min)
    throw BridgeError("tabulated: the scene's radius range must be positive and ordered");
  source_->prepare(c, radii);
  r_min_ = radii.min;
  r_max_ = radii.max;
  n_r_ = (r_max_ > r_min_ * (1 + 1e-12)) ? radius_points_ : 1;
  rupture_.assign(n_r_, 0.0);
  force_.assign(static_cast<size_t>(n_r_) * points_, 0.0);
  auto radius_of = [&](double x) { return n_r_ == 1 ? r_min_ : r_min_ + (r_max_ - r_min_) * x / (n_r_ - 1); };
  auto gap_of = [&](double drup, double u) { return drup * (1.0 - u * u); };
  for (int k = 0; k < n_r_; ++k) {
    const double R = radius_of(k);
    const BridgePair p = source_->pair(R, R);
    rupture_[k] = p.rupture_distance;
    for (int j = 0; j < points_; ++j) {
      const double u = static_cast<double>(j) / (points_ - 1);
      force_[static_cast<size_t>(k) * points_ + j] = source_->evaluate(p, gap_of(p.rupture_distance, u)).force;
    }
  }
  // Measure: every cell centre in u at every radius node, and at radius cell centres
  // (if any) the u nodes and centres.
  max_force_error_ = 0.0;
  max_rupture_error_ = 0.0;
  double worst_u = 0, worst_r = 0;
  const int probes_r = n_r_ == 1 ? 1 : 2 * n_r_ - 1;
  for (int kk = 0; kk < probes_r; ++kk) {
    const double R = radius_of(0.5 * kk);
    const BridgePair ps = source_->pair(R, R);
    const BridgePair pt = pair(R, R);
    max_rupture_error_ =
        std::max(max_rupture_error_, std::fabs(pt.rupture_distance - ps.rupture_distance) / ps.rupture_distance);
    for (int jj = 0; jj < 2 * points_ - 1; ++jj) {
      if (kk % 2 == 0 && jj % 2 == 0) continue;  // a node: exact by construction
      const double u = 0.5 * jj / (points_ - 1);
      const double fs = source_->evaluate(ps, gap_of(ps.rupture_distance, u)).force;
      const double ft = force(pt, gap_of(pt.rupture_distance, u));
      const double err = std::fabs(ft - fs) / fs;
      if (err > max_force_error_) {
        max_force_error_ = err;
        worst_u = u;
        worst_r = R;
      }
    }
  }
  std::ostringstream os;
  os << "tabulated from " << source_name_ << ": " << n_r_ << " radii in [" << r_min_ << ", " << r_max_ << "] m x "
     << points_ << " points; measured max relative error: force " << max_force_error_ << " (at R = " << worst_r
     << " m, u = " << worst_u << "), rupture distance " << max_rupture_error_;
  report_ = os.str();
  spdlog::info("{}", report_);
}

double TabulatedBridge::rupture_at(double base, double t) const {
  if (n_r_ == 1) return rupture_[0];
  if (n_r_ < 4) return rupture_[0];  // unreachable: radius_points >= 4
  double w[4];
  cubic_weights(t, w);
  const int b = static_cast<int>(base);
  return w[0] * rupture_[b] + w[1] * rupture_[b + 1] + w[2] * rupture_[b + 2] + w[3] * rupture_[b + 3];
}

BridgePair TabulatedBridge::pair(double r1, double r2) const {
  const double R = 2.0 * r1 * r2 / (r1 + r2);
  if (R < r_min_ * (1 - 1e-12) || R > r_max_ * (1 + 1e-12))
    throw BridgeError("tabulated: effective radius " + std::to_string(R) + " m lies outside the table's range [" +
                      std::to_string(r_min_) + ", " + std::to_string(r_max_) +
                      "] m; the table covers the radius range given to prepare()");
  BridgePair p;
  p.r1 = r1;
  p.r2 = r2;
  if (n_r_ == 1) {
    p.aux[0] = 0;
    p.aux[1] = 0;
  } else {
    int base;
    double t;
    stencil((R - r_min_) / (r_max_ - r_min_) * (n_r_ - 1), n_r_, base, t);
    p.aux[0] = base;
    p.aux[1] = t;
  }
  p.rupture_distance = rupture_at(p.aux[0], p.aux[1]);
  p.aux[2] = 1.0 / p.rupture_distance;
  return p;
}

double TabulatedBridge::table_force(int k0, double t, double u) const {
  int jb;
  double tu;
  stencil(u * (points_ - 1), points_, jb, tu);
  double wu[4];
  cubic_weights(tu, wu);
  auto row = [&](int k) {
    const double* f = &force_[static_cast<size_t>(k) * points_ + jb];
    return wu[0] * f[0] + wu[1] * f[1] + wu[2] * f[2] + wu[3] * f[3];
  };
  if (n_r_ == 1) return row(0);
  double wr[4];
  cubic_weights(t, wr);
  return wr[0] * row(k0) + wr[1] * row(k0 + 1) + wr[2] * row(k0 + 2) + wr[3] * row(k0 + 3);
}

double TabulatedBridge::force(const BridgePair& p, double gap) const {
  gap = std::max(gap, 0.0);
  if (gap > p.rupture_distance) return 0.0;
  const double u = std::sqrt(std::max(0.0, 1.0 - gap * p.aux[2]));
  return table_force(static_cast<int>(p.aux[0]), p.aux[1], u);
}

void TabulatedBridge::force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count) const {
  // The qualified call is not virtual: the table lookup inlines into this loop.
  for (int k = 0; k < count; ++k) out[k] = TabulatedBridge::force(*pairs[k], gaps[k]);
}

BridgeState TabulatedBridge::evaluate(const BridgePair& p, double gap) const {
  BridgeState s;
  s.gap = std::max(gap, 0.0);
  s.force = force(p, gap);
  s.exists = s.gap <= p.rupture_distance;
  // The table holds forces only; the geometry is the source's business.
  s.iterations = 0;
  return s;
}

}  // namespace pendular::bridge
