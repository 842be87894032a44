#pragma once
// Files the tests write and read back: one copy for every test that needs them.
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace test_support {

// A new, empty folder under the system's temp directory, PREFIX_XXXXXX made by mkdtemp,
// removed when the process that made it exits normally. Not PREFIX_<pid>: pids repeat
// (a fresh machine boots into the same sequence), and a folder an earlier run left in
// /tmp under the same pid held a finished run that a test then found (CI, stop 26).
inline std::filesystem::path fresh_temp_dir(const std::string& prefix) {
  struct Made {
    pid_t owner = ::getpid();
    std::vector<std::filesystem::path> dirs;
    ~Made() {
      if (::getpid() != owner) return;  // a forked child leaves its parent's folders alone
      for (const auto& d : dirs) {
        std::error_code ec;
        std::filesystem::remove_all(d, ec);
      }
    }
  };
  static Made made;
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot make a temp folder " + pattern + ": " + std::strerror(errno));
  made.dirs.emplace_back(pattern);
  return pattern;
}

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

// A LAMMPS data file of spheres (atom_style sphere) in the cube [0, box]^3: `atoms`
// holds "id type diameter density x y z" lines, `velocities` (if any) "id vx vy vz wx wy
// wz" lines, each ending in a newline.
inline std::string sphere_data(const std::string& box, int count, const std::string& atoms,
                               const std::string& velocities = "") {
  std::string s = "LAMMPS data file\n\n" + std::to_string(count) + " atoms\n1 atom types\n\n";
  for (const char* axis : {"x", "y", "z"}) s += "0 " + box + " " + axis + "lo " + axis + "hi\n";
  s += "\nAtoms # sphere\n\n" + atoms;
  if (!velocities.empty()) s += "\nVelocities\n\n" + velocities;
  return s;
}

}  // namespace test_support
