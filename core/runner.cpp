#include "pendular/runner.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"
#include "pendular/lammps_data.hpp"
#include "pendular/measurements.hpp"
#include "pendular/registry.hpp"
#include "pendular/scene.hpp"
#include "pendular/stage.hpp"
#include "pendular/statistics_set.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/internal_stress.hpp"
#include "pendular/vtk_output.hpp"

namespace fs = std::filesystem;

namespace pendular {
namespace {

std::vector<ParameterSpec> output_parameters() {
  return {
      ParameterSpec::integer("sample_interval").defaults_to(1000.0).at_least(1).described(
          "steps between rows of timeseries.csv"),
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

const std::vector<std::string> kColumns = {
    "time [s]", "step", "stage", "axial_strain", "volumetric_strain", "void_ratio", "sigma_a [Pa]", "sigma_r [Pa]",
    "p [Pa]", "q [Pa]", "sigma_xx [Pa]", "sigma_yy [Pa]", "sigma_zz [Pa]",
    "stress_contact_xx [Pa]", "stress_contact_yy [Pa]", "stress_contact_zz [Pa]", "stress_contact_xy [Pa]",
    "stress_contact_xz [Pa]", "stress_contact_yz [Pa]",
    "stress_capillary_xx [Pa]", "stress_capillary_yy [Pa]", "stress_capillary_zz [Pa]", "stress_capillary_xy [Pa]",
    "stress_capillary_xz [Pa]", "stress_capillary_yz [Pa]",
    "p_contact [Pa]", "q_contact [Pa]", "p_capillary [Pa]", "q_capillary [Pa]",
    "omega_s", "omega_w", "n_contacts", "n_bridges", "inertial_number", "unbalanced_force_ratio", "kinetic_energy [J]"};

struct TriaxialRow {
  double strain, q, e;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Keeps the header and the first `rows` data rows of a CSV, returning them.
std::vector<std::string> truncate_csv(const std::string& path, long rows) {
  std::ifstream in(path);
  if (!in) throw RunError("--resume: " + path + " is missing; the run cannot be continued");
  std::vector<std::string> lines;
  std::string line;
  while (static_cast<long>(lines.size()) < rows + 1 && std::getline(in, line)) lines.push_back(line);
  if (static_cast<long>(lines.size()) < rows + 1)
    throw RunError("--resume: " + path + " has fewer rows than the checkpoint recorded (" + std::to_string(rows) + ")");
  in.close();
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_file_atomically(path, text, true);
  return lines;
}

}  // namespace

std::vector<std::string> run_sections() { return {"stages", "output", "statistics"}; }

std::vector<ParameterSpec> output_table() { return output_parameters(); }

bool run_scene(const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  SceneFile file = SceneFile::load(opt.config);
  for (const auto& s : opt.sets) file.set(s);
  // The log of the run, beside its outputs (a check writes nothing).
  std::shared_ptr<spdlog::sinks::sink> file_sink;
  if (!opt.check_only) {
    fs::create_directories(opt.out_dir);
    file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>((fs::path(opt.out_dir) / "log.txt").string(), false);
    file_sink->set_level(spdlog::level::debug);
    spdlog::default_logger()->sinks().push_back(file_sink);
  }
  struct SinkGuard {
    std::shared_ptr<spdlog::sinks::sink> sink;
    ~SinkGuard() {
      if (!sink) return;
      auto& v = spdlog::default_logger()->sinks();
      v.erase(std::remove(v.begin(), v.end(), sink), v.end());
    }
  } guard{file_sink};

  BuiltScene scene = build_scene(file, run_sections());
  Simulation& sim = *scene.simulation;

  // Stages.
  if (!file.has("stages") || !file.section("stages").IsSequence() || file.section("stages").size() == 0)
    throw InputError(file.path() + ": stages is required and missing; allowed: a list of stages, each a map with "
                     "type: (radius-expansion, isotropic-compression, triaxial-compression, ...) and its parameters.");
  std::vector<std::unique_ptr<Stage>> stages;
  std::vector<std::string> stage_names;
  YAML::Node stages_resolved(YAML::NodeType::Sequence);
  const YAML::Node list = file.section("stages");
  for (size_t i = 0; i < list.size(); ++i) {
    ParameterSet params;
    stages.push_back(Registry::global().create_from_yaml<Stage>(list[i], file.path(), "stages[" + std::to_string(i) + "]",
                                                                "type", &params));
    stage_names.push_back(list[i]["type"].as<std::string>());
    YAML::Node n(YAML::NodeType::Map);
    n["type"] = stage_names.back();
    for (const auto& [k, v] : params.values()) n[k] = params.to_text(k);
    stages_resolved.push_back(n);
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
  if (opt.check_only) {
    std::fwrite(resolved_text.data(), 1, resolved_text.size(), stdout);
    std::string names;
    for (const auto& n : stage_names) names += (names.empty() ? "" : ", ") + n;
    spdlog::info("{}: valid ({} particles; stages: {})", file.path(), sim.particles().size(), names);
    return true;
  }
  write_file_atomically((fs::path(opt.out_dir) / "config.resolved.yaml").string(), resolved_text, false);

  const long sample_interval = out_p.integer("sample_interval");
  const long snapshot_interval = out_p.integer("snapshot_interval");
  const long checkpoint_interval = out_p.integer("checkpoint_interval");
  const double checkpoint_seconds = out_p.real("checkpoint_seconds");
  const std::string csv_path = (fs::path(opt.out_dir) / "timeseries.csv").string();
  const std::string ckpt_path = (fs::path(opt.out_dir) / "checkpoint.bin").string();
  fs::create_directories(fs::path(opt.out_dir) / "snapshots");
  PvdCollection pvd((fs::path(opt.out_dir) / "snapshots.pvd").string());

  double d_mean = 0;
  const Particles& parts = sim.particles();
  for (size_t i = 0; i < parts.size(); ++i)
    d_mean += 2.0 * (scene.full_radius.empty() ? parts.radius[i] : scene.full_radius[i]);
  d_mean /= static_cast<double>(parts.size());
  const double density = sim.material().density;

  // Start or resume.
  int stage_index = 0;
  long rows = 0;
  bool resumed = false;
  std::vector<TriaxialRow> triaxial;
  nlohmann::json stage_ends = nlohmann::json::array();
  if (opt.resume) {
    if (!fs::exists(ckpt_path))
      throw InputError("--resume: " + ckpt_path + " does not exist; run without --resume to start the scene.");
    Checkpoint cp = read_checkpoint(ckpt_path);
    if (cp.scene_fingerprint != fingerprint)
      throw InputError("--resume: " + ckpt_path + " was written for another configuration than " + opt.config +
                       " (with these --set values); resume with the same configuration.");
    restore_checkpoint(sim, cp, ckpt_path);
    stage_index = cp.stage_index;
    rows = cp.rows_written;
    stages[stage_index]->load_state(cp.stage_state);
    const auto lines = truncate_csv(csv_path, rows);
    for (size_t k = 1; k < lines.size(); ++k) {
      // Rebuild the triaxial curve (for the summary) from the rows kept.
      std::vector<std::string> cells;
      std::stringstream ss(lines[k]);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      if (cells.size() > 9 && cells[2] == "triaxial-compression")
        triaxial.push_back({std::stod(cells[3]), std::stod(cells[9]), std::stod(cells[5])});
    }
    const fs::path ends = fs::path(opt.out_dir) / "stage_ends.json";
    if (fs::exists(ends)) stage_ends = nlohmann::json::parse(std::ifstream(ends));
    while (static_cast<int>(stage_ends.size()) > stage_index) stage_ends.erase(stage_ends.size() - 1);
    pvd.load_existing(sim.time());
    resumed = true;
    spdlog::info("resumed from {} at step {} (stage {}, {} rows)", ckpt_path, sim.step_count(), stage_names[stage_index], rows);
  } else {
    std::string header;
    for (size_t c = 0; c < kColumns.size(); ++c) header += (c ? "," : "") + kColumns[c];
    for (const auto& h : statistics.headers()) header += "," + h;
    write_file_atomically(csv_path, header + "\n", true);
  }
  std::FILE* csv = std::fopen(csv_path.c_str(), "a");
  if (!csv) throw RunError("cannot append to " + csv_path);
  struct FileGuard {
    std::FILE* f;
    ~FileGuard() { std::fclose(f); }
  } csv_guard{csv};

  StageContext ctx{sim, scene.full_radius, density, StateMeasures{}};
  auto last_checkpoint = std::chrono::steady_clock::now();
  auto last_progress = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  long steps_since_report = 0;
  auto report_clock = std::chrono::steady_clock::now();
  double inertial_warned = 0.0;
  long steps_this_invocation = 0;

  auto write_checkpoint_now = [&]() {
    std::fflush(csv);
    ::fsync(::fileno(csv));
    Checkpoint cp = capture_checkpoint(sim);
    cp.stage_index = stage_index;
    cp.stage_state = stages[stage_index]->save_state();
    cp.rows_written = rows;
    cp.scene_fingerprint = fingerprint;
    write_checkpoint(ckpt_path, cp);
    write_file_atomically((fs::path(opt.out_dir) / "stage_ends.json").string(), stage_ends.dump(2), false);
    last_checkpoint = std::chrono::steady_clock::now();
  };
  auto snapshot = [&](const std::string& tag) {
    sim.request_interactions();
    sim.evaluate_forces();
    const auto& recs = sim.interactions();
    char name[64];
    std::snprintf(name, sizeof name, "%s_%010ld", tag.c_str(), sim.step_count());
    const fs::path base = fs::path(opt.out_dir) / "snapshots" / name;
    // The saved state for `pendular sff`, and the modules' tensors beside it.
    InteractionState state = interaction_state(sim);
    state.source = base.string() + "_interactions.csv";
    write_interactions_csv(state.source, state);
    std::vector<NamedTensor> tensors;
    if (!statistics.empty()) {
      const auto results = statistics.compute(state);
      write_file_atomically(base.string() + "_statistics.json", statistics.json(state, results) + "\n", false);
      tensors = statistics.tensors(results);
    }
    write_particles_vtu((fs::path(opt.out_dir) / "snapshots" / (std::string(name) + "_particles.vtu")).string(), sim,
                        contact_coordination(recs, sim.particles().size()), tensors);
    write_network_vtu((fs::path(opt.out_dir) / "snapshots" / (std::string(name) + "_network.vtu")).string(), sim, recs);
    pvd.add(sim.time(), "snapshots/" + std::string(name) + "_particles.vtu", 0);
    pvd.add(sim.time(), "snapshots/" + std::string(name) + "_network.vtu", 1);
  };

  bool stopped = false;
  for (; stage_index < static_cast<int>(stages.size()) && !stopped; ++stage_index) {
    Stage& stage = *stages[stage_index];
    const std::string& sname = stage_names[stage_index];
    ctx.now = measure_state(sim);
    if (!resumed) {
      stage.begin(ctx);
      spdlog::info("stage {} ({} of {}) begins at step {}", sname, stage_index + 1, stages.size(), sim.step_count());
    }
    resumed = false;
    sim.set_bridges_active(stage.bridges());
    ctx.now = measure_state(sim);
    while (!stage.done(ctx)) {
      if (opt.stop_after_steps > 0 && steps_this_invocation >= opt.stop_after_steps) {
        stopped = true;
        break;
      }
      // ctx.now describes the state after the last step (measured once per step).
      stage.control(ctx);
      const bool sample = (sim.step_count() + 1) % sample_interval == 0;
      if (sample) sim.request_interactions();
      sim.step();
      ++steps_this_invocation;
      ++steps_since_report;
      ctx.now = measure_state(sim);
      if (sample) {
        const StateMeasures& m = ctx.now;
        // One copy of the interactions serves Eq. (4) and the statistics modules.
        const InteractionState state = interaction_state(sim);
        const StressParts parts = stress_parts(state);
        const Tensor3 contact = parts.contact(), capillary = parts.capillary;
        const double rate = stage.strain_rate();
        const double inertial = rate > 0 && m.p > 0 ? rate * d_mean * std::sqrt(density / m.p) : 0.0;
        if (inertial > 1e-3 && inertial > 2 * inertial_warned) {
          spdlog::warn("inertial number {:.3g} exceeds 1e-3 in {} (not quasi-static): lower the strain rate", inertial, sname);
          inertial_warned = inertial;
        }
        const double ea = stage.axial_strain(ctx), ev = stage.volumetric_strain(ctx);
        // Appended cell by cell (GCC 12 warns falsely on long operator+ chains at -O3).
        std::string row;
        auto cell = [&row](const std::string& v) {
          if (!row.empty()) row.push_back(',');
          row.append(v);
        };
        cell(fmt(sim.time()));
        cell(std::to_string(sim.step_count()));
        cell(sname);
        for (double v : {ea, ev, m.void_ratio, m.sigma_a, m.sigma_r, m.p, m.q, m.sigma[0], m.sigma[1], m.sigma[2]}) cell(fmt(v));
        for (const Tensor3* t : {&contact, &capillary})
          for (auto [a, b] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}) cell(fmt((*t)[a][b]));
        for (double v : {mean_of(contact), deviator_of(contact), mean_of(capillary), deviator_of(capillary), m.omega_s, m.omega_w})
          cell(fmt(v));
        cell(std::to_string(m.contacts));
        cell(std::to_string(m.bridges));
        for (double v : {inertial, m.unbalanced_force_ratio, m.kinetic_energy}) cell(fmt(v));
        if (!statistics.empty())
          for (const auto& v : statistics.row_cells(state, rows)) cell(v);
        row.push_back('\n');
        std::fputs(row.c_str(), csv);
        ++rows;
        if (sname == "triaxial-compression") triaxial.push_back({ea, m.q, m.void_ratio});
      }
      if (snapshot_interval > 0 && sim.step_count() % snapshot_interval == 0) snapshot("step");
      const auto now = std::chrono::steady_clock::now();
      const bool by_steps = checkpoint_interval > 0 && sim.step_count() % checkpoint_interval == 0;
      const bool by_time = checkpoint_seconds > 0 && std::chrono::duration<double>(now - last_checkpoint).count() >= checkpoint_seconds;
      if (by_steps || by_time) write_checkpoint_now();
      if (opt.progress && now - last_progress > std::chrono::milliseconds(200)) {
        const double secs = std::chrono::duration<double>(now - report_clock).count();
        ProgressInfo pi;
        pi.stage = sname;
        pi.stage_index = stage_index;
        pi.stage_count = static_cast<int>(stages.size());
        pi.stage_fraction = stage.progress(ctx);
        pi.overall_fraction = (stage_index + pi.stage_fraction) / static_cast<double>(stages.size());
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
    }
    if (stopped) break;
    const StateMeasures m = measure_state(sim);
    stage_ends.push_back({{"stage", sname},
                          {"end_step", sim.step_count()},
                          {"end_time", sim.time()},
                          {"void_ratio", m.void_ratio},
                          {"p", m.p},
                          {"q", m.q},
                          {"sigma", {m.sigma[0], m.sigma[1], m.sigma[2]}},
                          {"omega_s", m.omega_s},
                          {"omega_w", m.omega_w},
                          {"unbalanced_force_ratio", m.unbalanced_force_ratio},
                          {"friction", sim.material().friction},
                          {"axial_strain", stage.axial_strain(ctx)}});
    spdlog::info("stage {} ends at step {}: e = {:.4f}, p = {:.4g} Pa, q = {:.4g} Pa", sname, sim.step_count(),
                 m.void_ratio, m.p, m.q);
    snapshot(sname);
    {
      // The state as a LAMMPS/LIGGGHTS data file, so the same packing can be run in
      // those codes (or read back by `particles: {data_file: ...}`).
      const WallBox& w = sim.walls();
      const double lo[3] = {w.lower(0).position, w.lower(1).position, w.lower(2).position};
      const double hi[3] = {w.upper(0).position, w.upper(1).position, w.upper(2).position};
      write_lammps_data((fs::path(opt.out_dir) / (sname + ".data")).string(), sim.particles(), lo, hi, density, true);
    }
    if (stage_index + 1 < static_cast<int>(stages.size())) {
      // The next stage starts from here on resume.
      ++stage_index;
      ctx.now = measure_state(sim);
      stages[stage_index]->begin(ctx);
      resumed = true;  // begin() already called
      write_checkpoint_now();
      --stage_index;
    }
  }
  std::fflush(csv);
  if (stopped) {
    write_checkpoint_now();
    return false;
  }

  // summary.json
  nlohmann::json summary;
  summary["config"] = opt.config;
  summary["particles"] = sim.particles().size();
  summary["steps"] = sim.step_count();
  summary["time_s"] = sim.time();
  summary["stages"] = stage_ends;
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!triaxial.empty()) {
    size_t ip = 0;
    for (size_t k = 0; k < triaxial.size(); ++k)
      if (triaxial[k].q > triaxial[ip].q) ip = k;
    const double max_strain = triaxial.back().strain;
    const double window = out_p.real("critical_window");
    double qs = 0, es = 0;
    int n = 0;
    for (const auto& r : triaxial)
      if (r.strain >= max_strain - window) {
        qs += r.q;
        es += r.e;
        ++n;
      }
    summary["peak_q"] = triaxial[ip].q;
    summary["axial_strain_at_peak"] = triaxial[ip].strain;
    summary["peak_window"] = {{"axial_strain_from", triaxial.front().strain}, {"axial_strain_to", max_strain}};
    summary["critical_q"] = n ? qs / n : 0.0;
    summary["critical_e"] = n ? es / n : 0.0;
    summary["critical_window"] = {{"axial_strain_from", max_strain - window}, {"axial_strain_to", max_strain},
                                  {"samples", n}};
    summary["critical_state_reached"] = max_strain >= 0.3;
  }
  write_file_atomically((fs::path(opt.out_dir) / "summary.json").string(), summary.dump(2) + "\n", true);
  spdlog::info("run finished: {} steps, {:.1f} s wall time; outputs in {}", sim.step_count(),
               summary["wall_time_s"].get<double>(), opt.out_dir);
  return true;
}

}  // namespace pendular
