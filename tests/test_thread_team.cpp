// The engine's thread team (thread_team.hpp): every thread runs the body once, the
// barrier holds every thread until all arrive, errors come back in thread order, idle
// threads sleep, and the wait policy comes from the environment or is refused.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "pendular/error.hpp"
#include "pendular/thread_team.hpp"

using pendular::ThreadTeam;
using pendular::WaitPolicy;

namespace {

const WaitPolicy kPolicies[] = {WaitPolicy::adaptive, WaitPolicy::passive, WaitPolicy::active};

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

TEST(ThreadTeam, EveryThreadRunsTheBodyOnceAndTheCallerIsThreadZero) {
  for (const WaitPolicy policy : kPolicies) {
    ThreadTeam team(3, policy);
    ASSERT_EQ(team.size(), 3);
    for (int job = 0; job < 200; ++job) {
      std::vector<int> calls(3, 0);
      std::vector<std::thread::id> who(3);
      team.run([&](int t) {
        ++calls[static_cast<size_t>(t)];
        who[static_cast<size_t>(t)] = std::this_thread::get_id();
      });
      EXPECT_EQ(calls, std::vector<int>({1, 1, 1})) << pendular::to_string(policy) << " job " << job;
      EXPECT_EQ(who[0], std::this_thread::get_id());
      EXPECT_EQ(std::set<std::thread::id>(who.begin(), who.end()).size(), 3u);
    }
  }
}

// Each round every thread writes its slot, meets the others, and reads every slot: a
// thread let through before the last arrival, or one that runs on into the next round
// before the others have read, shows as a slot holding another round.
TEST(ThreadTeam, NoThreadPassesABarrierBeforeAllHaveReachedIt) {
  for (const WaitPolicy policy : kPolicies) {
    for (const int threads : {2, 3}) {
      const int rounds = threads == 2 ? 2000 : 500;  // three threads on a 2-core machine take turns
      ThreadTeam team(threads, policy);
      std::vector<std::atomic<int>> slot(static_cast<size_t>(threads));
      std::atomic<int> wrong{0};
      team.run([&](int t) {
        for (int r = 1; r <= rounds; ++r) {
          slot[static_cast<size_t>(t)].store(r, std::memory_order_relaxed);
          team.barrier(t);
          for (int u = 0; u < threads; ++u)
            if (slot[static_cast<size_t>(u)].load(std::memory_order_relaxed) != r) ++wrong;
          team.barrier(t);
        }
      });
      EXPECT_EQ(wrong.load(), 0) << pendular::to_string(policy) << ", " << threads << " threads";
    }
  }
}

TEST(ThreadTeam, TheFirstErrorInThreadOrderComesBackAndTheTeamGoesOn) {
  ThreadTeam team(2, WaitPolicy::adaptive);
  try {
    team.run([](int t) { throw std::runtime_error("thread " + std::to_string(t)); });
    FAIL() << "no error came back";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "thread 0");
  }
  try {
    team.run([](int t) {
      if (t == 1) throw std::runtime_error("worker");
    });
    FAIL() << "the worker's error did not come back";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "worker");
  }
  int ran = 0;
  std::atomic<int> calls{0};
  team.run([&](int t) {
    ++calls;
    if (t == 0) ran = 1;
  });
  EXPECT_EQ(ran, 1);
  EXPECT_EQ(calls.load(), 2);
}

// Idle threads sleep (the mission's rule for a shared machine): a team between jobs
// uses next to no CPU time, whatever its policy but `active`. The bound is loose (a
// spinning worker would use all 300 ms).
TEST(ThreadTeam, IdleThreadsSleepBetweenJobs) {
  for (const WaitPolicy policy : {WaitPolicy::adaptive, WaitPolicy::passive}) {
    ThreadTeam team(2, policy);
    for (int job = 0; job < 100; ++job) team.run([](int) {});
    const double before = process_cpu_seconds();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double used = process_cpu_seconds() - before;
    EXPECT_LT(used, 0.06) << pendular::to_string(policy) << ": " << used << " s of CPU while idle";
    // The worker's wait for a job that did not come ended in a sleep, and was counted.
    team.run([](int) {});
    EXPECT_GE(team.sleeps(), 1) << pendular::to_string(policy);
  }
  ThreadTeam active(2, WaitPolicy::active);
  for (int job = 0; job < 10; ++job) active.run([](int) {});
  EXPECT_EQ(active.sleeps(), 0) << "an active team never sleeps";
}

TEST(ThreadTeam, ASpinOffersItsCoreEveryRoundWhileOtherWorkTakesItAndSeldomWhileNoneDoes) {
  // Alone on the cores a yield comes back at once (~1 us): the interval doubles, round
  // by round, up to the most; a yield that gave the core away (another program's
  // thread ran) brings it back to every round, whatever it was.
  std::uint32_t rounds = 1;
  std::vector<std::uint32_t> seen;
  for (int k = 0; k < 8; ++k) seen.push_back(rounds = pendular::next_yield_rounds(rounds, 1.1));
  EXPECT_EQ(seen, (std::vector<std::uint32_t>{2, 4, 8, 16, 16, 16, 16, 16}));
  EXPECT_EQ(ThreadTeam::max_yield_rounds, 16u);
  EXPECT_EQ(pendular::next_yield_rounds(16, 2.0 * ThreadTeam::yield_given_us), 1u);
  EXPECT_EQ(pendular::next_yield_rounds(4, 1000.0), 1u);
  EXPECT_EQ(pendular::next_yield_rounds(1, ThreadTeam::yield_given_us), 2u);  // at the bound: came back
  EXPECT_EQ(pendular::next_yield_rounds(0, 0.5), 2u);                         // (a zero interval counts as one)
  // A clock that failed (NaN) is no evidence that nothing else waits: every round.
  EXPECT_EQ(pendular::next_yield_rounds(8, std::nan("")), 1u);
}

TEST(ThreadTeam, TheWaitPolicyComesFromTheEnvironmentOrIsRefused) {
  const char* saved = std::getenv("PENDULAR_WAIT_POLICY");
  const std::string keep = saved ? saved : "";
  ::unsetenv("PENDULAR_WAIT_POLICY");
  EXPECT_EQ(pendular::wait_policy_from_environment(), WaitPolicy::adaptive);
  ::setenv("PENDULAR_WAIT_POLICY", "passive", 1);
  EXPECT_EQ(pendular::wait_policy_from_environment(), WaitPolicy::passive);
  ::setenv("PENDULAR_WAIT_POLICY", "active", 1);
  EXPECT_EQ(pendular::wait_policy_from_environment(), WaitPolicy::active);
  ::setenv("PENDULAR_WAIT_POLICY", "PASSIVE", 1);
  try {
    pendular::wait_policy_from_environment();
    FAIL() << "an unknown policy was taken";
  } catch (const pendular::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("PENDULAR_WAIT_POLICY = 'PASSIVE' is not a wait policy; allowed: adaptive"),
              std::string::npos)
        << e.what();
  }
  if (saved)
    ::setenv("PENDULAR_WAIT_POLICY", keep.c_str(), 1);
  else
    ::unsetenv("PENDULAR_WAIT_POLICY");
}

// run_ranges: every index of [0, count) once, each thread its even range, in order;
// without a team (or with one thread) the caller alone.
TEST(ThreadTeam, RunRangesCoversEveryIndexOnceInEvenRanges) {
  for (int threads : {1, 2, 3}) {
    ThreadTeam team(threads, pendular::WaitPolicy::passive);
    for (size_t count : {size_t{0}, size_t{1}, size_t{2}, size_t{10}, size_t{1001}}) {
      std::vector<int> seen(count, 0), by(count, -1);
      pendular::run_ranges(&team, count, [&](int t, size_t b, size_t e) {
        for (size_t k = b; k < e; ++k) {
          ++seen[k];
          by[k] = t;
        }
      });
      for (size_t k = 0; k < count; ++k) {
        EXPECT_EQ(seen[k], 1) << threads << " threads, " << count << " items, item " << k;
        size_t b, e;
        pendular::even_range(count, threads, by[k], b, e);
        EXPECT_TRUE(k >= b && k < e);
      }
      for (size_t k = 1; k < count; ++k) EXPECT_LE(by[k - 1], by[k]);
    }
  }
  std::vector<int> seen(5, 0);
  pendular::run_ranges(nullptr, 5, [&](int t, size_t b, size_t e) {
    EXPECT_EQ(t, 0);
    for (size_t k = b; k < e; ++k) ++seen[k];
  });
  EXPECT_EQ(seen, std::vector<int>(5, 1));
}
