#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "file_helpers.hpp"
#include "pendular/error.hpp"
#include "pendular/lammps_data.hpp"

using namespace pendular;

namespace {

std::filesystem::path test_dir() {
  static const auto dir = test_support::fresh_temp_dir("pendular_lammps_data_test");
  return dir;
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = test_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

using test_support::slurp;

template <class E = InputError>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

std::string data_dir() { return std::string(PENDULAR_SOURCE_DIR) + "/tests/data/"; }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A particle set with awkward values: ids out of order and with gaps, three types,
// densities per particle, negative coordinates, values that need all 17 digits.
struct Sample {
  Particles p;
  std::vector<double> density;
  double lo[3] = {-1.25e-4, -3.0e-5, 0.0};
  double hi[3] = {2.0e-4 + 1e-19, 1.7e-4, 1.0 / 3.0 * 1e-3};
};

Sample make_sample(size_t n) {
  Sample s;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::int64_t{1});
  for (auto& id : ids) id = id * 3 + 7;  // gaps
  std::shuffle(ids.begin(), ids.end(), rng);
  for (size_t i = 0; i < n; ++i) {
    const double rho = 2500.0 + 300.0 * u(rng);
    s.p.add(-1.2e-4 + 3.2e-4 * u(rng), -2e-5 + 1.8e-4 * u(rng), 3e-4 * u(rng), 9e-6 + 2e-6 * u(rng), rho, ids[i],
            1 + static_cast<int>(i % 3));
    s.density.push_back(rho);
    s.p.velocity.x[i] = u(rng) - 0.5;
    s.p.velocity.y[i] = 1e-9 * (u(rng) - 0.5);
    s.p.velocity.z[i] = -std::numbers::pi * u(rng);
    s.p.angular_velocity.x[i] = 1e4 * (u(rng) - 0.5);
    s.p.angular_velocity.y[i] = u(rng) < 0.5 ? -0.0 : 1e-300;
    s.p.angular_velocity.z[i] = 123.456 * u(rng);
  }
  return s;
}

// The index order that sorts the sample by id (the reader sorts by id).
std::vector<size_t> by_id(const Particles& p) {
  std::vector<size_t> o(p.size());
  std::iota(o.begin(), o.end(), size_t{0});
  std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return p.id[a] < p.id[b]; });
  return o;
}

void expect_same_particle(const Particles& a, size_t i, const Particles& b, size_t j, bool velocities) {
  EXPECT_EQ(a.id[i], b.id[j]);
  EXPECT_EQ(a.type[i], b.type[j]);
  EXPECT_TRUE(same_bits(a.position.x[i], b.position.x[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.position.y[i], b.position.y[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.position.z[i], b.position.z[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.radius[i], b.radius[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.mass[i], b.mass[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.inertia[i], b.inertia[j])) << a.id[i];
  if (!velocities) return;
  EXPECT_TRUE(same_bits(a.velocity.x[i], b.velocity.x[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.velocity.y[i], b.velocity.y[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.velocity.z[i], b.velocity.z[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.angular_velocity.x[i], b.angular_velocity.x[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.angular_velocity.y[i], b.angular_velocity.y[j])) << a.id[i];
  EXPECT_TRUE(same_bits(a.angular_velocity.z[i], b.angular_velocity.z[j])) << a.id[i];
}

// A well-formed file that the error cases below break one line at a time.
const std::string kGood =
    "title line: anything at all # even with a hash\n"
    "\n"
    "3 atoms\n"
    "2 atom types\n"
    "\n"
    "0 1e-4 xlo xhi\n"
    "0 1e-4 ylo yhi\n"
    "0 1e-4 zlo zhi\n"
    "\n"
    "Atoms # sphere\n"
    "\n"
    "1 1 2e-5 2500 1e-5 1e-5 1e-5 0 0 0\n"
    "2 2 2e-5 2500 4e-5 1e-5 1e-5 0 0 0\n"
    "3 1 2e-5 2500 7e-5 1e-5 1e-5 0 0 0\n"
    "\n"
    "Velocities\n"
    "\n"
    "1 0 0 0 0 0 0\n"
    "2 0 0 0 0 0 0\n"
    "3 0 0 0 0 0 0\n";

// kGood with line `number` (1-based) replaced by `text` (or removed when text is null).
std::string with_line(int number, const char* text) {
  std::istringstream in(kGood);
  std::string out, line;
  int k = 0;
  while (std::getline(in, line)) {
    ++k;
    if (k == number) {
      if (text) out += std::string(text) + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace

TEST(LammpsData, RoundTripIsExact) {
  const Sample s = make_sample(200);
  const std::string path = (test_dir() / "roundtrip.data").string();
  write_lammps_data(path, s.p, s.lo, s.hi, s.density, true);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const DataFile d = read_lammps_data(path);
  ASSERT_EQ(d.particles.size(), s.p.size());
  EXPECT_EQ(d.atom_style, "sphere");
  EXPECT_EQ(d.atom_types, 3);
  EXPECT_TRUE(d.has_velocities);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(same_bits(d.lo[k], s.lo[k]));
    EXPECT_TRUE(same_bits(d.hi[k], s.hi[k]));
  }
  const auto order = by_id(s.p);
  for (size_t j = 0; j < order.size(); ++j) {
    expect_same_particle(s.p, order[j], d.particles, j, true);
    EXPECT_TRUE(same_bits(d.density[j], s.density[order[j]]));
    EXPECT_EQ(d.image[j], (std::array<int, 3>{0, 0, 0}));
  }
  for (size_t j = 1; j < d.particles.size(); ++j) EXPECT_LT(d.particles.id[j - 1], d.particles.id[j]);

  // Writing what was read gives the same bytes; an existing file is replaced.
  const std::string again = (test_dir() / "roundtrip2.data").string();
  write(again.substr(again.rfind('/') + 1), "old content\n");
  write_lammps_data(again, d, true);
  const DataFile d2 = read_lammps_data(again);
  write_lammps_data(path, d2, true);
  EXPECT_EQ(slurp(path), slurp(again));
}

TEST(LammpsData, ScalarDensityAndNoVelocities) {
  Sample s = make_sample(10);
  const std::string path = (test_dir() / "scalar.data").string();
  write_lammps_data(path, s.p, s.lo, s.hi, 2650.0, false);
  const DataFile d = read_lammps_data(path);
  EXPECT_FALSE(d.has_velocities);
  EXPECT_EQ(slurp(path).find("Velocities"), std::string::npos);
  const auto order = by_id(s.p);
  for (size_t j = 0; j < order.size(); ++j) {
    EXPECT_EQ(d.density[j], 2650.0);
    EXPECT_TRUE(same_bits(d.particles.radius[j], s.p.radius[order[j]]));
    const double r = s.p.radius[order[j]];
    EXPECT_DOUBLE_EQ(d.particles.mass[j], 2650.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    EXPECT_EQ(d.particles.velocity.x[j], 0.0);
    EXPECT_EQ(d.particles.angular_velocity.z[j], 0.0);
  }
}

TEST(LammpsData, ImageFlagsSurviveTheRoundTrip) {
  DataFile d = read_lammps_data(data_dir() + "lammps_write_data_sphere.data");
  const std::string path = (test_dir() / "images.data").string();
  write_lammps_data(path, d, true);
  const DataFile e = read_lammps_data(path);
  EXPECT_EQ(e.image, d.image);
  for (size_t i = 0; i < d.particles.size(); ++i) expect_same_particle(d.particles, i, e.particles, i, true);
}

// tests/data/lammps_write_data_sphere.data was written by LAMMPS (29 Sep 2021) itself,
// see lammps_write_data_sphere.in beside it.
TEST(LammpsData, ReadsWhatLammpsWriteDataWrites) {
  const DataFile d = read_lammps_data(data_dir() + "lammps_write_data_sphere.data");
  EXPECT_EQ(d.title.rfind("LAMMPS data file via write_data", 0), 0u) << d.title;
  EXPECT_EQ(d.atom_style, "sphere");
  EXPECT_EQ(d.atom_types, 2);
  EXPECT_TRUE(d.has_velocities);
  ASSERT_EQ(d.particles.size(), 20u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(d.lo[k], 0.0);
    EXPECT_EQ(d.hi[k], 2e-4);
  }
  const Particles& p = d.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(p.type[i], i < 12 ? 1 : 2);
    EXPECT_EQ(d.density[i], i < 12 ? 2500.0 : 2650.0);
    EXPECT_GE(2 * p.radius[i], 1.8e-5);
    EXPECT_LE(2 * p.radius[i], 2.2e-5);
    const bool shifted = p.id[i] == 3 || p.id[i] == 7 || p.id[i] == 11;
    EXPECT_EQ(d.image[i], shifted ? (std::array<int, 3>{2, -1, 0}) : (std::array<int, 3>{0, 0, 0}));
  }
  // Line 12 of the file and line 34 (the first Velocities line), as LAMMPS wrote them.
  EXPECT_EQ(p.radius[0], 0.5 * 2.1273674249649048e-05);
  EXPECT_EQ(p.position.x[0], 0.0001042864873559617);
  EXPECT_EQ(p.position.y[0], 0.00014299299164814548);
  EXPECT_EQ(p.position.z[0], 8.321063038111228e-05);
  const double r = p.radius[0];
  EXPECT_EQ(p.mass[0], 2500.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
  EXPECT_DOUBLE_EQ(p.inertia[0], 0.4 * p.mass[0] * r * r);
  EXPECT_EQ(p.velocity.x[0], 0.005384418964385986);
  EXPECT_EQ(p.velocity.y[0], 0.00428729772567749);
  EXPECT_EQ(p.velocity.z[0], -0.008050974607467652);
  EXPECT_EQ(p.angular_velocity.x[0], 85.41284799575806);
  EXPECT_EQ(p.angular_velocity.y[0], 46.40132188796997);
  EXPECT_EQ(p.angular_velocity.z[0], 60.875046253204346);
}

// The same particles after LIGGGHTS 3.8.0 read the LAMMPS file and wrote it back
// ('Atoms' without a style comment, %.16e numbers, density recomputed from the mass).
TEST(LammpsData, ReadsWhatLiggghtsWriteDataWrites) {
  const DataFile a = read_lammps_data(data_dir() + "lammps_write_data_sphere.data");
  const DataFile b = read_lammps_data(data_dir() + "liggghts_write_data_granular.data");
  EXPECT_EQ(b.atom_style, "");
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles.id[i], b.particles.id[i]);
    EXPECT_EQ(a.particles.type[i], b.particles.type[i]);
    EXPECT_EQ(a.particles.position.x[i], b.particles.position.x[i]);
    EXPECT_EQ(a.particles.position.z[i], b.particles.position.z[i]);
    EXPECT_EQ(a.particles.radius[i], b.particles.radius[i]);
    EXPECT_DOUBLE_EQ(a.particles.mass[i], b.particles.mass[i]);
    EXPECT_EQ(a.particles.angular_velocity.y[i], b.particles.angular_velocity.y[i]);
    EXPECT_EQ(a.image[i], b.image[i]);
  }
}

TEST(LammpsData, AcceptsCommentsBlankLinesAndZeroTopology) {
  const std::string text =
      "# title\n"
      "   # a comment line\n"
      "2 atoms   # trailing comment\n"
      "0 bonds\n"
      "0 bond types\n"
      "1 atom types\n"
      "\t-1 1 xlo xhi\n"
      "-1 1 ylo yhi\n"
      "-1 1 zlo zhi\r\n"
      "Masses\n\n1 1.0\n\n"
      "Atoms # granular\n"
      "2 1 0.1 1000 +0.5 0 0\n"
      "\n"
      "1 1 2.0E-1 1e3 -0.5 0 0 # comment\n"
      "Velocities # no style here\n"
      "2 1 2 3 4 5 6\n"
      "1 -1 -2 -3 -4 -5 -6\n";
  const DataFile d = read_lammps_data(write("comments.data", text));
  ASSERT_EQ(d.particles.size(), 2u);
  EXPECT_EQ(d.atom_style, "granular");
  EXPECT_EQ(d.particles.id[0], 1);
  EXPECT_EQ(d.particles.radius[0], 0.1);
  EXPECT_EQ(d.particles.position.x[0], -0.5);
  EXPECT_EQ(d.particles.velocity.x[0], -1.0);
  EXPECT_EQ(d.particles.angular_velocity.z[0], -6.0);
  EXPECT_EQ(d.particles.radius[1], 0.05);
  EXPECT_EQ(d.particles.position.x[1], 0.5);
  EXPECT_EQ(d.particles.velocity.y[1], 2.0);
  EXPECT_EQ(d.particles.angular_velocity.x[1], 4.0);
  EXPECT_EQ(d.lo[0], -1.0);
  EXPECT_EQ(d.hi[2], 1.0);
}

TEST(LammpsData, GoodFileIsGood) {
  // The baseline the error cases break.
  const DataFile d = read_lammps_data(write("good.data", kGood));
  EXPECT_EQ(d.particles.size(), 3u);
}

struct BadLine {
  int line;             // line of kGood to replace
  const char* text;     // the replacement (nullptr: remove the line)
  const char* expect;   // a part of the message
  int reported_line;    // the line the message must name (0: none)
};

void PrintTo(const BadLine& c, std::ostream* os) {
  *os << "line " << c.line << " -> '" << (c.text ? c.text : "(removed)") << "'";
}

class LammpsDataBadLine : public ::testing::TestWithParam<BadLine> {};

TEST_P(LammpsDataBadLine, IsRefusedWithFileLineTextAndExpectation) {
  const BadLine& c = GetParam();
  const std::string path = write("bad_" + std::to_string(c.line) + ".data", with_line(c.line, c.text));
  const std::string e = error_of([&] { read_lammps_data(path); });
  ASSERT_FALSE(e.empty()) << "accepted: " << (c.text ? c.text : "(removed)");
  EXPECT_EQ(e.rfind(path + ":", 0), 0u) << e;
  EXPECT_NE(e.find(c.expect), std::string::npos) << e;
  if (c.reported_line > 0) {
    EXPECT_EQ(e.rfind(path + ":" + std::to_string(c.reported_line) + ": '", 0), 0u) << e;
    if (c.text) {
      std::string t(c.text);
      t = t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
      EXPECT_NE(e.find(t), std::string::npos) << e;
    }
    EXPECT_NE(e.find("expected"), std::string::npos) << e;
  }
  EXPECT_EQ(e.back(), '.') << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LammpsDataBadLine,
    ::testing::Values(
        // header
        BadLine{3, "3 atomz", "a header line", 3}, BadLine{3, "three atoms", "whole number", 3},
        BadLine{3, "-3 atoms", "non-negative whole number", 3}, BadLine{3, "3.5 atoms", "whole number", 3},
        BadLine{4, "2 atom types extra", "a header line", 4}, BadLine{4, "x atom types", "whole number", 4},
        BadLine{6, "0 1e-4 xlo", "a header line", 6}, BadLine{6, "0 abc xlo xhi", "two numbers", 6},
        BadLine{6, "1e-4 0 xlo xhi", "xlo < xhi", 6}, BadLine{7, "0 0 ylo yhi", "ylo < yhi", 7},
        BadLine{8, "0 1e-4 zlo zhi\n0 0 0 xy xz yz", "orthogonal box", 9},
        BadLine{8, "0 1e-4 zlo zhi\n0 1e-4 zlo zhi", "single 'zlo zhi'", 9},
        BadLine{4, "2 atom types\n1 bonds", "'0 bonds'", 5}, BadLine{4, "2 atom types\n3 atoms", "single 'N atoms'", 5},
        BadLine{5, "1 2 3", "a header line", 5},
        // sections
        BadLine{10, "Atoms # atomic", "atom style 'atomic' is not supported", 10},
        BadLine{10, "Bonds", "Atoms, Velocities", 10}, BadLine{10, "atoms", "Atoms, Velocities", 10},
        BadLine{16, "Velocities extra", "Atoms, Velocities", 16},
        BadLine{15, "Atoms", "single Atoms section", 15},
        // atom lines
        BadLine{12, "1 1 2e-5 2500 1e-5 1e-5", "7 or 10 values", 12},
        BadLine{12, "1 1 2e-5 2500 1e-5 1e-5 1e-5 0 0", "7 or 10 values", 12},
        BadLine{12, "0 1 2e-5 2500 1e-5 1e-5 1e-5", "positive whole-number id", 12},
        BadLine{12, "-1 1 2e-5 2500 1e-5 1e-5 1e-5", "positive whole-number id", 12},
        BadLine{12, "1.0 1 2e-5 2500 1e-5 1e-5 1e-5", "positive whole-number id", 12},
        BadLine{12, "1 3 2e-5 2500 1e-5 1e-5 1e-5", "type from 1 to 2", 12},
        BadLine{12, "1 0 2e-5 2500 1e-5 1e-5 1e-5", "type from 1 to 2", 12},
        BadLine{12, "1 1 0 2500 1e-5 1e-5 1e-5", "positive diameter", 12},
        BadLine{12, "1 1 -2e-5 2500 1e-5 1e-5 1e-5", "positive diameter", 12},
        BadLine{12, "1 1 2e-5x 2500 1e-5 1e-5 1e-5", "positive diameter", 12},
        BadLine{12, "1 1 2e-5 0 1e-5 1e-5 1e-5", "positive density", 12},
        BadLine{12, "1 1 2e-5 -2500 1e-5 1e-5 1e-5", "positive density", 12},
        BadLine{12, "1 1 2e-5 2500 nan 1e-5 1e-5", "numbers for x y z", 12},
        BadLine{12, "1 1 2e-5 2500 1e-5 inf 1e-5", "numbers for x y z", 12},
        BadLine{12, "1 1 2e-5 2500 1e-5 1e-5 1e-5 0 1.5 0", "whole numbers for ix iy iz", 12},
        // velocity lines
        BadLine{18, "1 0 0 0 0 0", "7 values", 18}, BadLine{18, "1 0 0 0 0 0 0 0", "7 values", 18},
        BadLine{18, "a 0 0 0 0 0 0", "positive whole-number id", 18},
        BadLine{18, "1 0 0 0 0 0 x", "numbers for the velocities", 18},
        BadLine{19, "1 0 0 0 0 0 0", "each id once", 19}));

struct BadFile {
  std::string text;
  const char* expect;
};

void PrintTo(const BadFile& c, std::ostream* os) { *os << "expect '" << c.expect << "'"; }

class LammpsDataBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(LammpsDataBadFile, IsRefusedClearly) {
  const std::string path = write("badfile.data", GetParam().text);
  const std::string e = error_of([&] { read_lammps_data(path); });
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e.rfind(path + ":", 0), 0u) << e;
  EXPECT_NE(e.find(GetParam().expect), std::string::npos) << e;
  EXPECT_EQ(e.back(), '.') << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LammpsDataBadFile,
    ::testing::Values(
        BadFile{with_line(3, "4 atoms"), "has 3 atom lines but the header (line 3) says 4 atoms"},
        BadFile{with_line(3, "2 atoms"), "has 3 atom lines but the header (line 3) says 2 atoms"},
        BadFile{with_line(3, nullptr), "has no 'N atoms' line"},
        BadFile{with_line(4, nullptr), "no 'N atom types' line"},
        BadFile{with_line(8, nullptr), "no 'zlo zhi' line"},
        BadFile{with_line(13, "1 2 2e-5 2500 4e-5 1e-5 1e-5 0 0 0"),
                "atom id 1 appears twice in the Atoms section (lines 12 and 13)"},
        BadFile{with_line(20, nullptr), "Velocities section (line 16) has 2 lines"},
        BadFile{with_line(20, "4 0 0 0 0 0 0"), "names atom id 4, which the Atoms section does not have"},
        BadFile{"title\n3 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n", "there is no Atoms section"},
        BadFile{"title\n3 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\nVelocities\n"
                "1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n3 0 0 0 0 0 0\n",
                "there is no Atoms section"}));

TEST(LammpsData, MissingFileIsNamed) {
  const std::string e = error_of([] { read_lammps_data("/nonexistent/packing.data"); });
  EXPECT_NE(e.find("'/nonexistent/packing.data' cannot be read"), std::string::npos) << e;
}

TEST(LammpsData, WriterRefusesInconsistentInput) {
  const std::string path = (test_dir() / "refused.data").string();
  Sample s = make_sample(4);
  EXPECT_NE(error_of([&] { write_lammps_data(path, s.p, s.lo, s.hi, 0.0); }).find("density that is not positive"),
            std::string::npos);
  EXPECT_NE(error_of([&] { write_lammps_data(path, s.p, s.lo, s.hi, std::vector<double>(3, 2500.0)); })
                .find("3 densities given for 4 particles"),
            std::string::npos);
  const double bad_hi[3] = {s.hi[0], s.lo[1], s.hi[2]};
  EXPECT_NE(error_of([&] { write_lammps_data(path, s.p, s.lo, bad_hi, 2500.0); }).find("ylo < yhi"),
            std::string::npos);
  Particles dup = s.p;
  dup.id[2] = dup.id[0];
  EXPECT_NE(error_of([&] { write_lammps_data(path, dup, s.lo, s.hi, 2500.0); }).find("appears twice"),
            std::string::npos);
  Particles zero = s.p;
  zero.id[1] = 0;
  EXPECT_NE(error_of([&] { write_lammps_data(path, zero, s.lo, s.hi, 2500.0); }).find("ids must be positive"),
            std::string::npos);
  Particles type0 = s.p;
  type0.type[3] = 0;
  EXPECT_NE(error_of([&] { write_lammps_data(path, type0, s.lo, s.hi, 2500.0); }).find("types start at 1"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const std::string e =
      error_of<RunError>([&] { write_lammps_data("/nonexistent/dir/out.data", s.p, s.lo, s.hi, 2500.0); });
  EXPECT_NE(e.find("'/nonexistent/dir/out.data' cannot be written"), std::string::npos) << e;
}

// The written file is read by the real programs when they are installed (Debian 12:
// `apt-get install lammps liggghts`): each reads it and writes it back with its own
// write_data, and the particles come back unchanged.
namespace {
void check_peer(const std::string& exe, const std::string& style) {
  if (std::system(("command -v " + exe + " > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << exe << " is not installed";
  Sample s = make_sample(50);
  for (int k = 0; k < 3; ++k) {  // keep every particle inside the (fixed) box
    s.lo[k] = -2e-4;
    s.hi[k] = 4e-4;
  }
  const auto dir = test_dir();
  const std::string in = (dir / (exe + "_in.data")).string(), out = (dir / (exe + "_out.data")).string();
  write_lammps_data(in, s.p, s.lo, s.hi, s.density, true);
  const std::string script = (dir / (exe + ".in")).string();
  std::ofstream(script) << "units si\natom_style " << style
                        << "\natom_modify map array\nboundary f f f\nread_data " << in
                        << "\nwrite_data " << out << "\n";
  const std::string cmd = "cd " + dir.string() + " && " + exe + " -in " + script + " -log none -screen none";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const DataFile d = read_lammps_data(out);
  ASSERT_EQ(d.particles.size(), s.p.size());
  const auto order = by_id(s.p);
  for (size_t j = 0; j < order.size(); ++j) {
    const size_t i = order[j];
    EXPECT_EQ(d.particles.id[j], s.p.id[i]);
    EXPECT_EQ(d.particles.type[j], s.p.type[i]);
    EXPECT_EQ(d.particles.position.x[j], s.p.position.x[i]);
    EXPECT_EQ(d.particles.position.y[j], s.p.position.y[i]);
    EXPECT_EQ(d.particles.position.z[j], s.p.position.z[i]);
    EXPECT_EQ(d.particles.radius[j], s.p.radius[i]);
    EXPECT_NEAR(d.particles.mass[j], s.p.mass[i], 1e-14 * s.p.mass[i]);
    EXPECT_EQ(d.particles.velocity.x[j], s.p.velocity.x[i]);
    EXPECT_EQ(d.particles.angular_velocity.z[j], s.p.angular_velocity.z[i]);
  }
}
}  // namespace

TEST(LammpsData, LammpsReadsTheWrittenFile) { check_peer("lmp", "sphere"); }
TEST(LammpsData, LiggghtsReadsTheWrittenFile) { check_peer("liggghts", "granular"); }
