// The round trip of one cache line between two cores: one thread writes a word, the
// other waits to see it and answers, N times; the median of R such runs.
//
// Why it is a benchmark of its own: the engine's two threads exchange a few thousand
// cache lines per step (the particles one part's pairs read and the other part
// integrates, the rows of force sums both parts add to, the team's meeting words), and
// on this project's virtual machines the host places the two virtual cores now on
// neighbouring physical cores (40-60 ns round trip here), now far apart (320-380 ns). The
// two-thread speed-up follows: bench/vs-liggghts.sh prints this figure beside it.
//
//   bench_core_to_core [--lines] [ROUND_TRIPS] [RUNS] [CPU_A] [CPU_B]   (defaults 50000
//   5, and the first two CPUs this process may run on)
// --lines also times, per line, what becomes of 480 lines (dense10k's ghost state at two
// threads) that one core wrote and the other read: the reads, with the lines asked for
// one at a time over the reader's own work or not; the writer's next writes, with the
// lines taken exclusive (prefetchw) one at a time before or not; and the writer's own
// next read of them (a line the other core read has left the writer's cache: on
// distant cores that read is a remote miss), against the same without the other's read.
// It also times the exchange an explicit ghost copy would make (one core writes 64 KiB
// the other read before, the other copies them: exchange_64KiB_us=Y, the line before
// the last, or before --lines' own line). Last line: core_to_core_round_trip_ns=X. Exit status 2 on a bad argument, 77 where the
// process may run on fewer than two CPUs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "cpu_pinning.hpp"
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace {

constexpr size_t kExchangeBytes = 64 * 1024;

using bench_support::allowed_cpus;
using bench_support::pin_to;

int parse_count(const char* text, const char* what, int least) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!end || *end != '\0' || v < least || v > 100000000) {
    std::fprintf(stderr, "bench_core_to_core: %s = '%s' is not a count; allowed: an integer from %d to 100000000\n", what,
                 text, least);
    std::exit(2);
  }
  return static_cast<int>(v);
}

// A spinning wait's pause (x86), nothing elsewhere.
inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// The first double of `v` at a cache line's start (v holds 8 spare doubles).
double* line_start(std::vector<double>& v) {
  return v.data() + (8 - (reinterpret_cast<std::uintptr_t>(v.data()) / sizeof(double)) % 8) % 8;
}

// One run: the mean round trip in ns of `trips` round trips between cpu_a and cpu_b.
double round_trip_ns(int trips, int cpu_a, int cpu_b) {
  alignas(64) std::atomic<int> word{0};
  bool pinned_b = true;
  std::thread partner([&] {
    pinned_b = pin_to(cpu_b);
    for (int k = 0; k < trips; ++k) {
      while (word.load(std::memory_order_acquire) != 2 * k + 1) pause();
      word.store(2 * k + 2, std::memory_order_release);
    }
  });
  const bool pinned_a = pin_to(cpu_a);
  // Wait until the partner runs (its first answer), then time the rest.
  word.store(1, std::memory_order_release);
  while (word.load(std::memory_order_acquire) != 2) {
  }
  const auto start = std::chrono::steady_clock::now();
  for (int k = 1; k < trips; ++k) {
    word.store(2 * k + 1, std::memory_order_release);
    while (word.load(std::memory_order_acquire) != 2 * k + 2) pause();
  }
  const auto stop = std::chrono::steady_clock::now();
  partner.join();
  if (!pinned_a || !pinned_b) {
    std::fprintf(stderr, "bench_core_to_core: could not pin the threads to CPUs %d and %d\n", cpu_a, cpu_b);
    std::exit(2);
  }
  return std::chrono::duration<double, std::nano>(stop - start).count() / (trips - 1);
}

// One run of the exchange an explicit ghost copy would make each step: cpu_a writes a
// buffer of `bytes` (which cpu_b read the cycle before), cpu_b copies it into a buffer of
// its own; the mean cycle in us (both writes, the copy, two hand-overs) of `cycles`.
double exchange_us(size_t bytes, int cycles, int cpu_a, int cpu_b) {
  const size_t n = bytes / sizeof(double);
  std::vector<double> shared(n + 8), copy(n + 8);
  double* src = line_start(shared);
  double* dst = line_start(copy);
  alignas(64) std::atomic<int> word{0};
  double sink = 0.0;
  std::thread partner([&] {
    pin_to(cpu_b);
    for (int k = 0; k < cycles; ++k) {
      while (word.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      std::memcpy(dst, src, n * sizeof(double));
      sink += dst[k % n];
      word.store(2 * k + 2, std::memory_order_release);
    }
  });
  pin_to(cpu_a);
  std::chrono::steady_clock::time_point start;
  for (int k = 0; k < cycles; ++k) {
    if (k == 1) start = std::chrono::steady_clock::now();  // the first cycle warms up
    for (size_t i = 0; i < n; ++i) src[i] = static_cast<double>(k) + static_cast<double>(i);
    word.store(2 * k + 1, std::memory_order_release);
    while (word.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  partner.join();
  if (sink == -1.0) std::printf("%g\n", sink);  // (keeps the copy)
  return std::chrono::duration<double, std::micro>(stop - start).count() / (cycles - 1);
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// --lines: what happens to cache lines one core wrote and the other read (session 20).
// cpu_a writes `lines` lines in a shuffled order (a pair loop's scattered ghosts), hands
// over; cpu_b reads them (or not), hands back; cpu_a reads them again. Per line, the
// medians over `cycles` of: cpu_a's writes, cpu_b's reads, cpu_a's read after.
// b_prefetch: cpu_b first asks for the lines spread over ~8 us of its own work, one at a
// time; a_prefetchw: cpu_a takes them exclusive so before its writes.
struct LineTimes {
  double write_ns, read_ns, reread_ns;
};

inline void prefetch_read(const void* p) { __builtin_prefetch(p, 0, 3); }
inline void prefetch_write(const void* p) {
#if defined(__x86_64__)
  asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));  // (__builtin_prefetch(p, 1) is prefetcht0 here)
#else
  __builtin_prefetch(p, 1, 3);
#endif
}

// About `us` microseconds of work that touches no memory, asking for line k of `at`
// (stride 8 doubles, `order`) every few steps when `ask` is set.
double local_work(double us, const double* at, const std::vector<int>& order, int ask) {
  const int steps = static_cast<int>(us * 250.0);  // ~4 ns per dependent step
  const int every = std::max(1, steps / std::max<int>(1, static_cast<int>(order.size())));
  double acc = 1.0;
  size_t k = 0;
  for (int s = 0; s < steps; ++s) {
    acc = acc * 1.0000001 + 1e-9;
    if (ask && s % every == 0 && k < order.size()) {
      const double* line = at + 8 * static_cast<size_t>(order[k++]);
      if (ask == 1)
        prefetch_read(line);
      else
        prefetch_write(line);
    }
  }
  return acc;
}

LineTimes line_times(int lines, int cycles, bool b_reads, bool b_prefetch, bool a_prefetchw, int cpu_a, int cpu_b) {
  std::vector<double> storage(static_cast<size_t>(lines) * 8 + 8, 0.0);
  double* d = line_start(storage);
  std::vector<int> order(static_cast<size_t>(lines));
  for (int l = 0; l < lines; ++l) order[static_cast<size_t>(l)] = l;
  std::uint64_t seed = 12345;
  for (size_t l = order.size() - 1; l > 0; --l) {  // a fixed shuffle
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    std::swap(order[l], order[(seed >> 33) % (l + 1)]);
  }
  alignas(64) std::atomic<int> word{0};
  std::vector<double> wr, rd, rr;
  double sink = 0.0;
  using clock = std::chrono::steady_clock;
  auto ns_per_line = [&](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::nano>(b - a).count() / lines;
  };
  std::thread partner([&] {
    pin_to(cpu_b);
    for (int k = 0; k < cycles; ++k) {
      while (word.load(std::memory_order_acquire) != 2 * k + 1) pause();
      if (b_reads) {
        if (b_prefetch) sink += local_work(8.0, d, order, 1);
        const auto t0 = clock::now();
        double s = 0.0;
        for (const int l : order) s += d[8 * static_cast<size_t>(l)];
        const auto t1 = clock::now();
        sink += s;
        rd.push_back(ns_per_line(t0, t1));
      }
      word.store(2 * k + 2, std::memory_order_release);
    }
  });
  pin_to(cpu_a);
  for (int k = 0; k < cycles; ++k) {
    if (a_prefetchw) sink += local_work(8.0, d, order, 2);
    auto t0 = clock::now();
    for (const int l : order) d[8 * static_cast<size_t>(l)] += 1.0;
    auto t1 = clock::now();
    wr.push_back(ns_per_line(t0, t1));
    word.store(2 * k + 1, std::memory_order_release);
    while (word.load(std::memory_order_acquire) != 2 * k + 2) pause();
    t0 = clock::now();
    double s = 0.0;
    for (const int l : order) s += d[8 * static_cast<size_t>(l)];
    t1 = clock::now();
    sink += s;
    rr.push_back(ns_per_line(t0, t1));
  }
  partner.join();
  if (sink == -1.0) std::printf("%g\n", sink);  // (keeps the loops)
  return {median_of(wr), rd.empty() ? 0.0 : median_of(rd), median_of(rr)};
}

}  // namespace

int main(int argc, char** argv) {
  bool lines_probe = false;
  if (argc > 1 && std::strcmp(argv[1], "--lines") == 0) {
    lines_probe = true;
    --argc;
    ++argv;
  }
  const int trips = argc > 1 ? parse_count(argv[1], "ROUND_TRIPS", 2) : 50000;
  const int runs = argc > 2 ? parse_count(argv[2], "RUNS", 1) : 5;
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.size() < 2) {
    std::fprintf(stderr, "bench_core_to_core: this process may run on %zu CPU(s); the probe needs two\n", cpus.size());
    return 77;  // (ctest: skipped, not failed, on a one-CPU machine)
  }
  const int cpu_a = argc > 3 ? parse_count(argv[3], "CPU_A", 0) : cpus[0];
  const int cpu_b = argc > 4 ? parse_count(argv[4], "CPU_B", 0) : cpus[1];
  std::string list;
  for (int c : cpus) {
    if (!list.empty()) list += ',';
    list += std::to_string(c);
  }
  for (const int c : {cpu_a, cpu_b})
    if (std::find(cpus.begin(), cpus.end(), c) == cpus.end() || cpu_a == cpu_b) {
      std::fprintf(stderr, "bench_core_to_core: CPU_A = %d, CPU_B = %d; allowed: two distinct CPUs of %s\n", cpu_a,
                   cpu_b, list.c_str());
      return 2;
    }
  std::vector<double> ns, us;
  for (int r = 0; r < runs; ++r) {
    ns.push_back(round_trip_ns(trips, cpu_a, cpu_b));
    us.push_back(exchange_us(kExchangeBytes, 200, cpu_a, cpu_b));
  }
  std::printf("cpus=%d,%d round_trips=%d runs_ns=", cpu_a, cpu_b, trips);
  for (size_t r = 0; r < ns.size(); ++r) std::printf("%s%.0f", r ? "," : "", ns[r]);
  std::printf("\n");
  // The explicit exchange's figure: 64 KiB, about what the engine's two threads would
  // copy each step for dense10k's ~900 ghosts (9 doubles each).
  std::printf("exchange_64KiB_us=%.2f\n", median_of(us));
  if (lines_probe) {
    // 480 lines: the state of dense10k's 428 ghosts at two threads (9 arrays).
    // (cycles: 1000, or fewer for a short probe: ROUND_TRIPS / 20, at least 10)
    constexpr int kLines = 480;
    const int cycles = std::clamp(trips / 20, 10, 1000);
    const LineTimes plain = line_times(kLines, cycles, true, false, false, cpu_a, cpu_b);
    const LineTimes spread_read = line_times(kLines, cycles, true, true, false, cpu_a, cpu_b);
    const LineTimes spread_write = line_times(kLines, cycles, true, false, true, cpu_a, cpu_b);
    const LineTimes alone = line_times(kLines, cycles, false, false, false, cpu_a, cpu_b);
    std::printf(
        "lines=%d ns_per_line: remote_read=%.2f remote_read_spread_prefetch=%.2f write_after_remote_read=%.2f "
        "write_after_remote_read_spread_prefetchw=%.2f owner_reread_after_remote_read=%.2f write_alone=%.2f "
        "owner_reread_alone=%.2f\n",
        kLines, plain.read_ns, spread_read.read_ns, plain.write_ns, spread_write.write_ns, plain.reread_ns, alone.write_ns,
        alone.reread_ns);
  }
  std::printf("core_to_core_round_trip_ns=%.1f\n", median_of(ns));
  return 0;
}
