// `pendular run CONFIG.yaml [--out DIR] [--set path.to.key=value ...] [--resume | --force] [--check]`
//
// Exit status: 0 finished (or, with --resume, already finished before); 2 bad input,
// a refused output folder included (a finished or interrupted run there without
// --force, a folder another process holds); 1 a failed run; 128 + the signal (130
// SIGINT, 143 SIGTERM) when stopped by a signal, after a checkpoint, with the command
// that resumes it on stderr.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <csignal>
#include <fstream>
#include <iostream>
#include <iterator>

#include "commands.hpp"
#include "out_folder.hpp"
#include "pendular/logging.hpp"
#include "pendular/run_signals.hpp"
#include "pendular/error.hpp"
#include "pendular/runner.hpp"
#include "progress.hpp"

namespace pendular::app {
namespace {

// A word as the shell reads it back.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-./=:,+@%") ==
                        std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// This process's own command line with --resume in place of --force: the exact
// command that continues the run (global options such as --plugin included).
std::string resume_command() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> words;
  for (size_t k = 0; k < all.size();) {
    const size_t e = all.find('\0', k);
    words.push_back(all.substr(k, e == std::string::npos ? std::string::npos : e - k));
    if (e == std::string::npos) break;
    k = e + 1;
  }
  // A case of `pendular study` is started as /proc/self/exe: name the program itself.
  std::error_code ec;
  if (!words.empty() && words[0] == "/proc/self/exe") {
    const auto real = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) words[0] = real.string();
  }
  std::string cmd;
  bool has_resume = false;
  for (const auto& w : words) {
    if (w == "--force") continue;
    has_resume = has_resume || w == "--resume";
    cmd += (cmd.empty() ? "" : " ") + shell_word(w);
  }
  if (cmd.empty()) cmd = "pendular run CONFIG --out DIR";
  return has_resume ? cmd : cmd + " --resume";
}


}  // namespace

Command add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a scene (stages, outputs, checkpoints)");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("config", o->config, "scene YAML file")->required();
  cmd->add_option("--out", o->out_dir, "output folder (default: out)");
  cmd->add_option("--set", o->sets, "override a config value: path.to.key=value (repeatable)")
      ->allow_extra_args(false);  // one value per --set: `--set k=v CONFIG` leaves CONFIG positional
  auto* resume = cmd->add_flag("--resume", o->resume,
                               "continue the interrupted run in the output folder from its last checkpoint "
                               "(a finished run: nothing to do, exit 0)");
  cmd->add_flag("--force", o->force,
                "delete the outputs of a run already in the output folder (finished or interrupted), then run")
      ->excludes(resume);
  cmd->add_flag("--check", o->check_only,
                "validate only: build the scene, stages and statistics, check the output folder (and the checkpoint "
                "with --resume), print the resolved config, write nothing");
  return [o]() {
    refuse_unusable_out(o->out_dir);
    auto reporter = std::make_shared<ProgressReporter>();
    RunOptions opt = *o;
    opt.progress = [reporter](const ProgressInfo& p) { reporter->update(p); };
    if (!opt.check_only) install_stop_signal_handlers();
    // A run refused for its input, or one whose scene could not be built (a plugin's
    // constructor that failed), leaves no folder it made itself (the lock is taken, and
    // the folder made, before the scene is read): it held nothing but the lock.
    namespace fs = std::filesystem;
    const bool out_existed = fs::exists(opt.out_dir);
    RunResult r;
    try {
      r = run_scene(opt);
    } catch (...) {
      std::error_code ec;
      if (!out_existed && fs::is_directory(opt.out_dir, ec)) {
        bool only_lock = true;
        for (const auto& e : fs::directory_iterator(opt.out_dir, ec)) only_lock = only_lock && e.path().filename() == "pendular.lock";
        if (only_lock) fs::remove_all(opt.out_dir, ec);
      }
      throw;
    }
    reporter->finish();
    check_log_files();
    switch (r.end) {
      case RunEnd::finished:
      case RunEnd::already_finished:
        return 0;
      case RunEnd::interrupted:
        say_to_stderr(std::string("interrupted by ") +
                      (r.signal == SIGINT ? "SIGINT" : r.signal == SIGTERM ? "SIGTERM" : "a signal") + " at step " +
                      std::to_string(r.step) + "; checkpoint written in " + opt.out_dir + "; resume with: " +
                      resume_command());
        return 128 + r.signal;
      case RunEnd::stopped:
        return 1;
    }
    return 1;
  };
}

}  // namespace pendular::app
