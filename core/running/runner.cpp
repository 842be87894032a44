#include "pendular/runner.hpp"

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>
#include <sys/resource.h>

#include <cstdlib>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "pendular/atomic_file.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/checkpoint_policy.hpp"
#include "pendular/error.hpp"
#include "pendular/integrator.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/lammps_data.hpp"
#include "pendular/logging.hpp"
#include "pendular/measurements.hpp"
#include "pendular/output_directory.hpp"
#include "pendular/simd.hpp"
#include "pendular/registry.hpp"
#include "pendular/resolved_changes.hpp"
#include "pendular/run_signals.hpp"
#include "pendular/run_summary.hpp"
#include "pendular/study_runner.hpp"
#include "pendular/sample_schedule.hpp"
#include "pendular/scene.hpp"
#include "pendular/scene_file.hpp"
#include "pendular/snapshot_writer.hpp"
#include "pendular/stage.hpp"
#include "pendular/statistics_set.hpp"
#include "pendular/timeseries_writer.hpp"

namespace fs = std::filesystem;

namespace pendular {
namespace {

// User + system time of every thread of this process so far.
double process_cpu_seconds() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

}  // namespace

namespace {

std::vector<ParameterSpec> output_parameters() {
  return {
      ParameterSpec::integer("sample_interval").defaults_to(1000.0).at_least(1).described(
          "steps between rows of timeseries.csv"),
      ParameterSpec::integer("shear_start_rows").defaults_to(12.0).at_least(0).described(
          "extra rows of a shearing stage, log-spaced in axial strain over its first sample_interval steps "
          "(steps 1, ..., sample_interval^((n-1)/n)), where q rises steepest; 0: none"),
      ParameterSpec::integer("snapshot_interval").defaults_to(0.0).at_least(0).described(
          "steps between ParaView snapshots; 0: at the end of every stage only"),
      ParameterSpec::integer("checkpoint_interval").defaults_to(0.0).at_least(0).described(
          "steps between checkpoints; 0: by wall time only"),
      ParameterSpec::real("checkpoint_seconds", "s").defaults_to(60.0).at_least(0).described(
          "wall-clock seconds between checkpoints (0: by steps only)"),
      ParameterSpec::real("critical_window", "1").defaults_to(0.05).above(0).at_most(1).described(
          "critical state: mean over this last span of axial strain (DESIGN: 0.05)"),
  };
}

// The error that ends a run, into the run's log file (main prints it on stderr; the
// file would otherwise end at the last progress line).
void log_failure(spdlog::sinks::sink& sink, const std::string& what) {
  sink.log(spdlog::details::log_msg(spdlog::default_logger()->name(), spdlog::level::err, what));
  sink.flush();
}

// Removes a sink from the default logger when it goes out of scope.
struct SinkGuard {
  std::shared_ptr<spdlog::sinks::sink> sink;
  ~SinkGuard() { detach(); }
  void detach() {
    if (!sink) return;
    auto& v = spdlog::default_logger()->sinks();
    v.erase(std::remove(v.begin(), v.end(), sink), v.end());
    sink.reset();
  }
};

// A timeseries.csv that cannot continue the run (missing, shorter than the checkpoint
// recorded, another header) is bad input of --resume (exit 2), with the way out.
template <class F>
void resumable_timeseries(F&& f) {
  try {
    f();
  } catch (const RunError& e) {
    throw InputError("--resume: " + std::string(e.what()) +
                     "; allowed: the run's own timeseries.csv, as long as its checkpoint recorded (--force runs the "
                     "scene from scratch there, or use another --out).");
  }
}

// The checkpoint a resume continues from, checked against this scene (--check too). A
// checkpoint that cannot be read is bad input of --resume (exit 2), with the way out.
// A checkpoint of another fingerprint is still this scene's where the run's
// config.resolved.yaml lacks only keys that this build resolves at their defaults (the
// run was begun by an older build; `scene` sets none of them) and the fingerprint is
// that of this resolution without them: those keys into `added`.
Checkpoint checkpoint_to_resume(const std::string& path, const std::string& fingerprint, const RunOptions& opt,
                                size_t stage_count, const YAML::Node& resolved, const YAML::Node& scene,
                                std::vector<AddedKey>& added) {
  Checkpoint cp;
  try {
    cp = read_checkpoint(path);
  } catch (const RunError& e) {
    throw InputError("--resume: " + std::string(e.what()) +
                     "; allowed: the run's own intact checkpoint (--force runs the scene from scratch there, or use "
                     "another --out).");
  }
  added.clear();
  if (cp.scene_fingerprint != fingerprint) {
    // What differs, from the configuration the folder's run wrote at its start.
    std::string what;
    try {
      const YAML::Node there = YAML::LoadFile((fs::path(opt.out_dir) / "config.resolved.yaml").string());
      what = first_difference(there, resolved);
      const auto only_added = keys_added_by_this_build(there, resolved, scene);
      if (only_added && !only_added->empty()) {
        YAML::Emitter e;
        e << without_keys(resolved, *only_added);
        if (config_fingerprint(e.c_str()) == cp.scene_fingerprint) added = *only_added;
      }
    } catch (const YAML::Exception&) {
    }
    if (added.empty())
      throw InputError("--resume: " + path + " was written for another configuration than " + opt.config +
                       (opt.sets.empty() ? "" : " with these --set values") +
                       (what.empty() ? "" : " (" + what + ")") + "; resume with the same configuration.");
  }
  if (cp.stage_index < 0 || static_cast<size_t>(cp.stage_index) >= stage_count)
    throw InputError("--resume: " + path + " is in stage " + std::to_string(cp.stage_index + 1) + " but " + opt.config +
                     " has " + std::to_string(stage_count) + " stages; resume with the same configuration.");
  return cp;
}

}  // namespace

std::vector<std::string> run_sections() { return {"stages", "output", "statistics"}; }

std::vector<ParameterSpec> output_table() { return output_parameters(); }

RunResult run_scene(const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (opt.force && opt.resume)
    throw InputError("--force and --resume exclude each other: --resume continues the run in --out " + opt.out_dir +
                     ", --force deletes it and starts again.");
  SceneFile file = SceneFile::load(opt.config);
  file.set(opt.sets);  // models first, then their parameters (SceneFile::set_values)
  const OutputMode mode = opt.force ? OutputMode::force : opt.resume ? OutputMode::resume : OutputMode::fresh;

  // One process per output folder; the folder's run is never replaced unasked.
  std::unique_ptr<RunFolderLock> lock;
  if (!opt.check_only) lock = std::make_unique<RunFolderLock>(opt.out_dir);
  // A finished run and --resume: nothing to do if it is this configuration's run (told
  // once the configuration is resolved, below), refused if it is another's.
  const bool finished_before = refuse_run_folder(opt.out_dir, inspect_run_folder(opt.out_dir), mode);
  // What the scene logs while it is built goes to log.txt too, once that is opened
  // (after --force has cleared the old run: a bad config must not cost the old run).
  SinkGuard early{opt.check_only ? nullptr : std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(2000)};
  if (early.sink) spdlog::default_logger()->sinks().push_back(early.sink);

  BuiltScene scene = build_scene(file, run_sections());
  Simulation& sim = *scene.simulation;
  // A run never starts more threads than the CPUs it may use (DESIGN.md; a study
  // refuses jobs x threads beyond them alike): threads: 100 on this 2-CPU machine ran
  // 100 (session 29's audit). Its team is made, but no step has run.
  if (const int cpus = usable_cpus(); sim.threads() > cpus) {
    const long given = scene.resolved["threads"] ? scene.resolved["threads"].as<long>() : 0;
    if (given > 0)
      throw InputError("threads = " + std::to_string(given) + " asks for more threads than the " +
                       std::to_string(cpus) + " CPUs this run may use (its CPU set and cgroup quota); allowed: 1 to " +
                       std::to_string(cpus) + " (--set threads=N).");
    // The default count is OpenMP's (OMP_NUM_THREADS, else the CPUs it sees, which a
    // cgroup quota does not lower): not refused, since nothing asked for it, but loud.
    spdlog::warn("threads = 0: OpenMP's default count here is {} (OMP_NUM_THREADS, or the CPUs it sees), more than "
                 "the {} CPUs this run may use (its CPU set and cgroup quota): the run starts more threads than "
                 "its CPUs; set threads (or OMP_NUM_THREADS) to at most {}",
                 sim.threads(), cpus, cpus);
  }

  // Stages.
  if (!file.has("stages") || !file.section("stages").IsSequence() || file.section("stages").size() == 0) {
    std::string types;
    for (const auto& n : Registry::global().names("stage")) types += (types.empty() ? "" : ", ") + n;
    const std::string allowed = "allowed: a list of stages, each a map with type: (" + types + ") and its parameters.";
    if (!file.has("stages")) throw InputError(file.path() + ": stages is required and missing; " + allowed);
    // Present, but not a list of stages: where it was written (its file and line, or
    // the --set that gave it) and what it is (session 29's audit: "required and missing").
    const YAML::Node given = file.section("stages");
    throw InputError(locate(file.path(), given, "stages").describe() + " = " +
                     (given.IsScalar() ? "'" + given.Scalar() + "'" : given.IsMap() ? "a map" : "an empty list") +
                     " is refused; " + allowed);
  }
  std::vector<std::unique_ptr<Stage>> stages;
  std::vector<std::string> stage_names;
  std::vector<ParameterSet> stage_params;
  stage_params.reserve(file.section("stages").size());  // (references into it are kept while it fills)
  // A stage may integrate with its own integrator (`integrator:` in the stage, any
  // stage type): e.g. local damping for preparation and consolidation, the scene's
  // integrator for shearing. Null: the scene's.
  std::vector<std::unique_ptr<Integrator>> stage_integrators;
  // The largest friction any stage sets, and where (for an integrator that cannot
  // carry friction: refused here, with the YAML path, not at the first frictional step
  // hours into the run).
  double stage_friction = 0.0;
  std::string stage_friction_at;
  YAML::Node stages_resolved(YAML::NodeType::Sequence);
  const YAML::Node list = file.section("stages");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = "stages[" + std::to_string(i) + "]";
    ParameterSet& params = stage_params.emplace_back();
    stages.push_back(Registry::global().create_from_yaml<Stage>(list[i], file.path(), at, "type", &params, {"integrator"}));
    stage_names.push_back(list[i]["type"].as<std::string>());
    for (const char* key : {"friction", "friction_after"})
      if (params.has(key) && params.real(key) > stage_friction) {
        stage_friction = params.real(key);
        stage_friction_at = at + "." + key;
      }
    YAML::Node n(YAML::NodeType::Map);
    n["type"] = stage_names.back();
    for (const auto& [k, v] : params.values()) n[k] = params.to_text(k);
    stage_integrators.emplace_back();
    if (list[i]["integrator"]) {
      const YAML::Node given = list[i]["integrator"];
      YAML::Node spec(YAML::NodeType::Map);  // `integrator: local-damping`: the model by name
      if (given.IsScalar()) spec["model"] = given.Scalar();
      const YAML::Node& use = given.IsScalar() ? spec : given;
      ParameterSet ip;
      stage_integrators.back() =
          Registry::global().create_from_yaml<Integrator>(use, file.path(), at + ".integrator", "model", &ip);
      YAML::Node r(YAML::NodeType::Map);
      r["model"] = use["model"].as<std::string>();
      for (const auto& [k, v] : ip.values()) r[k] = ip.to_text(k);
      n["integrator"] = r;
    }
    stages_resolved.push_back(n);
  }
  // A servo without walls moves planes that push nothing: the box it measures shrinks
  // through the particles (e fell to -0.996 while the strains stayed 0).
  for (size_t i = 0; i < stages.size(); ++i)
    if (stages[i]->moves_walls() && !sim.walls().enabled)
      throw InputError(file.path() + ": stages[" + std::to_string(i) + "] (" + stage_names[i] +
                       ") drives the walls, but walls.enabled = false; allowed: walls enabled (the default) for a "
                       "stage that loads the sample, or stages that do not move walls (radius-expansion).");
  // The friction each stage leaves, in order (a stage's `friction` while it runs, its
  // `friction_after` once it is applied; a key left out keeps the friction), and a loud
  // warning where a shearing stage would shear at another friction than
  // material.friction, the scene's friction for shearing (the paper's Table 1): a
  // dense preparation's friction 0 (radius-expansion's default) is kept unless a later
  // stage sets one, and the test then shears a frictionless sample.
  {
    double friction = sim.material().friction;
    std::string set_by = "material.friction";
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string at = "stages[" + std::to_string(i) + "]";
      const ParameterSet& params = stage_params[i];
      if (params.has("friction")) {
        friction = params.real("friction");
        set_by = at + ".friction" + (list[i]["friction"] ? "" : ", " + stage_names[i] + "'s default");
      }
      if (stages[i]->is_shearing() && friction != sim.material().friction)
        spdlog::warn("{} ({}) shears at friction {} (set by {}), not at material.friction = {}: give the friction to "
                     "shear at as friction_after of a stage before it (the paper's procedure: "
                     "isotropic-compression's friction_after: 0.5), or set material.friction to the one meant",
                     at, stage_names[i], friction, set_by, sim.material().friction);
      if (params.has("friction_after")) {
        friction = params.real("friction_after");
        set_by = at + ".friction_after";
      }
    }
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const Integrator& integ = stage_integrators[i] ? *stage_integrators[i] : sim.integrator();
    if (!integ.frictionless_only()) continue;
    const std::string where = stage_integrators[i] ? "stages[" + std::to_string(i) + "].integrator" : "integrator";
    std::ostringstream os;
    if (sim.material().friction > 0.0)
      os << "material.friction = " << sim.material().friction;
    else if (stage_friction > 0.0)
      os << stage_friction_at << " = " << stage_friction;
    if (os.str().empty()) continue;
    throw InputError(file.path() + ": " + where + " = " + integ.description() +
                     " integrates frictionless scenes only (a contact's tangential spring is a history, not a state "
                     "of its ODE), but " + os.str() + "; allowed: friction 0 throughout (material.friction and every "
                     "stage's friction keys), or another integrator (velocity-verlet)");
  }
  const ParameterSet out_p = parse_parameters(output_parameters(), file.has("output") ? file.section("output")
                                                                                       : YAML::Node(YAML::NodeType::Map),
                                              file.path(), "output");
  // Statistics modules: only those the scene names are built (none: no cost at all).
  YAML::Node statistics_resolved;
  const StatisticsSet statistics = make_statistics_set(file.section("statistics"), file.path(), &statistics_resolved);
  YAML::Node resolved = scene.resolved;
  resolved["stages"] = stages_resolved;
  if (!statistics.empty()) resolved["statistics"] = statistics_resolved;
  YAML::Emitter fp_emitter;
  fp_emitter << resolved;  // the fingerprint covers everything but the output settings
  const std::string fingerprint = config_fingerprint(fp_emitter.c_str());
  YAML::Node out_node(YAML::NodeType::Map);
  for (const auto& [k, v] : out_p.values()) out_node[k] = out_p.to_text(k);
  resolved["output"] = out_node;
  YAML::Emitter resolved_emitter;
  resolved_emitter << resolved;
  const std::string resolved_text = std::string(resolved_emitter.c_str()) + "\n";
  if (finished_before) {
    // The finished run's inputs against these (the output settings aside, as for a
    // checkpoint's fingerprint): "nothing to do" only for the same run.
    const std::string old_path = (fs::path(opt.out_dir) / "config.resolved.yaml").string();
    bool same = false;
    try {
      YAML::Node old = YAML::LoadFile(old_path);
      if (old.IsMap()) old.remove("output");
      YAML::Emitter old_e;
      old_e << old;
      same = old_e.c_str() == normalised_yaml(fp_emitter.c_str());
      // Begun and finished by an older build whose tables lacked keys this one resolves
      // at their defaults: the same scene's run.
      const auto added = same ? std::nullopt : keys_added_by_this_build(old, resolved, file.root());
      if (added && !added->empty()) {
        same = true;
        spdlog::info("--resume: the run in {} was made by a build without {} (this build's defaults)", opt.out_dir,
                     describe_keys(*added));
      }
    } catch (const YAML::Exception&) {
    }
    if (!same)
      throw InputError("--resume: the run in " + opt.out_dir + " is finished, with another configuration than " +
                       opt.config + " with these --set values (" + old_path +
                       " differs); allowed: the same configuration (nothing to do), --force to run this one there "
                       "from scratch, or another --out.");
    spdlog::info("--resume: the run in {} is finished (summary.json); nothing to do (--force runs it again)", opt.out_dir);
    return {RunEnd::already_finished, 0, 0};
  }

  {
    // How the engine's idle threads wait (PENDULAR_WAIT_POLICY, thread_team.hpp).
    spdlog::info("{} thread{}; idle threads wait: {}", sim.threads(), sim.threads() == 1 ? "" : "s",
                 describe(sim.wait_policy()));
    spdlog::info("force kernels: kernels.simd: {}; vector instruction set here: {}", simd_mode_name(sim.simd()),
                 simd_target());
  }
  const fs::path out(opt.out_dir);
  const std::string csv_path = (out / "timeseries.csv").string();
  const std::string ckpt_path = (out / "checkpoint.bin").string();
  const std::vector<std::string> columns = timeseries_columns(sim.wet(), statistics);
  // Output settings may change at a resume (they change no physics); said, since the
  // rows from its step on follow the new ones.
  auto warn_of_changed_output = [&](long step) {
    try {
      const YAML::Node old = YAML::LoadFile((out / "config.resolved.yaml").string());
      const std::string d = first_difference(old["output"], resolved["output"], "output");
      if (!d.empty())
        spdlog::warn("--resume: the output settings differ from the run's ({}): the rows, snapshots and checkpoints "
                     "from step {} on follow the new ones",
                     d, step);
    } catch (const YAML::Exception&) {
    }
  };
  // A resume's checkpoint and timeseries, checked (and changed output settings said)
  // before anything in the folder is written: config.resolved.yaml is the run's until
  // then, and what differs is read from it.
  // Keys this build resolves that the run's build did not have (a resume of an older
  // build's run): config.resolved.yaml keeps the run's text until the resumed part's
  // first checkpoint, whose fingerprint is this build's (a resume stopped before that
  // meets the old pair again, and resumes as this one did).
  std::vector<AddedKey> added_keys;
  auto checked_resume = [&] {
    Checkpoint cp =
        checkpoint_to_resume(ckpt_path, fingerprint, opt, stages.size(), resolved, file.root(), added_keys);
    resumable_timeseries([&] { TimeseriesWriter::check_resumable(csv_path, columns, cp.rows_written); });
    if (!added_keys.empty())
      spdlog::warn("--resume: the run in {} was begun by a build without {}: its steps from {} on take these keys at "
                   "this build's defaults (config.resolved.yaml lists them from the next checkpoint on)",
                   opt.out_dir, describe_keys(added_keys), cp.step);
    warn_of_changed_output(cp.step);
    return cp;
  };
  if (opt.check_only) {
    if (opt.resume) {
      const Checkpoint cp = checked_resume();
      spdlog::info("--resume: {} continues at step {} (stage {}, {} rows of {})", ckpt_path, cp.step,
                   stage_names[static_cast<size_t>(cp.stage_index)], cp.rows_written, csv_path);
    }
    std::fwrite(resolved_text.data(), 1, resolved_text.size(), stdout);
    std::string names;
    for (const auto& n : stage_names) names += (names.empty() ? "" : ", ") + n;
    spdlog::info("{}: valid ({} particles; stages: {})", file.path(), sim.particles().size(), names);
    return {RunEnd::finished, 0, 0};
  }

  std::optional<Checkpoint> resume_from;
  if (opt.resume) resume_from = checked_resume();
  if (opt.force && inspect_run_folder(opt.out_dir) != RunFolderState::no_run) {
    clear_run_outputs(opt.out_dir);
    spdlog::info("--force: the outputs of the run in {} were deleted", opt.out_dir);
  }
  remove_stale_temporaries(opt.out_dir);
  // The log of the run, beside its outputs, with what was logged while building.
  SinkGuard log_file{checked_file_sink((out / "log.txt").string())};
  log_file.sink->set_level(spdlog::level::debug);
  for (const auto& m : std::static_pointer_cast<spdlog::sinks::ringbuffer_sink_mt>(early.sink)->last_raw())
    log_file.sink->log(m);
  early.detach();
  spdlog::default_logger()->sinks().push_back(log_file.sink);
  bool resolved_pending = !added_keys.empty();
  auto write_resolved = [&] {
    write_file_atomically((out / "config.resolved.yaml").string(), resolved_text, false);
    resolved_pending = false;
  };
  if (!resolved_pending) write_resolved();

  const SampleSchedule schedule(out_p.integer("sample_interval"), out_p.integer("shear_start_rows"));
  const long snapshot_interval = out_p.integer("snapshot_interval");
  CheckpointPolicy checkpoint_policy(out_p.integer("checkpoint_interval"), out_p.real("checkpoint_seconds"));

  double d_mean = 0;
  const Particles& parts = sim.particles();
  for (size_t i = 0; i < parts.size(); ++i)
    d_mean += 2.0 * (parts.full_radius.empty() ? parts.radius[i] : parts.full_radius[i]);
  d_mean /= static_cast<double>(parts.size());
  const double density = sim.material().density;
  StageContext ctx{sim, density, StateMeasures{}};
  sim.keep_particle_sums(true);  // measure_state every step: the engine's threads sum

  // Start or resume. The run's record: the current stage and its start, the shearing
  // curve and the ends of the stages done (all in the checkpoint).
  int stage_index = 0;
  long stage_start_step = 0;
  std::vector<CurvePoint> curve;
  nlohmann::json stage_ends = nlohmann::json::array();
  bool begun = false;  // the current stage's begin() has been called
  // The cost of the invocations before this one (from the checkpoint): summary.json
  // reports the whole run's.
  double prior_wall_s = 0.0, prior_cpu_s = 0.0;
  bool prior_times_known = true;
  // The run's cost so far, over every invocation known.
  auto elapsed_wall_s = [&] {
    return prior_wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  auto elapsed_cpu_s = [&] { return prior_cpu_s + process_cpu_seconds(); };
  std::unique_ptr<TimeseriesWriter> csv;
  if (opt.resume) {
    const Checkpoint& cp = *resume_from;
    restore_checkpoint(sim, cp, ckpt_path);
    stage_index = cp.stage_index;
    stage_start_step = cp.stage_start_step;
    stages[static_cast<size_t>(stage_index)]->load_state(cp.stage_state);
    ctx.now = cp.measures;  // the engine's contact counts are not restored: measure_state() would read 0
    curve = cp.curve;
    if (cp.elapsed_wall_s < 0.0 || cp.elapsed_cpu_s < 0.0) {
      prior_times_known = false;
      spdlog::warn("checkpoint {} (format version {}) does not record the run's elapsed time: wall_time_s and "
                   "cpu_time_s in summary.json will cover this invocation only",
                   ckpt_path, cp.format_version);
    } else {
      prior_wall_s = cp.elapsed_wall_s;
      prior_cpu_s = cp.elapsed_cpu_s;
    }
    try {
      stage_ends = nlohmann::json::parse(cp.stage_ends_json);
    } catch (const nlohmann::json::exception&) {
      throw RunError("checkpoint " + ckpt_path + " is corrupt: its record of the stages done is not JSON");
    }
    resumable_timeseries(
        [&] { csv = std::make_unique<TimeseriesWriter>(TimeseriesWriter::resume(csv_path, columns, cp.rows_written)); });
    begun = true;
    spdlog::info("resumed from {} at step {} (stage {}, {} rows)", ckpt_path, sim.step_count(),
                 stage_names[static_cast<size_t>(stage_index)], cp.rows_written);
  } else {
    csv = std::make_unique<TimeseriesWriter>(TimeseriesWriter::start(csv_path, columns));
    ctx.now = measure_state(sim);
  }
  SnapshotWriter snapshots(opt.out_dir, statistics, opt.resume, sim.time());

  auto last_progress = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  long steps_since_report = 0;
  auto report_clock = std::chrono::steady_clock::now();
  double inertial_warned = 0.0;
  double stage_fraction = 0.0;  // the largest progress reached in the stage
  long steps_this_invocation = 0;
  int stages_this_invocation = 0;

  auto write_checkpoint_now = [&]() {
    sim.check_health();  // a blown-up state does not replace the last good checkpoint
    csv->sync();
    Checkpoint cp = capture_checkpoint(sim);
    cp.stage_index = stage_index;
    cp.stage_state = stages[static_cast<size_t>(stage_index)]->save_state();
    cp.rows_written = csv->rows();
    cp.scene_fingerprint = fingerprint;
    cp.stage_start_step = stage_start_step;
    cp.measures = ctx.now;
    cp.curve = curve;
    cp.stage_ends_json = stage_ends.dump();
    if (prior_times_known) {
      cp.elapsed_wall_s = elapsed_wall_s();
      cp.elapsed_cpu_s = elapsed_cpu_s();
    } else {
      cp.elapsed_wall_s = cp.elapsed_cpu_s = -1.0;  // still unknown
    }
    write_checkpoint(ckpt_path, cp);
    if (resolved_pending) write_resolved();  // after the checkpoint of this fingerprint
    checkpoint_policy.written();
    check_log_files();  // after the checkpoint: a run failed by its log can be resumed
  };
  // A row for the state now (ctx.now); the interactions must have been evaluated for it.
  auto write_row = [&](const Stage& stage, const std::string& sname) {
    // A state that has blown up is not written: the run stops here, naming the step
    // and the particle (between rows the engine checks only every health_interval steps).
    sim.check_health();
    const StateMeasures& m = ctx.now;
    // One copy of the interactions serves Eq. (4) and the statistics modules.
    const InteractionState state = interaction_state(sim);
    // The stage's prescribed strain rate, or, for a stage that prescribes none (a servo
    // consolidation, a wetting), the walls' own: the largest |dL/dt| / L over the axes
    // (that column read 0 in every consolidation row, and its quasi-static check never
    // looked there). p <= 0 has no inertial number: an empty cell, not 0.
    double rate = stage.strain_rate();
    if (!(rate > 0.0) && sim.walls().enabled) rate = sim.walls().strain_rate();
    const double inertial = m.p > 0 ? rate * d_mean * std::sqrt(density / m.p) : std::numeric_limits<double>::quiet_NaN();
    // Warned for a test only: a consolidation's servo starts fast on a loose sample at low
    // p (I 3e-3 to 7e-3 on the paper's dense one) and is judged by its equilibrium at the
    // end, not by its approach.
    if (stage.is_shearing() && inertial > 1e-3 && inertial > 2 * inertial_warned) {
      spdlog::warn("inertial number {:.3g} exceeds 1e-3 in {} (not quasi-static): lower the strain rate", inertial, sname);
      inertial_warned = inertial;
    }
    const double ea = stage.axial_strain(ctx), ev = stage.volumetric_strain(ctx);
    csv->append(timeseries_row(sim, m, state, {sname, ea, ev, inertial}, statistics, csv->rows()));
    if (stage.is_shearing()) curve.push_back({ea, m.q, m.void_ratio});
  };
  auto begin_stage = [&](int k) {
    Stage& stage = *stages[static_cast<size_t>(k)];
    // ctx.now stays the measures of the state after the last step (restored with a
    // checkpoint: measure_state() after a restore would read no contacts); begin()
    // sets controls (walls' speeds, friction), not the state measured.
    stage.begin(ctx);
    stage_start_step = sim.step_count();
    // summary.json's peak and critical state are one test's (DESIGN.md: a test that
    // reaches 30 %): a later shearing stage counts its axial strain from its own start,
    // and its rows mixed with an earlier one's gave a critical mean over both tests and
    // a peak outside the window the summary named. The last shearing stage's rows are
    // the curve; the earlier ones' stay in timeseries.csv.
    if (stage.is_shearing() && !curve.empty()) {
      spdlog::warn("stage {} ({} of {}) shears again: summary.json's peak and critical state describe this last "
                   "shearing stage only (its axial strain counted from its own start); the earlier shearing "
                   "stage's rows stay in timeseries.csv",
                   stage_names[static_cast<size_t>(k)], k + 1, stages.size());
      curve.clear();
    }
    spdlog::info("stage {} ({} of {}) begins at step {}", stage_names[static_cast<size_t>(k)], k + 1, stages.size(),
                 sim.step_count());
    // The state the stage starts from as its first row (for shearing: the consolidated
    // state, before the first step): the previous stage's last step with its own records
    // (Stage::ends_with_next_step), the state of that stage's end snapshot; evaluated
    // again only where that stage could not tell its last step. The first stage starts
    // from a state whose forces are not computed yet: its first row is after its first
    // sample interval.
    if (sim.step_count() > 0) {
      if (sim.interactions_step() != sim.step_count()) {
        sim.request_interactions();
        sim.evaluate_forces();  // leaves the trajectory as it is
      }
      write_row(stage, stage_names[static_cast<size_t>(k)]);
    }
    // Bridges switched on (or off) after the start row: that row is the state the
    // stage starts from, its stresses and its counts of one and the same evaluation.
    sim.set_bridges_active(stage.bridges());
  };
  auto stop_here = [&](RunEnd end, int sig) -> RunResult {
    write_checkpoint_now();
    spdlog::info("stopped at step {} in stage {}; checkpoint {} written", sim.step_count(),
                 stage_names[static_cast<size_t>(stage_index)], ckpt_path);
    check_log_files();
    return {end, sig, sim.step_count()};
  };

  // The error that ends the run goes into log.txt too (main prints it on stderr).
  try {
    for (; stage_index < static_cast<int>(stages.size()); ++stage_index) {
      Stage& stage = *stages[static_cast<size_t>(stage_index)];
      const std::string& sname = stage_names[static_cast<size_t>(stage_index)];
      if (!begun) begin_stage(stage_index);
      begun = false;
      sim.set_bridges_active(stage.bridges());
      sim.use_integrator(stage_integrators[static_cast<size_t>(stage_index)].get());
      if (stage_integrators[static_cast<size_t>(stage_index)])
        spdlog::info("stage {} integrates with {} (stages[{}].integrator)", sname, sim.integrator().description(),
                     stage_index);
      if (stage.is_shearing() && !sim.integrator().physical())
        spdlog::warn("stage {} shears with {}, which is not the equations of motion: its stresses and its fabric "
                     "carry the integrator's damping; use it for preparation and consolidation, and the scene's "
                     "velocity-verlet for shearing",
                     sname, sim.integrator().description());
      stage_fraction = 0.0;
      // done() once per step (a stage may log from it).
      bool stage_over = stage.done(ctx);
      while (!stage_over) {
        // ctx.now describes the state after the last step (measured once per step).
        stage.control(ctx);
        const bool sample = schedule.due(sim.step_count() + 1, stage_start_step, stage.is_shearing());
        // A scheduled snapshot takes the step's own records, as a row does; so does the
        // stage's last step, for its end row and snapshot and the next stage's first row.
        const bool snapshot = snapshot_interval > 0 && (sim.step_count() + 1) % snapshot_interval == 0;
        if (sample || snapshot || stage.ends_with_next_step(ctx)) sim.request_interactions();
        sim.step();
        ++steps_this_invocation;
        ++steps_since_report;
        ctx.now = measure_state(sim);
        stage_over = stage.done(ctx);
        if (sample) write_row(stage, sname);
        if (snapshot) snapshots.write(sim, "step");
        // No checkpoint and no stop on a stage's last step: its records live only in
        // memory, and a run resumed from there would evaluate its end again (another
        // boundary stress than the uninterrupted run's). The stage's end follows at once,
        // then the checkpoint between stages, where a stop is honoured; on the run's
        // last step the run finishes.
        if (!stage_over && checkpoint_policy.due(sim.step_count())) write_checkpoint_now();
        const auto now = std::chrono::steady_clock::now();
        stage_fraction = std::max(stage_fraction, std::clamp(stage.progress(ctx), 0.0, 1.0));
        if (opt.progress && now - last_progress > std::chrono::milliseconds(200)) {
          const double secs = std::chrono::duration<double>(now - report_clock).count();
          ProgressInfo pi;
          pi.stage = sname;
          pi.stage_index = stage_index;
          pi.stage_count = static_cast<int>(stages.size());
          pi.stage_fraction = stage_fraction;
          pi.overall_fraction = (stage_index + stage_fraction) / static_cast<double>(stages.size());
          pi.stage_fraction_exact = stage.progress_is_exact();
          pi.stage_steps_left = stage.steps_left_at_most(ctx);
          pi.axial_strain = stage.axial_strain(ctx);
          pi.steps_per_s = secs > 0 ? steps_since_report / secs : 0.0;
          pi.step = sim.step_count();
          opt.progress(pi);
          last_progress = now;
          if (secs > 5) {
            report_clock = now;
            steps_since_report = 0;
          }
        }
        if (stage_over) break;  // the stage's end, then a stop (above)
        // A signal or the test hook: the state after this step is what a resume continues.
        if (stop_signal() != 0) return stop_here(RunEnd::interrupted, stop_signal());
        if (opt.stop_after_steps > 0 && steps_this_invocation >= opt.stop_after_steps) return stop_here(RunEnd::stopped, 0);
      }
      // The run's last state as a row of its own, where the schedule gave it none (each
      // earlier stage's last state is the next stage's first row): the end of shearing
      // at its target strain, in timeseries.csv and in the curve of summary.json.
      if (stage_index + 1 == static_cast<int>(stages.size()) && sim.step_count() > stage_start_step &&
          !schedule.due(sim.step_count(), stage_start_step, stage.is_shearing())) {
        // The last step's own records (Stage::ends_with_next_step): the row, the end
        // snapshot and summary.json's end state are of the forces the run applied, as
        // every row. Evaluated again (leaving the trajectory as it is) only for a stage
        // that cannot tell its last step; the row's measures are the step's own all the
        // same (measure_state after a diagnostic evaluation would mix the step's particle
        // sums with its forces).
        if (sim.interactions_step() != sim.step_count()) {
          sim.request_interactions();
          sim.evaluate_forces();
        }
        write_row(stage, sname);
      }
      // ctx.now: the state after the stage's last step (restored with a checkpoint).
      stage_ends.push_back(stage_end_record(sname, sim, ctx.now, stage.axial_strain(ctx)));
      // The stage's own steps and the run's cost at its end (over every invocation when
      // the checkpoint knew it): what a stage's knobs cost, e.g. its integrator.
      stage_ends.back()["steps"] = sim.step_count() - stage_start_step;
      const StageOutcome outcome = stage.outcome(ctx);
      stage_ends.back()["target_reached"] = outcome.target_reached;
      if (!outcome.target_reached) stage_ends.back()["why_not"] = outcome.why_not;
      for (const auto& [name, value] : outcome.figures) stage_ends.back()[name] = value;
      if (!outcome.warning.empty()) spdlog::warn("stage {}: {}", sname, outcome.warning);
      if (prior_times_known) {
        stage_ends.back()["elapsed_wall_s"] = elapsed_wall_s();
        stage_ends.back()["elapsed_cpu_s"] = elapsed_cpu_s();
      }
      spdlog::info("stage {} ends at step {}: e = {:.4f}, p = {:.4g} Pa, q = {:.4g} Pa", sname, sim.step_count(),
                   ctx.now.void_ratio, ctx.now.p, ctx.now.q);
      snapshots.write(sim, sname);
      {
        // The state as a LAMMPS/LIGGGHTS data file, so the same packing can be run in
        // those codes (or read back by `particles: {data_file: ...}`).
        const WallBox& w = sim.walls();
        const double lo[3] = {w.lower(0).position, w.lower(1).position, w.lower(2).position};
        const double hi[3] = {w.upper(0).position, w.upper(1).position, w.upper(2).position};
        write_lammps_data((out / (sname + ".data")).string(), sim.particles(), lo, hi, density, true);
      }
      ++stages_this_invocation;
      if (stage_index + 1 < static_cast<int>(stages.size())) {
        // The next stage starts from here on resume.
        ++stage_index;
        begin_stage(stage_index);
        write_checkpoint_now();
        begun = true;
        if (stop_signal() != 0) return stop_here(RunEnd::interrupted, stop_signal());
        if (opt.stop_after_stages > 0 && stages_this_invocation >= opt.stop_after_stages)
          return stop_here(RunEnd::stopped, 0);
        // A stop asked for on the stage's last step, honoured here (see the loop).
        if (opt.stop_after_steps > 0 && steps_this_invocation >= opt.stop_after_steps)
          return stop_here(RunEnd::stopped, 0);
        --stage_index;
      }
    }
  } catch (const BlowUpError& e) {
    // The scene's models whose code came from a library: a plugin's non-finite or
    // runaway force shows first as a blown-up particle, which alone reads as a time
    // step too large.
    std::string plugins;
    const std::pair<const char*, const std::string*> models[] = {
        {"contact", &scene.contact_model}, {"bridge", &scene.bridge_model}, {"integrator", &scene.integrator_model}};
    for (const auto& [kind, name] : models) {
      if (name->empty() || !Registry::global().contains(kind, *name)) continue;
      const PluginInfo& info = Registry::global().info(kind, *name);
      if (!info.built_in())
        plugins += (plugins.empty() ? "" : ", ") + std::string(kind) + " '" + *name + "' " + info.origin_phrase();
    }
    const std::string what =
        plugins.empty() ? std::string(e.what())
                        : std::string(e.what()) + " (this scene's " + plugins +
                              " is a plugin: check that its forces are finite and of the right sign first)";
    log_failure(*log_file.sink, what);
    throw BlowUpError(what);
  } catch (const std::exception& e) {
    log_failure(*log_file.sink, e.what());
    throw;
  }

  if (stop_signal() != 0)
    spdlog::info("a stop asked for on the run's last step: the run finished instead (its end needs that step's "
                 "records, which a checkpoint does not hold)");
  // Everything written and logged before summary.json marks the run finished.
  csv->sync();
  const double wall_s = elapsed_wall_s();
  RunSummaryInputs si;
  si.config = opt.config;
  si.stage_ends = stage_ends;
  si.curve = curve;
  si.critical_window = out_p.real("critical_window");
  for (size_t k = stages.size(); k-- > 0;)
    if (stages[k]->is_shearing()) {
      // The last shearing stage's: its rows are the curve (begin_stage).
      si.shear_ramp_strain = stages[k]->ramp_strain();
      si.shearing_stage = static_cast<int>(k);
      break;
    }
  si.wall_time_s = wall_s;
  si.cpu_time_s = elapsed_cpu_s();
  si.times_cover_whole_run = prior_times_known;
  const nlohmann::json summary = run_summary(sim, si);  // (its warnings logged before the run's last line)
  spdlog::info("run finished: {} steps, {:.1f} s wall time{}; outputs in {}", sim.step_count(), wall_s,
               opt.resume ? (prior_times_known ? " over all invocations" : " in this invocation") : "",
               opt.out_dir);
  check_log_files();
  if (resolved_pending) write_resolved();
  write_file_atomically((out / "summary.json").string(), summary.dump(2) + "\n", true);
  return {RunEnd::finished, 0, sim.step_count()};
}

}  // namespace pendular
