// `pendular study` as a user runs it, on tiny cases (300 particles, seconds each):
// skip / resume / refuse-changed / --force, a failing case, --list / --check, bad
// study files, and (when built with MPI) the same study under mpirun.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_runner.hpp"
#include <nlohmann/json.hpp>

#include <functional>

#include "pendular/run_summary.hpp"

#include "file_helpers.hpp"
#include "pendular/study_file.hpp"

using test_support::run_pendular;
namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(PENDULAR_SOURCE_DIR) / "tests" / "data" / "study";
const fs::path tmp = test_support::fresh_temp_dir("pendular_study_cli");

using test_support::slurp;

// study.csv as rows of cells by column name (no quoted commas in these tests' values).
std::vector<std::map<std::string, std::string>> table(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::string cell;
    bool quoted = false;
    for (char ch : l) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) {
        c.push_back(cell);
        cell.clear();
      } else cell.push_back(ch);
    }
    c.push_back(cell);
    return c;
  };
  if (std::getline(in, line)) header = cells(line);
  while (std::getline(in, line)) {
    const auto c = cells(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < c.size(); ++i) row[header[i]] = c[i];
    rows.push_back(row);
  }
  return rows;
}

std::string study_file(const std::string& name, const std::string& body) {
  fs::create_directories(tmp);
  const fs::path p = tmp / name;
  std::ofstream(p) << "base: " << (data / "tiny.yaml").string() << "\n" << body;
  return p.string();
}

}  // namespace

TEST(StudyCli, RunsSkipsResumesRefusesChangedAndForces) {
  const fs::path out = tmp / "study";
  fs::remove_all(out);
  const std::string study = (data / "tiny-study.yaml").string();
  auto r = run_pendular("study " + study + " --out " + out.string() + " --jobs 2 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  // DESIGN.md's columns in its order (case, the varied paths, seed, status, reason, the
  // metrics, their errors, wall_time_s, particle_steps_per_s), this project's two after.
  const std::string header = slurp(out / "study.csv").substr(0, slurp(out / "study.csv").find('\n'));
  EXPECT_EQ(header.substr(0, header.find(",peak_q")), "case,stages.2.strain_rate,seed,status,reason") << header;
  EXPECT_NE(header.find("_error,wall_time_s,particle_steps_per_s,cpu_time_s,notes"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - 6), ",notes") << header;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "done") << row.at("case") << ": " << row.at("reason");
    EXPECT_FALSE(row.at("peak_q").empty());
    EXPECT_FALSE(row.at("q@0.01").empty());
    EXPECT_TRUE(row.at("q@0.5").empty());  // beyond the 2 % the runs reach: a reason, no number
    EXPECT_NE(row.at("reason").find("q@0.5"), std::string::npos);
    EXPECT_NE(row.at("reason").find("no column nothing"), std::string::npos);
    EXPECT_FALSE(row.at("particle_steps_per_s").empty());
  }
  EXPECT_EQ(rows[0].at("case"), "strain_rate=1000+seed=1");
  EXPECT_EQ(rows[0].at("peak_q_error"), "0");
  EXPECT_EQ(rows[0].at("stages.2.strain_rate"), "1000");
  EXPECT_EQ(rows[0].at("seed"), "1");
  EXPECT_TRUE(fs::exists(out / "study.json"));
  EXPECT_NE(slurp(out / "report.md").find("Seed-to-seed scatter"), std::string::npos);
  EXPECT_NE(slurp(out / "study.json").find("\"seed_scatter\""), std::string::npos);
  // Children ran with one thread each, idle threads sleeping.
  EXPECT_NE(slurp(out / "cases" / "strain_rate=1000+seed=1" / "config.resolved.yaml").find("threads: 1"), std::string::npos);

  // Again: every case finished and unchanged, so nothing runs.
  const auto summary = out / "cases" / "strain_rate=2000+seed=2" / "summary.json";
  const auto before = fs::last_write_time(summary);
  r = run_pendular("study " + study + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(summary), before);
  EXPECT_NE(r.err.find("study: 4 done, 0 running, 0 left, 0 failed"), std::string::npos) << r.err;
  // Finished by an older build, whose tables lacked a key this one resolves at its
  // default (session 24's neighbor.resort_disorder): the same cases, nothing to run.
  for (const auto& c : fs::directory_iterator(out / "cases")) {
    const fs::path resolved = c.path() / "config.resolved.yaml";
    std::string text = slurp(resolved);
    const size_t at = text.find("  resort_disorder: 0.005\n");
    ASSERT_NE(at, std::string::npos) << resolved;
    text.erase(at, 25);
    std::ofstream(resolved) << text;
  }
  r = run_pendular("study " + study + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(summary), before);
  EXPECT_NE(r.err.find("study: 4 done, 0 running, 0 left, 0 failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("was begun by a build without neighbor.resort_disorder = 0.005"), std::string::npos) << r.err;
  // --jobs alone keeps one thread per case (the help's default): still nothing to run.
  r = run_pendular("study " + study + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(summary), before);
  // Another thread count sums in another order, another realisation: refused unless --force.
  r = run_pendular("study " + study + " --out " + out.string() + " --jobs 1 --threads 2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("(it ran at threads = 1, this study runs 2)"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(summary), before);

  // An interrupted case (no summary, its checkpoint kept) resumes from the checkpoint.
  fs::remove(summary);
  r = run_pendular("study " + study + " --out " + out.string() + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("strain_rate=2000+seed=2: valid, interrupted: resumes from its checkpoint"), std::string::npos)
      << r.out;
  r = run_pendular("study " + study + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(summary));
  EXPECT_NE(slurp(out / "cases" / "strain_rate=2000+seed=2" / "log.txt").find("resumed from"), std::string::npos);
  EXPECT_EQ(table(out / "study.csv")[3].at("peak_q"), rows[3].at("peak_q"));  // resumed exactly

  // A changed study into the same folder: refused (exit 2, nothing run) unless --force.
  std::string text = slurp(study);
  text.erase(text.find("base: tiny.yaml\n"), 16);
  text.replace(text.find("sample_interval: 200"), 20, "sample_interval: 250");
  const std::string changed = study_file("changed.yaml", text);
  r = run_pendular("study " + changed + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("4 case(s) in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ran with another resolved config"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  const std::string kept = slurp(out / "cases" / "strain_rate=1000+seed=1" / "config.resolved.yaml");
  EXPECT_NE(kept.find("sample_interval: 200"), std::string::npos);
  r = run_pendular("study " + changed + " --out " + out.string() + " --force --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(out / "cases" / "strain_rate=1000+seed=1" / "config.resolved.yaml").find("sample_interval: 250"),
            std::string::npos);
  fs::remove_all(out);
}

// A value in two spellings is one scene run twice, and a folder holding another study's
// cases loses them from its tables: both said (the session-19 audit).
TEST(StudyCli, OneSceneTwiceAndAnotherStudysCasesAreSaid) {
  const fs::path out = tmp / "two_studies";
  fs::remove_all(out);
  const std::string first = study_file("first.yaml", "vary: {grid: {stages.2.strain_rate: [1000, 2000]}}\n");
  auto r = run_pendular("study " + first + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("are one scene"), std::string::npos) << r.err;
  const std::string second = study_file("second.yaml", "vary: {grid: {stages.2.strain_rate: [1000, 1e3]}}\n");
  r = run_pendular("study " + second + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("cases strain_rate=1000 and strain_rate=1e3 are one scene"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("holds 1 case that " + second + " does not have (strain_rate=2000)"), std::string::npos) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  // ... and said where the results are read (the session-21 audit, item 12): study.csv's
  // notes, report.md, and --check.
  const std::string same = "cases strain_rate=1000 and strain_rate=1e3 are one scene (identical resolved configurations): "
                           "stages.2.strain_rate = 1000 against 1e3 changes nothing in it";
  EXPECT_NE(rows[1].at("notes").find(same), std::string::npos) << rows[1].at("notes");
  EXPECT_NE(rows[1].at("notes").find("its timeseries.csv is byte for byte case strain_rate=1000's"), std::string::npos)
      << rows[1].at("notes");
  EXPECT_NE(slurp(out / "report.md").find("## Notes\n\n- `strain_rate=1000`: its timeseries.csv is byte for byte case "
                                          "strain_rate=1e3's\n- `strain_rate=1e3`: " + same),
            std::string::npos)
      << slurp(out / "report.md");
  r = run_pendular("study " + second + " --out " + out.string() + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("strain_rate=1e3: valid, done: skipped; " + same), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "cases" / "strain_rate=2000" / "summary.json"));  // kept
  fs::remove_all(out);
}

// Cases that compose to one scene are said by --list, which runs no check (cheap).
TEST(StudyCli, ListSaysWhichCasesComposeToOneScene) {
  // Each block sets a path to the base's own value: both cases are the base scene.
  const std::string study = study_file("list-same.yaml", "vary:\n  - grid: {stages.2.strain_rate: [1000]}\n"
                                                         "  - grid: {stages.2.lateral_stress: [10 kPa]}\n");
  const auto r = run_pendular("study " + study + " --out " + (tmp / "list-same").string() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lateral_stress=10kPa  [pending]  stages.2.lateral_stress=10 kPa  (cases strain_rate=1000 and "
                       "lateral_stress=10kPa are one scene (identical composed scenes)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(tmp / "list-same"));
}

// An axis that a later stage overrides (the session-21 audit's s1.yaml: material.friction
// under isotropic-compression's friction_after: 0.5) gives byte-identical runs; the
// case's warning and the identity reach study.csv's notes and report.md.
TEST(StudyCli, AnAxisThatChangesNothingIsSaidBesideItsNumbers) {
  const fs::path out = tmp / "friction";
  fs::remove_all(out);
  const std::string study = study_file("friction.yaml", "set: {stages.2.max_axial_strain: 0.003}\n"
                                                        "vary: {grid: {material.friction: [0.3, 0.5]}}\n"
                                                        "reference: {material.friction: 0.5}\nmetrics: [peak_q]\n");
  const auto r = run_pendular("study " + study + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("peak_q"), rows[1].at("peak_q"));
  const std::string& notes = rows[0].at("notes");
  EXPECT_NE(notes.find("its log warns: stages[2] (triaxial-compression) shears at friction 0.5 (set by "
                       "stages[1].friction_after), not at material.friction = 0.3"),
            std::string::npos)
      << notes;
  EXPECT_NE(rows[1].at("notes").find("its timeseries.csv is byte for byte case friction=0.3's: material.friction = 0.3 "
                                     "against 0.5 changed nothing in this run"),
            std::string::npos)
      << rows[1].at("notes");
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("| 0.3 (the reference's run byte for byte: see Notes) |"), std::string::npos) << report;
  EXPECT_NE(report.find("## Warnings in the cases' logs\n\n- `friction=0.3`:\n  - stages[2] (triaxial-compression) shears"),
            std::string::npos)
      << report;
  fs::remove_all(out);
}

// Case names over a file name's 255 bytes (the session-21 audit's study/s7.yaml, as it
// was: exit 1, "File name too long", and --list failing once the folder existed).
TEST(StudyCli, LongCaseNamesRunListAndCheckUnderOneShortName) {
  const fs::path out = tmp / "long";
  fs::remove_all(out);
  fs::create_directories(tmp);
  std::ofstream(tmp / "s7-base.yaml")
      << "base: " << (data / "tiny.yaml").string()
      << "\nparticles:\n  generate: {count: 150}\nstages:\n"
         "  - {type: radius-expansion, friction: 0.0, growth_steps: 1000, relax_steps: 200}\n"
         "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
         "     stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,\n"
         "     check_interval: 200, hold_samples: 2, max_steps: 2000}\n"
         "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 1000, max_axial_strain: 0.01}\n";
  const fs::path study = tmp / "s7.yaml";
  std::ofstream(study) << "base: s7-base.yaml\n" << slurp(data / "long-case-names.vary.yaml");
  const pendular::Study st = pendular::load_study(study.string());
  ASSERT_EQ(st.cases.size(), 2u);
  const std::string name = st.cases[0].name, full = st.cases[0].full_name;
  ASSERT_NE(name, full);
  auto r = run_pendular("study " + study.string() + " --out " + out.string() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(name + "  [pending]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(shortened; in full: " + full + ")"), std::string::npos) << r.out;
  r = run_pendular("study " + study.string() + " --out " + out.string() + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(name + ": valid, to run"), std::string::npos) << r.out;
  r = run_pendular("study " + study.string() + " --out " + out.string() + " --jobs 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("case"), name);
  EXPECT_EQ(rows[0].at("status"), "done") << rows[0].at("reason");
  EXPECT_NE(rows[0].at("notes").find("in full: " + full), std::string::npos) << rows[0].at("notes");
  EXPECT_TRUE(fs::exists(out / "cases" / name / "summary.json"));
  EXPECT_NE(slurp(out / "configs" / (name + ".yaml")).find("in full: " + full), std::string::npos);
  // With the folder there: --list reads it, and the same command finds its cases done.
  r = run_pendular("study " + study.string() + " --out " + out.string() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(name + "  [finished]"), std::string::npos) << r.out;
  r = run_pendular("study " + study.string() + " --out " + out.string() + " --jobs 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("study: 2 done, 0 running, 0 left, 0 failed"), std::string::npos) << r.err;
  fs::remove_all(out);
}

// A study started with SIGINT ignored (a background job of a non-interactive shell)
// stops on SIGINT as `run` does; it ran to its end before (the session-19 audit).
TEST(StudyCli, SigintStopsAStudyStartedWithItIgnored) {
  const fs::path out = tmp / "sigint_ignored";
  fs::remove_all(out);
  const std::string study = (data / "tiny-study.yaml").string();
  const std::string script = "(trap '' INT; exec " + std::string(PENDULAR_BIN) + " study " + study + " --out " +
                             out.string() + " --jobs 1 2>/dev/null) & pid=$!; "
                             // The signal once the study made its folder (it takes SIGINT back before
                             // that): a fixed sleep alone raced a start slowed by a loaded machine.
                             "i=0; while [ ! -e " + out.string() + " ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i+1)); done; "
                             "sleep 0.2; kill -INT $pid; wait $pid; echo $? > " + (tmp / "sigint_ignored.rc").string();
  ASSERT_EQ(std::system(script.c_str()), 0);  // (std::system runs it with sh -c)
  EXPECT_EQ(slurp(tmp / "sigint_ignored.rc"), "130\n");
  // (its case, signalled by the study's end, may still be writing its checkpoint)
  ::usleep(300000);
  std::error_code ec;
  fs::remove_all(out, ec);
}

TEST(StudyCli, AFailingCaseIsReportedAndTheOthersRun) {
  const fs::path out = tmp / "failing";
  fs::remove_all(out);
  // One particle at rest and one at 1e6 m/s, which blows up in its first step (a valid
  // config: the run fails, not the check).
  for (const std::string& v : {std::string("0"), std::string("1e6")})
    test_support::write_file_in(
        tmp, "v" + v + ".data",
        test_support::sphere_data("1e-4", 1, "1 1 2e-05 2500 5e-05 5e-05 5e-05 0 0 0\n", "1 " + v + " 0 0 0 0 0\n"));
  const std::string base = test_support::write_file_in(
      tmp, "one.yaml",
      "particles: {data_file: v0.data}\nbridge: none\nthreads: 1\nstages:\n"
      "  - {type: isotropic-compression, stress: 10 kPa, max_steps: 50}\noutput: {sample_interval: 10, checkpoint_seconds: 0}\n");
  const fs::path study = tmp / "failing.yaml";
  std::ofstream(study) << "base: " << base << "\nvary:\n  grid:\n    particles.data_file: [" << (tmp / "v0.data").string()
                       << ", " << (tmp / "v1e6.data").string() << "]\nmetrics: [stages.0.p]\n";
  const auto r = run_pendular("study " + study.string() + " --out " + out.string() + " --jobs 1");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "done") << rows[0].at("reason") << r.err;
  EXPECT_EQ(rows[1].at("status"), "failed");
  EXPECT_NE(rows[1].at("reason").find("blew up"), std::string::npos) << rows[1].at("reason");
  EXPECT_TRUE(rows[1].at("stages.0.p").empty());
  fs::remove_all(out);
}

// A case whose config cannot start (a value no scene takes, a key no scene has) is a
// bad study file: exit 2 before anything runs, naming the case and its error.
TEST(StudyCli, ACaseThatCannotStartRefusesTheStudyBeforeAnythingRuns) {
  for (const std::string& vary : {std::string("stages.2.strain_rate: [1000, -5]"), std::string("time_step.nokey: [0.2]")}) {
    const fs::path out = tmp / "invalid";
    fs::remove_all(out);
    const std::string study = study_file("invalid.yaml", "vary:\n  grid:\n    " + vary + "\nmetrics: [peak_q]\n");
    const auto r = run_pendular("study " + study + " --out " + out.string() + " --jobs 1");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("have a config that"), std::string::npos) << r.err;
    const std::string key = vary.substr(0, vary.find(':'));
    EXPECT_NE(r.err.find(key.substr(key.rfind('.') + 1)), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << vary;  // the folder it made is removed
    fs::remove_all(out);
  }
}

TEST(StudyCli, ListAndCheckWriteNothing) {
  const fs::path out = tmp / "listed";
  fs::remove_all(out);
  const std::string study = (data / "tiny-study.yaml").string();
  auto r = run_pendular("study " + study + " --out " + out.string() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 cases of"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("strain_rate=2000+seed=1  [pending]  stages.2.strain_rate=2000  seed=1"), std::string::npos) << r.out;
  r = run_pendular("study " + study + " --out " + out.string() + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("strain_rate=1000+seed=1: valid, to run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  const std::string bad = study_file("bad-case.yaml", "vary:\n  grid:\n    stages.2.strain_rate: [-5]\n");
  r = run_pendular("study " + bad + " --out " + out.string() + " --check");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("strain_rate=-5: invalid:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyCli, BadStudyFilesAndSplitsExitTwoWithASentence) {
  const std::string bad = study_file("bad.yaml", "vary:\n  grid:\n    stages.2.strain_rate: 1000\n");
  auto r = run_pendular("study " + bad + " --out " + (tmp / "x").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4: vary.grid.stages.2.strain_rate = 1000 is refused; allowed: a non-empty list"),
            std::string::npos)
      << r.err;
  r = run_pendular("study " + (data / "tiny-study.yaml").string() + " --out " + (tmp / "x").string() + " --jobs 64 --threads 64");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--jobs 64 --threads 64 asks for 4096 threads on"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x"));
}

#ifdef PENDULAR_MPIEXEC
// `mpirun -n RANKS [OPTIONS] pendular ` (`run_pendular` prefixes the program; mpirun
// needs it after its own options). Under the sanitizer preset: OpenMPI's MPI_Init
// allocates what MPI_Finalize never frees (its own documentation: use suppressions), so
// LeakSanitizer would fail every rank on memory that is not ours; the ranks run without
// leak detection (address and undefined-behaviour checks stay on).
namespace {
std::string mpirun_pendular(int ranks, const std::string& options = "") {
  const char* asan = std::getenv("ASAN_OPTIONS");
  return std::string("env ASAN_OPTIONS=") + (asan && *asan ? std::string(asan) + ":" : "") + "detect_leaks=0 " +
         PENDULAR_MPIEXEC + " -n " + std::to_string(ranks) + " --oversubscribe --allow-run-as-root " + options + " " +
         PENDULAR_BIN + " ";
}
}  // namespace

TEST(StudyCli, MpiRunGivesTheLocalMetrics) {
  const fs::path local = tmp / "local", mpi = tmp / "mpi";
  fs::remove_all(local);
  fs::remove_all(mpi);
  const std::string study = (data / "tiny-study.yaml").string();
  auto r = run_pendular("study " + study + " --out " + local.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // (The local study above keeps leak detection.)
  const std::string cmd = mpirun_pendular(3) + "study " + study + " --out " + mpi.string() + " --mpi 2>" +
                          (tmp / "mpi.err").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(tmp / "mpi.err");
  const auto a = table(local / "study.csv"), b = table(mpi / "study.csv");
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (const auto& [k, v] : a[i]) {
      if (k == "wall_time_s" || k == "cpu_time_s" || k == "particle_steps_per_s") continue;
      EXPECT_EQ(b[i].at(k), v) << k << " of " << a[i].at("case");
    }
  // Run again: everything is done, nothing runs.
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(tmp / "mpi.err");
  EXPECT_NE(slurp(tmp / "mpi.err").find("study: 4 done, 0 running, 0 left"), std::string::npos) << slurp(tmp / "mpi.err");
  fs::remove_all(local);
  fs::remove_all(mpi);
}
#endif

#ifdef PENDULAR_MPIEXEC
// Under mpirun the refusals are rank 0's, said once, naming what the user gave (the
// session-21 audit: "--jobs 1 --threads 2 asks for 2 threads on 1 usable CPUs", twice).
TEST(StudyCli, MpiRefusesThreadsAboveARanksCpuSetAndJobsOnce) {
  const std::string mpirun = mpirun_pendular(2, "--bind-to core");
  const std::string study = (data / "tiny-study.yaml").string();
  for (const auto& [args, text] :
       {std::pair{std::string("--threads 2"), std::string("--mpi --threads 2 asks for 2 threads per case, and the CPU set "
                                                          "mpirun gave rank 1 (")},
        std::pair{std::string("--jobs 2"), std::string("--jobs 2 is refused with --mpi")}}) {
    const std::string cmd = mpirun + "study " + study + " --out " + (tmp / "mpi-refused").string() +
                            " --mpi --list " + args + " 2>" + (tmp / "mpi-refused.err").string();
    EXPECT_NE(std::system(cmd.c_str()), 0);
    const std::string err = slurp(tmp / "mpi-refused.err");
    const size_t at = err.find("error: " + text);
    EXPECT_NE(at, std::string::npos) << err;
    EXPECT_EQ(err.find("error: ", at + 1), std::string::npos) << err;  // once
    if (args == "--threads 2") {
      EXPECT_NE(err.find("--bind-to none, or --map-by slot:PE=2"), std::string::npos) << err;
    }
    EXPECT_EQ(err.find("--jobs 1"), std::string::npos) << err;
  }
}
#endif

#ifdef PENDULAR_MPIEXEC
// A bad input found before MPI_Init (a study file that is not there, a flag's value)
// is said once, by rank 0, with every rank's exit code 2 (it was said by every rank).
TEST(StudyCli, MpiBadInputBeforeMpiInitIsSaidOnce) {
  const std::string mpirun = mpirun_pendular(2);
  const std::string study = (data / "tiny-study.yaml").string();
  for (const auto& [args, text] :
       {std::pair{"study " + (tmp / "no-such-study.yaml").string() + " --mpi --out " + (tmp / "x").string(),
                  std::string("no-such-study.yaml")},
        std::pair{"study " + study + " --mpi --jobs abc --out " + (tmp / "x").string(), std::string("--jobs")}}) {
    const std::string cmd = mpirun + args + " 2>" + (tmp / "mpi-bad.err").string();
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << args << " gave " << rc;
    const std::string err = slurp(tmp / "mpi-bad.err");
    const size_t at = err.find("error: ");
    ASSERT_NE(at, std::string::npos) << err;
    EXPECT_NE(err.find(text, at), std::string::npos) << err;
    EXPECT_EQ(err.find("error: ", at + 1), std::string::npos) << err;  // once
  }
}
#endif

// studies/paper.yaml: its 14 cases are the scenes of configs/paper/*.yaml, exactly
// (the same resolved config), and each passes --check.
TEST(StudyCli, PaperStudyCasesAreThePaperConfigs) {
  const pendular::Study st = pendular::load_study((fs::path(PENDULAR_SOURCE_DIR) / "studies" / "paper.yaml").string());
  ASSERT_EQ(st.cases.size(), 14u);
  fs::create_directories(tmp);
  for (const auto& c : st.cases) {
    const std::string density = pendular::value_text(c.values[0]) == "0.0" ? "dense" : "loose";
    std::string suction = pendular::value_text(c.values[2]);
    suction = suction.empty() ? "dry" : suction.substr(0, suction.find(' ')) + "kPa";
    const fs::path cfg = tmp / (c.name + ".yaml");
    std::ofstream(cfg) << pendular::case_yaml(st, c);
    const auto a = run_pendular("run '" + cfg.string() + "' --check");
    const auto b = run_pendular("run " + (fs::path(PENDULAR_SOURCE_DIR) / "configs" / "paper" / (density + "-" + suction + ".yaml")).string() +
                                " --check");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(a.out, b.out) << c.name << " against " << density << "-" << suction;
  }
}

// Every shipped study parses; suction-onset.yaml passes --check (speed-accuracy.yaml's
// --check builds 18 scenes with their tables, ~30 s: checked by hand, see README).
TEST(StudyCli, ShippedStudiesAreValid) {
  const fs::path studies = fs::path(PENDULAR_SOURCE_DIR) / "studies";
  int n = 0;
  for (const auto& e : fs::directory_iterator(studies)) {
    if (e.path().extension() != ".yaml") continue;
    const auto r = run_pendular("study " + e.path().string() + " --list");
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    ++n;
  }
  EXPECT_GE(n, 3);
  const auto r = run_pendular("study " + (studies / "suction-onset.yaml").string() + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("invalid"), std::string::npos) << r.out;
}

// The suction-onset protocols: with stages.1.bridges false the sample consolidates dry
// (no bridge at the end of stage 1) and is wetted at 10 kPa in stage 2.
TEST(StudyCli, WetAfterADryConsolidation) {
  const fs::path out = tmp / "onset";
  fs::remove_all(out);
  const auto r = run_pendular("study " + (data / "tiny-onset.yaml").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("case"), "bridges=true");
  EXPECT_GT(std::stod(rows[0].at("stages.1.omega_w")), 1.0);
  EXPECT_EQ(rows[1].at("case"), "bridges=false");
  EXPECT_EQ(std::stod(rows[1].at("stages.1.omega_w")), 0.0);  // consolidated dry
  EXPECT_GT(std::stod(rows[1].at("stages.2.omega_w")), 1.0);  // wetted at 10 kPa
  fs::remove_all(out);
}

// A case whose consolidation stopped before equilibrium is done, and its reason names
// the stage and why: its metrics are of an unconsolidated sample.
TEST(StudyCli, ACaseWhoseStageMissedItsTargetSaysSoInItsReason) {
  const fs::path out = tmp / "missed";
  fs::remove_all(out);
  const std::string study =
      study_file("missed.yaml", "vary:\n  grid:\n    stages.1.max_steps: [100]\nmetrics: [peak_q]\n");
  const auto r = run_pendular("study " + study + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = table(out / "study.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "done");
  EXPECT_EQ(rows[0].at("seed"), "3");  // no seeds in the study: the base scene's own
  EXPECT_NE(rows[0].at("reason").find("stages.1 (isotropic-compression) did not reach its target: no equilibrium after "
                                      "100 steps"),
            std::string::npos)
      << rows[0].at("reason");
  // Sheared to 2 %, less than the critical window: the window starts at the shearing's
  // start, not at a negative strain.
  const auto summary = nlohmann::json::parse(slurp(out / "cases" / rows[0].at("case") / "summary.json"));
  EXPECT_GE(summary["critical_window"]["axial_strain_from"].get<double>(), 0.0) << summary["critical_window"];
  // Every number this summary holds is one a study may name as a metric (the list the
  // study's check of its metrics reads).
  std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j, const std::string& at) {
    if (j.is_number()) {
      EXPECT_TRUE(pendular::summary_may_hold_number(at)) << at;
    }
    if (j.is_object())
      for (const auto& [k, v] : j.items()) walk(v, at.empty() ? k : at + "." + k);
    if (j.is_array())
      for (size_t k = 0; k < j.size(); ++k) walk(j[k], at + "." + std::to_string(k));
  };
  walk(summary, "");
  EXPECT_EQ(summary["critical_state_reached"], false);
  fs::remove_all(out);
}
