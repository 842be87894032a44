// The study model: expansion of a study file into cases, its errors, and the metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "file_helpers.hpp"
#include "pendular/error.hpp"
#include "pendular/study_collation.hpp"
#include "pendular/study_file.hpp"
#include "pendular/study_runner.hpp"

using namespace pendular;
using test_support::slurp;
namespace fs = std::filesystem;

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_study_test");
const std::string tiny = (fs::path(PENDULAR_SOURCE_DIR) / "tests" / "data" / "study" / "tiny.yaml").string();

std::string write(const std::string& name, const std::string& text) {
  return test_support::write_file_in(dir, name, text);
}

std::string error_of(const std::string& text) {
  const std::string p = write("bad.yaml", "base: " + tiny + "\n" + text);
  try {
    load_study(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> names(const Study& s) {
  std::vector<std::string> n;
  for (const auto& c : s.cases) n.push_back(c.name);
  return n;
}

}  // namespace

TEST(StudyFile, GridTimesZipTimesSeedsWithTheReference) {
  const Study s = load_study(write("grid.yaml", "base: " + tiny +
                                                    "\nvary:\n  grid:\n    bridge.model: [none, toroidal]\n"
                                                    "    time_step.rayleigh_fraction: [0.1, 0.2]\n"
                                                    "  zip:\n    stages.2.strain_rate: [25, 50, 100]\n"
                                                    "    output.sample_interval: [4000, 2000, 1000]\n"
                                                    "seeds: [1, 2]\n"
                                                    "reference: {bridge.model: toroidal, time_step.rayleigh_fraction: 0.1, "
                                                    "stages.2.strain_rate: 50, output.sample_interval: 2000, seed: 2}\n"));
  ASSERT_EQ(s.cases.size(), 2u * 2u * 3u * 2u);
  EXPECT_EQ(s.axes, (std::vector<std::string>{"bridge.model", "time_step.rayleigh_fraction", "stages.2.strain_rate",
                                               "output.sample_interval"}));
  EXPECT_EQ(s.cases[0].name, "model=none+rayleigh_fraction=0.1+strain_rate=25+sample_interval=4000+seed=1");
  EXPECT_EQ(s.cases[1].name, "model=none+rayleigh_fraction=0.1+strain_rate=25+sample_interval=4000+seed=2");
  EXPECT_EQ(s.cases[2].name, "model=none+rayleigh_fraction=0.1+strain_rate=50+sample_interval=2000+seed=1");
  ASSERT_GE(s.reference, 0);
  EXPECT_EQ(s.cases[s.reference].name, "model=toroidal+rayleigh_fraction=0.1+strain_rate=50+sample_interval=2000+seed=2");
  EXPECT_TRUE(s.seeds);
  EXPECT_EQ(s.metrics.size(), 4u);  // the summary's by default
}

TEST(StudyFile, OneKnobAtATimeFromTheReferenceKeepsEachCaseOnce) {
  const Study s = load_study(write(
      "one.yaml", "base: " + tiny +
                      "\nreference: {bridge: {model: tabulated, source: toroidal}, time_step.rayleigh_fraction: 0.2, seed: 1}\n"
                      "vary:\n  - seeds: [1, 2, 3]\n  - one_at_a_time:\n"
                      "      bridge: [{model: toroidal}, {model: tabulated, source: young-laplace, points: 16}]\n"
                      "      time_step.rayleigh_fraction: [0.1, 0.2, 0.4]\n    seeds: [1]\n"));
  EXPECT_EQ(names(s), (std::vector<std::string>{"reference+seed=1", "reference+seed=2", "reference+seed=3",
                                                 "bridge=toroidal+seed=1", "bridge=tabulated-young-laplace-16+seed=1",
                                                 "rayleigh_fraction=0.1+seed=1", "rayleigh_fraction=0.4+seed=1"}));
  EXPECT_EQ(s.reference, 0);
  // A case takes the reference's value of every path its block does not move.
  EXPECT_EQ(value_text(s.cases[3].values[1]), "0.2");
  EXPECT_EQ(value_text(s.cases[5].values[0]), "{model: tabulated, source: toroidal}");
  // The composed scene: the section replaced, the seed set.
  const SceneFile f = compose_case(s, s.cases[4]);
  EXPECT_EQ(f.section("bridge")["source"].as<std::string>(), "young-laplace");
  EXPECT_EQ(f.section("particles")["generate"]["seed"].as<long>(), 1);
  EXPECT_NE(case_yaml(s, s.cases[4]).find("# Case bridge=tabulated-young-laplace-16+seed=1 of the study"), std::string::npos);
}

// A study's set: values for a model slot are kept when an axis chooses the slot's
// model (session 29's audit: set: {bridge.points: 16} with an axis bridge.model:
// [tabulated] ran with points 0, in silence).
TEST(StudyFile, SetValuesForAModelAnAxisChoosesAreKept) {
  const Study s = load_study(write("set-model.yaml", "base: " + tiny +
                                                         "\nset: {bridge.points: 16, bridge.radius_points: 4}\n"
                                                         "vary:\n  grid:\n    bridge.model: [tabulated]\nmetrics: [steps]\n"));
  ASSERT_EQ(s.cases.size(), 1u);
  const SceneFile f = compose_case(s, s.cases[0]);
  EXPECT_EQ(f.section("bridge")["model"].as<std::string>(), "tabulated");
  EXPECT_EQ(f.section("bridge")["points"].as<int>(), 16);
  EXPECT_EQ(f.section("bridge")["radius_points"].as<int>(), 4);
}

TEST(StudyFile, BadStudyFilesNameFileLinePathValueAndWhatIsAllowed) {
  EXPECT_NE(error_of("vary:\n  grid:\n    bridge.model: none\n").find("bad.yaml:4: vary.grid.bridge.model = none is refused; "
                                                                    "allowed: a non-empty list of values"),
            std::string::npos)
      << error_of("vary:\n  grid:\n    bridge.model: none\n");
  EXPECT_NE(error_of("vary:\n  zip: {a.b: [1, 2], c.d: [1]}\n").find("has 1 values; allowed: as many as a.b (2)"),
            std::string::npos);
  EXPECT_NE(error_of("seeds: [1, x]\n").find("bad.yaml:2: seeds[1] = x is refused; allowed: an integer seed"),
            std::string::npos);
  // A value or seed given twice made one case of both, in silence (session 29's audit).
  EXPECT_NE(error_of("vary:\n  grid:\n    stages.2.strain_rate: [1000, 1000]\n")
                .find("bad.yaml:4: vary.grid.stages.2.strain_rate[1] = 1000 is refused: it repeats [0]"),
            std::string::npos)
      << error_of("vary:\n  grid:\n    stages.2.strain_rate: [1000, 1000]\n");
  EXPECT_NE(error_of("seeds: [1, 1]\n").find("bad.yaml:2: seeds[1] = 1 is refused: it repeats [0]"), std::string::npos);
  EXPECT_NE(error_of("vary: {grid: {a.b: [1]}}\nreference: {c.d: 1}\n")
                .find("bad.yaml:3: reference.c.d is not a varied path; allowed: seed, a.b"),
            std::string::npos);
  EXPECT_NE(error_of("vary: {grid: {a.b: [1]}}\nreference: {a.b: 2}\n").find("matches no case"), std::string::npos);
  EXPECT_NE(error_of("metrics: [q@2]\n").find("bad.yaml:2: metrics[0] = q@2 is refused; allowed:"), std::string::npos);
  EXPECT_NE(error_of("metric: [q]\n").find("bad.yaml:2: metric is not a known key of a study; allowed: base, set, vary"),
            std::string::npos);
  EXPECT_NE(error_of("vary: {grid: {a: [1]}, one_at_a_time: {b: [1]}}\n").find("refused beside grid or zip"),
            std::string::npos);
  const std::string missing = write("nobase.yaml", "base: nowhere.yaml\n");
  try {
    load_study(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nobase.yaml:1: base = nowhere.yaml"), std::string::npos) << e.what();
  }
}

TEST(StudyMetrics, InterpolatedAtAStrainAtThePeakAndOverTheCriticalWindow) {
  const std::string csv = write("ts.csv",
                                "time [s],step,stage,axial_strain,q [Pa],omega_s,sff_p_error\n"
                                "0,1,isotropic-compression,0,1,9,\n"
                                "1,2,triaxial-compression,0.00,2,4.0,\n"
                                "2,3,triaxial-compression,0.04,10,4.4,0.1\n"
                                "3,4,triaxial-compression,0.06,14,4.8,\n"
                                "4,5,triaxial-compression,0.08,12,5.2,0.3\n"
                                "5,6,triaxial-compression,0.10,11,5.6,\n");
  const Timeseries ts = read_timeseries(csv);
  const nlohmann::json summary = {{"peak_q", 14.0},
                                  {"stages", {{{"stage", "isotropic-compression"}}, {{"stage", "triaxial-compression"}}}},
                                  {"critical_window", {{"axial_strain_from", 0.075}, {"axial_strain_to", 0.10}}}};
  auto value = [&](const std::string& text) { return case_metric(parse_metric(text, "t"), summary, ts); };
  EXPECT_NEAR(*value("q@0.05").value, 12.0, 1e-12);  // halfway between 10 and 14
  EXPECT_NEAR(*value("omega_s@0.01").value, 4.1, 1e-12);
  EXPECT_NEAR(*value("omega_s@peak").value, 4.8, 1e-12);
  EXPECT_NEAR(*value("omega_s@critical").value, 5.4, 1e-12);  // rows at 0.08 and 0.10
  EXPECT_NEAR(*value("sff_p_error@0.06").value, 0.2, 1e-12);   // between the rows that have a value
  EXPECT_DOUBLE_EQ(*value("peak_q").value, 14.0);
  EXPECT_FALSE(value("stages.1.void_ratio").value);
  const nlohmann::json with_e = {{"stages", {{{"void_ratio", 0.7}}, {{"void_ratio", 0.65}}}}};
  EXPECT_DOUBLE_EQ(*case_metric(parse_metric("stages.1.void_ratio", "t"), with_e, ts).value, 0.65);
  // No value: the reason, never a number.
  const MetricValue beyond = value("q@0.2");
  EXPECT_FALSE(beyond.value);
  EXPECT_NE(beyond.reason.find("from axial strain 0 to 0.1 only"), std::string::npos) << beyond.reason;
  EXPECT_NE(value("omega_w@peak").reason.find("timeseries.csv has no column omega_w"), std::string::npos);
  EXPECT_NE(value("critical_q").reason.find("summary.json has no number critical_q"), std::string::npos);
  EXPECT_FALSE(value("sff_p_error@peak").value);  // an empty cell at the peak row
}

// A scene that shears twice (a second triaxial-compression stage, strain counted from
// its own start): the metrics are the last test's rows only, and a test that stopped
// short of 30 % has no critical state in the table (summary.json keeps its means, with
// critical_state_reached false).
TEST(StudyMetrics, TheLastTestsRowsOnlyAndNoCriticalStateBelowThirtyPercent) {
  const std::string csv = write("ts2.csv",
                                "time [s],step,stage,axial_strain,q [Pa],omega_s\n"
                                "0,10,isotropic-compression,0,1,9\n"
                                "1,10,triaxial-compression,0.000,2,4.0\n"
                                "2,20,triaxial-compression,0.005,50,4.2\n"
                                "3,30,triaxial-compression,0.010,40,4.4\n"
                                "4,30,triaxial-compression,0.000,30,5.0\n"
                                "5,40,triaxial-compression,0.002,20,5.2\n"
                                "6,50,triaxial-compression,0.004,25,5.4\n");
  const Timeseries ts = read_timeseries(csv);
  nlohmann::json summary = {
      {"stages",
       {{{"stage", "isotropic-compression"}, {"end_step", 10}},
        {{"stage", "triaxial-compression"}, {"end_step", 30}},
        {{"stage", "triaxial-compression"}, {"end_step", 50}}}},
      {"critical_q", 22.5},
      {"critical_state_reached", false},
      {"critical_window", {{"axial_strain_from", 0.001}, {"axial_strain_to", 0.004}}}};
  auto value = [&](const std::string& text) { return case_metric(parse_metric(text, "t"), summary, ts); };
  EXPECT_NEAR(*value("omega_s@peak").value, 5.0, 1e-12);   // the second test's peak (30), not the first's (50)
  EXPECT_NEAR(*value("q@0.003").value, 22.5, 1e-12);        // between its rows at 0.002 and 0.004
  EXPECT_FALSE(value("q@0.008").value);                     // the first test's strains are not the last's
  for (const char* m : {"critical_q", "omega_s@critical"}) {
    const MetricValue v = value(m);
    EXPECT_FALSE(v.value) << m;
    EXPECT_NE(v.reason.find("no critical state (the test ended at axial strain 0.004, below the 0.30"),
              std::string::npos)
        << v.reason;
  }
  summary["critical_state_reached"] = true;
  EXPECT_DOUBLE_EQ(*value("critical_q").value, 22.5);
  EXPECT_NEAR(*value("omega_s@critical").value, 5.3, 1e-12);  // its rows at 0.002 and 0.004 only
}

// Case names over a file name's 255 bytes (the session-21 audit's s7.yaml: a zip of 13
// paths, names of 274 and 284 bytes): shortened, readable, stable, distinct.
TEST(StudyFile, LongCaseNamesAreShortenedStablyAndKeepTheirFullName) {
  const std::string text = "base: " + tiny + "\n" + slurp(fs::path(tiny).parent_path() / "long-case-names.vary.yaml");
  const Study s = load_study(write("s7.yaml", text));
  ASSERT_EQ(s.cases.size(), 2u);
  for (const auto& c : s.cases) {
    EXPECT_GT(c.full_name.size(), 255u) << c.full_name;
    EXPECT_LE(c.name.size(), kMaxCaseNameBytes) << c.name;
    EXPECT_EQ(c.name.rfind("unbalanced_force_tolerance=0.3", 0), 0u) << c.name;  // readable: its first axes
    EXPECT_EQ(c.name, shortened_case_name(c.full_name));
    EXPECT_NE(case_yaml(s, c).find("in full: " + c.full_name), std::string::npos);
  }
  EXPECT_NE(s.cases[0].name, s.cases[1].name);
  EXPECT_EQ(s.cases[0].name.substr(s.cases[0].name.size() - 21, 5), "+...+");
  // Stable: the same study read again (a resumed study) gives the same names.
  const Study again = load_study(write("s7b.yaml", text));
  EXPECT_EQ(names(again), names(s));
  // Two long names that differ only past the cut still differ.
  const std::string a(300, 'a');
  EXPECT_NE(shortened_case_name(a + "1"), shortened_case_name(a + "2"));
  EXPECT_EQ(shortened_case_name("strain_rate=1000+seed=1"), "strain_rate=1000+seed=1");
}

// An error of `run` on a case's composed config is named where the study gave the
// value (the audit: the composed config's line, or in --check a removed file).
TEST(StudyFile, ACaseErrorNamesTheStudyFilesLine) {
  const std::string p = write("origin.yaml", "base: " + tiny +
                                                 "\nset: {particles.data_file: x.data}\n"
                                                 "vary:\n  grid:\n    stages.2.strain_rate: [1000, -5]\n");
  const Study s = load_study(p);
  const std::string cfg = "/tmp/x/configs/case.yaml";
  EXPECT_EQ(attribute_case_error(s, s.cases[0], cfg,
                                 cfg + ":3: particles.data_file cannot be combined with particles.generate; allowed: "
                                       "generate or data_file."),
            p + ":2: set.particles.data_file cannot be combined with particles.generate; allowed: generate or data_file.");
  EXPECT_EQ(attribute_case_error(s, s.cases[1], cfg, cfg + ":12: stages[2].strain_rate = '-5' is refused (out of range)"),
            p + ":5: vary.grid.stages.2.strain_rate = '-5' is refused (out of range)");
  // Not the study's value, or not this config: as it was.
  EXPECT_EQ(attribute_case_error(s, s.cases[0], cfg, cfg + ":7: bridge.model = 'x' is refused"),
            cfg + ":7: bridge.model = 'x' is refused");
  EXPECT_EQ(attribute_case_error(s, s.cases[0], cfg, "the run blew up"), "the run blew up");
}

TEST(StudyFile, SeedsNeedParticlesGenerate) {
  const std::string base = write("data-base.yaml", "base: " + tiny + "\nparticles: {generate: ~, data_file: p.data}\n");
  const Study s = load_study(write("seeds.yaml", "base: data-base.yaml\nseeds: [1, 2]\n"));
  try {
    compose_case(s, s.cases[0]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seeds.yaml:2: seeds = 1 is refused: a seed is particles.generate.seed, and the "
                                         "case's particles come from data_file p.data"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed: seeds over a base scene with particles.generate, or no seeds"),
              std::string::npos)
        << e.what();
  }
}

// The notes a study gives beside its numbers: one scene twice, and a log's warnings.
TEST(StudyCollation, SameSceneSentenceAndLogWarnings) {
  const Study s = load_study(write("friction.yaml", "base: " + tiny + "\nvary: {grid: {material.friction: [0.3, 0.5]}}\n"));
  EXPECT_EQ(same_scene_sentence(s, 0, 1, "resolved configurations"),
            "cases friction=0.3 and friction=0.5 are one scene (identical resolved configurations): material.friction = 0.3 "
            "against 0.5 changes nothing in it");
  const std::string log = write("log.txt",
                                "[2026-12-24 17:33:44.719] [pendular] [info] start\n"
                                "[2026-12-24 17:33:44.719] [pendular] [warning] stages[2] shears at friction 0.5\n"
                                "[17:33:43.098] [warning] stages[2] shears at friction 0.5\n"
                                "[17:33:43.098] [warning] another\n");
  EXPECT_EQ(log_warnings(log), (std::vector<std::string>{"stages[2] shears at friction 0.5", "another"}));
}

// `study --mpi`: what it refuses and warns about, without mpirun (the session-21 audit:
// "--jobs 1 --threads 2 asks for 2 threads on 1 usable CPUs" under OpenMPI's binding,
// --jobs silently ignored, 3 cases on 2 CPUs without a word).
TEST(StudyMpi, OptionsCpuSetsAndOversubscriptionAreSaid) {
  StudyOptions o;
  o.mpi = true;
  EXPECT_EQ(mpi_option_refusal(o), "");
  o.jobs = 2;
  EXPECT_NE(mpi_option_refusal(o).find("--jobs 2 is refused with --mpi: each worker rank runs one case at a time"),
            std::string::npos);
  o.mpi = false;
  EXPECT_EQ(mpi_option_refusal(o), "");

  const std::vector<RankCpus> bound{{1, "h", 1, 2}, {2, "h", 1, 2}};
  const std::string refusal = mpi_cpu_set_refusal(2, bound);
  EXPECT_NE(refusal.find("--mpi --threads 2 asks for 2 threads per case, and the CPU set mpirun gave ranks 1 (h: 1 CPU), "
                         "2 (h: 1 CPU) holds fewer"),
            std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("mpirun --bind-to none, or --map-by slot:PE=2"), std::string::npos) << refusal;
  EXPECT_EQ(refusal.find("--jobs"), std::string::npos) << refusal;
  EXPECT_EQ(mpi_cpu_set_refusal(1, bound), "");
  EXPECT_EQ(mpi_cpu_set_refusal(2, {{1, "h", 2, 2}}), "");

  // -np 4 on 2 CPUs: 3 worker ranks x 1 thread on one host.
  const std::vector<RankCpus> three{{1, "h", 2, 2}, {2, "h", 2, 2}, {3, "h", 2, 2}};
  const std::string warning = mpi_oversubscription_warning(1, three);
  EXPECT_NE(warning.find("the 3 worker ranks on h run 3 cases of 1 thread at once, 3 threads on its 2 CPUs"),
            std::string::npos)
      << warning;
  EXPECT_EQ(mpi_oversubscription_warning(1, {{1, "h", 2, 2}, {2, "h", 2, 2}}), "");
  EXPECT_EQ(mpi_oversubscription_warning(2, {{1, "a", 2, 2}, {2, "b", 2, 2}}), "");  // one per host
  EXPECT_NE(mpi_oversubscription_warning(2, {{1, "a", 2, 2}, {2, "a", 2, 2}}).find("4 threads on its 2 CPUs"),
            std::string::npos);
}

TEST(StudyProgress, TheEtaIsNeverNegative) {
  EXPECT_EQ(eta_text(-1e-12), "0 s");  // costs subtracted in floating point
  EXPECT_EQ(eta_text(-0.0), "0 s");
  EXPECT_EQ(eta_text(-0.3), "0 s");
  EXPECT_EQ(eta_text(25), "25 s");
  EXPECT_EQ(eta_text(1500), "25 min");
}
