// pendular: the single program. Subcommands: run, bridge, verify, sff, plugins, study.
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <thread>

#include "commands.hpp"
#include "pendular/error.hpp"
#include "pendular/logging.hpp"
#include "pendular/mpi_world.hpp"
#include "pendular/plugin_loader.hpp"

namespace pendular {
int builtin_plugins_anchor();
}

namespace {
// The engine runs its own threads (thread_team.hpp, PENDULAR_WAIT_POLICY); an OpenMP
// region elsewhere (a plugin loaded at run time, a library built with OpenMP) would
// run on libgomp's, whose default spins a waiting thread for ~0.3 ms at every barrier
// and between regions, taking the cores other work needs: two spinning 2-thread runs
// on 2 cores fell to a fraction of one run's throughput (README, bench/threads.sh).
// libgomp reads its settings before main, so the program starts itself again with
// OMP_WAIT_POLICY=PASSIVE when neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set.
// A failed exec leaves the run as it is, never stops it.
void make_idle_threads_sleep(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (::setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}
// A bad input (a flag, a study file) is the same on every rank of an mpirun: rank 0
// says it, the other ranks exit with the same code in silence (their copies of the
// sentence were the audit's "printed by every rank"). Read from the launcher's
// environment, since the error may come before MPI_Init; the study's cases, which are
// no ranks, start without these variables (study_runner.cpp).
bool another_ranks_bad_input() {
  for (const char* name : pendular::kLauncherRankVariables)
    if (const char* v = std::getenv(name)) {
      if (std::string(v) == "0") return false;
      // mpirun ends the whole job at the first rank that exits non-zero: a rank that
      // left at once could have rank 0 killed before its sentence was written, and the
      // user would see mpirun's banner alone (seen in StudyCli.MpiRefuses... under
      // load). So it leaves rank 0 the time to say it (rank 0 then exits first, and
      // mpirun ends this rank).
      std::this_thread::sleep_for(std::chrono::seconds(3));
      return true;
    }
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  make_idle_threads_sleep(argv);
  pendular::builtin_plugins_anchor();
  CLI::App app{"Pendular: DEM for wet granular materials in the pendular state"};
  app.require_subcommand(1);
  std::string log_level = "info", log_file;
  std::vector<std::string> plugin_paths;
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off");
  app.add_option("--log-file", log_file, "also write the log to this file");
  app.add_option("--plugin", plugin_paths, "load a plugin shared library (repeatable)");

  std::map<CLI::App*, pendular::app::Command> commands;
  auto add = [&](pendular::app::Command (*f)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    auto cmd = f(app);
    commands[app.get_subcommands({}).at(before)] = cmd;
  };
  add(&pendular::app::add_run_command);
  add(&pendular::app::add_plugins_command);
  add(&pendular::app::add_bridge_command);
  add(&pendular::app::add_verify_command);
  add(&pendular::app::add_sff_command);
  add(&pendular::app::add_study_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // The first word that is not an option (nor an option's value) names the command:
    // say so when it is not one, instead of CLI11's "A subcommand is required".
    std::string names, command;
    for (const auto* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--log-level" || a == "--log-file" || a == "--plugin") {
        ++i;
        continue;
      }
      if (a.rfind("-", 0) == 0) continue;
      bool known = false;
      for (const auto* sub : app.get_subcommands({})) known = known || sub->get_name() == a;
      if (!known) {
        if (another_ranks_bad_input()) return 2;
        pendular::say_to_stderr("error: '" + a + "' is not a pendular command; allowed: " + names + " (see pendular --help).");
        return 2;
      }
      command = a;
      break;
    }
    // CLI11's own sentence, and what is allowed: the command's options (session 29's
    // audit: "The following argument was not expected: --bogus" said nothing more).
    const std::string help = command.empty() ? "pendular --help" : "pendular " + command + " --help";
    if (!another_ranks_bad_input())
      pendular::say_to_stderr(std::string("error: ") + e.what() + "; allowed: the options and arguments `" + help +
                              "` lists.");
    return 2;
  }
  try {
    pendular::setup_logging(log_level, log_file);
    for (const auto& p : plugin_paths) {
      for (const auto& name : pendular::load_plugin_library(p, "--plugin")) spdlog::debug("loaded plugin {} from {}", name, p);
    }
    for (auto* sub : app.get_subcommands()) {
      const int rc = commands.at(sub)();
      // What a command printed (JSON, a resolved config, a table) is its result: a
      // standard output that could not take it (a full disk, /dev/full, a closed pipe)
      // is a failure, not exit 0 with the result lost.
      std::cout.flush();
      if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
        pendular::say_to_stderr(std::string("error: the standard output could not be written (") + std::strerror(errno) +
                                "); the command's result is lost.");
        return 1;
      }
      return rc;
    }
  } catch (const pendular::InputError& e) {
    if (!another_ranks_bad_input()) pendular::say_to_stderr(std::string("error: ") + e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    // A size the program should have refused with its limit; never the raw "std::bad_alloc".
    pendular::say_to_stderr("error: the run needs more memory than this machine can give it; allowed: smaller sizes "
                            "(particle counts, table points, curve points).");
    return 1;
  } catch (const std::exception& e) {
    pendular::say_to_stderr(std::string("error: ") + e.what());
    return 1;
  } catch (...) {
    // Only a plugin's code throws what is not a std::exception; without this,
    // std::terminate and an abort.
    pendular::say_to_stderr(
        "error: an exception that is not a std::exception ended the command (a plugin library's code threw it); the "
        "plugin must throw std::exception or pendular::RunError.");
    return 1;
  }
  return 0;
}
