// pendular::load_plugin_library: the success path and every refusal (DESIGN.md,
// "Plugins and the registry"). The libraries are built by tests/plugin/CMakeLists.txt
// and reach the test as PENDULAR_TEST_*_LIB.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "pendular/bridge_model.hpp"
#include "pendular/error.hpp"
#include "pendular/plugin_loader.hpp"
#include "pendular/registry.hpp"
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
  EXPECT_NE(msg.find("version 1"), std::string::npos) << msg;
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

}  // namespace
