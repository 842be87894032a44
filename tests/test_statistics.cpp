// The statistics modules on small states whose answers are known exactly, the
// interactions CSV format, and the modules in a run: columns present when named,
// absent (and never computed) when not, and clear errors for bad lists.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "anchor.hpp"
#include "cli_runner.hpp"
#include "pendular/error.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/runner.hpp"
#include "pendular/statistics_set.hpp"
#include "statistics/directional_statistics.hpp"
#include "file_helpers.hpp"

using namespace pendular;
namespace fs = std::filesystem;

namespace {

const fs::path dir = test_support::fresh_temp_dir("pendular_statistics");

InteractionRecord pair_record(long i, long j, Vec3 xi, Vec3 xj, double r, Vec3 fc, Vec3 fw, bool contact) {
  InteractionRecord rec;
  rec.i = i;
  rec.j = j;
  rec.xi = xi;
  rec.xj = xj;
  rec.ri = rec.rj = r;
  rec.point = pair_point_of_action(xi, xj, r, r);
  rec.fc = fc;
  rec.fw = fw;
  rec.in_contact = contact;
  rec.bridge = fw[0] != 0 || fw[1] != 0 || fw[2] != 0;
  return rec;
}

// Pairs along +-x, +-y, +-z around a centre particle 0: contacts with a repulsive
// force f_n and bridges with an attractive force f_w on each.
InteractionState star(double fn_x, double fn_y, double fn_z, double fw) {
  InteractionState s;
  s.volume = 1e-12;
  s.particle_count = 7;
  const double r = 1e-5, d = 2 * r - 1e-8;
  const double fn[3] = {fn_x, fn_y, fn_z};
  long k = 1;
  for (int a = 0; a < 3; ++a)
    for (int sign : {1, -1}) {
      Vec3 xj{0, 0, 0};
      xj[a] = sign * d;
      Vec3 fc{0, 0, 0}, w{0, 0, 0};
      fc[a] = -sign * fn[a];  // on 0, pushed away from j
      w[a] = sign * fw;       // on 0, pulled toward j
      s.records.push_back(pair_record(0, k++, {0, 0, 0}, xj, r, fc, w, true));
    }
  return s;
}

StatisticsSet modules(const std::string& yaml) {
  return make_statistics_set(YAML::Load(yaml), "test.yaml", nullptr);
}

std::map<std::string, double> scalars(const InteractionState& s, const std::string& yaml) {
  const StatisticsSet set = modules(yaml);
  const auto res = set.compute(s);
  std::map<std::string, double> out;
  for (size_t k = 0; k < set.modules.size(); ++k) {
    const auto cols = set.modules[k]->columns();
    for (size_t c = 0; c < cols.size(); ++c) out[cols[c].name] = res[k].scalars[c];
  }
  return out;
}

}  // namespace

TEST(Statistics, IsotropicStarHasNoAnisotropyAndExactMeans) {
  const InteractionState s = star(2.0, 2.0, 2.0, 0.5);
  auto v = scalars(s, "[fabric, force-fabric, sff, independence]");
  EXPECT_NEAR(v["D_s_aniso"], 0.0, 1e-14);
  EXPECT_NEAR(v["G_sf_aniso"], 0.0, 1e-14);
  EXPECT_NEAR(v["f_cont0"], 2.0, 1e-12);   // repulsive: positive (DESIGN.md)
  EXPECT_NEAR(v["f_cap0"], -0.5, 1e-12);   // attractive: negative
  EXPECT_NEAR(v["v_cont0"], 1e-5 - 0.5e-8, 1e-17);
  EXPECT_NEAR(v["zeta_cont"], 1.0, 1e-12);
  // Eq. (11) is exact for this state, and so is its agreement with Eq. (4).
  EXPECT_NEAR(v["sff_p_error_pairs"], 0.0, 1e-12);
  EXPECT_NEAR(v["sff_p_cap_error"], 0.0, 1e-12);
}

// The directional samples and fits are made once per state and shared by the modules
// of a row (InteractionState::shared), and every module gives what it gives alone.
TEST(Statistics, ModulesShareOneSetOfDirectionalSamplesPerState) {
  const InteractionState s = star(2.0, 1.0, 3.0, 0.25);
  const auto& a = pendular::statistics::directional_samples(s);
  const auto& b = pendular::statistics::directional_samples(s);
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a.contact.size(), 12u);
  EXPECT_EQ(&pendular::statistics::directional_summary(s), &pendular::statistics::directional_summary(s));
  EXPECT_EQ(pendular::statistics::directional_summary(s).contact_samples, a.contact.size());
  // Each module on a fresh state (nothing shared) against all of them on one.
  auto together = scalars(star(2.0, 1.0, 3.0, 0.25), "[fabric, force-fabric, sff, independence]");
  for (const std::string m : {"fabric", "force-fabric", "sff", "independence"}) {
    const auto alone = scalars(star(2.0, 1.0, 3.0, 0.25), "[" + m + "]");
    ASSERT_FALSE(alone.empty()) << m;
    for (const auto& [name, value] : alone) {
      if (std::isnan(value))  // undefined here (no boundary stress): undefined together too
        EXPECT_TRUE(std::isnan(together.at(name))) << m << " " << name;
      else
        EXPECT_EQ(together.at(name), value) << m << " " << name;
    }
  }
}

TEST(Statistics, ContactsAlongOneAxisGiveTheExtremeDirectionTensor) {
  InteractionState s;
  s.volume = 1e-12;
  s.particle_count = 2;
  s.records.push_back(pair_record(0, 1, {0, 0, 0}, {0, 0, 1.9e-5}, 1e-5, {0, 0, -1}, {0, 0, 0}, true));
  const StatisticsSet set = modules("[fabric]");
  const auto res = set.compute(s);
  // N = e_z e_z, so D = 15/2 (N - I/3): D_zz = 5, D_xx = D_yy = -2.5 (Eq. 18).
  const auto& D = res[0].tensors[2];
  ASSERT_EQ(D.name, "D_s");
  EXPECT_NEAR(D.values[8], 5.0, 1e-12);
  EXPECT_NEAR(D.values[0], -2.5, 1e-12);
  EXPECT_NEAR(res[0].scalars[0], 7.5, 1e-12);
}

TEST(Statistics, StressOfOneContactIsTheBranchVectorTimesTheForce) {
  InteractionState s;
  s.volume = 2e-15;
  s.particle_count = 2;
  const double r = 1e-5, d = 1.98e-5, f = 3e-3;
  s.records.push_back(pair_record(0, 1, {0, 0, 0}, {d, 0, 0}, r, {-f, 0, 0}, {1e-4, 0, 0}, true));
  const StatisticsSet set = modules("[stress-decomposition]");
  const auto res = set.compute(s);
  const auto& contact = res[0].tensors[0].values;
  const auto& cap = res[0].tensors[1].values;
  // v from the contact point to each centre is d/2 long: sum = d f / V (compression positive).
  EXPECT_NEAR(contact[0], d * f / s.volume, 1e-9 * d * f / s.volume);
  EXPECT_NEAR(cap[0], -d * 1e-4 / s.volume, 1e-9 * d * 1e-4 / s.volume);
  EXPECT_EQ(contact[4], 0.0);
}

TEST(Statistics, CoordinationCountsRattlersWithFewerThanTwoContacts) {
  // A triangle 0-1-2 in contact, particle 3 touching 0 only (a rattler), particle 4
  // bridged to 1 without contact (a rattler with no contact at all).
  InteractionState s;
  s.volume = 1e-12;
  s.particle_count = 5;
  const double r = 1e-5;
  auto add = [&](long i, long j, bool contact) {
    s.records.push_back(pair_record(i, j, {0, 0, 0}, {1.99e-5, 0, 0}, r, {contact ? -1e-3 : 0, 0, 0}, {1e-5, 0, 0}, contact));
  };
  add(0, 1, true);
  add(1, 2, true);
  add(0, 2, true);
  add(0, 3, true);
  add(1, 4, false);
  auto v = scalars(s, "[coordination]");
  EXPECT_NEAR(v["omega_s"], 2.0 * 4 / 5, 1e-12);
  EXPECT_NEAR(v["omega_w"], 2.0 * 5 / 5, 1e-12);
  EXPECT_NEAR(v["rattler_fraction"], 2.0 / 5, 1e-12);
  EXPECT_NEAR(v["omega_s_nonrattler"], 2.0 * 3 / 3, 1e-12);
  EXPECT_NEAR(v["omega_w_nonrattler"], 2.0 * 3 / 3, 1e-12);
}

TEST(Statistics, ThirdRankTermVanishesWithoutFabricAnisotropy) {
  statistics::Tensor4 g{};
  // A symmetric traceless 3rd-rank part: its stress term needs D != 0 (Eq. 11 drops it).
  g[statistics::index4(2, 2, 2, 2)] = 0.4;
  g[statistics::index4(2, 2, 0, 0)] = g[statistics::index4(2, 0, 2, 0)] = g[statistics::index4(2, 0, 0, 2)] = -0.2;
  g[statistics::index4(2, 2, 1, 1)] = g[statistics::index4(2, 1, 2, 1)] = g[statistics::index4(2, 1, 1, 2)] = -0.2;
  const Tensor3 none = statistics::third_rank_stress(Tensor3{}, g, 100, 1e-5, 1.0, 1e-12);
  for (const auto& row : none)
    for (double x : row) EXPECT_NEAR(x, 0.0, 1e-6);
  Tensor3 D{};
  D[2][2] = 0.4;
  D[0][0] = D[1][1] = -0.2;
  const Tensor3 with = statistics::third_rank_stress(D, g, 100, 1e-5, 1.0, 1e-12);
  EXPECT_GT(std::fabs(with[2][2]), 1.0);
}

TEST(Statistics, InteractionsCsvRoundTrips) {
  InteractionState s = star(2.0, 1.0, 3.0, 0.25);
  s.boundary_stress = Tensor3{{{1e4, 0, 0}, {0, 1.1e4, 0}, {0, 0, 1.2e4}}};
  InteractionRecord wall;
  wall.i = 3;
  wall.j = -2;
  wall.xi = s.records[2].xj;  // particle 3 of the star: one centre per particle (the reader refuses two)
  wall.ri = 1e-5;
  wall.point = {wall.xi[0], wall.xi[1], wall.xi[2] + 1e-5};
  wall.fc = {0, 0, -1e-3};
  wall.in_contact = true;
  s.records.push_back(wall);
  fs::create_directories(dir);
  const std::string path = (dir / "state.csv").string();
  write_interactions_csv(path, s);
  const InteractionState back = read_interactions_csv(path);
  EXPECT_EQ(back.volume, s.volume);
  EXPECT_EQ(back.particle_count, 7);
  ASSERT_TRUE(back.boundary_stress.has_value());
  EXPECT_EQ((*back.boundary_stress)[2][2], 1.2e4);
  ASSERT_EQ(back.records.size(), s.records.size());
  for (size_t k = 0; k < s.records.size(); ++k) {
    EXPECT_EQ(back.records[k].j, s.records[k].j);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(back.records[k].fc[a], s.records[k].fc[a]);
      EXPECT_NEAR(back.records[k].point[a], s.records[k].point[a], 1e-20);
    }
  }
}

TEST(Statistics, InteractionsCsvErrorsNameTheFileAndWhatIsMissing) {
  fs::create_directories(dir);
  auto error_of = [&](const std::string& text) {
    const std::string path = (dir / "bad.csv").string();
    std::ofstream(path) << text;
    try {
      read_interactions_csv(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header = "i,j,xi,yi,zi,xj,yj,zj,ri,rj,in_contact,fcx,fcy,fcz,fwx,fwy,fwz\n";
  EXPECT_NE(error_of(header + "0,1,0,0,0,2e-5,0,0,1e-5,1e-5,1,0,0,0,0,0,0\n").find("# V = "), std::string::npos);
  EXPECT_NE(error_of("# V = 1e-12\ni,j,xi\n").find("lacks the column 'yi'"), std::string::npos);
  EXPECT_NE(error_of("# V = -1\n" + header).find("# V = '-1' is refused"), std::string::npos);
  EXPECT_NE(error_of("# V = 1e-12\n" + header + "0,-1,0,0,0,0,0,0,1e-5,0,1,0,0,1,0,0,0\n").find("px, py, pz"),
            std::string::npos);
  EXPECT_NE(error_of("# V = 1e-12\n" + header + "0,1,0,0,0,2e-5,0,0,1e-5,1e-5,1,x,0,0,0,0,0\n").find("fcx = 'x'"),
            std::string::npos);
}

namespace {
// A valid two-particle state (a contact along x, particle 2 bridged to 1) as
// interactions CSV text, with `extra` lines appended; px, py, pz empty on pair rows.
const std::string kCsvHeader = "i,j,xi,yi,zi,xj,yj,zj,ri,rj,in_contact,fcx,fcy,fcz,fwx,fwy,fwz,px,py,pz\n";
const std::string kPairRow = "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n";

std::string csv_error(const std::string& text) {
  fs::create_directories(dir);
  const std::string path = (dir / "input.csv").string();
  std::ofstream(path) << text;
  try {
    read_interactions_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Statistics, InteractionsCsvKeepsATrailingEmptyCell) {
  // Before the fix getline dropped the last empty field: "has 19 cells, the header 20".
  EXPECT_EQ(csv_error("# V = 1e-12\n# N = 2\n" + kCsvHeader + kPairRow), "");
  // A cell too many is refused as one too few is.
  EXPECT_NE(csv_error("# V = 1e-12\n" + kCsvHeader + "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,,\n")
                .find(":3: has 21 cells, the header 20"),
            std::string::npos);
}

// Every case names the file and line, the value, and what is allowed; each was
// accepted (exit 0) before.
TEST(Statistics, InteractionsCsvRefusesWhatHasNoMeaning) {
  const std::string head = "# V = 1e-12\n" + kCsvHeader;
  const std::string pair = "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {head, "input.csv:2: the file holds a header and no interaction rows"},
      {head + "3,3,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", ":3: i = j = 3 pairs a particle with itself"},
      {head + "0,1,0,0,0,0,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", ":3: particles 0 and 1 have the same centre"},
      {head + "0.5,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", ":3: i = '0.5' is refused; allowed: a whole"},
      {head + "0,1e30,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", ":3: j = '1e30' is refused; allowed: a whole"},
      {head + "-1e30,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", ":3: i = '-1e30' is refused"},
      {"# V = 1e-13abc\n" + kCsvHeader + pair, ":1: # V = '1e-13abc' is refused"},
      {"# V = 1e-12\n# N = 2x\n" + kCsvHeader + pair, ":2: # N = '2x' is refused"},
      {"# V = 1e-12\n# N = 2.5\n" + kCsvHeader + pair, ":2: # N = '2.5' is refused"},
      {"# V = 1e-12\n# V = 2e-12\n" + kCsvHeader + pair, ":2: '# V = ' is given again (first at line 1)"},
      {"# V = 1e-12\n# boundary_stress = 1 2 3 4\n" + kCsvHeader + pair, ":2: # boundary_stress = '1 2 3 4' is refused"},
      {"# V = 1e-12\n# N = 1\n" + kCsvHeader + pair, ":4: j = '1' is refused; allowed: a whole particle index 0 <= index < N"},
      {head + pair + "# N = 1\n", ":3: the particle index 1 is refused; allowed: indices below # N = 1 (line 4)"},
      {head + "0,5,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n",
       ":3: the particle index 5 is refused: without a '# N = <particles>' line N is the 2 distinct indices"},
      {"# V = 1e-12\ni,j,xi,yi,zi,xj,yj,zj,ri,rj,in_contact,fcx,fcy,fcz,fwx,fwy,fwz,fcx\n",
       ":2: the header names the column 'fcx' twice"},
      {head + pair + "1,0,1.99e-5,0,0,0,0,0,1e-5,1e-5,1,1e-3,0,0,0,0,0,,,\n",
       ":4: the interaction 1-0 is listed again (first at line 3)"},
      {head + "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,2,-1e-3,0,0,0,0,0,,,\n", ":3: in_contact = '2' is refused; allowed: 0 or 1"},
      {head + "0,-1,0,0,0,,,,1e-5,,1,0,0,1e-3,0,0,0,0,0,0\n", ":3: the wall contact of particle 0 acts at its centre"},
      {head + "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,nan,0,0,0,0,0,,,\n", ":3: fcx = 'nan' is refused; allowed: a finite number"},
  };
  for (const Case& c : cases) {
    const std::string e = csv_error(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in '" << e << "' for\n" << c.text;
    EXPECT_EQ(e.find("-9223372036854775808"), std::string::npos) << e;
  }
  // Through the program, as a user meets them: exit 2 and the sentence on stderr.
  for (const Case& c : {cases[0], cases[4], cases[6]}) {
    std::ofstream(dir / "input.csv") << c.text;
    const auto r = test_support::run_pendular("sff " + (dir / "input.csv").string());
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
}

TEST(Statistics, WallCapillaryForcesAreCountedInEq4) {
  // Walls are dry in the paper and in Pendular, but another code's state may hold a
  // capillary force on a wall row: Eq. (4) counts it (it was dropped before).
  fs::create_directories(dir);
  std::ofstream(dir / "wet_wall.csv") << "# V = 1e-12\n# N = 2\n" + kCsvHeader + kPairRow +
                                             "1,-6,1.99e-5,0,0,,,,1e-5,,0,0,0,0,0,0,-2e-4,1.99e-5,0,1.1e-5\n";
  const InteractionState s = read_interactions_csv((dir / "wet_wall.csv").string());
  const StressParts parts = stress_parts(s);
  // v = centre - point = (0, 0, -1.1e-5), f = (0, 0, -2e-4): sigma_zz = 2.2e-9 / V.
  const double szz = 1.1e-5 * 2e-4 / 1e-12;
  EXPECT_NEAR(parts.capillary_walls[2][2], szz, 1e-9 * szz);
  EXPECT_NEAR(parts.capillary[2][2], szz, 1e-9 * szz);
  EXPECT_NEAR(parts.total()[2][2], szz, 1e-9 * szz);
  EXPECT_EQ(parts.pairs()[2][2], 0.0);  // the pair statistics see pairs only
  auto v = scalars(s, "[stress-decomposition]");
  EXPECT_NEAR(v["p_capillary"], szz / 3, 1e-9 * szz);
  EXPECT_NEAR(v["p_capillary_walls"], szz / 3, 1e-9 * szz);
}

// Principal values and directions against tensors built from a known decomposition.
TEST(Statistics, PrincipalAxesOfHandMadeTensors) {
  {
    const PrincipalAxes a = principal_axes(Tensor3{{{1, 0, 0}, {0, 3, 0}, {0, 0, 2}}});
    EXPECT_NEAR(a.values[0], 3, 1e-14);
    EXPECT_NEAR(a.values[1], 2, 1e-14);
    EXPECT_NEAR(a.values[2], 1, 1e-14);
    EXPECT_NEAR(a.directions[0][1], 1, 1e-14);  // y, z, x
    EXPECT_NEAR(a.directions[1][2], 1, 1e-14);
    EXPECT_NEAR(a.directions[2][0], 1, 1e-14);
    EXPECT_NEAR(major_angle_from_z_deg(a), 90.0, 1e-12);
  }
  // T = sum lambda_k q_k q_k^T, the q_k rotated 30 deg about y, plus an antisymmetric
  // part that the principal axes (of the symmetric part) must ignore.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const Vec3 q[3] = {{s, 0, c}, {0, 1, 0}, {c, 0, -s}};
  const double lambda[3] = {5e4, 2e4, -1e4};
  Tensor3 t{};
  for (int k = 0; k < 3; ++k) t = sum(t, scaled(outer(q[k], q[k]), lambda[k]));
  t[0][1] += 7e3;
  t[1][0] -= 7e3;
  t[0][2] += 3e3;
  t[2][0] -= 3e3;
  const PrincipalAxes a = principal_axes(t);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.values[k], lambda[k], 1e-10 * 5e4) << k;
    // Signed with z >= 0 (then y): q_3 has z < 0, so it comes back negated.
    const double sign = k == 2 ? -1.0 : 1.0;
    for (int m = 0; m < 3; ++m) EXPECT_NEAR(a.directions[k][m], sign * q[k][m], 1e-12) << k << " " << m;
  }
  EXPECT_NEAR(major_angle_from_z_deg(a), 30.0, 1e-9);
  // Isotropic: no major direction.
  EXPECT_TRUE(std::isnan(major_angle_from_z_deg(principal_axes(scaled(outer({1, 0, 0}, {1, 0, 0}), 0.0)))));
  const Tensor3 iso{{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}}};
  EXPECT_TRUE(std::isnan(major_angle_from_z_deg(principal_axes(iso))));
  // The Eigen products against the index definition (A B^T)_ij = A_im B_jm.
  const Tensor3 A{{{1, 2, 3}, {4, 5, 6}, {7, 8, 10}}}, B{{{2, 0, 1}, {1, 3, 0}, {0, 1, 4}}};
  const Tensor3 AB = times_transposed(A, B), At = transposed(A), S = symmetric_part(A);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double e = 0.0;
      for (int m = 0; m < 3; ++m) e += A[i][m] * B[j][m];
      EXPECT_DOUBLE_EQ(AB[i][j], e);
      EXPECT_EQ(At[i][j], A[j][i]);
      EXPECT_DOUBLE_EQ(S[i][j], 0.5 * (A[i][j] + A[j][i]));
    }
  EXPECT_DOUBLE_EQ(quadratic_form(A, {1, 2, 0}), 1 + 2 * 2 + 2 * 4 + 4 * 5);
}

TEST(Statistics, PrincipalValuesReachTheOutputs) {
  // Contacts along z carry 3x the force of those along x and y: the total stress is
  // diagonal with its major value along z; D^s is isotropic (one contact per axis
  // direction), G^sf is diagonal with its major value along z.
  const InteractionState s = star(1.0, 1.0, 3.0, 0.0);
  const StatisticsSet set = modules("[stress-decomposition, fabric, force-fabric]");
  const auto res = set.compute(s);
  auto v = scalars(s, "[stress-decomposition, fabric, force-fabric]");
  const StressParts parts = stress_parts(s);
  EXPECT_NEAR(v["sigma_1"], parts.total()[2][2], 1e-9 * parts.total()[2][2]);
  EXPECT_NEAR(v["sigma_2"], parts.total()[0][0], 1e-9 * parts.total()[2][2]);
  EXPECT_NEAR(v["sigma_3"], parts.total()[1][1], 1e-9 * parts.total()[2][2]);
  EXPECT_NEAR(v["sigma_1_angle_z"], 0.0, 1e-6);
  EXPECT_NEAR(v["sigma_contact_1"], v["sigma_1"], 1e-9 * v["sigma_1"]);
  EXPECT_EQ(v["sigma_capillary_1"], 0.0);
  EXPECT_NEAR(v["D_s_1"], 0.0, 1e-12);
  EXPECT_GT(v["G_sf_sym_1"], v["G_sf_sym_2"] + 0.1);
  bool directions = false;
  for (const auto& r : res)
    for (const auto& t : r.tensors)
      if (t.name == "sigma_principal_directions") {
        directions = true;
        EXPECT_NEAR(t.values[2], 1.0, 1e-12);  // row 0 (the major direction) is e_z
      }
  EXPECT_TRUE(directions);
  // The timeseries columns: the principal values of the total stress and the angle.
  const auto h = set.headers(true);
  for (const char* c : {"sigma_1 [Pa]", "sigma_2 [Pa]", "sigma_3 [Pa]", "sigma_1_angle_z [deg]"})
    EXPECT_NE(std::find(h.begin(), h.end(), c), h.end()) << c;
  EXPECT_EQ(std::find(h.begin(), h.end(), "D_s_1"), h.end());  // JSON only
  const std::string json = set.json(s, res);
  for (const char* k : {"\"sigma_capillary_principal_directions\"", "\"D_s_principal_directions\"", "\"G_sf_sym_1\"",
                        "\"G_sf_sym_principal_directions\""})
    EXPECT_NE(json.find(k), std::string::npos) << k;
}

TEST(Statistics, BadModuleListsAreRefusedNamingThePath) {
  auto error_of = [](const std::string& yaml) {
    try {
      modules(yaml);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("[fabrik]").find("fabrik"), std::string::npos);
  EXPECT_NE(error_of("[fabric, fabric]").find("named twice"), std::string::npos);
  EXPECT_NE(error_of("[{type: independence, bands: 0}]").find("statistics[0].bands"), std::string::npos);
  EXPECT_NE(error_of("fabric").find("must be a list"), std::string::npos);
  EXPECT_NE(error_of("[{type: sff, every: 0}]").find("statistics[0].every = '0' is refused"), std::string::npos);
}

namespace {
std::string run_scene_text(const std::string& statistics) {
  return "particles:\n  generate: {count: 200, solid_fraction: 0.45, initial_scale: 0.6, seed: 5}\n"
         "bridge: {model: tabulated, points: 32}\ncapillary: {suction: 50 kPa}\nthreads: 1\n" +
         statistics +
         "stages:\n"
         "  - {type: radius-expansion, growth_steps: 2000, relax_steps: 500}\n"
         "  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 3000, friction_after: 0.5,\n"
         "     stress_tolerance: 0.1, unbalanced_force_tolerance: 0.3, kinetic_energy_tolerance: 1e-2,\n"
         "     check_interval: 200, hold_samples: 1, max_steps: 10000}\n"
         "  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 400, max_axial_strain: 0.004}\n"
         "output: {sample_interval: 500, checkpoint_seconds: 0}\n";
}
std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string l;
  std::getline(in, l);
  return l;
}
}  // namespace

TEST(Statistics, NamedModulesWriteColumnsAndSnapshotsAndUnnamedOnesNothing) {
  fs::create_directories(dir);
  std::ofstream(dir / "with.yaml") << run_scene_text("statistics: [fabric, {type: independence, bands: 8, sectors: 16, every: 2}, sff]\n");
  std::ofstream(dir / "without.yaml") << run_scene_text("");
  RunOptions a;
  a.config = (dir / "with.yaml").string();
  a.out_dir = (dir / "with").string();
  ASSERT_TRUE(run_scene(a));
  RunOptions b = a;
  b.config = (dir / "without.yaml").string();
  b.out_dir = (dir / "without").string();
  ASSERT_TRUE(run_scene(b));
  const std::string with = first_line(dir / "with" / "timeseries.csv"), without = first_line(dir / "without" / "timeseries.csv");
  for (const char* c : {"D_s_aniso", "D_w_aniso", "zeta_cont", "zeta_cap", "sff_p [Pa]", "sff_q [Pa]", "sff_p_error"})
    EXPECT_NE(with.find(c), std::string::npos) << c;
  EXPECT_EQ(without.find("zeta"), std::string::npos);
  EXPECT_EQ(with.substr(0, without.size()), without);  // the base columns come first, unchanged
  // Snapshots: the saved state for `pendular sff` always; the tensors only when named.
  bool json = false, csv = false, json_without = false;
  for (const auto& e : fs::directory_iterator(dir / "with" / "snapshots")) {
    json = json || e.path().string().find("_statistics.json") != std::string::npos;
    csv = csv || e.path().string().find("_interactions.csv") != std::string::npos;
  }
  for (const auto& e : fs::directory_iterator(dir / "without" / "snapshots"))
    json_without = json_without || e.path().string().find("_statistics.json") != std::string::npos;
  EXPECT_TRUE(json);
  EXPECT_TRUE(csv);
  EXPECT_FALSE(json_without);
  const YAML::Node resolved = YAML::LoadFile((dir / "with" / "config.resolved.yaml").string());
  EXPECT_EQ(resolved["statistics"][1]["bands"].as<int>(), 8);
  EXPECT_EQ(resolved["statistics"][1]["every"].as<int>(), 2);
  // `every: 2`: zeta on rows 0, 2, 4, ... only; fabric on every row.
  {
    std::ifstream in(dir / "with" / "timeseries.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> h;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) h.push_back(c);
    const size_t zeta = std::find(h.begin(), h.end(), "zeta_cont") - h.begin();
    const size_t ds = std::find(h.begin(), h.end(), "D_s_aniso") - h.begin();
    ASSERT_LT(zeta, h.size());
    for (int row = 0; row < 6 && std::getline(in, line); ++row) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
      c.resize(h.size());
      EXPECT_EQ(c[zeta].empty(), row % 2 == 1) << "row " << row;
      EXPECT_FALSE(c[ds].empty());
    }
  }
  EXPECT_FALSE(YAML::LoadFile((dir / "without" / "config.resolved.yaml").string())["statistics"]);

  // `pendular sff` on the run directory: every name of the contract in --json.
  const auto r = test_support::run_pendular("sff " + (dir / "without").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  for (const char* k : {"stress_contact", "stress_capillary", "p", "q", "omega_s", "omega_w", "D_s", "D_w", "G_sf",
                        "f_cont0", "f_cap0", "zeta_cont", "zeta_cap", "sff_p", "sff_q", "G_sf3", "sff_p_third_rank"})
    EXPECT_TRUE(j[k]) << k;
  EXPECT_GT(j["f_cont0"].as<double>(), 0.0);
  EXPECT_LT(j["f_cap0"].as<double>(), 0.0);
  EXPECT_EQ(j["stress_contact"].size(), 3u);
  // The plots of Figs. 6-20 from the same run directory, by the documented command.
  if (fs::exists("/usr/bin/python3")) {
    const std::string cmd = std::string("/usr/bin/python3 ") + PENDULAR_SOURCE_DIR + "/scripts/plot_statistics.py " +
                            (dir / "figs").string() + " " + (dir / "with").string() + " > /dev/null 2>&1";
    if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0) {
      EXPECT_EQ(std::system(cmd.c_str()), 0);
      for (const char* f : {"fig06_independence.png", "fig08_sff_stress.png", "fig16_fabric_anisotropy.png"})
        EXPECT_TRUE(fs::exists(dir / "figs" / f)) << f;
    }
  }
  const auto bad = test_support::run_pendular("sff " + (dir / "nowhere").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("does not exist"), std::string::npos);
}

TEST(Statistics, LiggghtsPairDumpConvertsToAnInteractionsCsv) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  fs::create_directories(dir);
  // Two touching spheres along x (ids 7 and 3), in a 1e-4 m box; the force on 7 from 3.
  std::ofstream(dir / "two.data") << test_support::sphere_data("1e-4", 2,
                                                               "7 1 2e-5 2500 3e-5 5e-5 5e-5 0 0 0\n"
                                                               "3 1 2e-5 2500 4.99e-5 5e-5 5e-5 0 0 0\n",
                                                               "7 0 0 0 0 0 0\n3 0 0 0 0 0 0\n");
  std::ofstream(dir / "two.dump") << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS ff ff ff\n0 1e-4\n0 1e-4\n"
                                     "0 1e-4\nITEM: ENTRIES c_fc[1] c_fc[2] c_fc[3] c_fc[4] c_fc[5] c_fc[6] c_fc[7] c_fc[8] "
                                     "c_fc[9] c_fc[10] c_fc[11] c_fc[12]\n"
                                     "3e-5 5e-5 5e-5 4.99e-5 5e-5 5e-5 7 3 0 -2e-3 0 0\n";
  const std::string cmd = std::string("/usr/bin/python3 ") + PENDULAR_SOURCE_DIR +
                          "/scripts/liggghts_pair_dump_to_interactions.py " + (dir / "two.dump").string() + " " +
                          (dir / "two.data").string() + " " + (dir / "two.csv").string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const InteractionState s = read_interactions_csv((dir / "two.csv").string());
  EXPECT_EQ(s.particle_count, 2);
  EXPECT_NEAR(s.volume, 1e-12, 1e-24);
  ASSERT_EQ(s.records.size(), 1u);
  EXPECT_EQ(s.records[0].i, 0);  // ids become indices in the data file's order
  EXPECT_EQ(s.records[0].j, 1);
  EXPECT_DOUBLE_EQ(s.records[0].ri, 1e-5);
  EXPECT_TRUE(s.records[0].in_contact);
  EXPECT_FALSE(s.records[0].bridge);
  // sigma_xx = (x_i - x_j) f_x / V = (-1.99e-5)(-2e-3) / 1e-12 Pa.
  const StatisticsSet set = modules("[stress-decomposition]");
  EXPECT_NEAR(set.compute(s)[0].tensors[2].values[0], 1.99e-5 * 2e-3 / 1e-12, 1e-6);
}

// Audit 21, item 6: a '# key = value' line is one of the known keys or refused; before,
// '# n = 1000' left N at the distinct indices and '# boundary-stress' dropped the
// boundary stress, both with exit 0.
TEST(Statistics, InteractionsCsvRefusesUnknownHeaderKeys) {
  const std::string tail = kCsvHeader + kPairRow;
  const std::string allowed = "allowed: the keys V, N and boundary_stress";
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"# V = 1e-12\n# n = 1000\n" + tail, ":2: '# n = 1000' names the unknown key 'n'; " + allowed},
           {"# V = 1e-12\n# boundary-stress = 1 2 3\n" + tail, ":2: '# boundary-stress = 1 2 3' names the unknown key"},
           {"# foo = 3\n# V = 1e-12\n" + tail, ":1: '# foo = 3' names the unknown key 'foo'; " + allowed},
           {"# v = 1e-12\n" + tail, ":1: '# v = 1e-12' names the unknown key 'v'"}}) {
    const std::string e = csv_error(text);
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in '" << e << "'";
  }
  // Free text stays free: a comment without '=', or one whose text before its first
  // '=' is not one word (a converter's line naming a study case's folder).
  EXPECT_EQ(csv_error("# Pendular interactions\n# V=1e-12\n# converted from cases/friction=0.3/dump\n" + tail), "");
}

// Audit 21, item 7: one centre and one radius per particle, whichever row names it.
TEST(Statistics, InteractionsCsvRefusesTwoCentresOrRadiiForOneParticle) {
  const std::string head = "# V = 1e-12\n" + kCsvHeader;
  // Particle 1 at (1.99e-5, 0, 0) in the first row.
  const std::string moved = "1,2,5e-5,0,0,6.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n";
  const std::string grown = "1,2,1.99e-5,0,0,4.99e-5,0,0,2e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n";
  const std::string wall = "1,-3,3e-5,0,0,,,,1e-5,,1,-1e-3,0,0,0,0,0,4e-5,0,0\n";
  EXPECT_NE(csv_error(head + kPairRow + moved)
                .find(":4: particle 1 has the centre (5e-05, 0, 0) m and the radius 1e-05 m here but (1.99e-05, 0, 0) m "
                      "and 1e-05 m at line 3; allowed: one centre and one radius per particle"),
            std::string::npos);
  EXPECT_NE(csv_error(head + kPairRow + grown).find(":4: particle 1 has the centre (1.99e-05, 0, 0) m and the radius 2e-05 m"),
            std::string::npos);
  EXPECT_NE(csv_error(head + kPairRow + wall).find(":4: particle 1 has the centre (3e-05, 0, 0) m"), std::string::npos);
  // The same centre recomputed by a converter (x_i + d, rounded) is one centre.
  const double x1 = 1.99e-5 * (1 + 1e-15);
  char row[200];
  std::snprintf(row, sizeof row, "1,2,%.17g,0,0,4.99e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n", x1);
  EXPECT_EQ(csv_error(head + kPairRow + row), "");
}

// Audit 21, item 7: a flag that the row's own force or geometry contradicts is said
// once, with the count and the first line (the numbers are computed as flagged).
TEST(Statistics, InteractionsCsvWarnsOnceAboutContradictedContactFlags) {
  fs::create_directories(dir);
  // Rows 4-6: in_contact = 0 with a contact force (row 4 overlaps, row 6 has a gap);
  // row 7: in_contact = 1 at a gap of 1e-7 m.
  std::ofstream(dir / "flags.csv") << "# V = 1e-12\n" + kCsvHeader + kPairRow +
                                          "1,2,1.99e-5,0,0,3.98e-5,0,0,1e-5,1e-5,0,-1e-3,0,0,0,0,0,,,\n"
                                          "2,3,3.98e-5,0,0,5.97e-5,0,0,1e-5,1e-5,0,0,-1e-3,0,0,0,0,,,\n"
                                          "3,4,5.97e-5,0,0,7.99e-5,0,0,1e-5,1e-5,0,-1e-3,0,0,0,0,0,,,\n"
                                          "4,5,7.99e-5,0,0,10.01e-5,0,0,1e-5,1e-5,1,-1e-3,0,0,0,0,0,,,\n";
  const auto r = test_support::run_pendular("sff --json " + (dir / "flags.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto count = [&](const std::string& needle) {
    size_t n = 0;
    for (size_t at = 0; (at = r.err.find(needle, at)) != std::string::npos; ++at) ++n;
    return n;
  };
  EXPECT_EQ(count("in_contact flag that"), 2u) << r.err;
  EXPECT_NE(r.err.find("flags.csv:4: 3 rows with an in_contact flag that their force or geometry contradicts (the first: "
                       "in_contact = 0 with the contact force (-0.001, 0, 0) N): Eq. (4) counts the contact force"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("flags.csv:7: 1 row with an in_contact flag that its force or geometry contradicts (the first: "
                       "in_contact = 1 at the gap 1"),
            std::string::npos)
      << r.err;
  // A state Pendular wrote (contacts flagged by D < 0, exact centres) says nothing.
  write_interactions_csv((dir / "own.csv").string(), star(2.0, 1.0, 3.0, 0.25));
  const auto own = test_support::run_pendular("sff --json " + (dir / "own.csv").string());
  EXPECT_EQ(own.exit_code, 0);
  EXPECT_EQ(own.err, "");
}

// Audit 21, item 7: finite forces whose stress overflows are refused (exit 2) naming the
// row; before, `--json` wrote "p": null and the text "inf", with exit 0.
TEST(Statistics, InteractionsCsvRefusesAStressThatOverflows) {
  const std::string head = "# V = 1e-12\n" + kCsvHeader;
  const std::string expected = "the stress of Eq. (4) (v f / V summed up to this row) overflows the largest number";
  EXPECT_NE(csv_error(head + "0,1,0,0,0,1.99e-5,0,0,1e-5,1e-5,1,-1e308,0,0,0,0,0,,,\n").find(":3: " + expected),
            std::string::npos);
  // Each row's term is finite (9.95e-6 m x 1e300 N / 1e-12 m^3 = 1e307 Pa, twice per row); their sum is not.
  std::string rows;
  for (int k = 0; k < 12; ++k) {
    char row[200];
    std::snprintf(row, sizeof row, "%d,%d,%g,0,0,%g,0,0,1e-5,1e-5,1,-1e300,0,0,0,0,0,,,\n", 2 * k, 2 * k + 1, 1e-4 * k,
                  1e-4 * k + 1.99e-5);
    rows += row;
  }
  const std::string e = csv_error(head + rows);
  EXPECT_NE(e.find(expected), std::string::npos) << e;
  EXPECT_EQ(e.find(":3: "), std::string::npos) << e;  // not the first row: the row where the sum overflows
  std::ofstream(dir / "input.csv") << head + rows;
  const auto r = test_support::run_pendular("sff --json " + (dir / "input.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
}

namespace {
// Audit 21's E_neg_density: 9 contacts along z, 1 along x, F = 1e-3 N each: N_s =
// diag(0.1, 0, 0.9), D_s = diag(-1.75, -2.5, 4.25), so 1 + D:nn = -0.75 at the x samples.
InteractionState negative_density_state() {
  return read_interactions_csv(std::string(PENDULAR_SOURCE_DIR) + "/tests/bad_inputs/sff_negative_density.csv");
}
}  // namespace

// Audit 21, item 5: the density cap of Eqs. (21)/(24) is counted, its minimum reported,
// and said on the log once per run; states above the cap are untouched.
TEST(Statistics, DensityCapIsCountedReportedAndSaidOnce) {
  const InteractionState s = negative_density_state();
  auto v = scalars(s, "[force-fabric]");
  EXPECT_EQ(v["K_sf_capped_samples"], 2.0);  // the two samples of the x contact
  EXPECT_NEAR(v["E_s_min"], 1.0 - 2.5, 1e-12);  // 1 + the smallest eigenvalue of D_s (along y)
  EXPECT_EQ(v["K_wf_capped_samples"], 0.0);
  EXPECT_TRUE(std::isnan(v["E_w_min"]));  // no bridges: no density
  // The documented floor, as the README states it: (1/10)(9 F / 5.25 + F / 0.05).
  EXPECT_NEAR(v["f_cont0"], 0.1 * (9 * 1e-3 / 5.25 + 1e-3 / statistics::kMinimumDensity), 1e-15);
  // An isotropic state: E_s_min = 1, nothing capped, nothing said.
  const InteractionState iso = star(1.0, 1.0, 1.0, 0.0);
  auto w = scalars(iso, "[force-fabric]");
  EXPECT_NEAR(w["E_s_min"], 1.0, 1e-12);
  EXPECT_EQ(w["K_sf_capped_samples"], 0.0);
  std::atomic<bool> said{false};
  EXPECT_FALSE(statistics::warn_if_density_capped(iso, said));
  // Once per flag (a module's: the rows of one run), and once per state (two modules).
  const InteractionState row = negative_density_state();  // not yet seen by a module
  EXPECT_TRUE(statistics::warn_if_density_capped(row, said));
  std::atomic<bool> other{false};
  EXPECT_FALSE(statistics::warn_if_density_capped(row, other));  // the same state, the other module
  EXPECT_FALSE(statistics::warn_if_density_capped(negative_density_state(), said));  // the next row
  // Through the program, with force-fabric and sff both computed: one warning.
  const auto r = test_support::run_pendular(std::string("sff --json ") + PENDULAR_SOURCE_DIR +
                                            "/tests/bad_inputs/sff_negative_density.csv");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("E_s_min = -1.5 (negative there) and 2 of 20 samples of K^sf and K^sv"), std::string::npos) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  EXPECT_EQ(j["K_sf_capped_samples"].as<double>(), 2.0);
  EXPECT_NEAR(j["E_s_min"].as<double>(), -1.5, 1e-12);
}

// Audit 21, item 8: what no sample defines is null in JSON, an empty cell in
// timeseries.csv, 'undefined' in sff's text and absent from the VTU field data; never 0.
TEST(Statistics, UndefinedQuantitiesAreNullNotZero) {
  const double r = 1e-5, d = 2 * r - 1e-7;
  InteractionState contact_only;  // one contact along z, no bridges: both particles rattlers
  contact_only.volume = 1e-12;
  contact_only.particle_count = 2;
  contact_only.records.push_back(pair_record(0, 1, {0, 0, 0}, {0, 0, d}, r, {0, 0, -1e-3}, {0, 0, 0}, true));
  InteractionState bridge_only = contact_only;  // one bridge, no contacts
  bridge_only.records[0] = pair_record(0, 1, {0, 0, 0}, {0, 0, 2 * r + 1e-6}, r, {0, 0, 0}, {0, 0, 1e-6}, false);
  const StatisticsSet set = modules("[stress-decomposition, coordination, fabric, force-fabric, independence, sff]");
  auto json_of = [&](const InteractionState& s) { return nlohmann::json::parse(set.json(s, set.compute(s))); };
  auto tensor_names = [&](const InteractionState& s) {
    std::set<std::string> names;
    for (const auto& t : set.tensors(set.compute(s))) names.insert(t.name);
    return names;
  };
  {
    const auto j = json_of(contact_only);
    for (const char* k : {"D_w_1", "D_w_2", "D_w_3", "N_w", "D_w", "G_wf", "G_wv", "DG_w", "D_w_principal_directions",
                          "omega_s_nonrattler", "omega_w_nonrattler", "E_w_min"})
      EXPECT_TRUE(j.at(k).is_null()) << k << " = " << j.at(k);
    for (const char* k : {"D_s", "G_sf", "K_sf", "G_sf_sym_1", "f_cont0"}) EXPECT_FALSE(j.at(k).is_null()) << k;
    const auto names = tensor_names(contact_only);
    EXPECT_EQ(names.count("D_w"), 0u);  // VTK's ASCII reader has no NaN
    EXPECT_EQ(names.count("D_s"), 1u);
    // timeseries.csv: the non-rattler coordination cells are empty.
    const auto headers = set.headers(true);
    const auto cells = set.row_cells(contact_only, 0, true);
    ASSERT_EQ(headers.size(), cells.size());
    for (const char* h : {"omega_s_nonrattler", "omega_w_nonrattler"}) {
      const size_t k = std::find(headers.begin(), headers.end(), h) - headers.begin();
      ASSERT_LT(k, headers.size()) << h;
      EXPECT_EQ(cells[k], "") << h;
    }
  }
  {
    const auto j = json_of(bridge_only);
    for (const char* k : {"G_sf_sym_1", "G_sf_sym_2", "G_sf_sym_3", "K_sf", "G_sf", "G_sv", "DG_s", "G_sf3", "G_sf_sym",
                          "G_sf_sym_principal_directions", "N_s", "D_s", "D_s_1", "D_s_principal_directions", "E_s_min"})
      EXPECT_TRUE(j.at(k).is_null()) << k << " = " << j.at(k);
    for (const char* k : {"D_w", "G_wf", "f_cap0"}) EXPECT_FALSE(j.at(k).is_null()) << k;
  }
  // The text output of `pendular sff`.
  fs::create_directories(dir);
  write_interactions_csv((dir / "contact_only.csv").string(), contact_only);
  const auto t = test_support::run_pendular("sff " + (dir / "contact_only.csv").string());
  EXPECT_EQ(t.exit_code, 0);
  EXPECT_NE(t.out.find("D_w_1                                undefined"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("  D_w                                  undefined\n"), std::string::npos) << t.out;
  EXPECT_EQ(t.out.find("nan"), std::string::npos) << t.out;
}
