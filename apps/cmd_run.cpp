// `pendular run CONFIG.yaml [--out DIR] [--set path.to.key=value ...] [--resume] [--check]`
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "commands.hpp"
#include "pendular/error.hpp"
#include "pendular/runner.hpp"
#include "progress.hpp"

namespace pendular::app {
namespace {

// --out must name a folder that exists or can be made: refuse a file, or a path whose
// nearest existing ancestor is not a writable folder, with a sentence (exit 2) before
// anything runs, instead of a raw "filesystem error" later. Nothing is created here,
// so that --check still writes nothing.
void refuse_unusable_out(const std::string& out) {
  namespace fs = std::filesystem;
  const std::string allowed = "; allowed: a folder path that exists or can be created and written.";
  if (out.empty()) throw InputError("--out '' is refused (it is empty)" + allowed);
  std::error_code ec;
  fs::path p = fs::absolute(out, ec);
  if (ec) throw InputError("--out '" + out + "' is refused (" + ec.message() + ")" + allowed);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw InputError("--out '" + out + "' is a file" + allowed);
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' is not a folder" + allowed);
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' cannot be written (" + std::strerror(errno) +
                     ")" + allowed);
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a scene (stages, outputs, checkpoints)");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("config", o->config, "scene YAML file")->required();
  cmd->add_option("--out", o->out_dir, "output folder (default: out)");
  cmd->add_option("--set", o->sets, "override a config value: path.to.key=value (repeatable)");
  cmd->add_flag("--resume", o->resume, "continue from the last checkpoint in the output folder");
  cmd->add_flag("--check", o->check_only,
                "validate only: build the scene, stages and statistics, print the resolved config, write nothing");
  return [o]() {
    refuse_unusable_out(o->out_dir);
    auto reporter = std::make_shared<ProgressReporter>();
    RunOptions opt = *o;
    opt.progress = [reporter](const ProgressInfo& p) {
      reporter->update(p.stage, p.stage_fraction, p.overall_fraction, p.axial_strain, p.steps_per_s);
    };
    const bool finished = run_scene(opt);
    reporter->finish();
    return finished ? 0 : 1;
  };
}

}  // namespace pendular::app
