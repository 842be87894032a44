// Scenes from YAML: the builder refuses bad input with the file, line and path, and
// builds only what the scene names.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "anchor.hpp"
#include "pendular/error.hpp"
#include "pendular/lammps_data.hpp"
#include "pendular/runner.hpp"
#include "pendular/scene.hpp"
#include "file_helpers.hpp"

using namespace pendular;

namespace {

const auto dir = test_support::fresh_temp_dir("pendular_scene_builder");

std::string write(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

void write_packing() {
  Particles p;
  const double r = 1e-5;
  for (int k = 0; k < 8; ++k) p.add((k % 2) * 2.5 * r + 2 * r, ((k / 2) % 2) * 2.5 * r + 2 * r, (k / 4) * 2.5 * r + 2 * r, r, 2500, k + 1);
  const double lo[3] = {0, 0, 0}, hi[3] = {7 * r, 7 * r, 7 * r};
  std::filesystem::create_directories(dir);
  write_lammps_data((dir / "p.data").string(), p, lo, hi, 2500.0);
}

std::string error_of(const std::string& yaml) {
  try {
    build_scene(SceneFile::load(write("e.yaml", yaml)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneBuilder, BuildsADrySceneWithDefaults) {
  write_packing();
  auto s = build_scene(SceneFile::load(write("dry.yaml", "particles: {data_file: p.data}\n")));
  ASSERT_TRUE(s.simulation);
  EXPECT_FALSE(s.simulation->wet());
  EXPECT_EQ(s.contact_model, "hertz-mindlin");
  EXPECT_EQ(s.bridge_model, "none");
  EXPECT_NEAR(s.simulation->time_step(), 0.2 * s.rayleigh_time_step, 1e-20);
  EXPECT_EQ(s.simulation->particles().size(), 8u);
  EXPECT_DOUBLE_EQ(s.simulation->walls().upper(0).position, 7e-5);
  EXPECT_EQ(s.resolved["material"]["friction"].as<std::string>(), "0.5");
  s.simulation->run(10);
}

TEST(SceneBuilder, BuildsAWetScene) {
  write_packing();
  auto s = build_scene(SceneFile::load(write(
      "wet.yaml", "particles: {data_file: p.data}\nbridge: {model: tabulated, points: 32}\ncapillary: {suction: 20 kPa}\n")));
  EXPECT_TRUE(s.simulation->wet());
  EXPECT_GT(s.simulation->neighbor_list().interaction_range(), 1e-6);
  EXPECT_EQ(s.resolved["bridge"]["points"].as<std::string>(), "32");
}

TEST(SceneBuilder, AModelNameAloneChoosesItWithDefaults) {
  write_packing();
  auto s = build_scene(SceneFile::load(write("bare.yaml", "particles: {data_file: p.data}\nbridge: none\ncontact: linear\n")));
  EXPECT_FALSE(s.simulation->wet());
  EXPECT_EQ(s.bridge_model, "none");
  EXPECT_EQ(s.contact_model, "linear");
  EXPECT_NE(error_of("particles: {data_file: p.data}\nbridge: nonee\n").find("bridge.model = 'nonee'"), std::string::npos);
}

TEST(SceneBuilder, RefusesBadInputNamingWhere) {
  write_packing();
  EXPECT_NE(error_of("particles: {data_file: p.data}\ncontcat: {model: linear}\n").find("e.yaml:2: contcat is not a known section"),
            std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\ncontact: {model: hertz}\n").find("contact.model = 'hertz'"),
            std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\nmaterial: {poisson_ratio: 0.7}\n").find("material.poisson_ratio"),
            std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\nbridge: {model: toroidal}\n").find("capillary is required"),
            std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\ntime_step: {value: 1e-6}\n").find("exceeds the stability limit"),
            std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\ntime_step: {rayleigh_fraction: 1.5}\n").find("time_step.rayleigh_fraction"),
            std::string::npos);
  // A generated packing's smaller radii bound the step too: the key that set it, and its
  // bound here (the Rayleigh step scales with the radius: 0.6 at initial_scale 0.6).
  const std::string grown = "particles:\n  generate: {count: 60, solid_fraction: 0.4, initial_scale: 0.6, seed: 3}\n";
  const std::string by_fraction = error_of(grown + "time_step: {rayleigh_fraction: 0.8}\n");
  EXPECT_NE(by_fraction.find("e.yaml:3: time_step.rayleigh_fraction = 0.8 gives"), std::string::npos) << by_fraction;
  EXPECT_NE(by_fraction.find("allowed: time_step.rayleigh_fraction up to 0.6 "), std::string::npos) << by_fraction;
  EXPECT_NE(by_fraction.find("or a larger particles.generate.initial_scale"), std::string::npos) << by_fraction;
  EXPECT_EQ(error_of(grown), "");  // the default 0.2 fits
  EXPECT_NE(error_of("particles: {data_file: missing.data}\n").find("missing.data"), std::string::npos);
  EXPECT_NE(error_of("material: {}\n").find("particles.data_file is required"), std::string::npos);
  EXPECT_NE(error_of("particles: {data_file: p.data}\nthreads: -1\n").find("threads = '-1'"), std::string::npos);
}

// Issue 12: radius-expansion with bridges: true failed at its first step ("effective
// radius outside the table's range"): the table covered the full-size radii only,
// while the stage grows them from initial_scale x full size.
TEST(SceneBuilder, BridgesActWhileTheRadiiGrowFromTheInitialScale) {
  const std::string yaml =
      "particles:\n  generate: {count: 60, solid_fraction: 0.4, initial_scale: 0.6, seed: 3}\n"
      "bridge: {model: tabulated}\ncapillary: {suction: 20 kPa}\nthreads: 1\n"
      "stages:\n  - {type: radius-expansion, growth_steps: 300, update_interval: 50, relax_steps: 50, bridges: true}\n"
      "output: {sample_interval: 100, checkpoint_seconds: 0, checkpoint_interval: 0}\n";
  const std::string path = write("grow.yaml", yaml);
  auto s = build_scene(SceneFile::load(path), run_sections());
  ASSERT_TRUE(s.simulation->wet());
  // Every pair the stage meets, from the smallest reduced radius to the largest full one.
  const auto& fr = s.simulation->particles().full_radius;
  const double r_lo = 0.6 * *std::min_element(fr.begin(), fr.end()), r_hi = *std::max_element(fr.begin(), fr.end());
  EXPECT_NO_THROW(s.simulation->bridge_model()->pair(r_lo, r_lo));
  EXPECT_NO_THROW(s.simulation->bridge_model()->pair(r_hi, r_hi));
  EXPECT_NO_THROW(s.simulation->set_bridges_active(true));
  // And the stage itself, end to end.
  RunOptions o;
  o.config = path;
  o.out_dir = (dir / "grow").string();
  EXPECT_TRUE(run_scene(o));
}
