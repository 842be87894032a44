// A run begun by an older build, whose scene tables lacked keys that this build resolves
// at their defaults (session 24's neighbor.resort_disorder), is still this scene's run:
// --resume continues it (and says which keys its rest takes at their defaults), a
// finished one is "nothing to do", and a study counts its finished case as done. A key
// the scene sets itself, a value changed besides, or a checkpoint of another
// configuration is refused as before. The older build is made here from this one's
// outputs: the key taken out of config.resolved.yaml, the checkpoint's fingerprint that
// of the resolution without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "anchor.hpp"
#include "file_helpers.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"
#include "pendular/resolved_changes.hpp"
#include "pendular/runner.hpp"

using namespace pendular;
namespace fs = std::filesystem;

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_resume_across_builds");

// A dry scene of a few thousand steps, sheared a little (under a second).
std::string scene() {
  return "particles:\n  generate: {count: 200, solid_fraction: 0.45, initial_scale: 0.6, seed: 5}\n"
         "bridge: none\nthreads: 1\n"
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 1000, relax_steps: 500}\n"
         "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
         "     stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,\n"
         "     check_interval: 200, hold_samples: 1, max_steps: 6000}\n"
         "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 400, max_axial_strain: 0.003}\n"
         "output: {sample_interval: 250, checkpoint_seconds: 0, checkpoint_interval: 0}\n";
}

using test_support::slurp;

void put(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The run in `out` as the build before `key` existed would have left it: the key gone
// from config.resolved.yaml (`edit` applied to its text too) and the checkpoint's
// fingerprint that of the resolution without it (and without the output settings, as
// the runner takes it), unless `fingerprint_of` gives another text to take it from.
void as_older_build(const fs::path& out, const std::string& key, const std::string& fingerprint_of = "") {
  const fs::path resolved = out / "config.resolved.yaml";
  YAML::Node there = YAML::LoadFile(resolved.string());
  const size_t dot = key.find('.');
  there[key.substr(0, dot)].remove(key.substr(dot + 1));
  YAML::Emitter text;
  text << there;
  put(resolved, std::string(text.c_str()) + "\n");
  there.remove("output");
  YAML::Emitter covered;
  covered << there;
  Checkpoint cp = read_checkpoint((out / "checkpoint.bin").string());
  cp.scene_fingerprint = config_fingerprint(fingerprint_of.empty() ? covered.c_str() : fingerprint_of);
  write_checkpoint((out / "checkpoint.bin").string(), cp);
}

RunOptions options(const std::string& cfg, const std::string& name) {
  RunOptions o;
  o.config = cfg;
  o.out_dir = (dir / name).string();
  return o;
}

// A run stopped at step 2,000 (inside the radius expansion), as an older build left it.
RunOptions interrupted_by_older_build(const std::string& cfg, const std::string& name) {
  RunOptions part = options(cfg, name);
  part.stop_after_steps = 2000;
  EXPECT_FALSE(run_scene(part));
  as_older_build(dir / name, "neighbor.resort_disorder");
  part.stop_after_steps = 0;
  part.resume = true;
  return part;
}

}  // namespace

TEST(ResolvedChanges, OnlyKeysTheSceneDoesNotSetCountAsAdded) {
  const YAML::Node there = YAML::Load("neighbor: {skin: 0}\nstages: [{type: a, x: 1}]\nbridge: {model: t}\noutput: {a: 1}\n");
  const YAML::Node here = YAML::Load(
      "neighbor: {skin: 0, resort_disorder: 0.005}\nstages: [{type: a, x: 1, y: 2}]\nbridge: {model: t, p: 3}\n"
      "output: {a: 2, b: 1}\nkernels: {simd: auto}\n");
  const auto added = keys_added_by_this_build(there, here, YAML::Load("bridge: t\nstages: [{type: a}]\n"));
  ASSERT_TRUE(added.has_value());
  EXPECT_EQ(describe_keys(*added), "neighbor.resort_disorder = 0.005, stages.0.y = 2, bridge.p = 3, kernels = {simd: auto}");
  // The output settings aside, and the same resolution without the added keys.
  YAML::Emitter a, b;
  a << without_keys(here, *added);
  YAML::Node bare = YAML::Clone(there);
  bare.remove("output");
  b << bare;
  EXPECT_EQ(std::string(a.c_str()), std::string(b.c_str()));
  // The scene sets one of them: a choice, not a default.
  EXPECT_FALSE(keys_added_by_this_build(there, here, YAML::Load("stages: [{type: a, y: 2}]\n")));
  EXPECT_FALSE(keys_added_by_this_build(there, here, YAML::Load("neighbor: {resort_disorder: 0.005}\n")));
  // A value changed, a key gone, a list of another length: not only added keys.
  EXPECT_FALSE(keys_added_by_this_build(YAML::Load("neighbor: {skin: 1}"), here, YAML::Node()));
  EXPECT_FALSE(keys_added_by_this_build(YAML::Load("neighbor: {skin: 0, old: 1}"), YAML::Load("neighbor: {skin: 0}"),
                                        YAML::Node()));
  EXPECT_FALSE(keys_added_by_this_build(YAML::Load("stages: [{x: 1}]"), YAML::Load("stages: [{x: 1}, {x: 2}]"),
                                        YAML::Node()));
  // A study's case compares its output settings too.
  EXPECT_FALSE(keys_added_by_this_build(there, here, YAML::Node(), OutputSettings::compared));
  const YAML::Node with_output = YAML::Load("output: {a: 1}\nneighbor: {skin: 0}\n");
  const auto compared = keys_added_by_this_build(YAML::Load("output: {a: 1}\n"), with_output, YAML::Node(),
                                                 OutputSettings::compared);
  ASSERT_TRUE(compared.has_value());
  EXPECT_EQ(describe_keys(*compared), "neighbor = {skin: 0}");
  // The same: nothing added.
  const auto same = keys_added_by_this_build(there, there, YAML::Node());
  ASSERT_TRUE(same.has_value());
  EXPECT_TRUE(same->empty());
}

TEST(ResumeAcrossBuilds, AnOlderBuildsRunResumesAndEndsAsTheUninterruptedRun) {
  const std::string cfg = test_support::write_file_in(dir, "scene.yaml", scene());
  RunOptions full = options(cfg, "full");
  ASSERT_TRUE(run_scene(full));
  RunOptions part = interrupted_by_older_build(cfg, "part");
  const std::string old_resolved = slurp(dir / "part" / "config.resolved.yaml");
  ASSERT_EQ(old_resolved.find("resort_disorder"), std::string::npos);

  // --check --resume: accepted, nothing written.
  RunOptions check = part;
  check.check_only = true;
  EXPECT_TRUE(run_scene(check));
  EXPECT_EQ(slurp(dir / "part" / "config.resolved.yaml"), old_resolved);

  ASSERT_TRUE(run_scene(part));
  const std::string log = slurp(dir / "part" / "log.txt");
  EXPECT_NE(log.find("was begun by a build without neighbor.resort_disorder = 0.005"), std::string::npos) << log;
  // The key at its default, as the uninterrupted run had it: the same rows, and the
  // folder's configuration this build's from then on.
  EXPECT_EQ(slurp(dir / "part" / "timeseries.csv"), slurp(dir / "full" / "timeseries.csv"));
  EXPECT_EQ(slurp(dir / "part" / "config.resolved.yaml"), slurp(dir / "full" / "config.resolved.yaml"));

  // Finished by an older build: --resume has nothing to do.
  as_older_build(dir / "part", "neighbor.resort_disorder");
  const auto summary = fs::last_write_time(dir / "part" / "summary.json");
  EXPECT_EQ(run_scene(part).end, RunEnd::already_finished);
  EXPECT_EQ(fs::last_write_time(dir / "part" / "summary.json"), summary);
}

TEST(ResumeAcrossBuilds, AKeyTheSceneSetsOrAnotherDifferenceIsRefused) {
  const std::string cfg = test_support::write_file_in(dir, "scene2.yaml", scene());
  // The scene now sets the key the run's build did not have: a choice that run never made.
  RunOptions set = interrupted_by_older_build(cfg, "set");
  set.sets = {"neighbor.resort_disorder=0.005"};
  try {
    run_scene(set);
    ADD_FAILURE() << "resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another configuration"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("neighbor.resort_disorder: (absent) there, 0.005 here"), std::string::npos)
        << e.what();
  }
  // A checkpoint of another configuration whose config.resolved.yaml lacks the key all
  // the same: the fingerprint decides.
  RunOptions other = options(cfg, "other");
  other.stop_after_steps = 2000;
  EXPECT_FALSE(run_scene(other));
  as_older_build(dir / "other", "neighbor.resort_disorder", "material: {friction: 0.9}\n");
  other.stop_after_steps = 0;
  other.resume = true;
  EXPECT_THROW(run_scene(other), InputError);
  // A value changed besides the key.
  RunOptions changed = interrupted_by_older_build(cfg, "changed");
  changed.sets = {"stages.0.relax_steps=600"};
  EXPECT_THROW(run_scene(changed), InputError);
  EXPECT_EQ(slurp(dir / "changed" / "config.resolved.yaml").find("resort_disorder"), std::string::npos);
}
