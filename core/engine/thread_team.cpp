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
  stop_ = true;
  advance(job_);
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
  body_ = &body;
  for (auto& e : errors_) e = nullptr;
  remaining_.store(static_cast<std::uint32_t>(size_ - 1), std::memory_order_relaxed);
  const std::uint32_t before = finished_.load(std::memory_order_relaxed);
  advance(job_);  // publishes body_, errors_ and remaining_
  try {
    body(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  // The last worker to finish moves finished_ on (one wake-up per job, not one per worker).
  wait_while(finished_, before, 0);
  body_ = nullptr;
  for (const auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

void ThreadTeam::barrier(int t) {
  if (size_ == 1) return;
  // The round is read before arriving: the last thread to arrive ends it only after
  // every thread's arrival, so none can read the next one.
  const std::uint32_t round = round_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == static_cast<std::uint32_t>(size_)) {
    arrived_.store(0, std::memory_order_relaxed);
    advance(round_);
  } else {
    wait_while(round_, round, t);
  }
}

void ThreadTeam::work(int t) {
  std::uint32_t seen = 0;
  for (;;) {
    wait_while(job_, seen, t);
    seen = job_.load(std::memory_order_acquire);
    if (stop_) return;
    try {
      (*body_)(t);
    } catch (...) {
      errors_[static_cast<size_t>(t)] = std::current_exception();
    }
    // The workers' countdown is one release sequence: the last one's add to finished_
    // publishes every worker's errors to the caller.
    if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      advance(finished_);
    }
  }
}

void ThreadTeam::wait_while(const std::atomic<std::uint32_t>& word, std::uint32_t seen, int t) {
  if (word.load(std::memory_order_acquire) != seen) return;
  Waiter& me = waiters_[static_cast<size_t>(t)];
  const double start = policy_ == WaitPolicy::passive ? 0.0 : monotonic_us();  // (passive keeps no budget)
  if (policy_ != WaitPolicy::passive) {
    const bool forever = policy_ == WaitPolicy::active;
    // The word is read before each pause; every 64 pauses (~1.4 us: a pause takes 22
    // ns here, a sched_yield 360 ns) the core is offered to whatever else waits for it
    // and the clock read. Every 16, half the spin went to the system call, and a word
    // that moved on during one was seen a call late: two-thread dry 1.011 at 64 (and at
    // 256) against 16, 9 interleaved rounds.
    for (;;) {
      for (int k = 0; k < 64; ++k) {
        if (word.load(std::memory_order_acquire) != seen) {
          if (!forever) me.spin_us = std::min(max_spin_us, std::max(me.spin_us, 2.0 * (monotonic_us() - start)));
          return;
        }
        cpu_relax();
      }
      // Where another program's thread waits for this core, it gets the core now
      // (alone, the call returns at once): two runs sharing the cores then lose
      // nothing to the spinning (bench/threads.sh).
      yield_core();
      if (!forever && monotonic_us() - start >= me.spin_us) break;
    }
  }
  // Asleep until the word changes. The count is raised before the word is read again,
  // and the waker changes the word before it reads the count (both sequentially
  // consistent): either this thread sees the change or the waker sees the sleeper.
  sleepers_.fetch_add(1, std::memory_order_seq_cst);
  sleeps_.fetch_add(1, std::memory_order_relaxed);
  while (word.load(std::memory_order_seq_cst) == seen) sleep_on(word, seen);
  sleepers_.fetch_sub(1, std::memory_order_seq_cst);
  if (policy_ == WaitPolicy::adaptive) {
    // A wait the longest spin would have caught: spin twice as long as it lasted next
    // time. A longer one (the partner was off its core): spin half as long. The wait is
    // until the word moved on, not until this thread woke: a sleeper's own wake-up
    // (tens of us in a VM, whose idle core the host may have taken back) counted in
    // it made each sleep look like a late partner, halved the spin, and made the next
    // wait a sleep too (bench/threads.sh alone: 1.78 against active's 1.92 before).
    const double waited = std::max(0.0, changed_at_us_.load(std::memory_order_relaxed) - start);
    me.spin_us = waited <= max_spin_us ? std::min(max_spin_us, 2.0 * waited) : 0.5 * me.spin_us;
  }
}

void ThreadTeam::advance(std::atomic<std::uint32_t>& word) {
  // The stamp first: a thread that sees the word moved on sees the stamp too.
  changed_at_us_.store(monotonic_us(), std::memory_order_relaxed);
  word.fetch_add(1, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_sleepers(word);
}

}  // namespace pendular
