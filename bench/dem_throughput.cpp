// Whole-run throughput of the DEM engine on a scene file: builds the scene, runs a
// warm-up, then times N steps and prints particle-steps per second with the scene's
// contact and bridge counts. Used by bench/vs-liggghts.sh and bench/engine-ab.sh.
// Also the process CPU time of the timed steps (cpu_particle_steps_per_s): on a machine
// shared with other work a one-thread run gets a varying share of a core, and its CPU
// time is then the steadier figure (for several threads it sums over them).
// state_fnv1a: a hash of the bits of every position, velocity and spin at the end, so
// that two builds (or options) meant to give the same bits can be seen to.
// idle_sleeps: how many times the engine's idle threads went to sleep during the timed
// steps (ThreadTeam::sleeps; alone, an adaptive team sleeps at the rebuilds and little
// else).
// --phases: also, per thread, the mean wall time per step of the fused step's phases
// (Simulation::time_phases): lines `phases thread=T first_half_us=.. wait_us=..
// pairs_us=.. wait_us=.. sums_kick_us=.. prologue_us=.. start_lag_us=.. steps=..` (the
// timed steps that ran the fused pass: not the re-sort steps nor the ones a rebuild
// interrupted); prologue_us is the body's set-up before its first phase (its reads of
// the caller's locals and the simulation's members), start_lag_us how long after the
// first thread's body this thread's began (the team's start). Then one line
// `phase_imbalance first_half_us=.. pairs_us=.. sums_kick_us=.. pairs_p50_us=A,B
// pairs_p95_us=A,B steps=..`: per phase, the mean over steps of the slowest thread's time
// less the threads' mean (what the meetings wait for), and each thread's median and 95th
// percentile pairs phase.
//   [BENCH_TARGET=AVX2] bench_dem_throughput SCENE.yaml [--steps N] [--warmup N] [--phases] [--set path.key=value ...]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "bench_target.hpp"
#include "pendular/error.hpp"
#include "pendular/logging.hpp"
#include "pendular/simd.hpp"
#include "pendular/scene.hpp"

namespace pendular {
int builtin_plugins_anchor();
}

namespace {
// FNV-1a over the bytes of the final kinematic state.
std::uint64_t state_fnv1a(const pendular::Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::vector<double>& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    for (size_t k = 0; k < v.size() * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  for (const pendular::Vec3Array* a : {&p.position, &p.velocity, &p.angular_velocity}) {
    mix(a->x);
    mix(a->y);
    mix(a->z);
  }
  return h;
}
// What the threads' unequal phases cost a step: per phase, the mean over the timed
// steps of the slowest thread's time less the threads' mean (each phase ends at a
// meeting, so the step waits for the slowest); and each thread's median and 95th
// percentile pairs phase (its spread from step to step: the host's stalls, the lines
// that come from the other core).
void print_phase_imbalance(const std::vector<pendular::Simulation::ThreadPhaseTimes>& times) {
  if (times.empty()) return;
  size_t steps = times.front().per_step.size() / 3;
  for (const auto& pt : times) steps = std::min(steps, pt.per_step.size() / 3);
  if (steps == 0) return;
  double cost[3] = {0, 0, 0};
  for (size_t s = 0; s < steps; ++s)
    for (int ph = 0; ph < 3; ++ph) {
      double most = 0.0, sum = 0.0;
      for (const auto& pt : times) {
        const double v = pt.per_step[3 * s + ph];
        most = std::max(most, v);
        sum += v;
      }
      cost[ph] += most - sum / static_cast<double>(times.size());
    }
  std::string p50, p95;
  for (const auto& pt : times) {
    std::vector<float> pairs(steps);
    for (size_t s = 0; s < steps; ++s) pairs[s] = pt.per_step[3 * s + 1];
    std::sort(pairs.begin(), pairs.end());
    char b[64];
    std::snprintf(b, sizeof b, "%s%.1f", p50.empty() ? "" : ",", pairs[steps / 2]);
    p50 += b;
    std::snprintf(b, sizeof b, "%s%.1f", p95.empty() ? "" : ",", pairs[std::min(steps - 1, steps * 95 / 100)]);
    p95 += b;
  }
  const double k = 1.0 / static_cast<double>(steps);
  std::printf("phase_imbalance first_half_us=%.2f pairs_us=%.2f sums_kick_us=%.2f pairs_p50_us=%s pairs_p95_us=%s "
              "steps=%zu\n",
              cost[0] * k, cost[1] * k, cost[2] * k, p50.c_str(), p95.c_str(), steps);
}
}  // namespace

int main(int argc, char** argv) {
  pendular::builtin_plugins_anchor();
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.yaml [--steps N] [--warmup N] [--phases] [--set path.key=value ...]\n",
                 argv[0]);
    return 2;
  }
  if (!bench_support::apply_bench_target()) return 2;
  long steps = 2000, warmup = 200;
  std::vector<std::string> sets;
  bool phases = false;
  for (int a = 2; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--phases")) phases = true;
    else if (!std::strcmp(argv[a], "--steps") && a + 1 < argc) steps = std::atol(argv[++a]);
    else if (!std::strcmp(argv[a], "--warmup") && a + 1 < argc) warmup = std::atol(argv[++a]);
    else if (!std::strcmp(argv[a], "--set") && a + 1 < argc) sets.emplace_back(argv[++a]);
    else {
      std::fprintf(stderr, "error: unknown argument '%s'\n", argv[a]);
      return 2;
    }
  }
  try {
    pendular::setup_logging("warn");
    auto file = pendular::SceneFile::load(argv[1]);
    file.set(sets);
    auto scene = pendular::build_scene(file);
    auto& sim = *scene.simulation;
    sim.run(warmup);
    if (phases) sim.time_phases(true, static_cast<size_t>(steps));
    const long builds0 = sim.neighbor_list().builds(), sleeps0 = sim.idle_sleeps();
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(steps);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double n = static_cast<double>(sim.particles().size());
    std::printf("particles=%ld steps=%ld seconds=%.4f contacts_per_particle=%.3f bridges_per_particle=%.3f "
                "wall_contacts=%ld rebuilds=%ld neighbour_entries=%zu dt=%.4g kernels=%s\n",
                static_cast<long>(n), steps, secs, 2.0 * sim.counts().contacts / n, 2.0 * sim.counts().bridges / n,
                sim.counts().wall_contacts, sim.neighbor_list().builds() - builds0, sim.neighbor_list().entries(),
                sim.time_step(), sim.simd() == pendular::SimdMode::off ? "scalar" : pendular::simd_target().c_str());
    std::printf("cpu_seconds=%.4f cpu_particle_steps_per_s=%.6g\n", cpu, n * static_cast<double>(steps) / cpu);
    std::printf("state_fnv1a=%016llx\n", static_cast<unsigned long long>(state_fnv1a(sim.particles())));
    std::printf("idle_sleeps=%ld\n", sim.idle_sleeps() - sleeps0);
    if (phases) {
      const auto& times = sim.phase_times();
      for (size_t t = 0; t < times.size(); ++t) {
        const auto& pt = times[t];
        const double k = pt.steps > 0 ? 1.0 / static_cast<double>(pt.steps) : 0.0;
        std::printf("phases thread=%zu first_half_us=%.1f wait_us=%.1f pairs_us=%.1f wait_us=%.1f sums_kick_us=%.1f "
                    "prologue_us=%.2f start_lag_us=%.2f steps=%ld\n",
                    t, pt.first_half * k, pt.wait_first * k, pt.pairs * k, pt.wait_pairs * k, pt.sums * k,
                    pt.prologue * k, pt.start_lag * k, pt.steps);
      }
      print_phase_imbalance(times);
    }
    std::printf("particle_steps_per_s=%.6g\n", n * static_cast<double>(steps) / secs);
  } catch (const pendular::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
