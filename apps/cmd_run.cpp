// `pendular run CONFIG.yaml [--out DIR] [--set path.to.key=value ...] [--resume] [--check]`
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "pendular/runner.hpp"
#include "progress.hpp"

namespace pendular::app {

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
