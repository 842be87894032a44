// What the engine's team costs per step in meetings alone: a step of the force loop is
// one ThreadTeam::run with two barriers in it (the first half, the pairs, the sums),
// so this times `run` + 2 x `barrier` with almost no work between them (each thread
// writes one line of its own per phase), the median over R runs of N steps each.
//
// Why a benchmark of its own: on this project's virtual machines the host places the
// two virtual cores now close (~60 ns round trip), now far apart (~350-630 ns), and
// each cache line a meeting moves between the cores is on the step's critical path;
// the figure says what the team adds to a two-thread step on the placement of the
// moment (bench_core_to_core's round trip is printed beside it for that reason).
//
//   bench_team_meetings [STEPS] [RUNS]   (defaults 20000 5; two threads, adaptive waits)
//
// Last line: team_step_meetings_ns=X (the median run's mean per step). Exit status 2 on
// a bad argument, 77 where the process may run on fewer than two CPUs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "pendular/thread_team.hpp"

namespace {

int parse_count(const char* text, const char* what, int least) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!end || *end != '\0' || v < least || v > 100000000) {
    std::fprintf(stderr, "bench_team_meetings: %s = '%s' is not a count; allowed: an integer from %d to 100000000\n",
                 what, text, least);
    std::exit(2);
  }
  return static_cast<int>(v);
}

struct alignas(64) Line {
  double value = 0.0;
};

// The mean ns per step of `steps` steps of meetings on `team`.
double step_ns(pendular::ThreadTeam& team, int steps, std::vector<Line>& lines) {
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    team.run([&](int t) {
      Line& mine = lines[static_cast<size_t>(t)];
      mine.value += 1.0;  // "the first half"
      team.barrier(t);
      mine.value += 1.0;  // "the pairs"
      team.barrier(t);
      mine.value += 1.0;  // "the sums"
    });
  }
  const auto stop = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(stop - start).count() / steps;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? parse_count(argv[1], "STEPS", 10) : 20000;
  const int runs = argc > 2 ? parse_count(argv[2], "RUNS", 1) : 5;
  if (std::thread::hardware_concurrency() < 2) {
    std::fprintf(stderr, "bench_team_meetings: fewer than two CPUs; skipped\n");
    return 77;
  }
  pendular::ThreadTeam team(2, pendular::WaitPolicy::adaptive);
  std::vector<Line> lines(2);
  step_ns(team, steps / 10 + 1, lines);  // warm-up: the spin budgets settle
  std::vector<double> ns;
  for (int r = 0; r < runs; ++r) ns.push_back(step_ns(team, steps, lines));
  std::printf("steps=%d runs_ns=", steps);
  for (size_t r = 0; r < ns.size(); ++r) std::printf("%s%.0f", r ? "," : "", ns[r]);
  std::printf(" sleeps=%ld\n", team.sleeps());
  std::sort(ns.begin(), ns.end());
  std::printf("team_step_meetings_ns=%.0f\n", ns[ns.size() / 2]);
  return lines[0].value < 0 ? 1 : 0;
}
