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

using namespace pendular;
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

TEST(StudyFile, BadStudyFilesNameFileLinePathValueAndWhatIsAllowed) {
  EXPECT_NE(error_of("vary:\n  grid:\n    bridge.model: none\n").find("bad.yaml:4: vary.grid.bridge.model = none is refused; "
                                                                    "allowed: a non-empty list of values"),
            std::string::npos)
      << error_of("vary:\n  grid:\n    bridge.model: none\n");
  EXPECT_NE(error_of("vary:\n  zip: {a.b: [1, 2], c.d: [1]}\n").find("has 1 values; allowed: as many as a.b (2)"),
            std::string::npos);
  EXPECT_NE(error_of("seeds: [1, x]\n").find("bad.yaml:2: seeds[1] = x is refused; allowed: an integer seed"),
            std::string::npos);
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
