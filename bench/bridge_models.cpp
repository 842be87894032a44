// Speed against accuracy of the bridge models: nanoseconds per force evaluation
// (pair constants precomputed, as in a scene) for every model, solver and table
// resolution, with counters for the error against the exact Young-Laplace bridge
// over a stated grid (measured once per benchmark, outside the timed loop):
//   suctions 20, 50, 100, 200, 300, 700 kPa; R1 = R2 = 0.01 mm; T = 0.073 N/m;
//   theta = 0; 20 gaps from 0 to 0.95 x the smaller of the two rupture distances.
// Run: bench/bridge-speed-accuracy.sh (prints the README table).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "pendular/bridge_model.hpp"
#include "pendular/logging.hpp"
#include "pendular/registry.hpp"

namespace pendular {
int builtin_plugins_anchor();
}

namespace {

using pendular::BridgeModel;
constexpr double T = 0.073, R = 1e-5;
const std::vector<double> suctions = {20e3, 50e3, 100e3, 200e3, 300e3, 700e3};

std::unique_ptr<BridgeModel> make(const std::string& name, const std::vector<std::string>& sets, double S) {
  const auto& reg = pendular::Registry::global();
  auto m = reg.create<BridgeModel>(name, pendular::parse_parameter_overrides(reg.info("bridge", name).parameters, sets, "--set"));
  m->prepare({S, T, 0.0}, {R, R});
  return m;
}

struct Accuracy {
  double force = 0, rupture = 0;
};

Accuracy accuracy_vs_young_laplace(const std::string& name, const std::vector<std::string>& sets) {
  static std::map<double, std::unique_ptr<BridgeModel>> yl;
  Accuracy a;
  for (double S : suctions) {
    if (!yl.count(S)) yl[S] = make("young-laplace", {}, S);
    auto m = make(name, sets, S);
    const auto pm = m->pair(R, R), py = yl[S]->pair(R, R);
    a.rupture = std::max(a.rupture, std::fabs(pm.rupture_distance / py.rupture_distance - 1));
    const double dmax = 0.95 * std::min(pm.rupture_distance, py.rupture_distance);
    for (int i = 0; i < 20; ++i) {
      const double D = dmax * i / 19.0;
      a.force = std::max(a.force, std::fabs(m->force(pm, D) / yl[S]->evaluate(py, D).force - 1));
    }
  }
  return a;
}

void BM_force(benchmark::State& state, std::string name, std::vector<std::string> sets) {
  pendular::builtin_plugins_anchor();
  // stderr: stdout carries the JSON report. Errors only: the coarse tables below
  // warn, as they should, that they miss the default max_error.
  pendular::setup_logging("error");
  // Google Benchmark calls this function several times; measure the accuracy once.
  static std::map<std::string, Accuracy> cache;
  std::string key = name;
  for (const auto& s : sets) key += "," + s;
  if (!cache.count(key)) cache[key] = accuracy_vs_young_laplace(name, sets);
  const Accuracy acc = cache[key];
  auto m = make(name, sets, 100e3);
  const auto pair = m->pair(R, R);
  double gaps[64];
  for (int i = 0; i < 64; ++i) gaps[i] = pair.rupture_distance * ((i * 37) % 64) / 64.0;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m->force(pair, gaps[k]));
    k = (k + 1) & 63;
  }
  state.counters["max_force_err_vs_yl"] = acc.force;
  state.counters["rupture_err_vs_yl"] = acc.rupture;
  state.counters["err_vs_source"] = m->measured_force_error();
}

// A polydisperse scene's table: radii from R to 100 R (the radius axis in use), 16
// pairs of different effective radii in turn. Counters: the largest relative error
// of the force (21 gaps, 0 to 0.95 D_rup) and of the rupture distance against the
// source over 200 effective radii spread over the range, and what the table logged.
void BM_force_polydisperse(benchmark::State& state, std::vector<std::string> sets) {
  pendular::builtin_plugins_anchor();
  pendular::setup_logging("error");
  const auto& reg = pendular::Registry::global();
  const double S = 100e3, ratio = 100.0;
  auto m = reg.create<BridgeModel>("tabulated",
                                   pendular::parse_parameter_overrides(reg.info("bridge", "tabulated").parameters, sets, "--set"));
  m->prepare({S, T, 0.0}, {R, ratio * R});
  auto src = make("toroidal", {}, S);
  double force_err = 0, rupture_err = 0;
  for (int k = 0; k < 200; ++k) {
    const double r = R * std::pow(ratio, (k + 0.5) / 200.0);
    const auto pt = m->pair(r, r), ps = src->pair(r, r);
    rupture_err = std::max(rupture_err, std::fabs(pt.rupture_distance / ps.rupture_distance - 1));
    for (int i = 0; i <= 20; ++i) {
      const double D = 0.95 * ps.rupture_distance * i / 20.0;
      force_err = std::max(force_err, std::fabs(m->force(pt, D) / src->evaluate(ps, D).force - 1));
    }
  }
  std::vector<pendular::BridgePair> pairs;
  for (int k = 0; k < 16; ++k) pairs.push_back(m->pair(R, R * std::pow(ratio, k / 15.0)));
  double gaps[64];
  for (int i = 0; i < 64; ++i) gaps[i] = ((i * 37) % 64) / 64.0;
  int k = 0;
  for (auto _ : state) {
    const auto& p = pairs[k & 15];
    benchmark::DoNotOptimize(m->force(p, gaps[k & 63] * p.rupture_distance));
    k = (k + 1) & 1023;
  }
  state.counters["force_err_vs_source"] = force_err;
  state.counters["rupture_err_vs_source"] = rupture_err;
  state.counters["err_vs_source"] = m->measured_force_error();
}

void BM_pair_constants(benchmark::State& state, std::string name, std::vector<std::string> sets) {
  pendular::builtin_plugins_anchor();
  auto m = make(name, sets, 100e3);
  for (auto _ : state) benchmark::DoNotOptimize(m->pair(R, R).rupture_distance);
}

}  // namespace

BENCHMARK_CAPTURE(BM_force, toroidal_gsl, std::string("toroidal"), std::vector<std::string>{});
BENCHMARK_CAPTURE(BM_force, toroidal_gsl_bracket, std::string("toroidal"), std::vector<std::string>{"start=bracket"});
BENCHMARK_CAPTURE(BM_force, toroidal_paper, std::string("toroidal"), std::vector<std::string>{"solver=paper"});
BENCHMARK_CAPTURE(BM_force, young_laplace, std::string("young-laplace"), std::vector<std::string>{});
BENCHMARK_CAPTURE(BM_force, tabulated_toroidal_16, std::string("tabulated"), std::vector<std::string>{"points=16"});
BENCHMARK_CAPTURE(BM_force, tabulated_toroidal_32, std::string("tabulated"), std::vector<std::string>{"points=32"});
BENCHMARK_CAPTURE(BM_force, tabulated_toroidal_64, std::string("tabulated"), std::vector<std::string>{"points=64"});
BENCHMARK_CAPTURE(BM_force, tabulated_toroidal_64_stencil, std::string("tabulated"),
                  std::vector<std::string>{"points=64", "evaluation=stencil"});
BENCHMARK_CAPTURE(BM_force, tabulated_toroidal_256, std::string("tabulated"), std::vector<std::string>{"points=256"});
BENCHMARK_CAPTURE(BM_force, tabulated_young_laplace_16, std::string("tabulated"),
                  std::vector<std::string>{"source=young-laplace", "points=16"});
BENCHMARK_CAPTURE(BM_force, tabulated_young_laplace_64, std::string("tabulated"),
                  std::vector<std::string>{"source=young-laplace", "points=64"});
BENCHMARK_CAPTURE(BM_force_polydisperse, tabulated_toroidal_radii_1_to_100, std::vector<std::string>{});
BENCHMARK_CAPTURE(BM_pair_constants, toroidal, std::string("toroidal"), std::vector<std::string>{});
BENCHMARK_CAPTURE(BM_pair_constants, toroidal_bracket, std::string("toroidal"), std::vector<std::string>{"start=bracket"});
BENCHMARK_CAPTURE(BM_pair_constants, tabulated_toroidal_64, std::string("tabulated"), std::vector<std::string>{"points=64"});
BENCHMARK_CAPTURE(BM_pair_constants, tabulated_toroidal_64_stencil, std::string("tabulated"),
                  std::vector<std::string>{"points=64", "evaluation=stencil"});
BENCHMARK_CAPTURE(BM_pair_constants, young_laplace, std::string("young-laplace"), std::vector<std::string>{});

BENCHMARK_MAIN();
