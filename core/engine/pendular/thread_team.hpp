#pragma once
// The engine's threads (issue 11, item 5): a team that runs one function on every
// thread and meets at barriers, with its own way of waiting.
//
// Why not OpenMP's team: a step meets its threads three or four times (the region's
// start, two barriers, its end), and an idle libgomp thread either sleeps at once
// (OMP_WAIT_POLICY=PASSIVE: every meeting costs a futex wake-up, 15-30 us each in
// this project's VMs, ~25 % of a two-thread step on dense10k) or spins a fixed count
// (libgomp's default, ~0.3 ms: two runs sharing the cores fall to a fraction of one;
// bench/threads.sh). This team's `adaptive` waiting spins for as long as the thread's
// recent waits lasted (up to max_spin_us), then sleeps: alone the meetings are caught
// by the spin; where another program holds the partner's core, the waits grow long,
// the spin shrinks and the thread sleeps, leaving the core to the other work.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace pendular {

// How an idle thread of the team waits for the others.
enum class WaitPolicy {
  adaptive,  // spin as long as recent waits lasted (<= ThreadTeam::max_spin_us), then sleep
  passive,   // sleep at once (a futex)
  active,    // spin until released (a dedicated machine only)
};

// The policy the environment names: PENDULAR_WAIT_POLICY = adaptive (the default, also
// when unset), passive or active. Throws InputError for any other value.
WaitPolicy wait_policy_from_environment();
const char* to_string(WaitPolicy policy);
// A sentence's worth: the policy's name, what it does, and the variable that sets it.
std::string describe(WaitPolicy policy);

// Part t of n items split into `parts` contiguous, nearly equal ranges [b, e).
inline void even_range(size_t n, int parts, int t, size_t& b, size_t& e) {
  b = n * static_cast<size_t>(t) / static_cast<size_t>(parts);
  e = n * static_cast<size_t>(t + 1) / static_cast<size_t>(parts);
}

// A spinning thread's interval between the offers of its core (sched_yield), in rounds
// of 64 pauses, after an offer that took `yield_us`: every round where it gave the core
// away (later than ThreadTeam::yield_given_us: another program's thread ran), twice the
// interval, up to ThreadTeam::max_yield_rounds, where it came back at once.
std::uint32_t next_yield_rounds(std::uint32_t rounds, double yield_us);

class ThreadTeam;
// body(t, b, e) for each thread t of `team` with its even range [b, e) of [0, count),
// on the team's threads; body(0, 0, count) on the caller without a team (null, or of
// one thread). For work whose items are independent (a neighbour list's rows, a
// re-order's indices): each core writes the range it will use.
void run_ranges(ThreadTeam* team, size_t count, const std::function<void(int, size_t, size_t)>& body);

class ThreadTeam {
 public:
  // The longest an adaptive wait spins before it sleeps [us].
  static constexpr double max_spin_us = 50.0;
  // A spinning thread offers its core to other work (sched_yield) every `yield_rounds`
  // rounds of 64 pauses (~1.1-1.4 us each): every round while a yield gives the core
  // away (another program's thread took it: the call came back late), up to every
  // max_yield_rounds while the yields come back at once (nothing else waits for the
  // core). A yield takes ~1.1 us on this project's VMs, and a word that moved on during
  // one is seen late: with a yield every round the team's start lagged ~2 us (median)
  // behind on distant cores, 0.4 us (a line's transfer) without (issue 11, session 27).
  static constexpr std::uint32_t max_yield_rounds = 16;
  // A yield that came back later than this gave the core away [us].
  static constexpr double yield_given_us = 4.0;

  // `threads` (below 1 counts as 1); the caller is thread 0, threads - 1 workers are started here
  // (RunError where the system refuses one). run() is not reentrant: a body must not
  // call run() of its own team.
  ThreadTeam(int threads, WaitPolicy policy);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return size_; }
  WaitPolicy policy() const { return policy_; }

  // body(t) on every thread t of the team (0 on the caller); returns when all have
  // returned. An exception out of body is kept and the first one, in thread order,
  // rethrown here after all threads are done (body should keep its own: a thread
  // that throws skips the barriers the others wait at, so a body with barriers must
  // not throw between them).
  void run(const std::function<void(int)>& body);

  // Inside run(): thread t waits until every thread of the team has reached it.
  void barrier(int t);

  // How many times an idle thread has gone to sleep (a futex wait) since the team was
  // made: a diagnostic (bench_dem_throughput's idle_sleeps); alone, an adaptive team
  // sleeps at the neighbour rebuilds and little else.
  long sleeps() const { return sleeps_.load(std::memory_order_relaxed); }

 private:
  // Where each word lives is chosen for what a meeting moves between the cores: on this
  // project's VMs a line that changes hands costs 30-300 ns (bench_core_to_core), and a
  // step of the force loop meets its threads three times (bench_team_meetings). What a
  // job's start needs is in one line (the body, the stop flag, the job count: one line
  // read by the workers, written by the caller); a barrier is one counter; the end of a
  // job is one counter; the read-only members share a line no thread writes in a run.
  // A step's three meetings took 280 ns on close cores and 1.1 us on distant ones, against
  // 600 ns and 2.25 us with a word per line, a barrier of two words (an arrival count reset
  // by the last arriver, a round), a countdown and a word for a job's end, and the body
  // beside the clock stamp every meeting wrote (interleaved, 2026-12-24).
  struct alignas(64) Waiter {
    double spin_us = max_spin_us;  // this thread's spin budget (adaptive)
    std::uint32_t barriers = 0;    // barriers this thread has passed (the counter's target)
    std::uint32_t yield_rounds = 1;  // rounds of 64 pauses between its yields
  };
  void work(int t);
  void stop_workers();  // stops and joins the workers started
  // Returns once `word` has reached `target` (a count that only grows, modulo 2^32).
  void wait_until(const std::atomic<std::uint32_t>& word, std::uint32_t target, int t);
  // Adds one to `word` (publishing what was written before), wakes its sleepers and
  // returns the new value.
  std::uint32_t advance(std::atomic<std::uint32_t>& word);

  // Read-only while the team runs.
  const int size_;
  const WaitPolicy policy_;
  std::vector<Waiter> waiters_;
  std::vector<std::exception_ptr> errors_;
  std::vector<std::thread> workers_;
  // A job's start: written by the caller, read by the workers.
  struct alignas(64) Job {
    std::atomic<std::uint32_t> count{0};  // one more per run()
    bool stop = false;
    const std::function<void(int)>* body = nullptr;
  } job_;
  alignas(64) std::atomic<std::uint32_t> finished_{0};  // one more per worker done with a job
  alignas(64) std::atomic<std::uint32_t> arrivals_{0};  // one more per thread at a barrier
  alignas(64) std::atomic<int> sleepers_{0};            // threads asleep (or about to be) on any word
  std::atomic<long> sleeps_{0};
  // When the last word a sleeper waited on was moved on (steady clock, us), written only
  // while a thread sleeps: a sleeper's wait is what its partner took, not that plus its
  // own wake-up. One serves all three words: a word moves on only once every thread has
  // met the one before.
  alignas(64) std::atomic<double> changed_at_us_{0.0};
};

}  // namespace pendular
