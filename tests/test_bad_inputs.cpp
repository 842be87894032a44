// The bad-input corpus (tests/bad_inputs/): every case runs the real `pendular` program
// and must end with the contract's answer: the expected exit code and, for a refusal,
// exactly one "error: " line on stderr that holds the expected text. A case that
// crashes, hangs (60 s) or exits otherwise fails. See tests/bad_inputs/README.md for
// how to add a case (one line in cases.txt, or one self-describing file).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include "file_helpers.hpp"

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name;    // test name (letters, digits, '_')
  std::string origin;  // file:line of the case, for failure messages
  int exit_code = 2;
  std::string needle;  // must appear in the error line (exit != 0) or on stderr (exit 0)
  std::string args;    // arguments of `pendular`, with {dir}, {file} and {tmp} replaced
};

// Shown by GoogleTest in test names and failures instead of the object's bytes.
[[maybe_unused]] void PrintTo(const Case& c, std::ostream* os) { *os << c.origin; }

const fs::path corpus_dir() { return fs::path(PENDULAR_SOURCE_DIR) / "tests" / "bad_inputs"; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string test_name(std::string s) {
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// "EXIT | NEEDLE | ARGS" (the form of a cases.txt line after its name, and of a file's
// "# expect:" line, whose ARGS may be left out).
bool parse_expectation(const std::string& text, Case& c, bool args_required) {
  const auto a = text.find(" | ");
  if (a == std::string::npos) return false;
  c.exit_code = std::stoi(trim(text.substr(0, a)));
  const auto b = text.find(" | ", a + 3);
  if (b == std::string::npos) {
    if (args_required) return false;
    c.needle = trim(text.substr(a + 3));
    return true;
  }
  c.needle = trim(text.substr(a + 3, b - a - 3));
  c.args = trim(text.substr(b + 3));
  return true;
}

std::vector<Case> load_cases() {
  std::vector<Case> cases;
  auto bad = [&](const std::string& origin, const std::string& why) {
    Case c;
    c.name = "malformed_case_" + std::to_string(cases.size());
    c.origin = origin;
    c.exit_code = -1000;
    c.needle = why;
    cases.push_back(c);
  };
  // 1. cases.txt: "NAME | EXIT | NEEDLE | ARGS", one per line.
  std::ifstream list(corpus_dir() / "cases.txt");
  std::string line;
  for (int number = 1; std::getline(list, line); ++number) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    Case c;
    c.origin = "cases.txt:" + std::to_string(number);
    const auto bar = t.find(" | ");
    if (bar == std::string::npos || !parse_expectation(t.substr(bar + 3), c, true)) {
      bad(c.origin, "expected NAME | EXIT | NEEDLE | ARGS");
      continue;
    }
    c.name = test_name(trim(t.substr(0, bar)));
    cases.push_back(c);
  }
  // 2. Self-describing files: "# expect: EXIT | NEEDLE [| ARGS]" in their first lines;
  //    ARGS default to "run {file} --check".
  for (const auto& entry : fs::directory_iterator(corpus_dir())) {
    if (!entry.is_regular_file() || entry.path().filename() == "cases.txt" || entry.path().extension() == ".md") continue;
    std::ifstream in(entry.path());
    for (int number = 1; number <= 20 && std::getline(in, line); ++number) {
      const auto at = line.find("# expect:");
      if (at != 0) continue;
      Case c;
      c.origin = entry.path().filename().string() + ":" + std::to_string(number);
      if (!parse_expectation(line.substr(9), c, false)) {
        bad(c.origin, "expected '# expect: EXIT | NEEDLE [| ARGS]'");
        break;
      }
      if (c.args.empty()) c.args = "run {file} --check";
      c.name = test_name(entry.path().stem().string());
      cases.push_back(c);
      break;
    }
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, Case) {
  const Case& c = GetParam();
  ASSERT_NE(c.exit_code, -1000) << c.origin << ": malformed case: " << c.needle;
  const fs::path tmp = test_support::fresh_temp_dir("pendular_bad_input_" + c.name);
  auto expand = [&](std::string s) {
    s = replace_all(s, "{dir}", corpus_dir().string());
    s = replace_all(s, "{tmp}", tmp.string());
    return replace_all(s, "{file}", (corpus_dir() / c.origin.substr(0, c.origin.rfind(':'))).string());
  };
  const std::string args = expand(c.args), needle = expand(c.needle);
  // `timeout` turns a hang into exit 124; stdin is closed so that nothing waits on it.
  const auto r = test_support::run_pendular(args + " </dev/null", "timeout -s KILL 60 ");
  fs::remove_all(tmp);
  const std::string shown = c.origin + ": pendular " + args + "\nstderr:\n" + r.err;
  EXPECT_EQ(r.exit_code, c.exit_code) << shown;
  if (c.exit_code == 0) {
    EXPECT_NE(r.err.find(needle), std::string::npos) << shown;
    return;
  }
  // Exactly one error sentence, and it names what the case expects.
  std::istringstream lines(r.err);
  std::string line, error;
  int errors = 0;
  while (std::getline(lines, line))
    if (line.rfind("error: ", 0) == 0) {
      ++errors;
      error = line;
    }
  EXPECT_EQ(errors, 1) << shown;
  EXPECT_NE(error.find(needle), std::string::npos) << "expected '" << needle << "' in the error line\n" << shown;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
