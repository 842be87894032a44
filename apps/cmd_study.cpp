// `pendular study STUDY.yaml --out DIR [--jobs N] [--threads T] [--list] [--check] [--force] [--mpi]`
#include <csignal>
#include <filesystem>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "flag_value.hpp"
#include "out_folder.hpp"
#include "pendular/error.hpp"
#include "pendular/study_runner.hpp"

namespace pendular::app {

Command add_study_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("study", "run a study: a set of scenes along axes, skipped, resumed and collated");
  auto o = std::make_shared<StudyOptions>();
  cmd->add_option("study", o->study, "study YAML file")->required();
  cmd->add_option("--out", o->out_dir, "the study's folder: cases/, configs/, logs/, study.csv, study.json, report.md");
  // Read by a parameter table's rules (flag_value.hpp), not by CLI11: `--jobs abc` is
  // the program's sentence with what is allowed, not "Could not convert".
  auto texts = std::make_shared<std::pair<std::string, std::string>>();
  auto* jobs = cmd->add_option("--jobs", texts->first, "cases run at once (default: the usable CPUs / threads)");
  auto* threads = cmd->add_option("--threads", texts->second,
                                  "engine threads per case (default 1); jobs x threads <= the usable CPUs");
  cmd->add_flag("--list", o->list, "list the cases and their state; run nothing");
  cmd->add_flag("--check", o->check, "check every case's config (run --check) and what the study would do; write nothing");
  cmd->add_flag("--force", o->force, "run again, from scratch, the cases whose resolved config changed");
  cmd->add_flag("--mpi", o->mpi, "under mpirun: rank 0 deals the cases to the other ranks");
  return [o, texts, jobs, threads]() {
    // 0 is the options' "not given" inside (the default split); given, it must be 1 or
    // more (an integer written as the scene's are: 2, 2.0, 1e1).
    const ParameterSpec count = ParameterSpec::integer("count").at_least(1).at_most(1e6);
    if (jobs->count() > 0) o->jobs = static_cast<int>(flag_integer("--jobs", texts->first, count));
    if (threads->count() > 0) o->threads = static_cast<int>(flag_integer("--threads", texts->second, count));
    if (!o->out_dir.empty()) refuse_unusable_out(o->out_dir);
    // SIGINT stops a study as it stops a run, also where the study was started with it
    // ignored (a background job of a non-interactive shell): the cases, signalled by
    // the study's end (their parent-death signal) or with it, checkpoint and are
    // pending; the next study resumes them.
    if (!o->list && !o->check) std::signal(SIGINT, SIG_DFL);
    // A study refused for its input (a case that cannot start, found before anything
    // runs) leaves no folder it made itself, as a refused run does: it held only the
    // composed configs and empty cases/ and logs/ (the session-21 audit, item 4).
    namespace fs = std::filesystem;
    std::error_code ec;
    const bool out_existed = o->out_dir.empty() || fs::exists(o->out_dir, ec);
    try {
      if (!o->out_dir.empty() && !o->list && !o->check) make_out_folder(o->out_dir);
      return run_study(*o);
    } catch (const InputError&) {
      if (!out_existed) fs::remove_all(o->out_dir, ec);
      throw;
    }
  };
}

}  // namespace pendular::app
