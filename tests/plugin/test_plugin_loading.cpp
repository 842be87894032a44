// pendular::load_plugin_library: the success path and every refusal (DESIGN.md,
// "Plugins and the registry"). The libraries are built by tests/plugin/CMakeLists.txt
// and reach the test as PENDULAR_TEST_*_LIB.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "pendular/bridge_model.hpp"
#include "pendular/bridge_model_checks.hpp"
#include "pendular/error.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/plugin_api.hpp"
#include "pendular/plugin_loader.hpp"
#include "pendular/registry.hpp"
#include "pendular/statistics_set.hpp"
#include "pendular/timeseries_writer.hpp"
#include "../cli_runner.hpp"
#include "../file_helpers.hpp"

namespace {

namespace fs = std::filesystem;

// The InputError message load_plugin_library throws for `path` (fails if none).
std::string refusal(const std::string& path) {
  try {
    pendular::load_plugin_library(path, "--plugin");
  } catch (const pendular::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading '" << path << "' was not refused";
  return "";
}

class TempDir {
 public:
  TempDir() : path_(test_support::fresh_temp_dir("pendular_plugin_test")) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(PluginLoading, NonexistentPathIsRefusedNamingThePath) {
  const std::string path = "/nonexistent/dir/libnothing.so";
  const std::string msg = refusal(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("--plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
}

TEST(PluginLoading, FileThatIsNotALibraryIsRefused) {
  TempDir dir;
  const std::string path = (dir.path() / "not_a_library.so").string();
  std::ofstream(path) << "this is a text file, not a shared library\n";
  const std::string msg = refusal(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot be loaded"), std::string::npos) << msg;
}

TEST(PluginLoading, LibraryWithoutAbiSymbolIsRefused) {
  const std::string msg = refusal(PENDULAR_TEST_NO_ABI_LIB);
  EXPECT_NE(msg.find(PENDULAR_TEST_NO_ABI_LIB), std::string::npos) << msg;
  EXPECT_NE(msg.find("pendular_plugin_abi_version"), std::string::npos) << msg;
  EXPECT_NE(msg.find("PENDULAR_PLUGIN_LIBRARY()"), std::string::npos) << msg;
  // Its registration was held back and dropped.
  EXPECT_FALSE(pendular::Registry::global().contains("bridge", "test-no-abi-symbol"));
}

TEST(PluginLoading, LibraryOfAnotherInterfaceVersionIsRefused) {
  const std::string msg = refusal(PENDULAR_TEST_WRONG_ABI_LIB);
  EXPECT_NE(msg.find(PENDULAR_TEST_WRONG_ABI_LIB), std::string::npos) << msg;
  EXPECT_NE(msg.find("999"), std::string::npos) << msg;
  EXPECT_NE(msg.find("provides version " + std::to_string(PENDULAR_PLUGIN_ABI_VERSION)), std::string::npos) << msg;
  EXPECT_FALSE(pendular::Registry::global().contains("bridge", "test-wrong-abi-version"));
}

TEST(PluginLoading, CorrectLibraryRegistersItsPluginsWithTheirOrigin) {
  const std::string path = PENDULAR_TEST_MINIMAL_LIB;
  // The tests share one process when run as one program (--gtest_repeat, shuffled):
  // another test may have loaded the library already.
  if (!pendular::Registry::global().contains("bridge", "test-minimal")) {
    const auto names = pendular::load_plugin_library(path, "--plugin");
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0], "bridge/test-minimal");
  }
  const auto& info = pendular::Registry::global().info("bridge", "test-minimal");
  EXPECT_EQ(info.origin, path);
  EXPECT_EQ(info.summary, "test: a minimal correct plugin library");
  auto model = pendular::Registry::global().create<pendular::BridgeModel>("test-minimal", {});
  ASSERT_TRUE(model);
  // The same file again (as from both a scene and --plugin) is a no-op.
  EXPECT_TRUE(pendular::load_plugin_library(path, "scene.yaml:2: plugins[0]").empty());
}

TEST(PluginLoading, NameAlreadyTakenIsRefused) {
  // Make sure the original is registered (the test order is not guaranteed).
  pendular::load_plugin_library(PENDULAR_TEST_MINIMAL_LIB, "--plugin");
  TempDir dir;
  // A new file name each time: a file already loaded would be a no-op, not a refusal.
  static int copies = 0;
  const std::string copy = (dir.path() / ("libcopy_of_minimal_" + std::to_string(++copies) + ".so")).string();
  fs::copy_file(PENDULAR_TEST_MINIMAL_LIB, copy);
  const std::string msg = refusal(copy);
  EXPECT_NE(msg.find("'test-minimal'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("already registered"), std::string::npos) << msg;
  EXPECT_NE(msg.find(copy), std::string::npos) << msg;
  EXPECT_NE(msg.find(PENDULAR_TEST_MINIMAL_LIB), std::string::npos) << msg;
  // The first registration is kept.
  EXPECT_EQ(pendular::Registry::global().info("bridge", "test-minimal").origin, PENDULAR_TEST_MINIMAL_LIB);
}


// Builds `bridge: NAME` through the registry, as a scene does, and returns the error.
std::string build_error(const std::string& kind, const std::string& name) {
  YAML::Node node(YAML::NodeType::Map);
  node["model"] = name;
  try {
    if (kind == "bridge")
      pendular::Registry::global().create_from_yaml<pendular::BridgeModel>(node, "s.yaml", "bridge", "model");
    else
      pendular::Registry::global().create_from_yaml<pendular::StatisticsModule>(node, "s.yaml", "statistics[0]",
                                                                                "model");
  } catch (const pendular::RunError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was built";
  return "";
}

const std::string kFaulty = PENDULAR_TEST_FAULTY_LIB;

void load_faulty() {
  static bool loaded = false;
  if (!loaded) pendular::load_plugin_library(kFaulty, "--plugin");
  loaded = true;
}

}  // namespace

// A constructor's failure names the slot, the model and its library; one that throws
// what is not a std::exception (throw 42) ended the program in std::terminate.
TEST(PluginFaults, AConstructorThatThrowsIsOneSentenceNamingTheSlotAndTheLibrary) {
  load_faulty();
  const std::string e_int = build_error("bridge", "test-ctor-throws-int");
  EXPECT_NE(e_int.find("bridge.model = 'test-ctor-throws-int' (from " + kFaulty + ") could not be built: it threw an "
                       "exception that is not a std::exception"),
            std::string::npos)
      << e_int;
  const std::string e_std = build_error("bridge", "test-ctor-throws-std");
  EXPECT_NE(e_std.find("bridge.model = 'test-ctor-throws-std' (from " + kFaulty + ") could not be built: fails on purpose"),
            std::string::npos)
      << e_std;
}

// A bridge model's NaN force is refused before a run uses it; a repulsive one is
// warned about (the slot's force is an attractive magnitude), not refused.
TEST(PluginFaults, ABridgeForceThatIsNotANumberIsRefusedBeforeTheRun) {
  load_faulty();
  auto& reg = pendular::Registry::global();
  const pendular::RadiusRange radii{1e-5, 2e-5};
  auto nan_model = reg.create<pendular::BridgeModel>("test-nan-force", {});
  try {
    pendular::check_bridge_model(*nan_model, "bridge model 'test-nan-force'", radii);
    ADD_FAILURE() << "a NaN force passed";
  } catch (const pendular::BridgeError& e) {
    EXPECT_NE(std::string(e.what()).find("bridge model 'test-nan-force' gave the force nan N at the gap 0 m"),
              std::string::npos)
        << e.what();
  }
  auto repulsive = reg.create<pendular::BridgeModel>("test-repulsive", {});
  EXPECT_NO_THROW(pendular::check_bridge_model(*repulsive, "bridge model 'test-repulsive'", radii));
}

// A module's column named as another column, or one a CSV header cannot hold, is
// refused at build (it duplicated the header, or shifted every cell after it).
TEST(PluginFaults, StatisticsColumnsThatCollideOrCannotBeAHeaderAreRefused) {
  load_faulty();
  for (const auto& [module, says] : std::vector<std::pair<std::string, std::string>>{
           {"test-column-p", "names a column 'p' that the state's columns already has"},
           {"test-column-comma", "names a column 'a,b' that a CSV header cannot hold"}}) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.push_back(module);
    const pendular::StatisticsSet set = pendular::make_statistics_set(list, "s.yaml", nullptr);
    try {
      pendular::timeseries_columns(true, set);
      ADD_FAILURE() << module << " was accepted";
    } catch (const pendular::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("statistics module '" + module + "' (from " + kFaulty + ") " + says),
                std::string::npos)
          << e.what();
    }
  }
  // A column of its own passes.
  YAML::Node own(YAML::NodeType::Sequence);
  own.push_back("test-compute-throws");
  EXPECT_NO_THROW(pendular::timeseries_columns(false, pendular::make_statistics_set(own, "s.yaml", nullptr)));
}

TEST(PluginFaults, AModuleWhoseComputeThrowsIsNamed) {
  load_faulty();
  YAML::Node list(YAML::NodeType::Sequence);
  list.push_back("test-compute-throws");
  const pendular::StatisticsSet set = pendular::make_statistics_set(list, "s.yaml", nullptr);
  pendular::InteractionState state;
  try {
    set.compute(state);
    ADD_FAILURE() << "no error";
  } catch (const pendular::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("statistics module 'test-compute-throws' (from " + kFaulty +
                                         ") failed: it threw an exception that is not a std::exception"),
              std::string::npos)
        << e.what();
  }
}

// A parameter table with a name twice, or a default its own range refuses, is refused
// as the library loads (it showed both names, and blamed the user for the default).
TEST(PluginFaults, AParameterTableTheLoaderCannotTrustIsRefused) {
  const std::string twice = refusal(PENDULAR_TEST_TABLE_TWICE_LIB);
  EXPECT_NE(twice.find("declares the parameter 'x' twice"), std::string::npos) << twice;
  const std::string out_of_range = refusal(PENDULAR_TEST_TABLE_DEFAULT_LIB);
  EXPECT_NE(out_of_range.find("declares a default its own table refuses"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("'5'"), std::string::npos) << out_of_range;
  EXPECT_FALSE(pendular::Registry::global().contains("bridge", "test-bad-table"));
}

// Through the program: a constructor that throws an int is exit 1 and one sentence, and
// the run leaves no folder; config.resolved.yaml lists the libraries and runs again.
TEST(PluginFaults, TheProgramNamesAFailingPluginAndItsResolvedConfigRuns) {
  TempDir dir;
  const std::string scene = std::string(PENDULAR_SOURCE_DIR) + "/configs/quickstart.yaml";
  const fs::path out = dir.path() / "never";
  const auto r = test_support::run_pendular("run " + scene + " --set 'plugins=[" + kFaulty +
                                            "]' --set bridge=test-ctor-throws-int --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("bridge.model = 'test-ctor-throws-int' (from "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a run that built nothing left its folder";

  const auto c = test_support::run_pendular("run " + scene + " --set 'plugins=[" + kFaulty +
                                            "]' --set bridge=test-repulsive --check");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.err.find("gives a repulsive force"), std::string::npos) << c.err;
  EXPECT_NE(c.out.find("plugins:"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(fs::canonical(kFaulty).string()), std::string::npos) << c.out;
  // The resolved configuration, from another folder, builds as it is.
  const std::string resolved = (dir.path() / "resolved.yaml").string();
  std::ofstream(resolved) << c.out;
  const auto again = test_support::run_pendular("run " + resolved + " --check");
  EXPECT_EQ(again.exit_code, 0) << again.err;
}
