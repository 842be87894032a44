// What the host takes from this machine's cores: a thread pinned to a CPU spins reading
// the clock and records every gap between two reads longer than a threshold (the core
// ran something else: an interrupt, the guest kernel, or the host itself), first alone
// on the first CPU, then on the first two CPUs at once.
//
// Why it is a benchmark of its own (issue 11, session 29): the engine's two threads
// meet at barriers three times a step, so a stall on either core delays both, while a
// one-thread run loses only its own core's stalls. On this project's virtual machines
// (Firecracker, a paravirtualised guest) a spinning thread alone loses ~2.2 % of its
// time in ~1,400 stalls a second of 10-20 us, far more than the guest's own 250 Hz
// timer: most of them are the host's. With both cores spinning, most stalls fall on
// both cores at once, and the time at least one core is stalled is what a team that
// meets often can lose at most; its excess over a lone core's stalls is the share of the
// two-thread speed-up the host takes, whatever the engine does.
//
//   bench_host_stalls [SECONDS] [THRESHOLD_NS]   (defaults 2 and 3000)
// Lines:
//   alone cpu=A stalls_per_s=.. stalled_percent=.. median_stall_us=.. longest_stall_us=..
//   together cpu=A ... / together cpu=B ...
//   together either_stalled_percent=.. both_stalled_percent=..
// and last:
//   host_stalled_percent_alone=X host_stalled_percent_either=Y
// Exit status 2 on a bad argument, 77 where the process may run on fewer than two CPUs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <utility>
#include <vector>

#include "cpu_pinning.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double now_ns() { return std::chrono::duration<double, std::nano>(Clock::now().time_since_epoch()).count(); }

// One core's stalls over [begin, end) on the common clock: (start, length) in ns.
struct Stalls {
  int cpu = -1;
  bool pinned = false;
  double begin = 0.0, end = 0.0;
  std::vector<std::pair<double, double>> gaps;
};

// Spins on `cpu` from the moment `go` is set until `seconds` later, recording the gaps.
void spin(Stalls& out, int cpu, double seconds, double threshold_ns, const std::atomic<int>& go,
          std::atomic<int>& ready) {
  out.cpu = cpu;
  out.pinned = bench_support::pin_to(cpu);
  out.gaps.reserve(1 << 16);
  ready.fetch_add(1);
  while (go.load(std::memory_order_acquire) == 0) {
  }
  const double t0 = now_ns(), stop = t0 + seconds * 1e9;
  double last = t0;
  for (;;) {
    const double t = now_ns();
    if (t - last > threshold_ns) out.gaps.emplace_back(last, t - last);
    last = t;
    if (t >= stop) break;
  }
  out.begin = t0;
  out.end = last;
}

std::vector<Stalls> run(const std::vector<int>& cpus, double seconds, double threshold_ns) {
  std::vector<Stalls> result(cpus.size());
  std::atomic<int> go{0}, ready{0};
  std::vector<std::thread> threads;
  for (size_t k = 0; k < cpus.size(); ++k)
    threads.emplace_back(spin, std::ref(result[k]), cpus[k], seconds, threshold_ns, std::cref(go), std::ref(ready));
  while (ready.load() < static_cast<int>(cpus.size())) std::this_thread::yield();
  go.store(1, std::memory_order_release);
  for (auto& t : threads) t.join();
  return result;
}

double median_us(std::vector<std::pair<double, double>> gaps) {
  if (gaps.empty()) return 0.0;
  std::vector<double> len;
  for (const auto& g : gaps) len.push_back(g.second);
  std::nth_element(len.begin(), len.begin() + static_cast<std::ptrdiff_t>(len.size() / 2), len.end());
  return len[len.size() / 2] * 1e-3;
}

// The stalled time's share of [s.begin, s.end), in percent.
double stalled_percent(const Stalls& s) {
  double total = 0.0;
  for (const auto& g : s.gaps) total += g.second;
  return s.end > s.begin ? 100.0 * total / (s.end - s.begin) : 0.0;
}

void report(const char* label, const Stalls& s) {
  double longest = 0.0;
  for (const auto& g : s.gaps) longest = std::max(longest, g.second);
  const double span = (s.end - s.begin) * 1e-9;
  std::printf("%s cpu=%d stalls_per_s=%.0f stalled_percent=%.3f median_stall_us=%.1f longest_stall_us=%.1f%s\n", label,
              s.cpu, span > 0 ? static_cast<double>(s.gaps.size()) / span : 0.0, stalled_percent(s), median_us(s.gaps),
              longest * 1e-3, s.pinned ? "" : " (not pinned)");
}

// The lengths of the union and of the intersection of two cores' stalls within the
// window both spun in: the time at least one was stalled, and both.
std::pair<double, double> union_and_both(const Stalls& a, const Stalls& b) {
  const double lo = std::max(a.begin, b.begin), hi = std::min(a.end, b.end);
  // Sweep over the intervals' ends: +1 at a start, -1 at an end, per core.
  std::vector<std::pair<double, int>> events;
  for (const Stalls* s : {&a, &b})
    for (const auto& g : s->gaps) {
      const double x0 = std::max(g.first, lo), x1 = std::min(g.first + g.second, hi);
      if (x1 <= x0) continue;
      events.emplace_back(x0, +1);
      events.emplace_back(x1, -1);
    }
  std::sort(events.begin(), events.end());
  double either = 0.0, both = 0.0, prev = lo;
  int depth = 0;
  for (const auto& [x, d] : events) {
    if (depth >= 1) either += x - prev;
    if (depth >= 2) both += x - prev;
    depth += d;
    prev = x;
  }
  return {either, both};
}

double parse_number(const char* text, const char* what, double least, double most) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (!end || end == text || *end != '\0' || !(v >= least && v <= most)) {
    std::fprintf(stderr, "bench_host_stalls: %s = '%s' is not allowed; allowed: a number from %g to %g\n", what, text,
                 least, most);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? parse_number(argv[1], "SECONDS", 0.01, 600.0) : 2.0;
  const double threshold_ns = argc > 2 ? parse_number(argv[2], "THRESHOLD_NS", 200.0, 1e9) : 3000.0;
  if (argc > 3) {
    std::fprintf(stderr, "bench_host_stalls: unexpected argument '%s'; usage: bench_host_stalls [SECONDS] [THRESHOLD_NS]\n",
                 argv[3]);
    return 2;
  }
  const std::vector<int> cpus = bench_support::allowed_cpus();
  if (cpus.size() < 2) {
    std::fprintf(stderr, "bench_host_stalls: this process may run on %zu CPU(s); the probe needs two\n", cpus.size());
    return 77;  // (ctest: skipped, not failed, on a one-CPU machine)
  }
  const Stalls alone = run({cpus[0]}, seconds, threshold_ns).front();
  const std::vector<Stalls> together = run({cpus[0], cpus[1]}, seconds, threshold_ns);
  report("alone", alone);
  for (const Stalls& s : together) report("together", s);
  const auto [either, both] = union_and_both(together[0], together[1]);
  const double window = std::min(together[0].end, together[1].end) - std::max(together[0].begin, together[1].begin);
  const double either_percent = window > 0 ? 100.0 * either / window : 0.0;
  std::printf("together either_stalled_percent=%.3f both_stalled_percent=%.3f\n", either_percent,
              window > 0 ? 100.0 * both / window : 0.0);
  std::printf("host_stalled_percent_alone=%.3f host_stalled_percent_either=%.3f\n", stalled_percent(alone),
              either_percent);
  return 0;
}
