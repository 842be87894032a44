#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "anchor.hpp"
#include "pendular/error.hpp"
#include "pendular/parameters.hpp"
#include "pendular/registry.hpp"
#include "pendular/scene_file.hpp"
#include "file_helpers.hpp"

using namespace pendular;

namespace {

std::string write(const std::string& name, const std::string& text) {
  static const auto dir = test_support::fresh_temp_dir("pendular_scene_test");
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

// Composition: base chains, cycles, model slots, null removal, set:, relative paths.
TEST(SceneFileComposition, BaseChainDeepMergesRelativeToEachFile) {
  const auto dir = test_support::fresh_temp_dir("pendular_compose");
  std::filesystem::create_directories(dir / "sub" / "deeper");
  std::ofstream(dir / "sub" / "deeper" / "root.yaml")
      << "particles:\n  data_file: packing.data\nmaterial:\n  density: 2500 kg/m^3\n  friction: 0.5\nthreads: 2\n"
         "stages:\n  - {type: radius-expansion, friction: 0.0}\n  - {type: triaxial-compression}\n";
  std::ofstream(dir / "sub" / "middle.yaml") << "base: deeper/root.yaml\nmaterial:\n  friction: 0.3\n";
  std::ofstream(dir / "top.yaml") << "base: sub/middle.yaml\nmaterial:\n  restitution: 0.4\nthreads: 1\n"
                                     "set:\n  stages.0.friction: 0.9\n";
  const auto f = SceneFile::load((dir / "top.yaml").string());
  EXPECT_FALSE(f.has("base"));
  EXPECT_FALSE(f.has("set"));
  EXPECT_EQ(f.section("material")["density"].as<std::string>(), "2500 kg/m^3");  // from root
  EXPECT_EQ(f.section("material")["friction"].as<double>(), 0.3);                 // middle over root
  EXPECT_EQ(f.section("material")["restitution"].as<double>(), 0.4);              // top's own
  EXPECT_EQ(f.section("threads").as<int>(), 1);
  EXPECT_EQ(f.section("stages")[0]["friction"].as<double>(), 0.9);  // set: indexes the base's list
  EXPECT_EQ(f.section("stages").size(), 2u);
  // The base's data file stays where the base said it is.
  EXPECT_EQ(f.section("particles")["data_file"].as<std::string>(), "sub/deeper/packing.data");
  auto g = f;
  g.make_paths_absolute();
  EXPECT_EQ(g.section("particles")["data_file"].as<std::string>(),
            (std::filesystem::absolute(dir) / "sub" / "deeper" / "packing.data").lexically_normal().string());
}

// Each node of a composed scene is named with the file and line it was written at:
// the base's values with the base's file (they were named with the scene's file at the
// base's line), a key the scene adds to its base's section with the scene's line (it
// was named `--set`), a value of a `set:` section with that line (it was line 1), a
// rewritten data_file path where it was written, and a `--set` value with the flag.
TEST(SceneFileComposition, EveryNodeIsNamedWithItsOwnFileAndLine) {
  const auto dir = test_support::fresh_temp_dir("pendular_compose_origins");
  std::filesystem::create_directories(dir / "sub");
  const std::string root = (dir / "sub" / "root.yaml").string(), top = (dir / "top.yaml").string();
  std::ofstream(root) << "particles:\n  data_file: packing.data\nmaterial:\n  density: 2500 kg/m^3\n"
                         "  friction: 0.5\nthreads: 2\n";
  std::ofstream(top) << "base: sub/root.yaml\n"          // 1
                        "material:\n"                    // 2
                        "  friction: 0.3\n"              // 3: over the base's line 5
                        "  restitution: 0.4\n"           // 4: a key the base's section lacks
                        "set:\n"                         // 5
                        "  material.poisson_ratio: 0.2\n";  // 6
  auto f = SceneFile::load(top);
  f.set("threads=3");
  const YAML::Node m = f.section("material"), p = f.section("particles");
  auto at = [](const YAML::Node& n) { return locate("scene.yaml", n, "x").describe(); };
  EXPECT_EQ(at(m["density"]), root + ":4: x");
  EXPECT_EQ(at(m["friction"]), top + ":3: x");
  EXPECT_EQ(at(m["restitution"]), top + ":4: x");
  EXPECT_EQ(at(m["poisson_ratio"]), top + ":6: x");
  EXPECT_EQ(at(p["data_file"]), root + ":2: x");
  EXPECT_EQ(at(f.section("threads")), "--set x");
  for (const auto& kv : m)
    if (kv.first.Scalar() == "restitution") {
      EXPECT_EQ(at(kv.first), top + ":4: x");
    }
  f.make_paths_absolute();
  EXPECT_EQ(at(f.section("particles")["data_file"]), root + ":2: x");
  // A key the scene adds is found by every lookup (yaml-cpp's hidden entries aside).
  EXPECT_EQ(f.section("material")["restitution"].as<double>(), 0.4);
}

TEST(SceneFileComposition, CyclesAndMissingBasesAreRefusedWithTheLine) {
  write("cycle-a.yaml", "threads: 1\nbase: cycle-b.yaml\n");
  const auto b = write("cycle-b.yaml", "base: cycle-a.yaml\n");
  const std::string e = error_of([&] { SceneFile::load(b); });
  EXPECT_NE(e.find("cycle-a.yaml:2: base = cycle-b.yaml makes a cycle (cycle-b.yaml -> cycle-a.yaml -> cycle-b.yaml)"),
            std::string::npos)
      << e;
  const auto self = write("self.yaml", "base: self.yaml\n");
  EXPECT_NE(error_of([&] { SceneFile::load(self); }).find("makes a cycle"), std::string::npos);
  const auto missing = write("missing.yaml", "\nbase: nowhere.yaml\n");
  const std::string m = error_of([&] { SceneFile::load(missing); });
  EXPECT_NE(m.find("missing.yaml:2: base = nowhere.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("does not exist"), std::string::npos) << m;
  EXPECT_NE(error_of([&] { SceneFile::load(write("list-base.yaml", "base: [a, b]\n")); }).find("must be the path"),
            std::string::npos);
  EXPECT_NE(error_of([&] { SceneFile::load(write("set-list2.yaml", "set: [a]\n")); }).find("set-list2.yaml:1: set must be a map"),
            std::string::npos);
}

TEST(SceneFileComposition, AnotherModelInASlotStartsFromItsDefaults) {
  const auto base = write("slot-base.yaml",
                          "bridge:\n  model: tabulated\n  source: toroidal\n  points: 16\ncapillary:\n  suction: 20 kPa\n"
                          "contact:\n  model: hertz-mindlin\n  damping: liggghts\n");
  // Same model: merged key by key. Another model: the section is replaced. ~ removes.
  const auto same = SceneFile::load(write("slot-same.yaml", "base: slot-base.yaml\nbridge:\n  model: tabulated\n  points: 64\n"));
  EXPECT_EQ(same.section("bridge")["source"].as<std::string>(), "toroidal");
  EXPECT_EQ(same.section("bridge")["points"].as<int>(), 64);
  const auto other = SceneFile::load(write("slot-other.yaml", "base: slot-base.yaml\nbridge:\n  model: toroidal\n  solver: paper\n"
                                                                 "contact: linear\ncapillary: ~\n"));
  EXPECT_EQ(other.section("bridge")["model"].as<std::string>(), "toroidal");
  EXPECT_EQ(other.section("bridge")["solver"].as<std::string>(), "paper");
  EXPECT_FALSE(other.section("bridge")["source"]);
  EXPECT_FALSE(other.section("bridge")["points"]);
  EXPECT_EQ(other.section("contact").as<std::string>(), "linear");
  EXPECT_FALSE(other.has("capillary"));
  (void)base;
}

// Overrides given together choose the models first: a parameter given before the model
// it belongs to is that model's, not dropped by the model's reset (session 29's audit:
// `--set bridge.points=16 --set bridge.model=tabulated` ran with points 0).
TEST(SceneFileComposition, OverridesGivenTogetherSetTheModelBeforeItsParameters) {
  const std::string text = "bridge:\n  model: toroidal\n  solver: paper\n";
  auto a = SceneFile::load(write("together-a.yaml", text));
  a.set(std::vector<std::string>{"bridge.points=16", "bridge.radius_points=4", "bridge.model=tabulated"});
  EXPECT_EQ(a.section("bridge")["model"].as<std::string>(), "tabulated");
  EXPECT_EQ(a.section("bridge")["points"].as<int>(), 16);
  EXPECT_EQ(a.section("bridge")["radius_points"].as<int>(), 4);
  EXPECT_FALSE(a.section("bridge")["solver"]);  // the file's toroidal parameter: reset
  auto b = SceneFile::load(write("together-b.yaml", text));
  b.set(std::vector<std::string>{"bridge.points=32", "bridge={model: tabulated, points: 16}"});
  EXPECT_EQ(b.section("bridge")["points"].as<int>(), 32);  // the section first, then the key
  auto c = SceneFile::load(write("together-c.yaml", "bridge: none\n"));
  c.set(std::vector<std::string>{"bridge.solver=newton", "bridge=toroidal"});
  EXPECT_EQ(c.section("bridge")["model"].as<std::string>(), "toroidal");
  EXPECT_EQ(c.section("bridge")["solver"].as<std::string>(), "newton");
}

TEST(SceneFileComposition, SetFormsForAModelSlot) {
  const std::string text = "bridge:\n  model: tabulated\n  source: toroidal\n  points: 16\n";
  auto a = SceneFile::load(write("set-a.yaml", text));
  a.set("bridge.model=none");
  EXPECT_EQ(a.section("bridge")["model"].as<std::string>(), "none");
  EXPECT_EQ(a.section("bridge").size(), 1u);  // source and points dropped
  auto same = SceneFile::load(write("set-same.yaml", text));
  same.set("bridge.model=tabulated");  // the same model keeps its parameters
  EXPECT_EQ(same.section("bridge")["points"].as<int>(), 16);
  auto b = SceneFile::load(write("set-b.yaml", text));
  b.set("bridge=none");
  EXPECT_EQ(b.section("bridge").as<std::string>(), "none");
  b.set("bridge.model=toroidal");  // a model given by name becomes a slot map
  EXPECT_EQ(b.section("bridge")["model"].as<std::string>(), "toroidal");
  auto c = SceneFile::load(write("set-c.yaml", text));
  c.set("bridge={model: toroidal, solver: paper}");
  EXPECT_EQ(c.section("bridge")["model"].as<std::string>(), "toroidal");
  EXPECT_EQ(c.section("bridge")["solver"].as<std::string>(), "paper");
  EXPECT_FALSE(c.section("bridge")["source"]);
  c.set("statistics=[fabric, sff]");
  EXPECT_EQ(c.section("statistics").size(), 2u);
  const std::string e = error_of([&] { c.set("bridge={model: toroidal"); });
  EXPECT_NE(e.find("--set 'bridge={model: toroidal' is refused: the value is not a well-formed YAML flow value"),
            std::string::npos)
      << e;
}
