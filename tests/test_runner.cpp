// `pendular run` end to end on a tiny wet sample: the stages reach their targets, the
// outputs follow the contract, and a resumed run writes the same rows as an
// uninterrupted one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "anchor.hpp"
#include "file_helpers.hpp"
#include "pendular/error.hpp"
#include "pendular/runner.hpp"
#include "pendular/sample_schedule.hpp"

using namespace pendular;
namespace fs = std::filesystem;

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_runner");

std::string scene(const std::string& bridge) {
  return "particles:\n  generate: {count: 300, solid_fraction: 0.45, initial_scale: 0.6, seed: 3}\n"
         "bridge: " + bridge + "\n" +
         (bridge.find("none") == std::string::npos ? "capillary: {suction: 20 kPa}\n" : "") +
         "threads: 1\n"
         "statistics: [coordination, fabric, force-fabric, sff]\n"
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 3000, relax_steps: 1000}\n"
         "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
         "     stress_tolerance: 0.08, unbalanced_force_tolerance: 0.2, kinetic_energy_tolerance: 1e-3,\n"
         "     check_interval: 200, hold_samples: 2, max_steps: 20000}\n"
         "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 400, max_axial_strain: 0.01}\n"
         "output: {sample_interval: 500, checkpoint_seconds: 0, checkpoint_interval: 0}\n";
}

std::string write(const std::string& name, const std::string& text) {
  return test_support::write_file_in(dir, name, text);
}

using test_support::slurp;

std::vector<std::vector<std::string>> csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // getline drops a trailing empty cell
    rows.push_back(cells);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(Runner, WetSampleThroughAllStagesWritesTheContract) {
  RunOptions o;
  o.config = write("wet.yaml", scene("{model: tabulated, points: 32}"));
  o.out_dir = (dir / "wet").string();
  ASSERT_TRUE(run_scene(o));
  for (const char* f : {"timeseries.csv", "summary.json", "config.resolved.yaml", "log.txt", "snapshots.pvd",
                        "triaxial-compression.data", "isotropic-compression.data"})
    EXPECT_TRUE(fs::exists(dir / "wet" / f)) << f;
  const auto rows = csv(dir / "wet" / "timeseries.csv");
  ASSERT_GT(rows.size(), 5u);
  const auto& h = rows[0];
  for (const char* c : {"time [s]", "step", "stage", "axial_strain", "void_ratio", "p [Pa]", "q [Pa]", "omega_s",
                        "omega_w", "n_bridges", "inertial_number", "unbalanced_force_ratio", "kinetic_energy [J]",
                        "stress_contact_zz [Pa]", "stress_capillary_zz [Pa]"})
    EXPECT_GE(column(h, c), 0) << c;
  // During shearing the lateral stress is held (servo) and bridges exist.
  const int st = column(h, "stage"), sr = column(h, "sigma_r [Pa]"), nb = column(h, "n_bridges");
  const int cc = column(h, "stress_capillary_zz [Pa]");
  int shear_rows = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    if (rows[k][st] != "triaxial-compression") continue;
    ++shear_rows;
    EXPECT_GE(std::stod(rows[k][sr]), 0.0) << k;  // walls push, never pull; servo accuracy: larger samples
    EXPECT_GT(std::stol(rows[k][nb]), 0);
    EXPECT_LT(std::stod(rows[k][cc]), 0.0);  // capillary stress is tensile
  }
  EXPECT_GT(shear_rows, 1);
  const auto s = nlohmann::json::parse(slurp(dir / "wet" / "summary.json"));
  for (const char* k : {"peak_q", "axial_strain_at_peak", "critical_q", "critical_e", "critical_window", "wall_time_s", "cpu_time_s",
                        "stages"})
    EXPECT_TRUE(s.contains(k)) << k;
  ASSERT_EQ(s["stages"].size(), 3u);
  for (int a = 0; a < 3; ++a) EXPECT_GT(s["stages"][1]["sigma"][a].get<double>(), 0.0);

  // Undefined quantities are empty cells, never nan (the error of a capillary stress
  // that is zero: the radius expansion is dry).
  EXPECT_EQ(slurp(dir / "wet" / "timeseries.csv").find("nan"), std::string::npos);
  const int ce = column(h, "sff_p_cap_error");
  ASSERT_GE(ce, 0);
  ASSERT_EQ(rows[1][st], "radius-expansion");
  ASSERT_EQ(rows[1].size(), h.size());  // a trailing empty cell kept
  EXPECT_TRUE(rows[1][ce].empty()) << rows[1][ce];
  // Means and fabrics over no bridges are undefined, empty (they were 0: the session-19
  // audit); over some, numbers.
  int without = 0, with = 0;
  for (size_t k = 1; k < rows.size(); ++k)
    for (const char* c : {"D_w_aniso", "f_cap0 [N]", "v_cap0 [m]", "G_wf_aniso"}) {
      const int col = column(h, c);
      ASSERT_GE(col, 0) << c;
      if (std::stol(rows[k][nb]) == 0) {
        EXPECT_TRUE(rows[k][col].empty()) << c << " at row " << k << ": " << rows[k][col];
        ++without;
      } else {
        EXPECT_FALSE(rows[k][col].empty()) << c << " at row " << k;
        ++with;
      }
    }
  EXPECT_GT(without, 0);
  EXPECT_GT(with, 0);

  // The first row of shearing is the consolidated state, before its first step: the
  // isotropic stage's end (q from the isotropic state) at zero axial strain; then the
  // start of shearing is sampled log-spaced over its first sample interval.
  const int step = column(h, "step"), ea = column(h, "axial_strain"), q = column(h, "q [Pa]");
  size_t first = 0;
  for (size_t k = 1; k < rows.size() && !first; ++k)
    if (rows[k][st] == "triaxial-compression") first = k;
  ASSERT_GT(first, 0u);
  const long start = s["stages"][1]["end_step"].get<long>();
  EXPECT_EQ(std::stol(rows[first][step]), start);
  EXPECT_EQ(std::stod(rows[first][ea]), 0.0);
  EXPECT_NEAR(std::stod(rows[first][q]), s["stages"][1]["q"].get<double>(), 1e-6 * 10e3);
  const SampleSchedule schedule(500, 12);
  size_t early = 0;
  for (size_t k = first + 1; k < rows.size() && std::stol(rows[k][step]) - start < 500; ++k) {
    EXPECT_EQ(std::stol(rows[k][step]) - start, schedule.shear_start_steps()[early]) << k;
    ++early;
  }
  EXPECT_EQ(early, schedule.shear_start_steps().size());
  // The run's last state is the last row (shearing ends at its target strain between
  // two samples), once, and the end of summary.json's curve.
  const long end_step = s["stages"][2]["end_step"].get<long>();
  ASSERT_NE(end_step % 500, 0) << "the scene must end shearing between two samples";
  EXPECT_EQ(std::stol(rows.back()[step]), end_step);
  EXPECT_EQ(rows.back()[st], "triaxial-compression");
  EXPECT_GE(std::stod(rows.back()[ea]), 0.01);
  EXPECT_NEAR(std::stod(rows.back()[q]), s["stages"][2]["q"].get<double>(), 1e-6 * std::abs(s["stages"][2]["q"].get<double>()));
  EXPECT_LT(std::stol(rows[rows.size() - 2][step]), end_step);
  EXPECT_NEAR(s["peak_window"]["axial_strain_to"].get<double>(), std::stod(rows.back()[ea]), 1e-9);
  // Every stage after the first starts with its own row.
  for (size_t k = 2; k < rows.size(); ++k)
    if (rows[k][st] == "isotropic-compression" && rows[k - 1][st] == "radius-expansion") {
      EXPECT_EQ(std::stol(rows[k][step]), s["stages"][0]["end_step"].get<long>());
    }
}

TEST(Runner, ShearStartRowsAreLogSpacedUnderOneInterval) {
  const SampleSchedule s(2000, 12);
  const auto& k = s.shear_start_steps();
  ASSERT_EQ(k.size(), 12u);
  EXPECT_EQ(k.front(), 1);
  EXPECT_LT(k.back(), 2000);
  for (size_t i = 1; i < k.size(); ++i) EXPECT_GT(k[i], k[i - 1]);
  EXPECT_TRUE(s.due(4000, 3000, false));   // the run's own grid
  EXPECT_FALSE(s.due(3001, 3000, false));  // not shearing: no extra rows
  EXPECT_TRUE(s.due(3001, 3000, true));    // the first step of shearing
  EXPECT_FALSE(s.due(3000 + 2500, 3000, true));
  EXPECT_TRUE(SampleSchedule(500, 0).shear_start_steps().empty());
}

TEST(Runner, ResumedRunWritesTheSameRowsAsAnUninterruptedOne) {
  const std::string cfg = write("r.yaml", scene("{model: tabulated, points: 32}"));
  RunOptions full;
  full.config = cfg;
  full.out_dir = (dir / "full").string();
  ASSERT_TRUE(run_scene(full));
  RunOptions part = full;
  part.out_dir = (dir / "part").string();
  part.stop_after_steps = 12345;  // inside the isotropic stage
  ASSERT_FALSE(run_scene(part));
  // Rows appended after the checkpoint are dropped and written again on resume.
  { std::ofstream(dir / "part" / "timeseries.csv", std::ios::app) << "garbage,row\n"; }
  part.stop_after_steps = 0;
  part.resume = true;
  ASSERT_TRUE(run_scene(part));
  EXPECT_EQ(slurp(dir / "full" / "timeseries.csv"), slurp(dir / "part" / "timeseries.csv"));
}

namespace {

// A lighter scene for the resume boundaries (about 15,000 steps).
std::string boundary_scene() {
  return "particles:\n  generate: {count: 250, solid_fraction: 0.45, initial_scale: 0.6, seed: 4}\n"
         "bridge: {model: tabulated, points: 32}\ncapillary: {suction: 20 kPa}\nthreads: 1\n"
         "statistics: [coordination, independence]\n"
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 1500, relax_steps: 500}\n"
         "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
         "     stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,\n"
         "     check_interval: 200, hold_samples: 1, max_steps: 8000}\n"
         "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 400, max_axial_strain: 0.004}\n"
         "output: {sample_interval: 250, checkpoint_seconds: 0, checkpoint_interval: 0}\n";
}

// The summary without what the clock measures (the run's and each stage's elapsed times).
nlohmann::json without_wall_time(nlohmann::json j) {
  j.erase("wall_time_s");
  j.erase("cpu_time_s");
  for (auto& stage : j["stages"]) {
    EXPECT_TRUE(stage.contains("elapsed_wall_s") && stage.contains("elapsed_cpu_s")) << stage.dump();
    stage.erase("elapsed_wall_s");
    stage.erase("elapsed_cpu_s");
  }
  return j;
}

}  // namespace

TEST(Runner, AResumedRunRecordsExactlyWhatAnUninterruptedOneDoesAtEveryBoundary) {
  const std::string cfg = write("boundary.yaml", boundary_scene());
  RunOptions full;
  full.config = cfg;
  full.out_dir = (dir / "boundary_full").string();
  // The progress of each stage never goes back.
  std::map<std::string, double> reached;
  bool monotone = true;
  full.progress = [&](const ProgressInfo& p) {
    monotone = monotone && p.stage_fraction >= reached[p.stage];
    reached[p.stage] = p.stage_fraction;
  };
  ASSERT_TRUE(run_scene(full));
  EXPECT_TRUE(monotone);
  const auto reference = without_wall_time(nlohmann::json::parse(slurp(dir / "boundary_full" / "summary.json")));
  const std::string reference_csv = slurp(dir / "boundary_full" / "timeseries.csv");
  const auto& st = reference["stages"];
  ASSERT_EQ(st.size(), 3u);
  ASSERT_TRUE(reference.contains("peak_q"));
  const long end0 = st[0]["end_step"], end1 = st[1]["end_step"], end2 = st[2]["end_step"];
  struct Boundary {
    std::string name;
    long steps;
    int stages;
  };
  const std::vector<Boundary> boundaries = {
      {"mid_stage", 1234, 0},
      {"last_step_of_expansion", end0, 0},  // killed after the checkpoint of a stage's last step
      {"last_step_of_isotropic", end1, 0},
      {"between_stages", 0, 1},
      {"between_stages_before_shearing", 0, 2},
      {"in_shearing", end1 + (end2 - end1) / 2, 0},
      // A stop on the run's last step: the run finishes (its end row and snapshot need
      // that step's records, which no checkpoint holds).
      {"last_step_of_the_run", end2, 0},
  };
  for (const auto& b : boundaries) {
    RunOptions part;
    part.config = cfg;
    part.out_dir = (dir / ("boundary_" + b.name)).string();
    part.stop_after_steps = b.steps;
    part.stop_after_stages = b.stages;
    const RunResult stopped = run_scene(part);
    if (b.steps == end2) {
      ASSERT_EQ(stopped.end, RunEnd::finished) << b.name;
      EXPECT_EQ(without_wall_time(nlohmann::json::parse(slurp(fs::path(part.out_dir) / "summary.json"))).dump(2),
                reference.dump(2));
      EXPECT_EQ(slurp(fs::path(part.out_dir) / "timeseries.csv"), reference_csv);
      continue;
    }
    ASSERT_EQ(stopped.end, RunEnd::stopped) << b.name;
    EXPECT_FALSE(fs::exists(fs::path(part.out_dir) / "summary.json")) << b.name;
    part.stop_after_steps = 0;
    part.stop_after_stages = 0;
    part.resume = true;
    ASSERT_TRUE(run_scene(part)) << b.name;
    const auto resumed = without_wall_time(nlohmann::json::parse(slurp(fs::path(part.out_dir) / "summary.json")));
    EXPECT_EQ(resumed.dump(2), reference.dump(2)) << b.name;
    EXPECT_EQ(slurp(fs::path(part.out_dir) / "timeseries.csv"), reference_csv) << b.name;
  }
}

// A stage's end is its last step, with that step's own records: the end snapshot's
// boundary stress is the last row's (and summary.json's), and the next stage's first
// row is the end snapshot's state. Before, both were evaluated again after the step,
// with the damping at the end-of-step velocities: the snapshot's boundary stress
// differed from the row's by ~1e-4 while the walls moved, and the rows put the step's
// boundary stress beside a re-evaluated internal stress.
TEST(Runner, AStagesEndSnapshotAndRowsHoldItsLastStepsForces) {
  RunOptions o;
  o.config = write("stage_end.yaml", boundary_scene());
  o.out_dir = (dir / "stage_end").string();
  o.sets = {"output.snapshot_interval=1000000", "statistics=[stress-decomposition]"};
  ASSERT_TRUE(run_scene(o));
  const auto summary = nlohmann::json::parse(slurp(dir / "stage_end" / "summary.json"));
  const auto rows = csv(dir / "stage_end" / "timeseries.csv");
  const auto& h = rows[0];
  const int step = column(h, "step"), p_int = column(h, "p_internal [Pa]");
  const int sig[3] = {column(h, "sigma_xx [Pa]"), column(h, "sigma_yy [Pa]"), column(h, "sigma_zz [Pa]")};
  // The snapshot's '# boundary_stress' line and its statistics' p_internal.
  auto snapshot = [&](const std::string& stage, long at) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%010ld", stage.c_str(), at);
    const fs::path base = dir / "stage_end" / "snapshots" / name;
    std::ifstream in(base.string() + "_interactions.csv");
    std::array<double, 4> v{};
    for (std::string line; std::getline(in, line);)
      if (line.rfind("# boundary_stress = ", 0) == 0) {
        std::istringstream is(line.substr(20));
        is >> v[0] >> v[1] >> v[2];
      }
    v[3] = nlohmann::json::parse(slurp(fs::path(base.string() + "_statistics.json")))["p_internal"];
    return v;
  };
  // Every row at the step (a stage's end row and the next stage's first row) against it.
  auto agree = [&](const std::array<double, 4>& s, long at, const std::string& what) {
    int found = 0;
    for (size_t k = 1; k < rows.size(); ++k) {
      if (std::stol(rows[k][step]) != at) continue;
      ++found;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(std::stod(rows[k][sig[a]]) / s[a], 1.0, 1e-8) << what << " axis " << a;
      EXPECT_NEAR(std::stod(rows[k][p_int]) / s[3], 1.0, 1e-8) << what;
    }
    EXPECT_GE(found, 1) << what;
  };
  const auto& st = summary["stages"];
  const long end1 = st[1]["end_step"], end2 = st[2]["end_step"];
  const auto iso = snapshot("isotropic-compression", end1);
  agree(iso, end1, "the shearing's first row against the consolidation's end snapshot");
  const auto tri = snapshot("triaxial-compression", end2);
  agree(tri, end2, "the run's last row against its end snapshot");
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(st[2]["sigma"][a].get<double>() / tri[a], 1.0, 1e-12) << a;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(st[1]["sigma"][a].get<double>() / iso[a], 1.0, 1e-12) << a;
}

// The lateral stress a triaxial stage held, in its summary entry: the largest error over
// its steps bounds every shearing row's (each row's state is one its servo saw, the last
// row's aside: no step follows it), and the mean lies within the largest.
TEST(Runner, ATriaxialStageSaysHowWellItHeldItsLateralStress) {
  RunOptions o;
  o.config = write("lateral.yaml", boundary_scene());
  o.out_dir = (dir / "lateral").string();
  o.sets = {"stages.2.max_axial_strain=0.01"};
  ASSERT_TRUE(run_scene(o));
  const auto stage = nlohmann::json::parse(slurp(dir / "lateral" / "summary.json"))["stages"][2];
  ASSERT_TRUE(stage.contains("lateral_stress_error_mean") && stage.contains("lateral_stress_error_max")) << stage;
  const double mean = stage["lateral_stress_error_mean"], largest = stage["lateral_stress_error_max"];
  EXPECT_LE(std::fabs(mean), largest);
  const auto rows = csv(dir / "lateral" / "timeseries.csv");
  const int name = column(rows[0], "stage"), sx = column(rows[0], "sigma_xx [Pa]"), sy = column(rows[0], "sigma_yy [Pa]");
  int seen = 0;
  for (size_t k = 1; k + 1 < rows.size(); ++k) {
    if (rows[k][name] != "triaxial-compression") continue;
    const double err = (0.5 * (std::stod(rows[k][sx]) + std::stod(rows[k][sy])) - 10e3) / 10e3;
    EXPECT_LE(std::fabs(err), largest * (1 + 1e-9)) << "row " << k;
    ++seen;
  }
  EXPECT_GE(seen, 5);
  EXPECT_GT(largest, 0.0);
}

TEST(Runner, BadStageListsAreRefused) {
  RunOptions o;
  o.out_dir = (dir / "bad").string();
  auto err = [&](const std::string& yaml) {
    o.config = write("bad.yaml", yaml);
    try {
      run_scene(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string base = "particles:\n  generate: {count: 20}\n";
  EXPECT_NE(err(base).find("stages is required"), std::string::npos);
  EXPECT_NE(err(base + "stages:\n  - {type: shear-box}\n").find("stages[0].type = 'shear-box'"), std::string::npos);
  EXPECT_NE(err(base + "stages:\n  - {type: triaxial-compression, strain_rat: 1}\n").find("stages[0].strain_rat"),
            std::string::npos);
  EXPECT_NE(err(base + "stages:\n  - {type: triaxial-compression, max_axial_strain: 2}\n").find("out of range"),
            std::string::npos);
  o.resume = true;
  EXPECT_NE(err(base + "stages:\n  - {type: triaxial-compression}\n").find("--resume"), std::string::npos);
}

TEST(Runner, IntegralActionHoldsTheLateralStressOnTarget) {
  // A dense dry sample dilates while sheared: the proportional lateral servo holds the
  // lateral stress a few per cent high; its integral term removes the offset.
  const std::string text =
      "particles:\n  generate: {count: 300, solid_fraction: 0.45, initial_scale: 0.6, seed: 3}\nbridge: none\n"
      "threads: 1\nstages:\n"
      "  - {type: radius-expansion, friction: 0.0, growth_steps: 3000, relax_steps: 1000}\n"
      "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
      "     stress_tolerance: 0.08, unbalanced_force_tolerance: 0.2, kinetic_energy_tolerance: 1e-3,\n"
      "     check_interval: 200, hold_samples: 2, max_steps: 20000}\n"
      "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 200, max_axial_strain: 0.05}\n"
      "output: {sample_interval: 500, checkpoint_seconds: 0}\n";
  auto offset = [&](const std::string& name, const std::vector<std::string>& sets) {
    RunOptions o;
    o.config = write(name + ".yaml", text);
    o.out_dir = (dir / name).string();
    o.sets = sets;
    EXPECT_TRUE(run_scene(o));
    const auto rows = csv(dir / name / "timeseries.csv");
    const int st = column(rows[0], "stage"), sr = column(rows[0], "sigma_r [Pa]");
    std::vector<double> s;
    for (size_t k = 1; k < rows.size(); ++k)
      if (rows[k][st] == "triaxial-compression") s.push_back(std::stod(rows[k][sr]));
    double mean = 0;
    for (size_t k = s.size() / 2; k < s.size(); ++k) mean += s[k];
    return mean / static_cast<double>(s.size() - s.size() / 2) / 10e3 - 1.0;
  };
  const double p_only = offset("lateral_p", {});
  const double pi = offset("lateral_pi", {"stages.2.servo_integral_steps=2000"});
  EXPECT_GT(p_only, 0.01);  // the proportional servo's offset (2.9 % when measured)
  EXPECT_LT(std::fabs(pi), 0.01);
}

TEST(Runner, ASpinningSphereDoesNotHoldOffTheConsolidationsEquilibrium) {
  // One sphere between six smooth walls, spinning at 1e5 rad/s: no contact can brake
  // its spin, which holds 2.1e-12 J, 300 x the kinetic energy test's 6.4e-15 J
  // (1e-5 x 10 kPa x the box). The spin moves no mass and loads no wall, so the stage
  // reaches its equilibrium; a test on the whole kinetic energy never did (the loose
  // paper sample of session 23 held 99.8 % of its kinetic energy in one caged spinner).
  const std::string data = write("spinner.data",
                                 "one spinning sphere\n\n1 atoms\n1 atom types\n\n"
                                 "0 2e-5 xlo xhi\n0 2e-5 ylo yhi\n0 2e-5 zlo zhi\n\n"
                                 "Atoms # sphere\n\n1 1 2e-5 2500 1e-5 1e-5 1e-5 0 0 0\n\n"
                                 "Velocities\n\n1 0 0 0 0 0 1e5\n");
  RunOptions o;
  o.config = write("spinner.yaml", "particles: {data_file: " + data +
                                       "}\nbridge: none\nthreads: 1\n"
                                       "stages:\n"
                                       "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 20,\n"
                                       "     check_interval: 200, hold_samples: 2, max_steps: 40000}\n"
                                       "output: {sample_interval: 1000, checkpoint_seconds: 0}\n");
  o.out_dir = (dir / "spinner").string();
  ASSERT_TRUE(run_scene(o));
  const auto summary = nlohmann::json::parse(slurp(dir / "spinner" / "summary.json"));
  const auto& stage = summary["stages"][0];
  EXPECT_FALSE(stage.contains("target_reached") && !stage["target_reached"].get<bool>()) << stage.dump();
  EXPECT_LT(stage["steps"].get<long>(), 40000);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(stage["sigma"][a].get<double>(), 10e3, 0.011 * 10e3);
  // The spin is still there: the energy the old test looked at.
  const auto rows = csv(dir / "spinner" / "timeseries.csv");
  const int ke = column(rows[0], "kinetic_energy [J]");
  ASSERT_GE(ke, 0);
  EXPECT_GT(std::stod(rows.back()[static_cast<size_t>(ke)]), 1e-12);
}

TEST(Runner, ARampedShearStartsAtRestAndReachesTheFullRateAtRampStrain) {
  // ramp_strain: the axial rate rises linearly in time over T = 2 ramp_strain / rate, so
  // the strain of the walls follows 0.5 rate t^2 / T during the ramp and reaches
  // ramp_strain at T; after it, the full rate.
  const double rate = 400, ramp = 0.004;
  RunOptions o;
  o.config = write("ramp.yaml", scene("none"));
  o.out_dir = (dir / "ramp").string();
  o.sets = {"stages.2.ramp_strain=0.004", "stages.2.max_axial_strain=0.01", "output.sample_interval=100"};
  ASSERT_TRUE(run_scene(o));
  const auto rows = csv(dir / "ramp" / "timeseries.csv");
  const int st = column(rows[0], "stage"), ea = column(rows[0], "axial_strain"), tt = column(rows[0], "time [s]");
  ASSERT_GE(ea, 0);
  ASSERT_GE(tt, 0);
  double t0 = -1;
  int during = 0, after = 0;
  const double T = 2 * ramp / rate;
  double last_e = 0, last_t = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    if (rows[k][st] != "triaxial-compression") continue;
    const double t = std::stod(rows[k][tt]), e = std::stod(rows[k][ea]);
    if (t0 < 0) {
      t0 = t;  // the start row: the consolidated state
      continue;
    }
    const double s = t - t0;
    if (s > 0.05 * T && s < 0.95 * T) {
      EXPECT_NEAR(e, 0.5 * rate * s * s / T, 0.02 * 0.5 * rate * s * s / T) << "t - t0 = " << s;
      ++during;
    } else if (s > 1.1 * T && last_t > 1.05 * T + t0) {
      EXPECT_NEAR((e - last_e) / (t - last_t), rate, 1e-3 * rate);  // the full rate after the ramp
      ++after;
    }
    last_e = e;
    last_t = t;
  }
  EXPECT_GE(during, 5);
  EXPECT_GE(after, 3);
  // A ramp that does not end before the test does is refused.
  RunOptions bad = o;
  bad.out_dir = (dir / "ramp_bad").string();
  bad.sets = {"stages.2.ramp_strain=0.02", "stages.2.max_axial_strain=0.01"};
  EXPECT_THROW(run_scene(bad), InputError);
}
