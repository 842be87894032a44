#pragma once
// Files the tests write and read back: one copy for every test that needs them.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace test_support {

// The whole file as text ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` to dir/name (creating dir) and returns the file's path.
inline std::string write_file_in(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

}  // namespace test_support
