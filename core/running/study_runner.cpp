#include "pendular/study_runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "pendular/atomic_file.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"
#include "pendular/logging.hpp"
#include "pendular/mpi_world.hpp"
#include "pendular/output_directory.hpp"
#include "pendular/resolved_changes.hpp"
#include "pendular/study_collation.hpp"
#include "pendular/scene_file.hpp"
#include "pendular/study_file.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace pendular {
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Starts `args` with stdout and stderr into files, OMP_NUM_THREADS=threads and
// OMP_WAIT_POLICY=PASSIVE (idle OpenMP threads outside the engine sleep instead of
// spinning on cores the other cases need; the engine's own wait, PENDULAR_WAIT_POLICY,
// is adaptive and offers the core while it spins). The child gets SIGTERM if the study dies, so a killed study
// leaves no case running behind it (the next study run resumes the case).
pid_t spawn(const std::vector<std::string>& args, int threads, const std::string& out_file, const std::string& err_file) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string s(*e);
    if (s.rfind("OMP_NUM_THREADS=", 0) == 0 || s.rfind("OMP_WAIT_POLICY=", 0) == 0) continue;
    // A case is no MPI rank: with a rank's number it would keep its bad-input error to
    // itself (main.cpp says it on rank 0 only), and the study would lose the sentence.
    bool rank_variable = false;
    for (const char* name : kLauncherRankVariables) rank_variable = rank_variable || s.rfind(std::string(name) + "=", 0) == 0;
    if (rank_variable) continue;
    env.push_back(s);
  }
  env.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  env.push_back("OMP_WAIT_POLICY=PASSIVE");
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw RunError(std::string("cannot start a case: fork failed (") + std::strerror(errno) + ")");
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(126);
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = err_file == out_file ? out : ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(125);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

// Why a child failed: its last "error: ..." line, else how it ended.
std::string failure_of(int status, const std::string& err_file) {
  std::ifstream in(err_file);
  std::string line, last_error, last;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.rfind("error: ", 0) == 0) last_error = line.substr(7);
  }
  if (!last_error.empty()) return last_error;
  std::string how = WIFEXITED(status)     ? "exit code " + std::to_string(WEXITSTATUS(status))
                    : WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                          : "ended abnormally";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) how += " (the program could not be started)";
  return how + (last.empty() ? "" : " after: " + last);
}

int wait_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

bool succeeded(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }


// The expected cost of a case in particle-steps, from its resolved config: particles x
// (fixed-length stages' steps + strain / (strain rate x time step)). Consolidation
// has no fixed length; the ETA measures wall time per unit of this estimate.
double expected_cost(const std::string& resolved_text) {
  try {
    const YAML::Node n = YAML::Load(resolved_text);
    double particles = 1000;
    if (n["particles"] && n["particles"]["generate"] && n["particles"]["generate"]["count"])
      particles = n["particles"]["generate"]["count"].as<double>();
    const double dt = n["time_step"] && n["time_step"]["resolved_value"] ? n["time_step"]["resolved_value"].as<double>() : 0.0;
    double steps = 0;
    if (n["stages"])
      for (const auto& s : n["stages"]) {
        for (const char* k : {"growth_steps", "relax_steps"})
          if (s[k]) steps += s[k].as<double>();
        if (s["max_axial_strain"] && s["strain_rate"] && dt > 0 && s["strain_rate"].as<double>() > 0)
          steps += s["max_axial_strain"].as<double>() / (s["strain_rate"].as<double>() * dt);
      }
    return particles * std::max(steps, 1.0);
  } catch (const YAML::Exception&) {
    return 1.0;
  }
}

}  // namespace

std::string eta_text(double s) {
  // The estimate left can end a hair below zero (costs subtracted in floating point),
  // and "%.0f" prints that (and -0.0) as "-0".
  if (!(s > 0)) s = 0;
  char buf[64];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

namespace {

enum class State { Fresh, Done, Resume, Changed, Invalid };

struct Plan {
  State state = State::Fresh;
  std::string reason;
  int threads = 1;
  double cost = 1;
  std::string ran_at_threads;  // Changed: the other thread count its finished run had, if that is what differs
  int same_scene_as = -1;      // an earlier case whose resolved config is this one's
};

struct Layout {
  fs::path out, cases, configs, logs;
  explicit Layout(const std::string& dir)
      : out(dir), cases(fs::path(dir) / "cases"), configs(fs::path(dir) / "configs"), logs(fs::path(dir) / "logs") {}
};

// Checks every case with `run --check` (its composed config in `config_dir`) and
// decides what the study does with it.
std::vector<Plan> plan_cases(const Study& st, const Layout& L, const fs::path& config_dir, const std::string& program,
                             int threads) {
  std::vector<Plan> plans(st.cases.size());
  // Cases whose resolved configurations are one (a value spelled two ways: "20 kPa"
  // and 20000): said, since they run the same scene twice.
  std::map<std::string, size_t> case_of_config;
  fs::create_directories(config_dir);
  const fs::path scratch = config_dir / ".check";
  fs::create_directories(scratch);
  for (size_t i = 0; i < st.cases.size(); ++i) {
    const StudyCase& c = st.cases[i];
    Plan& p = plans[i];
    p.threads = threads;
    const fs::path cfg = config_dir / (c.name + ".yaml");
    try {
      write_file_atomically(cfg.string(), case_yaml(st, c), false);
    } catch (const InputError& e) {
      p.state = State::Invalid;
      p.reason = e.what();
      continue;
    }
    const std::string out = (scratch / (c.name + ".out")).string(), err = (scratch / (c.name + ".err")).string();
    // --out names a folder that never exists: `run --check` also checks the folder it
    // would write into, and the case's own folder may hold its finished run.
    const std::string never = (scratch / (c.name + ".no-run")).string();
    const int status = wait_child(
        spawn({program, "run", cfg.string(), "--check", "--out", never, "--set", "threads=" + std::to_string(threads)}, 1,
              out, err));
    if (!succeeded(status)) {
      p.state = State::Invalid;
      // Named where the study file gave the value, not by a line of the composed config
      // (which --check writes into a folder it then removes).
      p.reason = attribute_case_error(st, c, cfg.string(), failure_of(status, err));
      continue;
    }
    const std::string resolved = read_text(out);
    p.cost = expected_cost(resolved);
    const auto [same, fresh] = case_of_config.emplace(normalised_yaml(resolved), i);
    if (!fresh) {
      p.same_scene_as = static_cast<int>(same->second);
      spdlog::warn("study: {}; both run", same_scene_sentence(st, same->second, i, "resolved configurations"));
    }
    const fs::path dir = L.cases / c.name;
    const fs::path old = dir / "config.resolved.yaml";
    if (!fs::exists(old)) continue;  // never started (or nothing kept): a fresh run
    const std::string old_text = read_text(old);
    // `threads` included: another thread count sums every force in another order, and
    // the dynamics amplify the last bit (200 particles, one case at one and at two
    // threads: peak q 9,685 against 14,194 Pa), so a case finished at another count is
    // another realisation, not this study's case.
    // A case begun by an older build whose tables lacked keys this build resolves at
    // their defaults is still this case (runner.cpp resumes it alike).
    bool same_case = normalised_yaml(old_text) == normalised_yaml(resolved);
    if (!same_case) {
      std::optional<std::vector<AddedKey>> added;
      try {
        added = keys_added_by_this_build(YAML::Load(old_text), YAML::Load(resolved), SceneFile::load(cfg.string()).root(),
                                         OutputSettings::compared);
      } catch (const std::exception&) {
      }
      same_case = added && !added->empty();
      if (same_case)
        spdlog::info("study: case {} was begun by a build without {} (this build's defaults): the same case",
                     c.name, describe_keys(*added));
    }
    if (!same_case) {
      p.state = State::Changed;
      p.reason = "its resolved config differs from " + old.string();
      try {
        const std::string ran_at = YAML::Load(old_text)["threads"].as<std::string>("");
        if (!ran_at.empty() && ran_at != std::to_string(threads)) p.ran_at_threads = ran_at;
      } catch (const YAML::Exception&) {
      }
      if (!p.ran_at_threads.empty())
        p.reason += " (it ran at threads = " + p.ran_at_threads + ", this study runs " + std::to_string(threads) + ")";
      continue;
    }
    if (fs::exists(dir / "summary.json")) {
      p.state = State::Done;
    } else if (fs::exists(dir / "checkpoint.bin")) {
      p.state = State::Resume;
    }
  }
  fs::remove_all(scratch);
  return plans;
}

const char* state_name(State s) {
  switch (s) {
    case State::Fresh: return "to run";
    case State::Done: return "done: skipped";
    case State::Resume: return "interrupted: resumes from its checkpoint";
    case State::Changed: return "changed";
    case State::Invalid: return "invalid";
  }
  return "";
}

std::vector<std::string> run_args(const std::string& program, const Layout& L, const StudyCase& c, const Plan& p) {
  std::vector<std::string> a{program, "run", (L.configs / (c.name + ".yaml")).string(), "--out", (L.cases / c.name).string(),
                             "--set", "threads=" + std::to_string(p.threads)};
  if (p.state == State::Resume) a.push_back("--resume");
  return a;
}

// A case that starts from scratch starts in an empty directory: what is there is a
// changed run (the user gave --force) or a start that never reached a checkpoint.
void prepare_fresh(const Layout& L, const StudyCase& c, const Plan& p) {
  if (p.state == State::Resume) return;
  const fs::path dir = L.cases / c.name;
  if (fs::exists(dir)) fs::remove_all(dir);
}

struct Progress {
  size_t total = 0, done = 0, failed = 0, running = 0;
  double done_cost = 0, done_wall = 0, left_cost = 0;
  int jobs = 1;
  std::chrono::steady_clock::time_point last{};
  void print(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last < std::chrono::seconds(60)) return;
    last = now;
    const size_t left = total - done - failed - running;
    std::string eta = "ETA: after the first case";
    if (done_cost > 0 && done_wall > 0) eta = "ETA " + eta_text(left_cost * (done_wall / done_cost) / jobs);
    say_to_stderr("study: " + std::to_string(done) + " done, " + std::to_string(running) + " running, " +
                  std::to_string(left) + " left, " + std::to_string(failed) + " failed; " + eta);
  }
};

double wall_time_of(const fs::path& dir) {
  try {
    const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    return j.value("wall_time_s", 0.0);
  } catch (const std::exception&) {
    return 0.0;
  }
}

int cgroup_cpu_limit() {
  std::ifstream quota("/sys/fs/cgroup/cpu.max");
  std::string q;
  long period = 0;
  if (quota >> q >> period && q != "max" && period > 0) return static_cast<int>((std::stol(q) + period - 1) / period);
  return 0;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

void validate_split(int jobs, int threads, int cpus) {
  if (jobs < 1) throw InputError("--jobs " + std::to_string(jobs) + " is refused; allowed: 1 or more.");
  if (threads < 1) throw InputError("--threads " + std::to_string(threads) + " is refused; allowed: 1 or more.");
  if (jobs * threads > cpus)
    throw InputError("--jobs " + std::to_string(jobs) + " --threads " + std::to_string(threads) + " asks for " +
                     std::to_string(jobs * threads) + " threads on " + std::to_string(cpus) +
                     " usable CPUs (cgroup quota included); allowed: jobs x threads <= " + std::to_string(cpus) + ".");
}

int list_cases(const Study& st, const Layout& L) {
  // Cases that compose to one scene, found without a check (cheap); --check compares
  // their resolved configurations, which also finds a value given in two spellings.
  std::vector<std::string> same(st.cases.size());
  std::map<std::string, size_t> first_of;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    try {
      YAML::Emitter e;
      e << compose_case(st, st.cases[i]).root();
      const auto [it, fresh] = first_of.emplace(normalised_yaml(e.c_str()), i);
      if (!fresh) same[i] = same_scene_sentence(st, it->second, i, "composed scenes");
    } catch (const InputError&) {
      // (--check names it)
    }
  }
  std::cout << st.cases.size() << " cases of " << st.path << " (base " << st.base_path << ")";
  if (st.reference >= 0) std::cout << "; reference: " << st.cases[st.reference].name;
  std::cout << "; [state] is what each case's folder holds (--check says whether it is still this study's case)\n";
  for (size_t i = 0; i < st.cases.size(); ++i) {
    const StudyCase& c = st.cases[i];
    const fs::path dir = L.cases / c.name;
    // What the case's folder holds, not whether it is still this study's case (a
    // changed config or thread count): --list runs no check; --check says that.
    const char* state = fs::exists(dir / "summary.json")      ? "finished"
                        : fs::exists(dir / "checkpoint.bin")  ? "interrupted"
                        : fs::exists(dir / "config.resolved.yaml") ? "started"
                                                              : "pending";
    std::cout << c.name << "  [" << state << "]";
    for (size_t a = 0; a < st.axes.size(); ++a)
      if (!c.values[a].IsNull()) std::cout << "  " << st.axes[a] << "=" << value_text(c.values[a]);
    if (c.seed) std::cout << "  seed=" << *c.seed;
    if (c.full_name != c.name) std::cout << "  (shortened; in full: " << c.full_name << ")";
    if (!same[i].empty()) std::cout << "  (" << same[i] << ")";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

int usable_cpus() {
  int n = static_cast<int>(std::thread::hardware_concurrency());
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) n = CPU_COUNT(&set);
  const int limit = cgroup_cpu_limit();
  if (limit > 0 && limit < n) n = limit;
  return std::max(n, 1);
}

int host_cpus() {
  int n = static_cast<int>(std::thread::hardware_concurrency());
  const int limit = cgroup_cpu_limit();
  if (limit > 0 && (n <= 0 || limit < n)) n = limit;
  return std::max(n, 1);
}

std::string mpi_option_refusal(const StudyOptions& o) {
  if (o.mpi && o.jobs != 0)
    return "--jobs " + std::to_string(o.jobs) +
           " is refused with --mpi: each worker rank runs one case at a time, so mpirun -n K runs K - 1 cases at once; "
           "allowed: leave --jobs out and choose the ranks (K).";
  return "";
}

std::string mpi_cpu_set_refusal(int threads, const std::vector<RankCpus>& workers) {
  std::string ranks;
  int fewest = threads;
  size_t short_of = 0;
  for (const auto& w : workers) {
    if (w.cpus >= threads) continue;
    ++short_of;
    fewest = std::min(fewest, w.cpus);
    if (short_of <= 4)
      ranks += (ranks.empty() ? "" : ", ") + std::to_string(w.rank) + " (" + w.host + ": " + std::to_string(w.cpus) +
               (w.cpus == 1 ? " CPU" : " CPUs") + ")";
  }
  if (short_of == 0) return "";
  if (short_of > 4) ranks += " and " + std::to_string(short_of - 4) + " more";
  const std::string t = std::to_string(threads);
  return "--mpi --threads " + t + " asks for " + t + " threads per case, and the CPU set mpirun gave rank" +
         (short_of == 1 ? " " : "s ") + ranks + " holds fewer (mpirun binds each rank to CPUs; OpenMPI to one core by " +
         "default); allowed: --threads " + std::to_string(fewest) + " or fewer, or give each rank " + t +
         " CPUs: with OpenMPI mpirun --bind-to none, or --map-by slot:PE=" + t + ".";
}

std::string mpi_oversubscription_warning(int threads, const std::vector<RankCpus>& workers) {
  std::map<std::string, std::pair<int, int>> per_host;  // host -> (worker ranks, its CPUs)
  for (const auto& w : workers) {
    auto& [n, cpus] = per_host[w.host];
    ++n;
    cpus = std::max(cpus, w.host_cpus);
  }
  std::string out;
  for (const auto& [host, nc] : per_host) {
    const auto [n, cpus] = nc;
    if (n * threads <= cpus) continue;
    out += std::string(out.empty() ? "" : "; ") + "the " + std::to_string(n) + " worker rank" + (n == 1 ? "" : "s") +
           " on " + host + " run " + std::to_string(n) + " case" + (n == 1 ? "" : "s") + " of " + std::to_string(threads) +
           (threads == 1 ? " thread" : " threads") + " at once, " + std::to_string(n * threads) + " threads on its " +
           std::to_string(cpus) + " CPUs: they share the CPUs, so each case runs slower (its wall time and the ETA " +
           "with it); allowed without sharing: at most " + std::to_string(std::max(cpus / threads, 1)) +
           " worker ranks there (mpirun -n K counts rank 0 too)";
  }
  return out;
}

int run_study(const StudyOptions& o) {
  if (o.out_dir.empty() && !o.list && !o.check) throw InputError("--out is required; allowed: the study's output folder.");
  std::unique_ptr<MpiWorld> world;
  if (o.mpi) {
    world = std::make_unique<MpiWorld>();
    if (world->size() < 2)
      throw InputError("--mpi with " + std::to_string(world->size()) +
                       " rank is refused; allowed: mpirun -n K with K >= 2 (rank 0 deals the cases to the others).");
  }
  const int cpus = usable_cpus();
  int jobs = o.jobs, threads = o.threads;
  if (o.mpi) {
    // Every rank finds the same refusal; rank 0 says it, once.
    if (const std::string refusal = mpi_option_refusal(o); !refusal.empty()) {
      if (world->rank() == 0) throw InputError(refusal);
      return 2;
    }
    // One case at a time per worker rank; the ranks are placed by mpirun, so whether a
    // rank's CPU set holds --threads is the workers' to report (rank 0 runs no case).
    if (threads == 0) threads = 1;
    if (world->rank() != 0) {
      world->send(0, "cpus " + std::to_string(cpus) + " " + std::to_string(host_cpus()) + " " + host_name());
    } else {
      std::vector<RankCpus> workers;
      for (int k = 1; k < world->size(); ++k) {
        RankCpus w;
        std::istringstream in(world->receive(w.rank));
        std::string word;
        in >> word >> w.cpus >> w.host_cpus >> w.host;
        workers.push_back(w);
      }
      std::sort(workers.begin(), workers.end(), [](const RankCpus& a, const RankCpus& b) { return a.rank < b.rank; });
      if (const std::string refusal = mpi_cpu_set_refusal(threads, workers); !refusal.empty()) {
        for (int r = 1; r < world->size(); ++r) world->send(r, "stop");
        throw InputError(refusal);
      }
      if (const std::string warning = mpi_oversubscription_warning(threads, workers); !warning.empty())
        spdlog::warn("study --mpi: {}", warning);
    }
  } else {
    // The default split: measured on the 2-core VM, see README "Studies".
    if (jobs == 0 && threads == 0) {
      jobs = cpus;
      threads = 1;
    } else if (jobs == 0) {
      jobs = std::max(1, cpus / std::max(threads, 1));
    } else if (threads == 0) {
      // One thread per case whatever --jobs says (the help's default): a case's result
      // depends on its thread count, and must not on how many cases ran beside it.
      threads = 1;
    }
    validate_split(jobs, threads, cpus);
  }

  if (world && world->rank() != 0) {
    // A worker: run what rank 0 deals until it says stop.
    for (;;) {
      int from = 0;
      const std::string msg = world->receive(from);
      if (msg == "stop") return 0;
      // "run <index> <resume 0|1> <threads> <case name>"
      std::istringstream in(msg);
      std::string word, name;
      size_t index = 0;
      int resume = 0, t = 1;
      in >> word >> index >> resume >> t >> name;
      const Layout L(o.out_dir);
      StudyCase c;
      c.name = name;
      Plan p;
      p.state = resume ? State::Resume : State::Fresh;
      p.threads = t;
      const std::string log = (L.logs / (name + ".txt")).string();
      const int status = wait_child(spawn(run_args(o.program, L, c, p), t, log, log));
      const bool ok = succeeded(status) && fs::exists(L.cases / name / "summary.json");
      world->send(0, "done " + std::to_string(index) + " " + (ok ? std::string() : failure_of(status, log)));
    }
  }

  // Rank 0 (or the local study): a bad study file stops the workers too.
  auto stop_workers = [&]() {
    if (world)
      for (int r = 1; r < world->size(); ++r) world->send(r, "stop");
  };
  const Study st = [&]() {
    try {
      return load_study(o.study);
    } catch (...) {
      stop_workers();
      throw;
    }
  }();
  const Layout L(o.out_dir.empty() ? fs::temp_directory_path().string() : o.out_dir);
  if (o.list) {
    stop_workers();
    return list_cases(st, L);
  }

  std::vector<Plan> plans;
  fs::path check_dir;
  // One study process per output folder (as one run per run folder): a second one
  // would empty and rerun cases under the first.
  std::unique_ptr<RunFolderLock> study_lock;
  try {
    if (o.check) {
      check_dir = fs::temp_directory_path() / ("pendular-study-check-" + std::to_string(::getpid()));
      plans = plan_cases(st, L, check_dir, o.program, threads);
      fs::remove_all(check_dir);
    } else {
      fs::create_directories(L.cases);
      fs::create_directories(L.logs);
      study_lock = std::make_unique<RunFolderLock>(L.out.string());
      plans = plan_cases(st, L, L.configs, o.program, threads);
      // Cases in the folder that this study does not have (another study file's, or
      // values since taken out): kept, but left out of study.csv, which is this study's.
      std::set<std::string> names;
      for (const auto& c : st.cases) names.insert(c.name);
      std::vector<std::string> others;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(L.cases, ec))
        if (e.is_directory() && !names.count(e.path().filename().string())) others.push_back(e.path().filename().string());
      std::sort(others.begin(), others.end());
      if (!others.empty()) {
        std::string list;
        for (size_t k = 0; k < others.size() && k < 5; ++k) list += (k ? ", " : "") + others[k];
        if (others.size() > 5) list += ", ...";
        spdlog::warn("study: {} holds {} case{} that {} does not have ({}): kept in {}, left out of study.csv, "
                     "study.json and report.md, which this study rewrites",
                     L.out.string(), others.size(), others.size() == 1 ? "" : "s", o.study, list, L.cases.string());
      }
    }
  } catch (...) {
    if (!check_dir.empty()) fs::remove_all(check_dir);
    stop_workers();
    throw;
  }

  std::vector<std::string> changed;
  size_t invalid = 0;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    if (plans[i].state == State::Changed) changed.push_back(st.cases[i].name);
    if (plans[i].state == State::Invalid) ++invalid;
  }
  if (o.check) {
    for (size_t i = 0; i < st.cases.size(); ++i) {
      const Plan& p = plans[i];
      std::cout << st.cases[i].name << ": "
                << (p.state == State::Invalid ? "invalid: " + p.reason
                    : p.state == State::Changed ? std::string(o.force ? "changed: runs again (--force): "
                                                                      : "changed: refused without --force: ") +
                                                      p.reason
                                                : std::string("valid, ") + state_name(p.state))
                << (p.same_scene_as >= 0
                        ? "; " + same_scene_sentence(st, static_cast<size_t>(p.same_scene_as), i, "resolved configurations")
                        : std::string())
                << "\n";
    }
    stop_workers();
    return invalid > 0 || (!changed.empty() && !o.force) ? 2 : 0;
  }
  if (invalid > 0) {
    // A case that cannot start is a bad study (or base scene), found before anything
    // runs (as --check finds it): not a failed case hours into the study. A case that
    // fails while it runs is `failed`, and the others run.
    stop_workers();
    std::string list, first;
    for (size_t i = 0; i < st.cases.size(); ++i)
      if (plans[i].state == State::Invalid) {
        list += (list.empty() ? "" : ", ") + st.cases[i].name;
        if (first.empty()) {
          first = st.cases[i].name + ": " + plans[i].reason;
          while (!first.empty() && (first.back() == '.' || first.back() == '\n')) first.pop_back();
        }
      }
    throw InputError(o.study + ": " + std::to_string(invalid) + " case(s) have a config that the study or `pendular run --check` refuses (" + list + "; the first: " + first +
                     "); nothing ran: fix the study file's values (or its base scene); --check lists every case");
  }
  if (!changed.empty() && !o.force) {
    stop_workers();
    std::string list, threads_note;
    for (const auto& n : changed) list += (list.empty() ? "" : ", ") + n;
    for (size_t i = 0; i < st.cases.size() && threads_note.empty(); ++i)
      if (plans[i].state == State::Changed && !plans[i].ran_at_threads.empty())
        threads_note = "; the first (it ran at threads = " + plans[i].ran_at_threads + ", this study runs " +
                       std::to_string(threads) + ")";
    throw InputError(o.study + ": " + std::to_string(changed.size()) + " case(s) in " + L.cases.string() +
                     " ran with another resolved config (" + list + threads_note +
                     "); refused: give --force to run them again from scratch, or another --out.");
  }

  std::vector<CaseOutcome> outcomes(st.cases.size());
  for (size_t i = 0; i < st.cases.size(); ++i)
    if (plans[i].same_scene_as >= 0)
      outcomes[i].notes.push_back(
          same_scene_sentence(st, static_cast<size_t>(plans[i].same_scene_as), i, "resolved configurations"));
  Progress progress;
  progress.total = st.cases.size();
  progress.jobs = world ? world->size() - 1 : jobs;
  std::vector<size_t> queue;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    const Plan& p = plans[i];
    if (p.state == State::Done) {  // (no case is invalid here: the study was refused above)
      ++progress.done;
      progress.done_cost += p.cost;
      progress.done_wall += wall_time_of(L.cases / st.cases[i].name);
    } else {
      queue.push_back(i);
      progress.left_cost += p.cost;
    }
  }
  // Longest expected first: the last cases to finish are then the short ones.
  std::stable_sort(queue.begin(), queue.end(), [&](size_t a, size_t b) { return plans[a].cost > plans[b].cost; });
  collate_study(st, L.out.string(), outcomes);
  progress.print(true);

  auto finished = [&](size_t i, const std::string& failure) {
    --progress.running;
    if (failure.empty()) {
      ++progress.done;
      progress.done_cost += plans[i].cost;
      progress.done_wall += wall_time_of(L.cases / st.cases[i].name);
    } else {
      outcomes[i].failure = failure;
      ++progress.failed;
      spdlog::warn("case {} failed: {}", st.cases[i].name, failure);
    }
    collate_study(st, L.out.string(), outcomes);
    progress.print(true);
  };
  auto start = [&](size_t i) {
    prepare_fresh(L, st.cases[i], plans[i]);
    progress.left_cost -= plans[i].cost;
    ++progress.running;
  };

  if (world) {
    size_t next = 0;
    int active = 0;
    for (int r = 1; r < world->size(); ++r) {
      if (next < queue.size()) {
        const size_t i = queue[next++];
        start(i);
        world->send(r, "run " + std::to_string(i) + " " + (plans[i].state == State::Resume ? "1" : "0") + " " +
                           std::to_string(plans[i].threads) + " " + st.cases[i].name);
        ++active;
      } else {
        world->send(r, "stop");
      }
    }
    while (active > 0) {
      int from = 0;
      const std::string msg = world->receive(from);
      std::istringstream in(msg);
      std::string word;
      size_t i = 0;
      in >> word >> i;
      std::string failure;
      std::getline(in, failure);
      if (!failure.empty() && failure.front() == ' ') failure.erase(0, 1);
      finished(i, failure);
      if (next < queue.size()) {
        const size_t k = queue[next++];
        start(k);
        world->send(from, "run " + std::to_string(k) + " " + (plans[k].state == State::Resume ? "1" : "0") + " " +
                              std::to_string(plans[k].threads) + " " + st.cases[k].name);
      } else {
        world->send(from, "stop");
        --active;
      }
    }
  } else {
    std::map<pid_t, size_t> running;
    size_t next = 0;
    while (next < queue.size() || !running.empty()) {
      while (static_cast<int>(running.size()) < jobs && next < queue.size()) {
        const size_t i = queue[next++];
        start(i);
        const std::string log = (L.logs / (st.cases[i].name + ".txt")).string();
        running[spawn(run_args(o.program, L, st.cases[i], plans[i]), plans[i].threads, log, log)] = i;
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && running.count(pid)) {
        const size_t i = running[pid];
        running.erase(pid);
        const std::string log = (L.logs / (st.cases[i].name + ".txt")).string();
        // A case stopped by SIGINT or SIGTERM (the study's own stop, passed on) wrote a
        // checkpoint and exits 128 + the signal: it is pending, not failed, and resumes
        // when the study runs again.
        const bool stopped = WIFEXITED(status) && (WEXITSTATUS(status) == 128 + SIGINT || WEXITSTATUS(status) == 128 + SIGTERM);
        if (stopped) {
          --progress.running;
          spdlog::info("case {} was stopped; it resumes from its checkpoint when the study runs again", st.cases[i].name);
          collate_study(st, L.out.string(), outcomes);
          continue;
        }
        const bool ok = succeeded(status) && fs::exists(L.cases / st.cases[i].name / "summary.json");
        finished(i, ok ? std::string() : failure_of(status, log));
        continue;
      }
      if (pid < 0 && errno != EINTR && errno != ECHILD) throw RunError(std::string("waitpid: ") + std::strerror(errno));
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      progress.print(false);
    }
  }
  const int done = collate_study(st, L.out.string(), outcomes);
  say_to_stderr("study: " + std::to_string(done) + " of " + std::to_string(st.cases.size()) + " cases done; " +
                (L.out / "study.csv").string());
  return done == static_cast<int>(st.cases.size()) ? 0 : 1;
}

}  // namespace pendular
