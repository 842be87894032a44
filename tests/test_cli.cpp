// The command-line contract of DESIGN.md, exercised through the real program.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_runner.hpp"
#include "file_helpers.hpp"

using test_support::run_pendular;

namespace {
const std::string pair_args = "--r1 1e-5 --r2 1e-5 --suction 20kPa --tension 0.073 --theta 0";
}

// Audit session 23: a table refined automatically on both axes that still missed
// max_error told the user to set points and radius_points to 0 (automatic), which
// they were; it now says where the refinement stopped and why.
TEST(Cli, TabulatedWarningDoesNotAdviseTheAutomaticResolutionItAlreadyUsed) {
  const auto r = run_pendular("bridge --model tabulated --r1 0.01mm --r2 0.012mm --suction 20kPa --tension 0.073 "
                              "--theta 0 --gap 0 --set max_error=1e-12 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("exceeds max_error = 1e-12"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("set points and radius_points to 0 (automatic)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the automatic refinement (points: 0, radius_points: 0) stopped at"), std::string::npos) << r.err;
  // With a fixed resolution the advice stands.
  const auto f = run_pendular("bridge --model tabulated --r1 0.01mm --r2 0.012mm --suction 20kPa --tension 0.073 "
                              "--theta 0 --gap 0 --set points=8 --json");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_NE(f.err.find("set points and radius_points to 0 (automatic) or larger"), std::string::npos) << f.err;
}

TEST(Cli, BridgeJsonFollowsTheContract) {
  const auto r = run_pendular("bridge --model toroidal " + pair_args + " --gap 1e-7 --gap 5e-6 --curve 11 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "toroidal");
  const double Dr = j["rupture_distance"].get<double>();
  EXPECT_GT(Dr, 1e-6);
  EXPECT_LT(Dr, 2e-6);
  const auto& pts = j["points"];
  ASSERT_EQ(pts.size(), 13u);
  // --gap first, in the order given, then the curve.
  EXPECT_DOUBLE_EQ(pts[0]["gap"].get<double>(), 1e-7);
  EXPECT_DOUBLE_EQ(pts[1]["gap"].get<double>(), 5e-6);
  EXPECT_FALSE(pts[1]["bridge"].get<bool>());
  EXPECT_EQ(pts[1]["force"].get<double>(), 0.0);
  for (size_t i = 2; i < pts.size(); ++i) {
    const double g = pts[i]["gap"].get<double>();
    EXPECT_NEAR(g, 1.05 * Dr * (i - 2) / 10.0, 1e-18);
    for (const char* k : {"gap", "force", "r_int", "r_ext", "volume", "bridge"}) EXPECT_TRUE(pts[i].contains(k)) << k;
    EXPECT_EQ(pts[i]["bridge"].get<bool>(), g <= Dr);
    if (g <= Dr) {
      EXPECT_GT(pts[i]["force"].get<double>(), 0.0);
    }
  }
}

// A model of forces only (tabulated) gives its force and says it has no shape: null
// geometry and a note, not a bridge of zero volume (the CLI audit); the toroidal model
// at the same point has its neck, meridian and volume.
TEST(Cli, ATableOfForcesGivesNullGeometryAndSaysSo) {
  const auto tab = run_pendular("bridge --model tabulated " + pair_args + " --gap 0 --json");
  ASSERT_EQ(tab.exit_code, 0) << tab.err;
  const auto t = nlohmann::json::parse(tab.out);
  const auto& p = t["points"][0];
  EXPECT_TRUE(p["bridge"].get<bool>());
  for (const char* k : {"r_int", "r_ext", "volume", "filling_angle_1", "filling_angle_2"}) EXPECT_TRUE(p[k].is_null()) << k;
  EXPECT_NE(t.value("note", std::string()).find("holds forces only"), std::string::npos) << t.dump();
  const auto tor = nlohmann::json::parse(run_pendular("bridge --model toroidal " + pair_args + " --gap 0 --json").out);
  EXPECT_GT(tor["points"][0]["volume"].get<double>(), 0.0);
  EXPECT_NEAR(p["force"].get<double>() / tor["points"][0]["force"].get<double>(), 1.0, 1e-6);
  EXPECT_FALSE(tor.contains("note"));
}

TEST(Cli, SetPassesModelParameters) {
  const auto r = run_pendular("bridge --model toroidal " + pair_args + " --gap 0 --set solver=paper --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["solver"], "paper");
  EXPECT_GT(j["points"][0]["iterations"].get<int>(), 10);
}

// --set gives a slot's parameters to its model: over a scene with no contact section
// (the default model's), and before the model they belong to (session 29's audit,
// items 2 and 3: the first was refused as "contact.model is required and missing", the
// second ran with the parameter dropped).
TEST(Cli, SetGivesParametersToTheModelOfTheirSlot) {
  const std::string dir = std::string(PENDULAR_SOURCE_DIR) + "/tests/bad_inputs/";
  const auto contact = run_pendular("run " + dir + "base.yaml --check --set contact.damping=liggghts");
  ASSERT_EQ(contact.exit_code, 0) << contact.err;
  EXPECT_NE(contact.out.find("contact:\n  model: hertz-mindlin\n  damping: liggghts\n"), std::string::npos) << contact.out;
  const auto bridge =
      run_pendular("run " + dir + "wet_base.yaml --check --set bridge.points=16 --set bridge.model=tabulated");
  ASSERT_EQ(bridge.exit_code, 0) << bridge.err;
  EXPECT_NE(bridge.out.find("  model: tabulated\n"), std::string::npos) << bridge.out;
  EXPECT_NE(bridge.out.find("  points: 16\n"), std::string::npos) << bridge.out;
  // A parameter the new model does not have is refused, not dropped.
  const auto refused =
      run_pendular("run " + dir + "wet_base.yaml --check --set bridge.solver=paper --set bridge.model=tabulated");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--set bridge.solver is not a known key"), std::string::npos) << refused.err;
}

// --set takes one value each, wherever it stands, and its path may be written as the
// errors print it (session 29's audit: `run --set threads=1 CONFIG` took CONFIG as a
// second --set value; `stages[1].stress` was not a known section).
TEST(Cli, SetTakesOneValueAndThePathAsErrorsPrintIt) {
  const std::string base = std::string(PENDULAR_SOURCE_DIR) + "/tests/bad_inputs/base.yaml";
  const auto before = run_pendular("run --set material.friction=0.3 " + base + " --check");
  ASSERT_EQ(before.exit_code, 0) << before.err;
  EXPECT_NE(before.out.find("  friction: 0.3\n"), std::string::npos) << before.out;
  const auto indexed = run_pendular("run " + base + " --check --set 'stages[1].stress = 5 kPa'");
  ASSERT_EQ(indexed.exit_code, 0) << indexed.err;
  EXPECT_NE(indexed.out.find("stress: 5000"), std::string::npos) << indexed.out;
}

TEST(Cli, BadInputIsOneSentenceAndExitCodeTwo) {
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"bridge --model torus " + pair_args + " --gap 0", "'torus'"},
      {"bridge --model toroidal --r1 -1 --r2 1e-5 --suction 20kPa --tension 0.073 --theta 0", "--r1 = '-1'"},
      {"bridge --model toroidal --r1 1e-5 --r2 1e-5 --suction 20kPaa --tension 0.073 --theta 0", "--suction = '20kPaa'"},
      {"bridge --model toroidal --r1 1e-5 --r2 1e-5 --suction 20kPa --tension 0.073 --theta 90", "--theta = '90'"},
      {"bridge --model toroidal " + pair_args + " --set solver=newton", "--set solver = 'newton'"},
      {"bridge --model toroidal " + pair_args + " --set nope=1", "--set nope"},
      {"bridge --model toroidal --r1 1e-5", "required"},
      {"plugins --kind bridges", "--kind 'bridges'"},
      {"--plugin /nonexistent/libx.so plugins", "/nonexistent/libx.so"},
  };
  for (const auto& c : cases) {
    const auto r = run_pendular(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A path the file system cannot use (a loop of links, a name too long, a folder under
// /proc) is refused with a sentence naming the flag, exit 2, not a raw "filesystem error"
// with exit 1 (session 29's audit, item 1).
TEST(Cli, PathsTheFileSystemCannotUseAreSentencesNamingTheFlag) {
  const auto dir = test_support::fresh_temp_dir("pendular_cli_paths");
  const auto loop = dir / "loop";
  std::filesystem::create_symlink(loop, loop);  // a link to itself
  const std::string too_long = (dir / std::string(300, 'a')).string();
  const std::string scene = std::string(PENDULAR_SOURCE_DIR) + "/tests/bad_inputs/base.yaml";
  const std::string study = std::string(PENDULAR_SOURCE_DIR) + "/tests/data/study/tiny-study.yaml";
  struct Case {
    std::string args, needle;
  };
  std::vector<Case> cases = {
      {"run " + scene + " --out " + loop.string() + " --set threads=1", "--out '" + loop.string() + "' cannot be used"},
      {"run " + scene + " --out " + too_long + " --set threads=1", "--out '" + too_long + "' cannot be used"},
      {"sff " + loop.string(), "'" + loop.string() + "' cannot be used"},
      {"--plugin " + too_long + ".so plugins", "--plugin '" + too_long + ".so' cannot be used"},
      {"study " + study + " --out " + loop.string() + " --jobs 1", "--out '" + loop.string() + "' cannot be used"},
  };
  if (std::filesystem::is_directory("/proc/self"))  // a folder no one can make folders in
    for (const std::string& cmd : {std::string("verify --only statistics.fabric.synthetic-recovery --out /proc/x"),
                                   "study " + study + " --out /proc/x --jobs 1"})
      cases.push_back({cmd, "--out '/proc/x'"});
  for (const auto& c : cases) {
    const auto r = run_pendular(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/proc/x"));
  std::filesystem::remove_all(dir);
}

// --only PREFIX keeps exactly the checks whose id starts with PREFIX, whichever group
// records them: the engine group's sliding sphere is a contact.hertz-mindlin check, and
// `--only contact` missed it while `--only contact.hertz-mindlin.peak-overlap` gave the
// whole contact group (audit 22). A prefix that no id has is bad input.
TEST(Cli, VerifyOnlyKeepsExactlyTheChecksItsPrefixNames) {
  const auto dir = test_support::fresh_temp_dir("pendular_verify_only");
  const auto r = run_pendular("verify --quick --only contact.hertz-mindlin --out " + (dir / "a").string(), "OMP_NUM_THREADS=1 ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test_support::slurp(dir / "a" / "verification.json"));
  std::set<std::string> ids;
  for (const auto& c : j["checks"]) ids.insert(c["id"].get<std::string>());
  for (const auto& id : ids) EXPECT_EQ(id.rfind("contact.hertz-mindlin", 0), 0u) << id;
  for (const char* id : {"contact.hertz-mindlin.sliding-to-rolling.velocity", "contact.hertz-mindlin.wall-impact-restitution",
                         "contact.hertz-mindlin.peak-overlap", "contact.hertz-mindlin.tangential-stiffness"})
    EXPECT_EQ(ids.count(id), 1u) << id;

  const auto one = run_pendular("verify --quick --only contact.hertz-mindlin.peak-overlap --out " + (dir / "b").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto jb = nlohmann::json::parse(test_support::slurp(dir / "b" / "verification.json"));
  ASSERT_EQ(jb["checks"].size(), 1u) << jb.dump();
  EXPECT_EQ(jb["checks"][0]["id"], "contact.hertz-mindlin.peak-overlap");

  const auto none = run_pendular("verify --quick --only contact.hertz-mindlin.nonsense --out " + (dir / "c").string());
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("--only 'contact.hertz-mindlin.nonsense' matches no check id"), std::string::npos) << none.err;
}

TEST(Cli, PluginsListsEveryKindAndParameter) {
  const auto r = run_pendular("plugins");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* s : {"contact:", "bridge:", "integrator:", "statistics:", "toroidal", "tabulated", "none", "solver"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const auto j = nlohmann::json::parse(run_pendular("plugins --kind bridge --json").out);
  bool found = false;
  for (const auto& p : j) found = found || p["name"] == "toroidal";
  EXPECT_TRUE(found);
  // Every statistics module lists `every`, which each entry takes (the schedule's key).
  const auto stats = nlohmann::json::parse(run_pendular("plugins --kind statistics --json").out);
  ASSERT_FALSE(stats.empty());
  for (const auto& m : stats) {
    bool every = false;
    for (const auto& p : m["parameters"]) every = every || p["name"] == "every";
    EXPECT_TRUE(every) << m["name"];
  }
}

// Every config the project ships (the quickstart and the paper's 14 runs) is valid:
// scene, models (bridge tables built), stages and statistics modules, as a run would
// build them at its start. --check prints the resolved config and writes nothing.
TEST(Cli, EveryShippedConfigPassesCheckAndCheckWritesNothing) {
  namespace fs = std::filesystem;
  const fs::path configs = fs::path(PENDULAR_SOURCE_DIR) / "configs";
  const fs::path out = test_support::fresh_temp_dir("pendular_check") / "out";
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(configs)) {
    if (entry.path().extension() != ".yaml") continue;
    const auto r = run_pendular("run " + entry.path().string() + " --check --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    EXPECT_NE(r.out.find("stages:"), std::string::npos) << entry.path() << ": no resolved config printed";
    ++checked;
  }
  EXPECT_GE(checked, 18);  // quickstart, quickstart-dry, 14 paper runs, their two bases
  EXPECT_FALSE(fs::exists(out)) << "--check wrote " << out;
}

// The paper gives one void ratio per density for all seven suctions (dense 0.629 at
// 10 kPa): its wet samples are the dry sample, wetted. So a wet paper config consolidates
// dry (no bridge before stage 2) to the dry config's state, then wets the sample at
// 10 kPa (stage 2: bridges formed), then shears (stage 3). Run at 300 particles with
// the stages shortened and their tolerances relaxed (~2 s each).
TEST(Cli, PaperConfigsWetTheSampleAfterADryConsolidation) {
  namespace fs = std::filesystem;
  const fs::path dir = test_support::fresh_temp_dir("pendular_paper_protocol");
  std::string shorter =
      " --set threads=1 --set particles.generate.count=300 --set stages.0.growth_steps=20000"
      " --set stages.0.relax_steps=5000 --set stages.3.max_axial_strain=0.001 --set stages.3.strain_rate=500";
  for (const char* s : {"1", "2"})
    shorter += std::string(" --set stages.") + s + ".stress_tolerance=0.05 --set stages." + s +
               ".unbalanced_force_tolerance=0.1 --set stages." + s + ".kinetic_energy_tolerance=1e-3 --set stages." +
               s + ".check_interval=200 --set stages." + s + ".hold_samples=2";
  auto run = [&](const std::string& config) {
    const fs::path out = dir / config;
    const auto r = run_pendular("run " + (fs::path(PENDULAR_SOURCE_DIR) / "configs" / "paper" / (config + ".yaml")).string() +
                                " --out " + out.string() + shorter);
    EXPECT_EQ(r.exit_code, 0) << config << ": " << r.err;
    return nlohmann::json::parse(test_support::slurp(out / "summary.json"))["stages"];
  };
  const auto dry = run("dense-dry"), wet = run("dense-20kPa");
  ASSERT_EQ(wet.size(), 4u);
  ASSERT_EQ(dry.size(), 4u);
  const std::vector<std::string> types = {"radius-expansion", "isotropic-compression", "isotropic-compression",
                                          "triaxial-compression"};
  for (size_t k = 0; k < types.size(); ++k) {
    EXPECT_EQ(wet[k]["stage"], types[k]);
    EXPECT_EQ(dry[k]["stage"], types[k]);
  }
  // Dry through consolidation, to the dry sample's void ratio.
  EXPECT_EQ(wet[0]["omega_w"].get<double>(), 0.0);
  EXPECT_EQ(wet[1]["omega_w"].get<double>(), 0.0);
  const double e_dry = dry[1]["void_ratio"].get<double>(), e_wet = wet[1]["void_ratio"].get<double>();
  EXPECT_NEAR(e_wet, e_dry, 1e-3 * e_dry);
  // Wetted at 10 kPa: the bridges formed (at 20 kPa more of them than contacts) and the
  // stress held.
  EXPECT_GT(wet[2]["omega_w"].get<double>(), wet[2]["omega_s"].get<double>());
  EXPECT_NEAR(wet[2]["p"].get<double>(), 10e3, 0.05 * 10e3);
  // The dry sample passes the wetting stage in equilibrium: its void ratio stays.
  EXPECT_NEAR(dry[2]["void_ratio"].get<double>(), e_dry, 1e-4 * e_dry);
  EXPECT_EQ(dry[2]["omega_w"].get<double>(), 0.0);
}

TEST(Cli, CheckRefusesABadStageParameterLikeTheRunWould) {
  namespace fs = std::filesystem;
  // quickstart-dry.yaml composes quickstart.yaml: the stages come from its base.
  const fs::path cfg = fs::path(PENDULAR_SOURCE_DIR) / "configs" / "quickstart-dry.yaml";
  const auto r = run_pendular("run " + cfg.string() + " --check --set stages.2.strain_rate=-1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("strain_rate"), std::string::npos) << r.err;
}

// The engine's idle threads wait as PENDULAR_WAIT_POLICY says (issue 11, item 5;
// thread_team.hpp): adaptive unless set, and the run's log says which; any other value
// is refused with a sentence naming the variable.
TEST(Cli, TheRunSaysHowIdleThreadsWaitAndRefusesAnUnknownPolicy) {
  namespace fs = std::filesystem;
  const fs::path cfg = fs::path(PENDULAR_SOURCE_DIR) / "configs" / "quickstart.yaml";
  // (one thread: a run may not ask for more than the machine's CPUs, and this test runs
  // on any machine; the policy is read and said whatever the count)
  const std::string args = "run " + cfg.string() + " --check --set threads=1";
  const auto plain = run_pendular(args, "env -u PENDULAR_WAIT_POLICY ");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.err.find("1 thread; idle threads wait: adaptive"), std::string::npos) << plain.err;
  const auto passive = run_pendular(args, "env PENDULAR_WAIT_POLICY=passive ");
  EXPECT_EQ(passive.exit_code, 0) << passive.err;
  EXPECT_NE(passive.err.find("idle threads wait: passive"), std::string::npos) << passive.err;
  const auto bad = run_pendular(args, "env PENDULAR_WAIT_POLICY=spinning ");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("PENDULAR_WAIT_POLICY = 'spinning' is not a wait policy; allowed: adaptive"),
            std::string::npos)
      << bad.err;
}

// A key left empty in a scene over a base removes the base's value (YAML null): said
// with the child's file and line, since the "required and missing" that may follow
// names the line where the base set the section (the session-19 audit).
TEST(Cli, AKeyLeftEmptyOverABaseIsSaidToRemoveItsValue) {
  const auto dir = test_support::fresh_temp_dir("pendular_cli_empty_key");
  const std::string file = test_support::write_file_in(
      dir, "child.yaml", "base: " + std::string(PENDULAR_SOURCE_DIR) + "/configs/quickstart.yaml\ncapillary:\n  suction:\n");
  const auto r = run_pendular("run " + file + " --check --out " + (dir / "never").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("child.yaml:3: capillary.suction is null (~ or empty): the value its base gave is removed"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("capillary.suction is required and missing"), std::string::npos) << r.err;
}
