#pragma once
// Runs the `pendular` program as a user would and captures what it prints.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "file_helpers.hpp"

namespace test_support {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// `prefix` goes before the program (for example "timeout 60 ").
inline CommandResult run_pendular(const std::string& args, const std::string& prefix = "") {
  static int counter = 0;
  static const std::filesystem::path dir = fresh_temp_dir("pendular_test_stderr");
  const std::string err_file = (dir / ("stderr_" + std::to_string(counter++))).string();
  const std::string cmd = prefix + std::string(PENDULAR_BIN) + " " + args + " 2>" + err_file;
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while ((n = fread(buf.data(), 1, buf.size(), f)) > 0) r.err.append(buf.data(), n);
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  return r;
}

}  // namespace test_support
