// The force loop's kernels, scalar reference against vector (kernels.simd), per call:
//   BM_HertzMindlinBatch/<simd>: one batch of 64 contacts (a chunk of the force loop:
//     random overlaps, normals and relative velocities; a third sliding; springs tilted
//     out of the tangent plane), nanoseconds per contact.
//   BM_TabulatedSeriesBatch/<simd>: one chunk of 64 bridges of the tabulated toroidal
//     model at 20 kPa (radii 0.9-1.1 R, gaps from contact to beyond rupture), its
//     per-pair series, nanoseconds per bridge.
// The springs are reset before each batch (a 1.5 kB copy, timed with it, the same for
// both paths) so that every call sees the same mix. Run: build/release/bin/bench_contact_kernels
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "bench_target.hpp"
#include "pendular/bridge_model.hpp"
#include "pendular/contact_law.hpp"
#include "pendular/logging.hpp"
#include "pendular/simd.hpp"
#include "pendular/registry.hpp"

namespace pendular {
int builtin_plugins_anchor();
}

namespace {

using namespace pendular;
constexpr double R = 1e-5, RHO = 2500.0;
constexpr int kBatch = 64;

struct HertzBatchData {
  std::unique_ptr<ContactLaw> law;
  int cs = 0;
  std::vector<double> constants, overlap, n[3], v[3], spring0, spring, fn, f[3];
  std::vector<const double*> cp;
  std::vector<double*> hp;
  ContactBatch b;

  HertzBatchData() {
    builtin_plugins_anchor();
    const auto& reg = Registry::global();
    law = reg.create<ContactLaw>("hertz-mindlin", parse_parameter_overrides(reg.info("contact", "hertz-mindlin").parameters, {}, "--set"));
    Material mat;
    mat.friction = 0.5;
    law->prepare(mat);
    cs = law->constants_size();
    const double m = RHO * 4.0 / 3.0 * std::numbers::pi * R * R * R;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    constants.resize(kBatch * cs);
    overlap.resize(kBatch);
    spring0.resize(3 * kBatch);
    fn.resize(kBatch);
    for (int a = 0; a < 3; ++a) {
      n[a].resize(kBatch);
      v[a].resize(kBatch);
      f[a].resize(kBatch);
    }
    for (int k = 0; k < kBatch; ++k) {
      law->write_pair_constants(R * (1 + 0.1 * u(rng)), R * (1 + 0.1 * u(rng)), m, m, &constants[k * cs]);
      overlap[k] = 1e-3 * R * (1.5 + u(rng));
      double nn[3] = {u(rng), u(rng), u(rng)};
      const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      for (int a = 0; a < 3; ++a) n[a][k] = nn[a] / len;
      const double speed = k % 3 == 0 ? 1.0 : 1e-3;  // a third sliding
      for (int a = 0; a < 3; ++a) v[a][k] = speed * u(rng);
      for (int a = 0; a < 3; ++a) spring0[3 * k + a] = 1e-3 * overlap[k] * (u(rng) + 1e-4 * n[a][k]);
    }
    spring = spring0;
    for (int k = 0; k < kBatch; ++k) {
      cp.push_back(&constants[k * cs]);
      hp.push_back(&spring[3 * k]);
    }
    b.size = kBatch;
    b.dt = 2e-9;
    b.overlap = overlap.data();
    for (int a = 0; a < 3; ++a) {
      b.n[a] = n[a].data();
      b.v_rel[a] = v[a].data();
      b.f[a] = f[a].data();
    }
    b.constants = cp.data();
    b.history = hp.data();
    b.fn = fn.data();
  }
};

void BM_HertzMindlinBatch(benchmark::State& state) {
  static HertzBatchData data;
  data.b.simd = state.range(0) != 0 ? SimdMode::always : SimdMode::off;
  for (auto _ : state) {
    std::copy(data.spring0.begin(), data.spring0.end(), data.spring.begin());  // ~50 ns, both paths
    data.law->compute_batch(data.b);
    benchmark::DoNotOptimize(data.fn.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.SetLabel(data.b.simd == SimdMode::always ? "vector " + simd_target() : "scalar");
}
BENCHMARK(BM_HertzMindlinBatch)->ArgName("simd")->Arg(0)->Arg(1);

struct SeriesBatchData {
  std::unique_ptr<BridgeModel> model;
  std::vector<BridgePair> pairs;
  std::vector<const BridgePair*> ptrs;
  std::vector<double> gaps, out;

  SeriesBatchData() {
    builtin_plugins_anchor();
    const auto& reg = Registry::global();
    model = reg.create<BridgeModel>("tabulated", parse_parameter_overrides(reg.info("bridge", "tabulated").parameters, {}, "--set"));
    model->prepare({20e3, 0.073, 0.0}, {0.9 * R, 1.1 * R});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < kBatch; ++k) {
      pairs.push_back(model->pair(R * (0.9 + 0.2 * u(rng)), R * (0.9 + 0.2 * u(rng))));
      gaps.push_back(pairs.back().rupture_distance * (-0.1 + 1.2 * u(rng)));
    }
    for (const auto& p : pairs) ptrs.push_back(&p);
    out.resize(kBatch);
  }
};

void BM_TabulatedSeriesBatch(benchmark::State& state) {
  static SeriesBatchData data;
  const bool vector = state.range(0) != 0;
  for (auto _ : state) {
    if (!vector || !data.model->vector_force_batch(data.ptrs.data(), data.gaps.data(), data.out.data(), kBatch,
                                                   SimdMode::always))
      data.model->force_batch(data.ptrs.data(), data.gaps.data(), data.out.data(), kBatch);
    benchmark::DoNotOptimize(data.out.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.SetLabel(vector ? "vector " + simd_target() : "scalar");
}
BENCHMARK(BM_TabulatedSeriesBatch)->ArgName("simd")->Arg(0)->Arg(1);

}  // namespace

int main(int argc, char** argv) {
  pendular::setup_logging("warn");
  if (!bench_support::apply_bench_target()) return 2;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
