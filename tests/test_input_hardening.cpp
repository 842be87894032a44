// Issue 12 at the causes the bad-input corpus (tests/bad_inputs) reaches through the
// program: the neighbour list on positions and sizes that overflow an int cell index,
// optional parameters instead of sentinels, and duplicate keys in a scene file.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cli_runner.hpp"
#include "pendular/error.hpp"
#include "pendular/neighbor_list.hpp"
#include "pendular/parameters.hpp"
#include "pendular/scene_file.hpp"
#include "file_helpers.hpp"

using namespace pendular;

namespace {

std::vector<std::pair<int, int>> pairs_of(const NeighborList& l) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < l.rows(); ++i)
    for (auto k = l.offsets()[i]; k < l.offsets()[i + 1]; ++k) out.emplace_back(static_cast<int>(i), l.neighbors()[k]);
  return out;
}

}  // namespace

// Far-flung finite coordinates and a tiny cell overflowed the double -> int cell
// index (a segfault); the pair that touches must still be found.
TEST(NeighborListHardening, HugeCoordinatesAndTinyRadiiAreIndexedWithoutOverflow) {
  Particles p;
  p.add(0.0, 0.0, 0.0, 1e-100, 2500, 1);
  p.add(1.5e-100, 0.0, 0.0, 1e-100, 2500, 2);  // overlaps particle 1
  p.add(1e300, -1e300, 1e299, 1e-100, 2500, 3);
  p.add(-1e300, 1e300, -1e299, 1e-100, 2500, 4);
  NeighborList l;
  l.configure(0.0, 0.0);
  l.build(p);
  EXPECT_EQ(pairs_of(l), (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(NeighborListHardening, ManyFarApartParticlesKeepTheCellCountBounded) {
  Particles p;
  for (int i = 0; i < 1000; ++i) p.add(1e6 * (i % 10), 1e6 * ((i / 10) % 10), 1e6 * (i / 100), 1e-5, 2500, i + 1);
  p.add(1e-5, 0.0, 0.0, 1e-5, 2500, 1001);  // touches particle 1
  NeighborList l;
  l.configure(0.0, 0.0);
  l.build(p);
  EXPECT_EQ(pairs_of(l), (std::vector<std::pair<int, int>>{{0, 1000}}));
}

TEST(NeighborListHardening, NonFinitePositionIsNamedWithItsParticleAndStep) {
  Particles p;
  p.add(0.0, 0.0, 0.0, 1e-5, 2500, 11);
  p.add(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 1e-5, 2500, 42);
  NeighborList l;
  try {
    l.build(p, 1234);
    FAIL() << "a NaN position was indexed";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 1234"), std::string::npos) << m;
    EXPECT_NE(m.find("particle 42"), std::string::npos) << m;
  }
  EXPECT_EQ(first_non_finite(p), std::optional<size_t>(1));
}

// "Keep the current friction" was friction: -1, so -0.5 meant it too. An optional key
// is absent from the set instead; every number is checked against the range.
TEST(ParameterHardening, OptionalKeyIsAbsentWhenNotGivenAndRangeCheckedWhenGiven) {
  const std::vector<ParameterSpec> specs = {ParameterSpec::real("friction", "1").optional_key().at_least(0).at_most(10)};
  const ParameterSet none = parse_parameters(specs, YAML::Load("{}"), "s.yaml", "stage");
  EXPECT_FALSE(none.has("friction"));
  EXPECT_FALSE(none.optional_real("friction"));
  EXPECT_DOUBLE_EQ(*parse_parameters(specs, YAML::Load("{friction: 0.3}"), "s.yaml", "stage").optional_real("friction"),
                   0.3);
  EXPECT_THROW(parse_parameters(specs, YAML::Load("{friction: -0.5}"), "s.yaml", "stage"), InputError);
  EXPECT_EQ(specs[0].default_description(), "optional");
}

TEST(ParameterHardening, AValueMadeByDashDashSetIsNamedAsTheFlag) {
  YAML::Node n = YAML::Load("suction: 1\n");
  n["suction"] = YAML::Node("-3");  // what SceneFile::set does
  try {
    parse_parameters({ParameterSpec::real("suction", "Pa").above(0).at_most(1e9)}, n, "s.yaml", "capillary");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set capillary.suction = '-3'", 0), 0u) << e.what();
  }
}

TEST(SceneFileHardening, DuplicateKeysAreRefusedWithBothLines) {
  const auto path = test_support::fresh_temp_dir("pendular_dup") / "dup.yaml";
  std::ofstream(path) << "bridge:\n  model: toroidal\ncapillary:\n  suction: 1 kPa\n  suction: 2 kPa\n";
  try {
    SceneFile::load(path.string());
    FAIL() << "a repeated key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":5: capillary.suction is given twice (also on line 4)"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

// The README's promise: `pendular plugins` lists every table, the scene's own
// sections included.
TEST(PluginsListing, ListsTheSceneSections) {
  const auto r = test_support::run_pendular("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"  particles - ", "  particles.generate - ", "  material - ", "  capillary - ", "  walls - ",
                        "  time_step - ", "  neighbor - ", "  threads - ", "  output - ", "      sample_interval (",
                        "      rayleigh_fraction (", "      friction (-, optional)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const auto j = test_support::run_pendular("plugins --kind scene --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"time_step\""), std::string::npos);
  EXPECT_EQ(j.out.find("\"hertz-mindlin\""), std::string::npos);
}
