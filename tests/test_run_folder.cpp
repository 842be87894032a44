// The output folder of `pendular run`, through the real program: a finished or an
// interrupted run is never overwritten without --force, --force keeps the inputs, a
// folder holds one process at a time, SIGTERM/SIGINT leave a resumable checkpoint
// and the command that resumes it, a log that cannot be written fails the run, and
// --check --resume checks the resume without writing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "anchor.hpp"
#include "cli_runner.hpp"
#include <nlohmann/json.hpp>

#include "file_helpers.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/output_directory.hpp"
#include "pendular/study_collation.hpp"

using test_support::run_pendular;
namespace fs = std::filesystem;

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_run_folder");

// A dry scene of a few thousand steps (under a second).
std::string tiny(long relax_steps = 500) {
  return "particles:\n  generate: {count: 200, solid_fraction: 0.45, initial_scale: 0.6, seed: 5}\n"
         "bridge: none\nthreads: 1\n"
         "statistics: [coordination, fabric, independence, sff]\n"
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 1000, relax_steps: " +
         std::to_string(relax_steps) +
         "}\n"
         "output: {sample_interval: 250, checkpoint_seconds: 0}\n";
}

// tiny() with more stages after its radius expansion, sampled every `sample_interval` steps.
std::string tiny_with(const std::string& stages, long sample_interval = 250) {
  std::string text = tiny();
  text.replace(text.find("output:"), 0, stages);
  text.replace(text.find("sample_interval: 250"), 20, "sample_interval: " + std::to_string(sample_interval));
  return text;
}

std::string config(const std::string& name, const std::string& text) {
  return test_support::write_file_in(dir, name, text);
}

using test_support::slurp;

// Built by append: g++ 12 warns falsely (-Wrestrict) on "'" + s + "'" here.
std::string q(const fs::path& p) {
  std::string s(1, '\'');
  s.append(p.string());
  s.push_back('\'');
  return s;
}

// Starts `pendular ARGS` in the background (stderr to `err`), returning its pid.
// `argv0`: what the program sees as its name (a study starts its cases as
// /proc/self/exe); empty: its path.
pid_t spawn(const std::vector<std::string>& args, const fs::path& err, const std::string& argv0 = "") {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = argv0.empty() ? std::string(PENDULAR_BIN) : argv0;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen(err.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    ::execv(PENDULAR_BIN, argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool wait_for_rows(const fs::path& csv, int rows, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream in(csv);
    int n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    if (n > rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

TEST(RunFolder, AFinishedRunIsRefusedUnlessForcedAndForceKeepsTheInputs) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path out = dir / "finished";
  fs::create_directories(out);
  std::ofstream(out / "case.yaml") << "# an input a study wrote\n";  // not a run
  auto first = run_pendular("run " + q(cfg) + " --out " + q(out));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const std::string summary = slurp(out / "summary.json");

  const auto again = run_pendular("run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("holds a finished run"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find(out.string()), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "summary.json"), summary);  // untouched

  // --check says what the run would meet.
  EXPECT_EQ(run_pendular("run " + q(cfg) + " --out " + q(out) + " --check").exit_code, 2);
  // --resume of a finished run: nothing to do, exit 0, nothing changed.
  const auto resumed = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("is finished"), std::string::npos) << resumed.err;
  EXPECT_EQ(slurp(out / "summary.json"), summary);
  // ... but of another configuration's finished run: refused, exit 2, nothing changed;
  // the output settings aside (as a checkpoint's fingerprint has them).
  const auto other = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume --set material.friction=0.3");
  EXPECT_EQ(other.exit_code, 2) << other.err;
  EXPECT_NE(other.err.find("is finished, with another configuration"), std::string::npos) << other.err;
  EXPECT_EQ(run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume --set output.sample_interval=500").exit_code, 0);
  EXPECT_EQ(slurp(out / "summary.json"), summary);
  // --force and --resume together: refused.
  EXPECT_EQ(run_pendular("run " + q(cfg) + " --out " + q(out) + " --force --resume").exit_code, 2);

  // --force: the old run's outputs go (a stale snapshot too), the inputs stay.
  std::ofstream(out / "snapshots" / "step_0000009999_particles.vtu") << "old";
  std::ofstream(out / "snapshots" / "my_notes.txt") << "the user's";  // not the run's: it stays (session 29's audit)
  const auto forced = run_pendular("run " + q(cfg) + " --out " + q(out) + " --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "case.yaml"));
  EXPECT_FALSE(fs::exists(out / "snapshots" / "step_0000009999_particles.vtu"));
  EXPECT_TRUE(fs::exists(out / "snapshots" / "my_notes.txt"));
}

TEST(RunFolder, AnInterruptedRunIsRefusedAndAFolderOfInputsIsNot) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path out = dir / "interrupted";
  fs::create_directories(out);
  std::ofstream(out / "timeseries.csv") << "time [s],step\n";
  // A run that stopped before its first checkpoint: refused, and said not to be
  // resumable (session 29's audit: "--resume continues it", which --resume refused).
  const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds a run that stopped before its first checkpoint"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it cannot be resumed; --force deletes its outputs"), std::string::npos) << r.err;
  // --resume with no checkpoint: the sentence names it, and what can be done.
  const auto nothing = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume");
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("checkpoint.bin does not exist): it cannot be resumed; --force"), std::string::npos)
      << nothing.err;
  // With a checkpoint it is an interrupted run, which --resume continues.
  std::ofstream(out / "checkpoint.bin") << "x";
  const auto interrupted = run_pendular("run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(interrupted.exit_code, 2);
  EXPECT_NE(interrupted.err.find("holds an interrupted run (checkpoint.bin, no summary.json); --resume continues it"),
            std::string::npos)
      << interrupted.err;
  // An empty folder and --resume: nothing to resume, start without it.
  fs::create_directories(dir / "empty_resume");
  const auto empty = run_pendular("run " + q(cfg) + " --out " + q(dir / "empty_resume") + " --resume");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("does not exist; run without --resume"), std::string::npos) << empty.err;

  EXPECT_EQ(pendular::inspect_run_folder((dir / "none").string()), pendular::RunFolderState::no_run);
  fs::create_directories(dir / "inputs");
  std::ofstream(dir / "inputs" / "case.yaml") << "x: 1\n";
  std::ofstream(dir / "inputs" / "log.txt") << "a log alone is not a run\n";
  EXPECT_EQ(pendular::inspect_run_folder((dir / "inputs").string()), pendular::RunFolderState::no_run);
}

TEST(RunFolder, ASecondProcessIsRefusedWithTheHoldersPid) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path out = dir / "locked";
  {
    const pendular::RunFolderLock lock(out.string());  // held by this process
    const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("is in use by another pendular process (pid " + std::to_string(::getpid())), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
    EXPECT_FALSE(fs::exists(out / "config.resolved.yaml"));
  }
  const auto free = run_pendular("run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(free.exit_code, 0) << free.err;
}

TEST(RunFolder, SigtermAndSigintCheckpointAndPrintTheResumeCommand) {
  // Long enough to be caught mid-run (~10^5 steps).
  const std::string cfg = config("long.yaml", tiny(200000));
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path out = dir / ("signal_" + std::to_string(sig));
    const fs::path err = dir / ("signal_" + std::to_string(sig) + ".err");
    const pid_t pid = spawn({"run", cfg, "--out", out.string()}, err);
    ASSERT_TRUE(wait_for_rows(out / "timeseries.csv", 3, 60.0));
    ::kill(pid, sig);
    EXPECT_EQ(wait_exit(pid), 128 + sig);
    const std::string text = slurp(err);
    EXPECT_NE(text.find(sig == SIGTERM ? "interrupted by SIGTERM" : "interrupted by SIGINT"), std::string::npos) << text;
    const auto k = text.find("resume with: ");
    ASSERT_NE(k, std::string::npos) << text;
    std::string command = text.substr(k + 13);
    command = command.substr(0, command.find('\n'));
    EXPECT_NE(command.find("--resume"), std::string::npos) << command;
    EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    // The printed command resumes (checked, not run to the end: --check).
    EXPECT_EQ(std::system((command + " --check >/dev/null 2>&1").c_str()), 0) << command;
  }
  // A second signal before the first is handled (`timeout -s INT` signals the child and
  // its group): stopped at once by the signal, with a line that says so.
  {
    const fs::path out = dir / "signal_twice";
    const fs::path err = dir / "signal_twice.err";
    const pid_t pid = spawn({"run", cfg, "--out", out.string()}, err);
    ASSERT_TRUE(wait_for_rows(out / "timeseries.csv", 3, 60.0));
    ::kill(pid, SIGINT);
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const std::string text = slurp(err);
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), SIGINT);
      EXPECT_NE(text.find("a second stop signal: stopped at once"), std::string::npos) << text;
    } else {  // the first one handled before the second came: the ordinary stop
      EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << text;
    }
  }
  // Started as /proc/self/exe (a study's case): the command names the program itself.
  const fs::path out = dir / "signal_as_study_case";
  const fs::path err = dir / "signal_as_study_case.err";
  const pid_t pid = spawn({"run", cfg, "--out", out.string()}, err, "/proc/self/exe");
  ASSERT_TRUE(wait_for_rows(out / "timeseries.csv", 3, 60.0));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 128 + SIGTERM);
  const std::string text = slurp(err);
  const auto k = text.find("resume with: ");
  ASSERT_NE(k, std::string::npos) << text;
  const std::string command = text.substr(k + 13, text.find('\n', k) - k - 13);
  EXPECT_EQ(command.find("/proc/self/exe"), std::string::npos) << command;
  EXPECT_EQ(std::system((command + " --check >/dev/null 2>&1").c_str()), 0) << command;
}

// summary.json's wall_time_s and cpu_time_s of a resumed run are the whole run's: the
// checkpoint carries the cost of the invocations before (here set to 1000 s wall and
// 2000 s CPU, far more than the tiny run takes, so that a resume counting only itself
// would fail).
TEST(RunFolder, AResumedRunReportsTheWholeRunsWallAndCpuTime) {
  const std::string cfg = config("elapsed.yaml", tiny(200000));
  const fs::path out = dir / "elapsed";
  const fs::path err = dir / "elapsed.err";
  const pid_t pid = spawn({"run", cfg, "--out", out.string()}, err);
  ASSERT_TRUE(wait_for_rows(out / "timeseries.csv", 3, 60.0));
  ::kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 128 + SIGTERM) << slurp(err);
  const std::string ckpt = (out / "checkpoint.bin").string();
  pendular::Checkpoint cp = pendular::read_checkpoint(ckpt);
  EXPECT_GT(cp.elapsed_wall_s, 0.0);
  EXPECT_GT(cp.elapsed_cpu_s, 0.0);
  EXPECT_LT(cp.elapsed_wall_s, 600.0);
  cp.elapsed_wall_s = 1000.0;
  cp.elapsed_cpu_s = 2000.0;
  pendular::write_checkpoint(ckpt, cp);
  const auto t0 = std::chrono::steady_clock::now();
  const auto resumed = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume");
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  const double wall = summary.at("wall_time_s").get<double>(), cpu = summary.at("cpu_time_s").get<double>();
  EXPECT_GE(wall, 1000.0);
  EXPECT_LE(wall, 1000.0 + took);
  EXPECT_GE(cpu, 2000.0);
  EXPECT_LE(cpu, 2000.0 + 4.0 * took);  // at most a few threads' worth
  EXPECT_FALSE(summary.contains("times_cover"));
}

TEST(RunFolder, ALogThatCannotBeWrittenFailsTheRun) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path out = dir / "full";
  const auto r = run_pendular("--log-file /dev/full run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write the log file /dev/full"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // never a finished run with its log lost
}

TEST(RunFolder, CheckResumeValidatesTheCheckpointAndWritesNothing) {
  const std::string cfg = config("long.yaml", tiny(200000));
  const fs::path out = dir / "check_resume";
  // No checkpoint yet.
  const auto none = run_pendular("run " + q(cfg) + " --out " + q(out) + " --check --resume");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("checkpoint.bin does not exist"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(out));
  const pid_t pid = spawn({"run", cfg, "--out", out.string()}, dir / "check_resume.err");
  ASSERT_TRUE(wait_for_rows(out / "timeseries.csv", 2, 60.0));
  ::kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 143);
  const std::string csv = slurp(out / "timeseries.csv"), log = slurp(out / "log.txt");
  const auto ok = run_pendular("run " + q(cfg) + " --out " + q(out) + " --check --resume");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("continues at step"), std::string::npos) << ok.err;
  const auto other = run_pendular("run " + q(cfg) + " --out " + q(out) + " --check --resume --set stages.0.friction=0.3");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("another configuration"), std::string::npos) << other.err;
  // ... naming what differs, and the --set values only where some were given.
  EXPECT_NE(other.err.find("with these --set values (stages.0.friction: 0 there, 0.3 here)"), std::string::npos)
      << other.err;
  const auto real_other = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume --set stages.0.friction=0.3");
  EXPECT_EQ(real_other.exit_code, 2);
  EXPECT_NE(real_other.err.find("(stages.0.friction: 0 there, 0.3 here)"), std::string::npos) << real_other.err;
  EXPECT_EQ(slurp(out / "timeseries.csv"), csv);
  EXPECT_EQ(slurp(out / "log.txt"), log);
  // Output settings may change (warned: the rows from there on follow them); --check says so too.
  const auto output_changed =
      run_pendular("run " + q(cfg) + " --out " + q(out) + " --check --resume --set output.sample_interval=300");
  EXPECT_EQ(output_changed.exit_code, 0) << output_changed.err;
  EXPECT_NE(output_changed.err.find("the output settings differ from the run's (output.sample_interval: 250 there, 300 "
                                    "here)"),
            std::string::npos)
      << output_changed.err;
  // A damaged checkpoint is bad input of --resume (exit 2), with or without --check, and
  // nothing in the folder changes.
  const std::string checkpoint = slurp(out / "checkpoint.bin");
  const std::string config_text = slurp(out / "config.resolved.yaml");
  std::ofstream(out / "checkpoint.bin", std::ios::binary | std::ios::trunc) << checkpoint.substr(0, checkpoint.size() / 2);
  for (const char* check : {" --check", ""}) {
    const auto damaged = run_pendular("run " + q(cfg) + " --out " + q(out) + " --resume" + check);
    EXPECT_EQ(damaged.exit_code, 2) << check << ": " << damaged.err;
    EXPECT_NE(damaged.err.find("is truncated"), std::string::npos) << damaged.err;
    EXPECT_NE(damaged.err.find("--force runs the scene from scratch"), std::string::npos) << damaged.err;
  }
  EXPECT_EQ(slurp(out / "timeseries.csv"), csv);
  EXPECT_EQ(slurp(out / "log.txt"), log);
  EXPECT_EQ(slurp(out / "config.resolved.yaml"), config_text);
}

TEST(RunFolder, ADrySceneWritesNoCapillaryColumnsAndNoNan) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path out = dir / "dry";
  ASSERT_EQ(run_pendular("run " + q(cfg) + " --out " + q(out)).exit_code, 0);
  const std::string csv = slurp(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* c : {"stress_capillary_xx", "p_capillary", "q_capillary", "omega_w", "n_bridges", "D_w_aniso",
                        "zeta_cap", "sff_p_cap", "omega_w_nonrattler"})
    EXPECT_EQ(header.find(c), std::string::npos) << c;
  for (const char* c : {"stress_contact_xx", "p_contact", "omega_s", "n_contacts", "D_s_aniso", "zeta_cont", "sff_p_cont"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

// A run that blows up stops at the first row or checkpoint it would write of the
// blown-up state (not at the engine's next periodic check, 100 steps on: 75 rows of
// energies up to 1e307 J were written before), names the step, and its log ends with
// the error. A particle given 1e6 m/s moves more than half its radius in its first step.
TEST(RunFolder, ABlownUpRunWritesNoRowOfItAndItsLogSaysWhy) {
  test_support::write_file_in(
      dir, "fast.data",
      test_support::sphere_data("1e-4", 1, "1 1 2e-05 2500 5e-05 5e-05 5e-05 0 0 0\n", "1 1e6 0 0 0 0 0\n"));
  const std::string cfg = config("explodes.yaml",
                                 "particles: {data_file: fast.data}\nbridge: none\nthreads: 1\nstages:\n"
                                 "  - {type: isotropic-compression, stress: 10 kPa, max_steps: 100}\n"
                                 "output: {sample_interval: 1, checkpoint_seconds: 0}\n");
  const fs::path out = dir / "explodes";
  const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the run blew up at step 1 "), std::string::npos) << r.err;
  const std::string csv = slurp(out / "timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1) << "rows of a blown-up state were written:\n" << csv.substr(0, 2000);
  const std::string log = slurp(out / "log.txt");
  EXPECT_NE(log.find("[error] the run blew up at step 1 "), std::string::npos) << log;
}

// A linear spring stiffer than the time step can integrate is refused when the scene
// is built (above velocity Verlet's stability limit 2 / omega it blew up in one step);
// one the step resolves in fewer than 20 steps per contact is warned about.
TEST(RunFolder, ALinearSpringTooStiffForTheTimeStepIsRefused) {
  auto with_kn = [&](const std::string& kn) {
    return config("kn" + kn + ".yaml", tiny() + "contact: {model: linear, kn: " + kn + "}\n");
  };
  const auto stiff = run_pendular("run " + q(with_kn("1e9")) + " --check --out " + q(dir / "never"));
  EXPECT_EQ(stiff.exit_code, 2) << stiff.err;
  EXPECT_NE(stiff.err.find("above the stability limit 2 / omega"), std::string::npos) << stiff.err;
  const auto coarse = run_pendular("run " + q(with_kn("1e5")) + " --check --out " + q(dir / "never"));
  EXPECT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_NE(coarse.err.find("a smaller time step is advised"), std::string::npos) << coarse.err;
  const auto fine = run_pendular("run " + q(with_kn("1e3")) + " --check --out " + q(dir / "never"));
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(fine.err.find("time step is advised"), std::string::npos) << fine.err;
}

// A shearing stage that would shear at another friction than material.friction (a
// dense preparation's 0 kept because no stage set friction_after) is warned about
// when the scene is checked, naming the stage and what set its friction; with
// friction_after it is not.
TEST(RunFolder, AShearingStageAtAnotherFrictionThanTheMaterialsIsWarnedAbout) {
  const std::string stages =
      "stages:\n  - {type: radius-expansion, growth_steps: 1000, relax_steps: 500}\n"
      "  - {type: isotropic-compression, max_steps: 1000FA}\n  - {type: triaxial-compression}\n";
  std::string base = tiny();
  base.erase(base.find("stages:"), base.find("output:") - base.find("stages:"));
  auto with = [&](const std::string& after) {
    std::string s = stages;
    s.replace(s.find("FA"), 2, after);
    return base + s;
  };
  const auto warned = run_pendular("run " + q(config("frictionless_shear.yaml", with(""))) + " --check --out " +
                                   q(dir / "never"));
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("stages[2] (triaxial-compression) shears at friction 0 (set by stages[0].friction, "
                            "radius-expansion's default), not at material.friction = 0.5"),
            std::string::npos)
      << warned.err;
  const auto fine = run_pendular("run " + q(config("frictional_shear.yaml", with(", friction_after: 0.5"))) +
                                 " --check --out " + q(dir / "never"));
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(fine.err.find("shears at friction"), std::string::npos) << fine.err;
}

// A consolidation with friction_after that finds no equilibrium before max_steps sets
// friction_after at its last step, warned, so that shearing runs at it: it sheared at
// the preparation's 0 in silence while the build said 0.5 (the session-19 audit).
TEST(RunFolder, FrictionAfterIsSetWhereTheConsolidationFindsNoEquilibrium) {
  std::string text = tiny_with(
      "  - {type: isotropic-compression, max_steps: 100, friction_after: 0.5}\n"
      "  - {type: triaxial-compression, max_axial_strain: 0.001}\n");
  text.replace(text.find("bridge: none"), 0, "material: {friction: 0.5}\n");
  const fs::path out = dir / "friction_without_equilibrium";
  const auto r = run_pendular("run " + q(config("friction_without_equilibrium.yaml", text)) + " --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("friction 0 -> 0.5 (friction_after) set at the stage's last step"), std::string::npos) << r.err;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(summary["stages"].size(), 3u);
  EXPECT_EQ(summary["stages"][1]["target_reached"], false);
  EXPECT_NE(summary["stages"][1]["why_not"].get<std::string>().find("friction_after set at its last step"),
            std::string::npos)
      << summary["stages"][1];
  EXPECT_DOUBLE_EQ(summary["stages"][1]["friction"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(summary["stages"][2]["friction"].get<double>(), 0.5);
}

// A consolidation stopped by its step budget before equilibrium says so in its entry
// of summary.json (the stage's help promises it); a stage that reached its target too.
TEST(RunFolder, AConsolidationWithoutEquilibriumSaysSoInTheSummary) {
  const std::string cfg =
      config("short_consolidation.yaml", tiny_with("  - {type: isotropic-compression, max_steps: 100}\n"));
  const fs::path out = dir / "short_consolidation";
  const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(summary["stages"].size(), 2u);
  EXPECT_EQ(summary["stages"][0]["target_reached"], true);
  EXPECT_FALSE(summary["stages"][0].contains("why_not"));
  EXPECT_EQ(summary["stages"][1]["target_reached"], false);
  EXPECT_NE(summary["stages"][1]["why_not"].get<std::string>().find("no equilibrium after 100 steps"), std::string::npos)
      << summary["stages"][1];
  // No shearing stage: the contract's keys are there, null.
  for (const char* k : {"peak_q", "axial_strain_at_peak", "critical_q", "critical_e", "critical_window"}) {
    ASSERT_TRUE(summary.contains(k)) << k;
    EXPECT_TRUE(summary[k].is_null()) << k;
  }
  EXPECT_EQ(summary["critical_state_reached"], false);
}

// A scene that shears twice: each test counts its axial strain from its own start, and
// summary.json's peak and critical state are the last test's alone (the session-28
// audit: both tests' rows in one curve gave a critical mean over both and a peak outside
// the window the summary named), said in the log and by shearing_stage.
TEST(RunFolder, ASecondShearingStageHasTheSummaryToItself) {
  const std::string text = tiny_with(
      "  - {type: isotropic-compression, max_steps: 100}\n"
      "  - {type: triaxial-compression, max_axial_strain: 0.002}\n"
      "  - {type: triaxial-compression, max_axial_strain: 0.001}\n",
      50);
  const fs::path out = dir / "shears_twice";
  const auto r = run_pendular("run " + q(config("shears_twice.yaml", text)) + " --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stage triaxial-compression (4 of 4) shears again: summary.json's peak and critical state "
                       "describe this last shearing stage only"),
            std::string::npos)
      << r.err;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["shearing_stage"], 3);
  // The last test's rows: from its start (strain 0) to its 0.001, never the first's 0.002.
  const auto& window = summary["critical_window"];
  EXPECT_NEAR(window["axial_strain_to"].get<double>(), 0.001, 1e-4) << window;
  EXPECT_GE(window["axial_strain_from"].get<double>(), 0.0) << window;
  const pendular::Timeseries ts = pendular::read_timeseries((out / "timeseries.csv").string());
  const auto shearing_rows = std::count(ts.stage.begin(), ts.stage.end(), "triaxial-compression");
  EXPECT_LT(window["samples"].get<int>(), static_cast<int>(shearing_rows)) << "critical samples from both tests";
  EXPECT_LE(summary["axial_strain_at_peak"].get<double>(), window["axial_strain_to"].get<double>() + 1e-12);
  EXPECT_EQ(summary["critical_state_reached"], false);
  // A test below 30 %: its means are said not to be a critical state, in the summary and
  // the log (session 29's audit: the log said nothing).
  ASSERT_TRUE(summary.contains("critical_state_note")) << summary;
  EXPECT_NE(summary["critical_state_note"].get<std::string>().find("not a critical state"), std::string::npos);
  EXPECT_NE(r.err.find("[info] the test ended at axial strain 0.001"), std::string::npos) << r.err;
  EXPECT_NE(slurp(out / "log.txt").find("not a critical state"), std::string::npos);
}

// A servo consolidation prescribes no strain rate: its rows' inertial number is the
// walls' own rate's (it read 0 in every consolidation row, the session-28 audit).
TEST(RunFolder, AConsolidationsInertialNumberIsItsWallsRate) {
  const std::string text = tiny_with("  - {type: isotropic-compression, max_steps: 400}\n", 100);
  const fs::path out = dir / "consolidation_inertial";
  const auto r = run_pendular("run " + q(config("consolidation_inertial.yaml", text)) + " --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const pendular::Timeseries ts = pendular::read_timeseries((out / "timeseries.csv").string());
  const std::vector<double>* inertial = ts.column("inertial_number");
  ASSERT_TRUE(inertial);
  int moving = 0, rows = 0;
  for (size_t k = 0; k < ts.stage.size(); ++k) {
    if (ts.stage[k] != "isotropic-compression") continue;
    ++rows;
    if ((*inertial)[k] > 0.0) ++moving;  // an empty cell reads NaN
  }
  EXPECT_GT(rows, 0);
  EXPECT_GT(moving, 0) << "every consolidation row had inertial number 0";
}

// time_step.value sets the step; a rayleigh_fraction given beside it is not used, and
// says so (it was dropped in silence: the session-28 audit). The default fraction, which
// config.resolved.yaml writes beside every value, says nothing.
TEST(RunFolder, ARayleighFractionBesideATimeStepValueIsSaidToBeUnused) {
  const std::string cfg = config("tiny.yaml", tiny());
  const auto both = run_pendular("run " + q(cfg) + " --check --out " + q(dir / "dt_both") +
                                 " --set time_step.value=1e-10 --set time_step.rayleigh_fraction=0.05");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_NE(both.err.find("time_step.value = 1e-10 s sets the time step"), std::string::npos) << both.err;
  EXPECT_NE(both.err.find("time_step.rayleigh_fraction = 0.05 is not used"), std::string::npos) << both.err;
  const auto resolved_like = run_pendular("run " + q(cfg) + " --check --out " + q(dir / "dt_default") +
                                          " --set time_step.value=1e-10 --set time_step.rayleigh_fraction=0.2");
  ASSERT_EQ(resolved_like.exit_code, 0) << resolved_like.err;
  EXPECT_EQ(resolved_like.err.find("is not used"), std::string::npos) << resolved_like.err;
}

// A run refused for its input leaves no folder of its own making (it held only the
// lock); a folder that was there stays.
TEST(RunFolder, ARefusedRunLeavesNoFolderItMade) {
  const std::string cfg = config("tiny.yaml", tiny());
  const fs::path fresh = dir / "refused_fresh";
  EXPECT_EQ(run_pendular("run " + q(cfg) + " --out " + q(fresh) + " --set material.friction=-1").exit_code, 2);
  EXPECT_FALSE(fs::exists(fresh));
  const fs::path kept = dir / "refused_kept";
  fs::create_directories(kept);
  EXPECT_EQ(run_pendular("run " + q(cfg) + " --out " + q(kept) + " --set material.friction=-1").exit_code, 2);
  EXPECT_TRUE(fs::is_directory(kept));
}

// A snapshot at a step that took records holds that step's own interactions (the
// forces the run applied, with velocity Verlet's damping at the half-step velocity):
// its statistics equal the timeseries row of the step. Through a damped head-on
// impact, where a re-evaluation at the end-of-step velocity differed by up to 6 %.
TEST(RunFolder, ASnapshotHoldsTheForcesOfItsStepAsTheRowDoes) {
  test_support::write_file_in(dir, "two.data",
                              test_support::sphere_data("1e-3", 2,
                                                        "1 1 2e-05 2500 4.9e-4 5e-4 5e-4 0 0 0\n"
                                                        "2 1 2e-05 2500 5.1e-4 5e-4 5e-4 0 0 0\n",
                                                        "1 1.0 0 0 0 0 0\n2 -1.0 0 0 0 0 0\n"));
  const std::string cfg = config("impact.yaml",
                                 "particles: {data_file: two.data}\nbridge: none\nthreads: 1\nmaterial: {restitution: 0.2}\n"
                                 "statistics: [stress-decomposition]\nstages:\n"
                                 "  - {type: isotropic-compression, stress: 10 kPa, max_steps: 400, max_strain_rate: 0.001}\n"
                                 "output: {sample_interval: 1, snapshot_interval: 1, checkpoint_seconds: 0}\n");
  const fs::path out = dir / "impact";
  const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(out / "timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::string cell;
    std::istringstream in(l);
    while (std::getline(in, cell, ',')) c.push_back(cell);
    return c;
  };
  const auto header = cells(line);
  const auto at = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t step_col = at("step"), p_col = at("p_contact [Pa]");
  ASSERT_LT(p_col, header.size());
  int compared = 0;
  while (std::getline(csv, line)) {
    const auto row = cells(line);
    const long step = std::stol(row[step_col]);
    const double p_row = std::stod(row[p_col]);
    char name[64];
    std::snprintf(name, sizeof name, "step_%010ld_statistics.json", step);
    const fs::path snap = out / "snapshots" / name;
    if (!fs::exists(snap) || p_row == 0.0) continue;
    const double p_snap = nlohmann::json::parse(slurp(snap))["p_contact"].get<double>();
    EXPECT_NEAR(p_snap / p_row, 1.0, 1e-8) << "step " << step;
    ++compared;
  }
  EXPECT_GT(compared, 10);  // the impact lasts tens of steps
}

// A radius expansion whose particles cannot fit at full size (a solid fraction of 0.7
// in a walled box of 200: random close packing is ~0.64) ends with deep overlaps; its
// entry in summary.json says so, and the log warns. The same scene at 0.45 does not.
TEST(RunFolder, ARadiusExpansionThatCannotFitItsParticlesSaysSo) {
  for (const char* fraction : {"0.7", "0.45"}) {
    std::string text = tiny();
    text.replace(text.find("solid_fraction: 0.45"), 20, std::string("solid_fraction: ") + fraction);
    const std::string cfg = config(std::string("expansion_") + fraction + ".yaml", text);
    const fs::path out = dir / (std::string("expansion_") + fraction);
    const auto r = run_pendular("run " + q(cfg) + " --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto stage = nlohmann::json::parse(slurp(out / "summary.json"))["stages"][0];
    const bool crowded = std::string(fraction) == "0.7";
    EXPECT_EQ(stage["target_reached"], !crowded) << stage;
    if (crowded) {
      EXPECT_NE(stage["why_not"].get<std::string>().find("overlap by more than 5 % of the smaller radius"),
                std::string::npos)
          << stage;
      EXPECT_NE(r.err.find("radius-expansion: at full size"), std::string::npos) << r.err;
    }
  }
}
