// verification.json of the quick suite (written by the verify.quick test), read back as
// a tool reads it: DESIGN.md's fields in every check, dotted ids, the counts, and each
// check's `passed` exactly |measured - reference| <= tolerance (a bound check wrote the
// bound as its reference with tolerance 0, which such a rule reads as failed).
// Usage: verification_json_test FILE
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s verification.json\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "FAIL: %s cannot be read\n", argv[1]);
    return 1;
  }
  const nlohmann::json j = nlohmann::json::parse(in);
  int failures = 0, passed = 0, failed = 0;
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "FAIL: %s\n", what.c_str());
    ++failures;
  };
  if (!j.contains("checks") || !j["checks"].is_array() || j["checks"].empty()) fail("no checks");
  for (const auto& c : j.value("checks", nlohmann::json::array())) {
    for (const char* k : {"id", "passed", "measured", "reference", "tolerance", "unit", "note"})
      if (!c.contains(k)) fail(c.dump() + ": no " + k);
    const std::string id = c.value("id", std::string());
    if (id.find('.') == std::string::npos) fail(id + ": the id is not dotted");
    if (!c["measured"].is_number() || !c["reference"].is_number() || !c["tolerance"].is_number()) {
      fail(id + ": measured, reference and tolerance must be numbers");
      continue;
    }
    const double m = c["measured"].get<double>(), r = c["reference"].get<double>(), t = c["tolerance"].get<double>();
    const bool rule = std::isfinite(m) && std::fabs(m - r) <= t;
    if (rule != c["passed"].get<bool>())
      fail(id + ": passed = " + (c["passed"].get<bool>() ? "true" : "false") + " but |measured - reference| <= tolerance is " +
           (rule ? "true" : "false") + " (" + c.dump() + ")");
    (c["passed"].get<bool>() ? passed : failed)++;
  }
  if (j.value("passed", -1) != passed || j.value("failed", -1) != failed) fail("the counts passed / failed differ from the checks'");
  std::printf("%d checks, %d passed, %d failed; %d problems\n", passed + failed, passed, failed, failures);
  return failures == 0 ? 0 : 1;
}
