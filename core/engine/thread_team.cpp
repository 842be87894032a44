#include "pendular/thread_team.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <string>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "pendular/error.hpp"
#include "pendular/monotonic_clock.hpp"

namespace pendular {
namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

inline void yield_core() { std::this_thread::yield(); }

// Sleep while `word` holds `seen` (it may return early: the caller tests again).
inline void sleep_on(const std::atomic<std::uint32_t>& word, std::uint32_t seen) {
#if defined(__linux__)
  // The kernel compares the word with `seen` under its lock: a change made before the
  // call returns at once, one made after it wakes the sleeper (advance).
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t) &&
                alignof(std::atomic<std::uint32_t>) == alignof(std::uint32_t) &&
                std::atomic<std::uint32_t>::is_always_lock_free);
  ::syscall(SYS_futex, reinterpret_cast<const std::uint32_t*>(&word), FUTEX_WAIT_PRIVATE, seen, nullptr, nullptr, 0);
#else
  word.wait(seen, std::memory_order_seq_cst);
#endif
}

inline void wake_sleepers(std::atomic<std::uint32_t>& word) {
#if defined(__linux__)
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
#else
  word.notify_all();
#endif
}

}  // namespace

WaitPolicy wait_policy_from_environment() {
  const char* value = std::getenv("PENDULAR_WAIT_POLICY");
  if (!value || std::string(value).empty() || std::string(value) == "adaptive") return WaitPolicy::adaptive;
  const std::string v(value);
  if (v == "passive") return WaitPolicy::passive;
  if (v == "active") return WaitPolicy::active;
  throw InputError("environment variable PENDULAR_WAIT_POLICY = '" + v +
                   "' is not a wait policy; allowed: adaptive (the default), passive or active");
}

const char* to_string(WaitPolicy policy) {
  switch (policy) {
    case WaitPolicy::adaptive: return "adaptive";
    case WaitPolicy::passive: return "passive";
    case WaitPolicy::active: return "active";
  }
  return "?";
}

std::string describe(WaitPolicy policy) {
  switch (policy) {
    case WaitPolicy::adaptive:
      return "adaptive (spin as long as recent waits lasted, at most " +
             std::to_string(static_cast<int>(ThreadTeam::max_spin_us)) +
             " us, offering the core to other work, then sleep; PENDULAR_WAIT_POLICY=passive|active to change)";
    case WaitPolicy::passive: return "passive (sleep at once; PENDULAR_WAIT_POLICY)";
    case WaitPolicy::active: return "active (spin until released, offering the core to other work; PENDULAR_WAIT_POLICY)";
  }
  return "?";
}

std::uint32_t next_yield_rounds(std::uint32_t rounds, double yield_us) {
  if (!(yield_us <= ThreadTeam::yield_given_us)) return 1;
  return std::min(ThreadTeam::max_yield_rounds, 2 * std::max<std::uint32_t>(rounds, 1));
}

ThreadTeam::ThreadTeam(int threads, WaitPolicy policy)
    : size_(threads < 1 ? 1 : threads), policy_(policy), waiters_(static_cast<size_t>(size_)),
      errors_(static_cast<size_t>(size_)) {
  workers_.reserve(static_cast<size_t>(size_ - 1));
  try {
    for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { work(t); });
  } catch (...) {
    // The threads already started are stopped and joined first (a joinable std::thread
    // destroyed would end the program); std::thread throws system_error or bad_alloc.
    const size_t started = workers_.size() + 1;
    stop_workers();
    std::string why = "unknown error";
    try {
      throw;
    } catch (const std::exception& e) {
      why = e.what();
    } catch (...) {
    }
    throw RunError("threads = " + std::to_string(size_) + ": could not start thread " + std::to_string(started + 1) +
                   " (" + why + "); allowed: as many threads as this machine lets a process start");
  }
}

ThreadTeam::~ThreadTeam() { stop_workers(); }

void ThreadTeam::stop_workers() {
  job_.stop = true;
  advance(job_.count);
  for (auto& w : workers_) w.join();
  workers_.clear();
}

void run_ranges(ThreadTeam* team, size_t count, const std::function<void(int, size_t, size_t)>& body) {
  if (!team || team->size() < 2) {
    body(0, 0, count);
    return;
  }
  const int parts = team->size();
  team->run([&](int t) {
    size_t b, e;
    even_range(count, parts, t, b, e);
    body(t, b, e);
  });
}

void ThreadTeam::run(const std::function<void(int)>& body) {
  if (size_ == 1) {
    body(0);
    return;
  }
  // The body in the job's line, with the count that publishes it: a worker's one read
  // of that line brings both. (It is not reset after the job: a worker reads it only
  // after the next count, which comes with the next body.)
  job_.body = &body;
  for (auto& e : errors_) e = nullptr;
  const std::uint32_t done = finished_.load(std::memory_order_relaxed) + static_cast<std::uint32_t>(size_ - 1);
  advance(job_.count);  // publishes the body and errors_
  try {
    body(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  // Each worker adds one to finished_ when done (for two threads one line moves once;
  // a countdown and a separate word moved two).
  wait_until(finished_, done, 0);
  for (const auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

void ThreadTeam::barrier(int t) {
  if (size_ == 1) return;
  // One counter, one more per arrival: barrier k ends when it reaches k * size (each
  // thread counts the barriers it has passed). Nothing is reset, so the thread that
  // ends a barrier writes one line, not two (an arrival count and a round).
  Waiter& me = waiters_[static_cast<size_t>(t)];
  me.barriers += 1;
  const std::uint32_t target = me.barriers * static_cast<std::uint32_t>(size_);
  if (advance(arrivals_) != target) wait_until(arrivals_, target, t);
}

void ThreadTeam::work(int t) {
  std::uint32_t seen = 0;
  for (;;) {
    wait_until(job_.count, seen + 1, t);
    seen = job_.count.load(std::memory_order_acquire);
    if (job_.stop) return;
    try {
      (*job_.body)(t);
    } catch (...) {
      errors_[static_cast<size_t>(t)] = std::current_exception();
    }
    // The workers' adds are one release sequence: the caller's read of the last
    // publishes every worker's errors to it.
    advance(finished_);
  }
}

void ThreadTeam::wait_until(const std::atomic<std::uint32_t>& word, std::uint32_t target, int t) {
  // The words only grow, and none runs more than a barrier's threads past a waiter's
  // target before the waiter has seen it: the difference's sign says whether it came.
  const auto reached = [target](std::uint32_t v) { return static_cast<std::int32_t>(v - target) >= 0; };
  if (reached(word.load(std::memory_order_acquire))) return;
  Waiter& me = waiters_[static_cast<size_t>(t)];
  double start = -1.0;  // when the spin's first round ended (us; the clock is read no sooner)
  if (policy_ != WaitPolicy::passive) {
    const bool forever = policy_ == WaitPolicy::active;
    // The word is read before each pause; every 64 pauses (~1.1-1.4 us: a pause takes
    // 18-22 ns here) the clock is read, and every yield_rounds of those the core is
    // offered to whatever else waits for it. A wait that ends within the first 64 (the
    // meetings of a step, alone on the cores) reads no clock at all.
    std::uint32_t rounds = 0;
    for (;;) {
      for (int k = 0; k < 64; ++k) {
        if (reached(word.load(std::memory_order_acquire))) {
          if (!forever && start >= 0.0)
            me.spin_us = std::min(max_spin_us, std::max(me.spin_us, 2.0 * (monotonic_us() - start)));
          return;
        }
        cpu_relax();
      }
      double now = monotonic_us();
      if (start < 0.0) start = now;
      if (++rounds >= me.yield_rounds) {
        rounds = 0;
        // Where another program's thread waits for this core, it gets the core now
        // (alone, the call returns at once): two runs sharing the cores then lose
        // nothing to the spinning (bench/threads.sh). Every round while it does, less
        // often while nothing else waits.
        yield_core();
        const double back = monotonic_us();
        me.yield_rounds = next_yield_rounds(me.yield_rounds, back - now);
        now = back;
      }
      if (!forever && now - start >= me.spin_us) break;
    }
  }
  // Asleep until the word reaches the target. The count is raised before the word is
  // read again, and the waker changes the word before it reads the count (both
  // sequentially consistent): either this thread sees the change or the waker sees
  // the sleeper.
  sleepers_.fetch_add(1, std::memory_order_seq_cst);
  sleeps_.fetch_add(1, std::memory_order_relaxed);
  for (;;) {
    const std::uint32_t v = word.load(std::memory_order_seq_cst);
    if (reached(v)) break;
    sleep_on(word, v);
  }
  sleepers_.fetch_sub(1, std::memory_order_seq_cst);
  if (policy_ == WaitPolicy::adaptive) {
    // A wait the longest spin would have caught: spin twice as long as it lasted next
    // time. A longer one (the partner was off its core): spin half as long. The wait is
    // until the word moved on, not until this thread woke: a sleeper's own wake-up
    // (tens of us in a VM, whose idle core the host may have taken back) counted in
    // it made each sleep look like a late partner, halved the spin, and made the next
    // wait a sleep too (bench/threads.sh alone: 1.78 against active's 1.92 before).
    // The mover stamps the time only when it sees a sleeper; a stamp older than this
    // wait (the word moved as this thread went to sleep) leaves the budget as it was.
    const double moved_at = changed_at_us_.load(std::memory_order_relaxed);
    if (start >= 0.0 && moved_at >= start) {
      const double waited = moved_at - start;
      me.spin_us = waited <= max_spin_us ? std::min(max_spin_us, 2.0 * waited) : 0.5 * me.spin_us;
    }
  }
}

std::uint32_t ThreadTeam::advance(std::atomic<std::uint32_t>& word) {
  // The stamp first, and only for a sleeper (each store would move its line to this
  // core): a thread that sees the word moved on sees the stamp too.
  if (sleepers_.load(std::memory_order_seq_cst) > 0) changed_at_us_.store(monotonic_us(), std::memory_order_relaxed);
  const std::uint32_t now = word.fetch_add(1, std::memory_order_seq_cst) + 1;
  if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_sleepers(word);
  return now;
}

}  // namespace pendular
