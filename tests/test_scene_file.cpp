#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "anchor.hpp"
#include "pendular/error.hpp"
#include "pendular/registry.hpp"
#include "pendular/scene_file.hpp"

using namespace pendular;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular_scene_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneFile, SyntaxErrorsNameFileLineAndColumn) {
  const auto p = write("bad.yaml", "bridge:\n  model: toroidal\n  solver: [gsl\n");
  const std::string e = error_of([&] { SceneFile::load(p); });
  EXPECT_NE(e.find(p + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("not well formed"), std::string::npos) << e;
  EXPECT_NE(error_of([] { SceneFile::load("/nonexistent/scene.yaml"); }).find("/nonexistent/scene.yaml"),
            std::string::npos);
  EXPECT_NE(error_of([&] { SceneFile::load(write("list.yaml", "- a\n- b\n")); }).find("top level must be a map"),
            std::string::npos);
}

TEST(SceneFile, UnknownSectionIsRefusedWithItsLine) {
  const auto f = SceneFile::load(write("s.yaml", "bridge:\n  model: none\nbrige:\n  model: none\n"));
  const std::string e = error_of([&] { f.require_known_keys({"bridge", "capillary", "plugins"}); });
  EXPECT_NE(e.find("s.yaml:3: brige is not a known section; allowed: bridge, capillary, plugins"), std::string::npos)
      << e;
}

TEST(SceneFile, CapillarySectionWithUnitsAndDefaults) {
  const auto f = SceneFile::load(write("c.yaml", "capillary:\n  suction: 20 kPa\n  contact_angle: 30 deg\n"));
  const auto c = capillary_conditions(parse_parameters(capillary_parameters(), f.section("capillary"), f.path(), "capillary"));
  EXPECT_DOUBLE_EQ(c.suction, 20e3);
  EXPECT_DOUBLE_EQ(c.surface_tension, 0.073);
  EXPECT_NEAR(c.contact_angle, std::numbers::pi / 6, 1e-15);
  const auto g = SceneFile::load(write("d.yaml", "capillary:\n  contact_angle: 30 deg\n"));
  EXPECT_NE(error_of([&] { parse_parameters(capillary_parameters(), g.section("capillary"), g.path(), "capillary"); })
                .find("capillary.suction is required"),
            std::string::npos);
}

TEST(SceneFile, PluginsListLoadsLibrariesRelativeToTheFile) {
  const auto lib = std::filesystem::path(PENDULAR_TEST_MINIMAL_LIB);
  const auto p = write("p.yaml", "plugins: [" + lib.string() + "]\n");
  const auto f = SceneFile::load(p);
  const auto names = f.load_plugins();
  ASSERT_FALSE(names.empty());
  const auto slash = names[0].find('/');
  EXPECT_TRUE(Registry::global().contains(names[0].substr(0, slash), names[0].substr(slash + 1)));
  // Loading the same file again (YAML and --plugin both naming it) is harmless.
  EXPECT_NO_THROW(f.load_plugins());
  const auto bad = SceneFile::load(write("q.yaml", "plugins:\n  - libmissing.so\n"));
  const std::string e = error_of([&] { bad.load_plugins(); });
  EXPECT_NE(e.find("q.yaml:2: plugins[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("libmissing.so"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { SceneFile::load(write("r.yaml", "plugins: lib.so\n")).load_plugins(); }).find("must be a list"),
            std::string::npos);
}

TEST(SceneFile, CommandLineOverridesCreateOrReplaceKeys) {
  auto f = SceneFile::load(write("o.yaml", "bridge:\n  model: toroidal\n"));
  f.set("bridge.solver=paper");
  f.set("capillary.suction=20 kPa");
  f.set("threads=2");
  EXPECT_EQ(f.section("bridge")["solver"].as<std::string>(), "paper");
  EXPECT_EQ(f.section("bridge")["model"].as<std::string>(), "toroidal");
  EXPECT_EQ(f.section("capillary")["suction"].as<std::string>(), "20 kPa");
  EXPECT_EQ(f.section("threads").as<int>(), 2);
  EXPECT_THROW(f.set("bridge.model.x=1"), InputError);
  EXPECT_THROW(f.set("=1"), InputError);
  EXPECT_THROW(f.set("a..b=1"), InputError);
}

TEST(SceneFile, CommandLineOverridesIndexLists) {
  auto f = SceneFile::load(write("l.yaml", "stages:\n  - {type: radius-expansion}\n  - {type: triaxial-compression, max_axial_strain: 0.35}\n"));
  f.set("stages.1.max_axial_strain=0.1");
  f.set("stages.0.friction=0.9");
  EXPECT_EQ(f.section("stages")[1]["max_axial_strain"].as<double>(), 0.1);
  EXPECT_EQ(f.section("stages")[0]["friction"].as<double>(), 0.9);
  EXPECT_EQ(f.section("stages")[1]["type"].as<std::string>(), "triaxial-compression");
  try {
    f.set("stages.2.friction=0.5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("index 0..1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.set("stages.x.friction=0.5"), InputError);
}
