#include "tabulated.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <sstream>

#include "pendular/error.hpp"
#include "pendular/numerics/chebyshev.hpp"
#include "pendular/registry.hpp"
#include "solution_branch.hpp"

namespace pendular::bridge {
namespace {
constexpr size_t kMaxTableEntries = size_t(1) << 22;  // 32 MiB of table
}  // namespace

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
  return "force and rupture distance tabulated from a source model on sqrt(1 - D/D_rupture) x ln R, cubic "
         "interpolation, error against the source measured and logged";
}

std::vector<ParameterSpec> TabulatedBridge::parameters() {
  return {
      ParameterSpec::text("source").defaults_to("toroidal").described(
          "bridge model the table is computed from (evaluated for equal spheres of the effective radius)"),
      ParameterSpec::text("source_options")
          .defaults_to("")
          .described("parameters of the source, comma-separated key=value (e.g. solver=gsl); a source with a "
                     "radius_rule is set to effective"),
      ParameterSpec::integer("points").defaults_to(0.0).at_least(0).at_most(1e6).described(
          "table nodes from the fold to contact, uniform in sqrt(1 - D/D_rupture): 0 or 4 to 1000000 (1 to 3 are "
          "refused); 0: doubled from 64 until the measured error is at most max_error"),
      ParameterSpec::integer("radius_points")
          .defaults_to(0.0)
          .at_least(0)
          .at_most(10000)
          .described("table nodes uniform in ln R across the scene's radius range (one node for a single radius): 0 or "
                     "4 to 10000 (1 to 3 are refused); 0: doubled from 4 until the measured error is at most max_error"),
      ParameterSpec::real("max_error", "1")
          .defaults_to(1e-7)
          .at_least(1e-12)
          .at_most(1e-2)
          .described("largest relative error of force and rupture distance against the source: the target of "
                     "points: 0 and radius_points: 0, and a warning if the measured error exceeds it"),
      ParameterSpec::choice("evaluation", {"series", "stencil"})
          .defaults_to("series")
          .described("series: a per-pair Chebyshev series in sqrt(1 - D/D_rupture) made from the table when the pair "
                     "enters the neighbour list (terms chosen in prepare() against the source, error logged); "
                     "stencil: the 4 x 4 cubic stencil of the two-dimensional table at every evaluation"),
  };
}

TabulatedBridge::TabulatedBridge(const ParameterSet& p)
    : source_name_(p.text("source")),
      source_options_(p.text("source_options")),
      requested_points_(static_cast<int>(p.integer("points"))),
      radius_points_(static_cast<int>(p.integer("radius_points"))),
      max_error_(p.real("max_error")),
      series_wanted_(p.choice("evaluation") == "series") {
  if (requested_points_ > 0 && requested_points_ < 4)
    throw InputError("tabulated: points = " + std::to_string(requested_points_) +
                     " is refused; allowed: 0 (refined to max_error) or an integer from 4 to 1000000.");
  if (radius_points_ > 0 && radius_points_ < 4)
    throw InputError("tabulated: radius_points = " + std::to_string(radius_points_) +
                     " is refused; allowed: 0 (refined to max_error) or an integer from 4 to 10000.");
  // The table is points x radius_points doubles: refuse what would not fit in the
  // 32 MiB the automatic refinement stops at, instead of a bad_alloc (or the kernel's
  // out-of-memory kill) later.
  if (requested_points_ > 0 && static_cast<size_t>(requested_points_) * std::max(radius_points_, 4) > kMaxTableEntries)
    throw InputError("tabulated: points = " + std::to_string(requested_points_) + " with radius_points = " +
                     std::to_string(radius_points_) + " is refused (" +
                     std::to_string(static_cast<size_t>(requested_points_) * std::max(radius_points_, 4)) +
                     " table entries); allowed: points x radius_points (radius_points 0 counts as 4) at most " +
                     std::to_string(kMaxTableEntries) + ".");
  if (source_name_ == "tabulated" || source_name_ == "none")
    throw InputError("tabulated: source '" + source_name_ + "' is refused; allowed: a bridge model that computes "
                     "bridges (toroidal, young-laplace, or a loaded one).");
  const Registry& reg = Registry::global();
  const PluginInfo& info = reg.info("bridge", source_name_);
  std::vector<std::string> sets;
  bool rule_given = false;
  std::stringstream ss(source_options_);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    rule_given = rule_given || item.rfind("radius_rule=", 0) == 0;
    sets.push_back(item);
  }
  // The table is indexed by the effective radius: a source that knows radius rules
  // uses the effective one (young-laplace defaults to the exact two-sphere meniscus).
  const bool has_rule = std::any_of(info.parameters.begin(), info.parameters.end(),
                                    [](const ParameterSpec& s) { return s.name == "radius_rule"; });
  if (has_rule && !rule_given) sets.push_back("radius_rule=effective");
  const ParameterSet sp = parse_parameter_overrides(info.parameters, sets, "tabulated source_options");
  if (sp.has("radius_rule") && sp.choice("radius_rule") != "effective")
    throw InputError("tabulated source_options radius_rule=" + sp.choice("radius_rule") +
                     " is refused; allowed: effective (the table is indexed by the effective radius).");
  source_ = reg.create<BridgeModel>(source_name_, sp);
}

namespace {
double u_gap(double rupture, double u) { return rupture * (1.0 - u * u); }
}  // namespace

TabulatedBridge::Node TabulatedBridge::compute_node(double R) const {
  Node n;
  n.radius = R;
  n.pair = source_->pair(R, R);
  if (!(n.pair.rupture_distance > 0.0) || !std::isfinite(n.pair.rupture_distance))
    throw BridgeError("tabulated: the source " + source_name_ + " gave rupture distance " +
                      num(n.pair.rupture_distance) + " m for radius " + num(R) +
                      " m; a table needs a positive one");
  n.log_rupture = std::log(n.pair.rupture_distance);
  refine_node(n, points_);
  return n;
}

// Fills node n's forces on `count` u nodes; an old grid of (count + 1) / 2 nodes is
// reused as the even nodes of the new one.
void TabulatedBridge::refine_node(Node& n, int count) const {
  std::vector<double> f(count, 0.0);
  const int old = static_cast<int>(n.force.size());
  const bool reuse = old > 0 && 2 * old - 1 == count;
  for (int j = 0; j < count; ++j) {
    if (reuse && j % 2 == 0) {
      f[j] = n.force[j / 2];
      continue;
    }
    const double u = static_cast<double>(j) / (count - 1);
    const double gap = u_gap(n.pair.rupture_distance, u);
    const BridgeState s = source_->evaluate(n.pair, gap);
    // A table must not carry a value its source could not compute.
    if (!s.converged || !std::isfinite(s.force))
      throw BridgeError("tabulated: the source " + source_name_ + " did not converge at radius " +
                        num(n.radius) + " m, gap " + num(gap) +
                        " m; the table refuses an unconverged value");
    f[j] = s.force / n.radius;
  }
  n.force = std::move(f);
}

void TabulatedBridge::install(const std::vector<Node>& nodes) {
  n_r_ = static_cast<int>(nodes.size());
  log_rupture_.assign(n_r_, 0.0);
  force_.assign(static_cast<size_t>(n_r_) * points_, 0.0);
  for (int k = 0; k < n_r_; ++k) {
    log_rupture_[k] = nodes[k].log_rupture;
    std::copy(nodes[k].force.begin(), nodes[k].force.end(), force_.begin() + static_cast<size_t>(k) * points_);
  }
}

void TabulatedBridge::measure() {
  max_force_error_ = 0.0;
  max_rupture_error_ = 0.0;
  node_force_error_ = 0.0;
  worst_u_ = worst_r_ = 0.0;
  if (probes_n_r_ != n_r_ || probes_points_ != points_) {
    // Radius positions in node units: every node (u cell centres only; the nodes
    // themselves are exact), every cell centre, and the quarter points of the two end
    // cells, where the stencil is one-sided.
    std::vector<double> xs;
    for (int k = 0; k < n_r_; ++k) {
      xs.push_back(k);
      if (k + 1 < n_r_) xs.push_back(k + 0.5);
    }
    if (n_r_ > 1) {
      for (double x : {0.25, 0.75, n_r_ - 1.75, n_r_ - 1.25}) xs.push_back(x);
    }
    probes_.clear();
    for (double x : xs) {
      ProbeRadius pr;
      pr.at_node = x == std::floor(x);
      pr.radius = n_r_ == 1 ? r_min_ : r_min_ * std::exp(log_span_ * x / (n_r_ - 1));
      pr.source_pair = source_->pair(pr.radius, pr.radius);
      for (int jj = 0; jj < 2 * points_ - 1; ++jj) {
        // A table node of a radius node is exact by construction, so not probed; the
        // series is not exact there, and these points are the one place its error is
        // not measured here (the tests and pendular verify probe other gaps).
        if (pr.at_node && jj % 2 == 0) continue;
        const double u = 0.5 * jj / (points_ - 1);
        const double gap = u_gap(pr.source_pair.rupture_distance, u);
        pr.u.push_back(u);
        pr.gap.push_back(gap);
        pr.force.push_back(source_->evaluate(pr.source_pair, gap).force);
      }
      probes_.push_back(std::move(pr));
    }
    probes_n_r_ = n_r_;
    probes_points_ = points_;
  }
  for (const ProbeRadius& pr : probes_) {
    const double R = pr.radius;
    const BridgePair& ps = pr.source_pair;
    const BridgePair pt = pair(R, R);
    max_rupture_error_ =
        std::max(max_rupture_error_, std::fabs(pt.rupture_distance - ps.rupture_distance) / ps.rupture_distance);
    for (size_t q = 0; q < pr.u.size(); ++q) {
      // At the source's gap, as a scene sees it: an error of the rupture distance
      // shifts u there, and near the fold that costs more force than the
      // interpolation itself. Within 1 % of the rupture distance (u < 0.1), where any
      // error of it is a sure miss at some gap, at the same u.
      const double u = pr.u[q];
      const double fs = pr.force[q];
      const double ft = force(pt, u >= 0.1 ? pr.gap[q] : u_gap(pt.rupture_distance, u));
      const double err = std::fabs(ft - fs) / fs;
      if (pr.at_node) node_force_error_ = std::max(node_force_error_, err);
      if (err > max_force_error_) {
        max_force_error_ = err;
        worst_u_ = u;
        worst_r_ = R;
      }
    }
  }
}

// The fewest series terms (6 to BridgePair::series_capacity; up to 7 fit in the pair's
// first cache line with its rupture distance) whose
// measured error is within max(max_error, 1.1 x the stencil's): the series is fitted
// to the table, so it cannot beat the table's own error, only add to it. None: the
// stencil serves.
void TabulatedBridge::choose_series_terms() {
  const double target = std::max(max_error_, 1.1 * stencil_force_error_);
  const double stencil_rupture = max_rupture_error_;
  for (int terms = 6; terms <= BridgePair::series_capacity; ++terms) {
    series_terms_ = terms;
    series_fit_ = numerics::ChebyshevFit(terms);
    measure();
    if (max_force_error_ <= target) return;
  }
  const double best = max_force_error_;
  series_terms_ = 0;
  measure();
  spdlog::info("tabulated: {} series terms per pair reach a force error of {:.3g} only, above {:.3g}: the "
               "two-dimensional stencil serves (rupture distance error {:.3g})",
               BridgePair::series_capacity, best, target, stencil_rupture);
}

void TabulatedBridge::prepare(const CapillaryConditions& c, const RadiusRange& radii) {
  if (!(radii.min > 0.0) || !(radii.max >= radii.min) || !std::isfinite(radii.max))
    throw BridgeError("tabulated: the scene's radius range must be positive, finite and ordered");
  source_->prepare(c, radii);
  probes_.clear();  // a second prepare() (other conditions) must not reuse the last one's
  probes_n_r_ = probes_points_ = -1;
  r_min_ = radii.min;
  r_max_ = radii.max;
  const bool single = !(r_max_ > r_min_ * (1 + 1e-12));
  log_span_ = single ? 0.0 : std::log(r_max_ / r_min_);
  auto radius_of = [&](int k, int n) { return n == 1 ? r_min_ : r_min_ * std::exp(log_span_ * k / (n - 1)); };
  // Automatic resolution: double the u nodes (n -> 2n - 1, the old ones kept) while
  // the error at the radius nodes (interpolation in u alone) misses the target, then
  // the radius nodes while the rupture distance or the force between them does. A
  // doubling that does not halve the error has met the source's own noise: stop.
  const bool auto_u = requested_points_ == 0, auto_r = radius_points_ == 0 && !single;
  points_ = auto_u ? 64 : requested_points_;
  series_terms_ = 0;  // the table is refined with the stencil; the series is fitted to it after
  int n = single ? 1 : (radius_points_ > 0 ? radius_points_ : 4);
  std::vector<Node> nodes;
  for (int k = 0; k < n; ++k) nodes.push_back(compute_node(radius_of(k, n)));
  install(nodes);
  measure();
  constexpr size_t max_entries = kMaxTableEntries;
  bool u_done = !auto_u, r_done = !auto_r;
  while (!(u_done && r_done)) {
    if (!u_done && node_force_error_ > max_error_) {
      const int m = 2 * points_ - 1;
      if (static_cast<size_t>(m) * n > max_entries) break;
      const double before = node_force_error_;
      points_ = m;
      for (auto& node : nodes) refine_node(node, m);
      install(nodes);
      measure();
      if (node_force_error_ > 0.5 * before) u_done = true;
      continue;
    }
    u_done = true;
    if (!r_done && (max_rupture_error_ > max_error_ || max_force_error_ > max_error_)) {
      const int m = 2 * n - 1;
      if (static_cast<size_t>(m) * points_ > max_entries) break;
      const double before = std::max(max_rupture_error_, max_force_error_);
      std::vector<Node> finer;
      for (int k = 0; k < m; ++k) finer.push_back(k % 2 == 0 ? std::move(nodes[k / 2]) : compute_node(radius_of(k, m)));
      nodes = std::move(finer);
      n = m;
      install(nodes);
      measure();
      if (std::max(max_rupture_error_, max_force_error_) > 0.5 * before) r_done = true;
      continue;
    }
    r_done = true;
  }
  stencil_force_error_ = max_force_error_;
  if (series_wanted_) choose_series_terms();
  std::ostringstream os;
  os << "tabulated from " << source_name_ << ": " << n_r_ << " radii uniform in ln R over [" << r_min_ << ", "
     << r_max_ << "] m x " << points_
     << " points; measured max relative error over that range: force (at the source's gap; within 1 % of rupture at "
        "the same u) "
     << max_force_error_ << " (at R = " << worst_r_ << " m, u = " << worst_u_ << "), rupture distance "
     << max_rupture_error_;
  if (series_terms_ > 0)
    os << "; evaluated per pair by a " << series_terms_ << "-term Chebyshev series in u (the stencil's own force error "
       << stencil_force_error_ << ")";
  else
    os << "; evaluated by the 4 x 4 stencil";
  report_ = os.str();
  spdlog::info("{}", report_);
  if (max_force_error_ > max_error_ || max_rupture_error_ > max_error_) {
    // Where both axes were refined automatically, "set them to 0" is no advice: the
    // refinement stopped because a doubling no longer halved the error (the source's
    // own noise) or the table reached its size limit; say so (audit session 23).
    const std::string advice =
        auto_u && (auto_r || single)
            ? fmt::format("the automatic refinement (points: 0, radius_points: 0) stopped at {} points x {} radii, "
                          "where a doubling no longer halved the error (the source's own noise, a few 1e-8 near the "
                          "fold) or the table reached its {} entries: raise max_error",
                          points_, n_r_, kMaxTableEntries)
            : std::string("set points and radius_points to 0 (automatic) or larger, or raise max_error");
    spdlog::warn("tabulated: the measured error exceeds max_error = {:g}: force {:.3g}, rupture distance {:.3g}; {}",
                 max_error_, max_force_error_, max_rupture_error_, advice);
  }
}

BridgePair TabulatedBridge::pair(double r1, double r2) const {
  const double R = 2.0 * r1 * r2 / (r1 + r2);
  if (!(R >= r_min_ * (1 - 1e-12) && R <= r_max_ * (1 + 1e-12)))
    throw BridgeError("tabulated: effective radius " + num(R) + " m lies outside the table's range [" + num(r_min_) +
                      ", " + num(r_max_) + "] m; the table covers the radius range given to prepare()");
  BridgePair p;
  p.r1 = r1;
  p.r2 = r2;
  double log_rupture = log_rupture_[0];
  if (n_r_ > 1) {
    int base;
    double t;
    stencil(std::log(R / r_min_) / log_span_ * (n_r_ - 1), n_r_, base, t);
    p.aux[0] = base;
    p.aux[1] = t;
    double w[4];
    cubic_weights(t, w);
    log_rupture = w[0] * log_rupture_[base] + w[1] * log_rupture_[base + 1] + w[2] * log_rupture_[base + 2] +
                  w[3] * log_rupture_[base + 3];
  }
  p.rupture_distance = std::exp(log_rupture);
  p.aux[2] = 1.0 / p.rupture_distance;
  p.aux[3] = R;
  if (series_terms_ > 0) {
    // The table at this pair's radius, once: the force at the Chebyshev nodes in u.
    const int n = series_terms_;
    double values[BridgePair::series_capacity];
    for (int k = 0; k < n; ++k)
      values[k] = R * table_force(static_cast<int>(p.aux[0]), p.aux[1], series_fit_.node(k));
    series_fit_.fit(values, p.series);
    p.series_terms = n;
  }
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
  if (p.series_terms > 0)
    return numerics::chebyshev_value(p.series, p.series_terms, std::sqrt(std::max(0.0, 1.0 - gap / p.rupture_distance)));
  const double u = std::sqrt(std::max(0.0, 1.0 - gap * p.aux[2]));
  return p.aux[3] * table_force(static_cast<int>(p.aux[0]), p.aux[1], u);
}

namespace {
// The per-pair series of N terms over a chunk: the square roots first (independent,
// vectorisable), then the recurrences with N known at compile time, unrolled, so that
// the recurrences of successive pairs overlap (each alone is a chain of dependent
// operations).
template <int N>
void series_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count) {
  double u[64];
  for (int b = 0; b < count; b += 64) {
    const int m = std::min(64, count - b);
    for (int k = 0; k < m; ++k) {
      // Only the pair's first cache line: the rupture distance and the first terms.
      const BridgePair& p = *pairs[b + k];
      const double gap = std::max(gaps[b + k], 0.0);
      u[k] = gap > p.rupture_distance ? -1.0 : std::sqrt(std::max(0.0, 1.0 - gap / p.rupture_distance));
    }
    for (int k = 0; k < m; ++k)
      out[b + k] = u[k] < 0.0 ? 0.0 : numerics::chebyshev_value<N>(pairs[b + k]->series, N, u[k]);
  }
}
}  // namespace

int TabulatedBridge::record_bytes_per_evaluation() const {
  if (series_terms_ == 0) return BridgeModel::record_bytes_per_evaluation();
  return static_cast<int>(offsetof(BridgePair, series) + series_terms_ * sizeof(double));
}

void TabulatedBridge::force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count) const {
  // Every pair this model made after prepare() carries series_terms_ terms (pair()
  // refuses radii before it): the batch reads no per-pair count, which lies on a cache
  // line the series does not need.
  switch (series_terms_) {
    case 6: return series_batch<6>(pairs, gaps, out, count);
    case 7: return series_batch<7>(pairs, gaps, out, count);
    case 8: return series_batch<8>(pairs, gaps, out, count);
    case 9: return series_batch<9>(pairs, gaps, out, count);
    case 10: return series_batch<10>(pairs, gaps, out, count);
    case 11: return series_batch<11>(pairs, gaps, out, count);
    case 12: return series_batch<12>(pairs, gaps, out, count);
    case 13: return series_batch<13>(pairs, gaps, out, count);
    case 14: return series_batch<14>(pairs, gaps, out, count);
    case 15: return series_batch<15>(pairs, gaps, out, count);
    case 16: return series_batch<16>(pairs, gaps, out, count);
    default: break;
  }
  // The qualified call is not virtual: the lookup inlines into this loop.
  for (int k = 0; k < count; ++k) out[k] = TabulatedBridge::force(*pairs[k], gaps[k]);
}

BridgeState TabulatedBridge::evaluate(const BridgePair& p, double gap) const {
  BridgeState s;
  s.gap = std::max(gap, 0.0);
  s.force = force(p, gap);
  s.exists = s.gap <= p.rupture_distance;
  // The table holds forces only; the geometry is the source's business (said so, not
  // left at zero: a bridge with a force and no volume is no bridge).
  s.has_geometry = false;
  s.iterations = 0;
  return s;
}

}  // namespace pendular::bridge
