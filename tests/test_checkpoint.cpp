// Checkpoints: the file format refuses what it cannot trust, and a run restored from a
// checkpoint continues bit for bit like the uninterrupted run.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <thread>
#include <tuple>

#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"
#include "sim_helpers.hpp"
#include "file_helpers.hpp"

using namespace pendular;
using namespace test_support;
namespace fs = std::filesystem;

namespace {
constexpr double R = 1e-5, RHO = 2500.0;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

fs::path scratch_dir(const std::string& name) {
  return test_support::fresh_temp_dir("pendular_test_checkpoint_" + name);
}

// 27 slightly overlapping spheres of scattered radii, moving and spinning, in a box
// whose walls touch the outer layer; the upper z wall moves in, so contacts persist.
Particles wet_cluster(unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double spacing = 1.998 * R;
  for (int k = 0; k < 27; ++k) {
    const int a = k % 3, b = (k / 3) % 3, c = k / 9;
    p.add(a * spacing + 0.0005 * R * u(rng), b * spacing + 0.0005 * R * u(rng), c * spacing + 0.0005 * R * u(rng),
          R * (1.0 + 0.002 * u(rng)), RHO, 100 + 3 * k);  // ids not equal to indices
    p.velocity.x[k] = 0.05 * u(rng);
    p.velocity.y[k] = 0.05 * u(rng);
    p.velocity.z[k] = 0.05 * u(rng);
    p.angular_velocity.x[k] = 0.05 / R * u(rng);
    p.angular_velocity.y[k] = 0.05 / R * u(rng);
    p.angular_velocity.z[k] = 0.05 / R * u(rng);
  }
  return p;
}

SceneSpec wet_scene(int threads, double wall_friction, const std::string& bridge) {
  SceneSpec s;
  s.material.friction = 0.5;
  s.bridge = bridge;
  s.walls = true;
  for (int a = 0; a < 3; ++a) {
    s.lo[a] = -0.999 * R;
    s.hi[a] = 2 * 1.998 * R + 0.999 * R;
  }
  s.options.time_step = 0.2 * rayleigh_time_step(s.material, 0.998 * R);
  s.options.threads = threads;
  s.options.skin = 0.002 * R;  // many neighbour-list rebuilds, at different steps in A and C
  s.options.wall_friction = wall_friction;
  return s;
}

std::unique_ptr<Simulation> make_wet(int threads, double wall_friction, const std::string& bridge,
                                     double resort_disorder = SimulationOptions{}.resort_disorder) {
  SceneSpec s = wet_scene(threads, wall_friction, bridge);
  s.options.resort_disorder = resort_disorder;
  auto sim = make_simulation(wet_cluster(11), s);
  sim->walls().upper(2).velocity = -0.02;
  return sim;
}

void expect_same_grid(const SpatialGrid& a, const SpatialGrid& b) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bits(a.lo[k]), bits(b.lo[k])) << k;
    EXPECT_EQ(a.axis[k], b.axis[k]) << k;
  }
  EXPECT_EQ(bits(a.cell), bits(b.cell));
  EXPECT_EQ(a.levels, b.levels);
}

void expect_same_particles(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(bits(a.position.x[i]), bits(b.position.x[i])) << i;
    EXPECT_EQ(bits(a.position.y[i]), bits(b.position.y[i])) << i;
    EXPECT_EQ(bits(a.position.z[i]), bits(b.position.z[i])) << i;
    EXPECT_EQ(bits(a.velocity.x[i]), bits(b.velocity.x[i])) << i;
    EXPECT_EQ(bits(a.velocity.y[i]), bits(b.velocity.y[i])) << i;
    EXPECT_EQ(bits(a.velocity.z[i]), bits(b.velocity.z[i])) << i;
    EXPECT_EQ(bits(a.angular_velocity.x[i]), bits(b.angular_velocity.x[i])) << i;
    EXPECT_EQ(bits(a.angular_velocity.y[i]), bits(b.angular_velocity.y[i])) << i;
    EXPECT_EQ(bits(a.angular_velocity.z[i]), bits(b.angular_velocity.z[i])) << i;
  }
}

// A checkpoint whose every field holds a distinct, awkward value.
Checkpoint awkward_checkpoint() {
  auto sim = make_wet(1, 0.3, "toroidal");
  sim->run(300);
  Checkpoint cp = capture_checkpoint(*sim);
  cp.particles.velocity.x[0] = -0.0;
  cp.particles.velocity.y[1] = std::numeric_limits<double>::denorm_min();
  cp.particles.torque.z[2] = std::numeric_limits<double>::infinity();
  cp.particles.force.x[3] = std::bit_cast<double>(0x7ff80000deadbeefull);  // a NaN with a payload
  cp.particles.type[4] = -7;
  cp.particles.id[5] = std::numeric_limits<std::int64_t>::min();
  cp.walls.enabled = false;
  cp.walls.walls[3].velocity = 1.0 / 3.0;
  cp.walls.walls[5].force[1] = -2.5e-300;
  cp.material.friction = 0.9;
  cp.material.restitution = 0.123456789012345678;
  cp.time = 1.0 / 7.0;
  cp.step = 1234567890123L;
  cp.bridges_active = false;
  cp.history.push_back(PairHistoryRecord{7, -4, {1e-9, -2e-10, 3.3e-11}});
  cp.stage_index = 3;
  static const char state[] = "servo:\n  target: 1e5\0binary\xff";  // an embedded NUL and a high byte
  cp.stage_state = std::string(state, sizeof state - 1);
  cp.rows_written = 98765;
  cp.scene_fingerprint = config_fingerprint("material: {friction: 0.5}\n");
  return cp;
}

void expect_same_doubles(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << what << "[" << i << "]";
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

std::string refusal(const fs::path& p) {
  try {
    read_checkpoint(p.string());
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitExactForEveryField) {
  const fs::path dir = scratch_dir("roundtrip");
  Checkpoint a = awkward_checkpoint();
  ASSERT_FALSE(a.history.empty());
  // The runner's record (version 2), with values a text format would round.
  a.stage_start_step = 123457;
  a.measures.void_ratio = 0.1 + 0.2;
  a.measures.q = -1.0 / 3.0;
  a.measures.sigma[2] = 9.87654321012345e-300;
  a.measures.unbalanced_force_ratio = std::nextafter(1.0, 2.0);
  a.measures.contacts = 1234;
  a.measures.bridges = 5678;
  a.curve = {{0.0, 1.0 / 3.0, 0.7}, {1e-7, std::nextafter(3.0e4, 0.0), 2.0 / 3.0}};
  a.stage_ends_json = R"([{"stage":"radius-expansion","q":0.30000000000000004}])";
  // Version 3: the run's cost so far.
  a.elapsed_wall_s = 1.0 / 7.0;
  a.elapsed_cpu_s = 1234.5678901234567;
  a.force_split = {0, 7, 13, 27};  // version 4
  a.order_grid.lo[0] = -1.0 / 3.0;    // version 5
  a.order_grid.lo[1] = std::numeric_limits<double>::denorm_min();
  a.order_grid.lo[2] = 1e-300;
  a.order_grid.cell = std::nextafter(2.0e-5, 1.0);
  a.order_grid.axis[0] = 2;
  a.order_grid.axis[1] = 0;
  a.order_grid.axis[2] = 1;
  a.order_grid.levels = 21;
  write_checkpoint((dir / "state.ckpt").string(), a);
  EXPECT_FALSE(fs::exists(dir / "state.ckpt.tmp"));
  EXPECT_FALSE(fs::exists(dir / ("state.ckpt.tmp." + std::to_string(::getpid()))));
  const Checkpoint b = read_checkpoint((dir / "state.ckpt").string());

  const Particles &p = a.particles, &q = b.particles;
  const std::pair<const Vec3Array*, const Vec3Array*> vecs[] = {{&p.position, &q.position},
                                                                 {&p.velocity, &q.velocity},
                                                                 {&p.angular_velocity, &q.angular_velocity},
                                                                 {&p.force, &q.force},
                                                                 {&p.torque, &q.torque}};
  for (const auto& [u, v] : vecs) {
    expect_same_doubles(u->x, v->x, "x");
    expect_same_doubles(u->y, v->y, "y");
    expect_same_doubles(u->z, v->z, "z");
  }
  expect_same_doubles(p.radius, q.radius, "radius");
  expect_same_doubles(p.mass, q.mass, "mass");
  expect_same_doubles(p.inv_mass, q.inv_mass, "inv_mass");
  expect_same_doubles(p.inertia, q.inertia, "inertia");
  expect_same_doubles(p.inv_inertia, q.inv_inertia, "inv_inertia");
  EXPECT_EQ(p.id, q.id);
  EXPECT_EQ(p.type, q.type);

  EXPECT_EQ(a.walls.enabled, b.walls.enabled);
  for (int w = 0; w < 6; ++w) {
    const Wall &u = a.walls.walls[w], &v = b.walls.walls[w];
    EXPECT_EQ(u.axis, v.axis);
    EXPECT_EQ(u.side, v.side);
    EXPECT_EQ(bits(u.position), bits(v.position));
    EXPECT_EQ(bits(u.velocity), bits(v.velocity));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(u.force[c]), bits(v.force[c]));
  }
  EXPECT_EQ(bits(a.material.density), bits(b.material.density));
  EXPECT_EQ(bits(a.material.youngs_modulus), bits(b.material.youngs_modulus));
  EXPECT_EQ(bits(a.material.poisson_ratio), bits(b.material.poisson_ratio));
  EXPECT_EQ(bits(a.material.restitution), bits(b.material.restitution));
  EXPECT_EQ(bits(a.material.friction), bits(b.material.friction));
  EXPECT_EQ(bits(a.time), bits(b.time));
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.bridges_active, b.bridges_active);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].id_i, b.history[k].id_i);
    EXPECT_EQ(a.history[k].id_j, b.history[k].id_j);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(a.history[k].history[c]), bits(b.history[k].history[c]));
  }
  EXPECT_EQ(a.stage_index, b.stage_index);
  EXPECT_EQ(a.stage_state, b.stage_state);
  EXPECT_EQ(a.rows_written, b.rows_written);
  EXPECT_EQ(a.scene_fingerprint, b.scene_fingerprint);
  EXPECT_EQ(a.stage_start_step, b.stage_start_step);
  for (auto [u, v] : {std::pair{a.measures.void_ratio, b.measures.void_ratio}, {a.measures.q, b.measures.q},
                      {a.measures.sigma[2], b.measures.sigma[2]},
                      {a.measures.unbalanced_force_ratio, b.measures.unbalanced_force_ratio}})
    EXPECT_EQ(bits(u), bits(v));
  EXPECT_EQ(a.measures.contacts, b.measures.contacts);
  EXPECT_EQ(a.measures.bridges, b.measures.bridges);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (size_t k = 0; k < a.curve.size(); ++k) {
    EXPECT_EQ(bits(a.curve[k].axial_strain), bits(b.curve[k].axial_strain));
    EXPECT_EQ(bits(a.curve[k].q), bits(b.curve[k].q));
    EXPECT_EQ(bits(a.curve[k].void_ratio), bits(b.curve[k].void_ratio));
  }
  EXPECT_EQ(a.stage_ends_json, b.stage_ends_json);
  EXPECT_EQ(bits(a.elapsed_wall_s), bits(b.elapsed_wall_s));
  EXPECT_EQ(bits(a.elapsed_cpu_s), bits(b.elapsed_cpu_s));
  EXPECT_EQ(a.force_split, b.force_split);
  EXPECT_TRUE(b.has_order_grid);
  expect_same_grid(a.order_grid, b.order_grid);
  EXPECT_EQ(b.format_version, kCheckpointFormatVersion);
  fs::remove_all(dir);
}

TEST(Checkpoint, ChecksumAndFingerprintAreTheStandardOnes) {
  // Reference values: zlib.crc32(b"123456789") and the FNV-1a 64 test vector for "a".
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(config_fingerprint("a"), "af63dc4c8601ec8c");
  EXPECT_NE(config_fingerprint("friction: 0.5"), config_fingerprint("friction: 0.9"));
}

TEST(Checkpoint, DamagedFilesAreRefusedWithOneSentenceNamingThePath) {
  const fs::path dir = scratch_dir("damaged");
  const fs::path good = dir / "good.ckpt";
  write_checkpoint(good.string(), awkward_checkpoint());
  const std::string bytes = read_bytes(good);
  ASSERT_GT(bytes.size(), 1000u);

  struct Case {
    std::string name, content, expected;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  std::string magic = bytes;
  magic[0] = 'X';
  std::string version = bytes;
  version[8] = 99;
  std::string appended = bytes + "x";
  const Case cases[] = {
      {"flipped.ckpt", flipped, "checksum"},
      {"truncated.ckpt", bytes.substr(0, bytes.size() - 100), "truncated"},
      {"header-only.ckpt", bytes.substr(0, 20), "truncated"},
      {"magic.ckpt", magic, "not a Pendular checkpoint"},
      {"empty.ckpt", "", "not a Pendular checkpoint"},
      {"version.ckpt", version, "format version 99"},
      {"appended.ckpt", appended, "corrupt"},
  };
  for (const auto& c : cases) {
    const fs::path p = dir / c.name;
    write_bytes(p, c.content);
    const std::string m = refusal(p);
    EXPECT_NE(m.find(p.string()), std::string::npos) << c.name << ": " << m;
    EXPECT_NE(m.find(c.expected), std::string::npos) << c.name << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  const std::string missing = refusal(dir / "missing.ckpt");
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing.ckpt"), std::string::npos) << missing;
  fs::remove_all(dir);
}

namespace {
// CRC-32 (IEEE, as zlib), bit by bit: the test's own, to build a version-2 file.
std::uint32_t crc32_reference(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}
// Version 5's curve grid at the payload's end: lo (3 doubles), cell, axis (3 x i32), levels.
constexpr size_t kOrderGridBytes = 4 * 8 + 4 * 4;
void put_u32(std::string& s, size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s[at + k] = static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put_u64(std::string& s, size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) s[at + k] = static_cast<char>((v >> (8 * k)) & 0xFF);
}
// Header: magic (8) | u32 version | u32 0 | u64 payload bytes | u32 CRC | u32 0.
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 8 + 4 + 4;

// A checkpoint file's bytes as an older version's: its payload less its last `tail`
// bytes (what the later versions added), the header's version, size and CRC to match.
std::string as_older_version(const std::string& bytes, size_t tail, std::uint32_t version) {
  const std::string payload = bytes.substr(kHeaderBytes, bytes.size() - kHeaderBytes - tail);
  std::string older = bytes.substr(0, kHeaderBytes) + payload;
  put_u32(older, 8, version);
  put_u64(older, 16, payload.size());
  put_u32(older, 24, crc32_reference(payload));
  return older;
}
}  // namespace

// A version-2 file (the previous release's: no elapsed times) still resumes; its
// elapsed times read as unknown (negative), so the runner can say its summary's times
// cover the last invocation only.
TEST(Checkpoint, AVersionTwoFileIsReadWithItsElapsedTimesUnknown) {
  const fs::path dir = scratch_dir("version2");
  Checkpoint a = awkward_checkpoint();
  a.stage_ends_json = "[]";
  a.elapsed_wall_s = 10.0;
  a.elapsed_cpu_s = 20.0;
  write_checkpoint((dir / "v3.ckpt").string(), a);
  // Less what versions 3 to 5 added: the two elapsed times, the thread split and the
  // curve's grid.
  const std::string v2 =
      as_older_version(read_bytes(dir / "v3.ckpt"), 16 + 8 + 8 * a.force_split.size() + kOrderGridBytes, 2);
  write_bytes(dir / "v2.ckpt", v2);
  const Checkpoint b = read_checkpoint((dir / "v2.ckpt").string());
  EXPECT_EQ(b.format_version, 2u);
  EXPECT_LT(b.elapsed_wall_s, 0.0);
  EXPECT_LT(b.elapsed_cpu_s, 0.0);
  EXPECT_EQ(b.step, a.step);
  EXPECT_EQ(b.particles.id, a.particles.id);
  // Version 1 is refused with the versions this program reads.
  std::string v1 = v2;
  put_u32(v1, 8, 1);
  write_bytes(dir / "v1.ckpt", v1);
  const std::string m = refusal(dir / "v1.ckpt");
  EXPECT_NE(m.find("format version 1;"), std::string::npos) << m;
  EXPECT_NE(m.find("versions 2 to 5"), std::string::npos) << m;
  fs::remove_all(dir);
}

// A version-4 file (no grid of the last re-sort) still resumes: the restored run keeps
// the grid of the positions it was restored at.
TEST(Checkpoint, AVersionFourFileIsReadWithoutTheOrderGrid) {
  const fs::path dir = scratch_dir("version4");
  const Checkpoint a = awkward_checkpoint();
  write_checkpoint((dir / "v5.ckpt").string(), a);
  const std::string bytes = read_bytes(dir / "v5.ckpt");
  write_bytes(dir / "v4.ckpt", as_older_version(bytes, kOrderGridBytes, 4));
  const Checkpoint b = read_checkpoint((dir / "v4.ckpt").string());
  EXPECT_EQ(b.format_version, 4u);
  EXPECT_FALSE(b.has_order_grid);
  EXPECT_EQ(b.force_split, a.force_split);
  EXPECT_EQ(b.step, a.step);
  // A grid no re-sort could have made (an axis twice) is a corrupt file.
  std::string bad = bytes;
  const size_t axis_at = bytes.size() - 16;  // the three axes and the levels: 4 x i32 at the end
  put_u32(bad, axis_at, 0);
  put_u32(bad, axis_at + 4, 0);
  put_u32(bad, 24, crc32_reference(bad.substr(kHeaderBytes)));
  write_bytes(dir / "bad.ckpt", bad);
  const std::string m = refusal(dir / "bad.ckpt");
  EXPECT_NE(m.find("corrupt"), std::string::npos) << m;
  fs::remove_all(dir);
}

TEST(Checkpoint, AKillWhileWritingLeavesTheOldOrTheNewCompleteFile) {
  const fs::path dir = scratch_dir("kill");
  const std::string path = (dir / "state.ckpt").string();
  // A large checkpoint (a few MB), so that a kill often lands inside a write.
  Checkpoint cp;
  for (int k = 0; k < 100000; ++k) cp.particles.add(k * 1e-6, 0, 0, 1e-7, RHO);
  cp.step = 0;
  write_checkpoint(path, cp);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> delay_ms(1, 40);
  for (int round = 0; round < 6; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // The child rewrites the checkpoint with increasing step numbers until killed.
      for (long s = 1;; ++s) {
        cp.step = s;
        write_checkpoint(path, cp);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    const Checkpoint back = read_checkpoint(path);  // never a torn file
    EXPECT_EQ(back.particles.size(), cp.particles.size());
    EXPECT_GE(back.step, 0);
  }
  fs::remove_all(dir);
}

TEST(Checkpoint, RestoreRefusesAnotherScene) {
  auto sim = make_wet(1, 0.0, "toroidal");
  const Checkpoint cp = capture_checkpoint(*sim);
  SceneSpec s = wet_scene(1, 0.0, "toroidal");
  Particles fewer;
  for (int k = 0; k < 8; ++k) fewer.add(k * 2.1 * R, 0, 0, R, RHO, 100 + 3 * k);
  auto other = make_simulation(fewer, s);
  try {
    restore_checkpoint(*other, cp, "run/checkpoint.bin");
    FAIL() << "a checkpoint of 27 particles was restored into 8";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("run/checkpoint.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("27"), std::string::npos) << e.what();
  }
  Particles renumbered = wet_cluster(11);
  renumbered.id[13] = 5;
  auto third = make_simulation(renumbered, s);
  EXPECT_THROW(restore_checkpoint(*third, cp, "run/checkpoint.bin"), RunError);
}

// (threads, wall friction, bridge model)
// threads, wall friction, bridge model, resort_disorder (0: a re-sort at every interval).
class ResumeIsBitwise : public ::testing::TestWithParam<std::tuple<int, double, std::string, double>> {};

TEST_P(ResumeIsBitwise, ARestoredRunContinuesExactlyLikeTheUninterruptedOne) {
  const auto [threads, wall_friction, bridge, disorder] = GetParam();
  const fs::path dir =
      scratch_dir("resume_" + std::to_string(threads) + "_" + bridge + (disorder > 0.0 ? "_adaptive" : "_every"));
  const std::string path = (dir / "checkpoint.bin").string();

  auto a = make_wet(threads, wall_friction, bridge, disorder);
  ASSERT_TRUE(a->wet());
  a->run(3000);

  auto b = make_wet(threads, wall_friction, bridge, disorder);
  b->run(1200);
  Checkpoint cp = capture_checkpoint(*b);
  // The engine re-sorted its particles at step 1000 (SimulationOptions::resort_interval;
  // the scene's order is shuffled, far from the curve's): the checkpoint holds them in
  // another order than the scene it is restored into, and the restored run re-sorts, or
  // finds the order within resort_disorder, at the uninterrupted run's steps (2000).
  EXPECT_EQ(b->resorts(), 1);
  const Particles fresh = wet_cluster(11);
  long reordered = 0;
  for (size_t i = 0; i < fresh.size(); ++i) reordered += fresh.id[i] != cp.particles.id[i];
  EXPECT_GT(reordered, 5);
  // The scene must exercise what a checkpoint has to carry: touching pairs with
  // tangential springs, bridges, wall contacts.
  long springs = 0, wall_springs = 0;
  for (const auto& r : cp.history) {
    const bool loaded = r.history[0] != 0.0 || r.history[1] != 0.0 || r.history[2] != 0.0;
    if (r.id_j >= 0) springs += loaded;
    if (r.id_j < 0) wall_springs += loaded;
  }
  EXPECT_GE(springs, 10);
  if (wall_friction > 0.0) {
    EXPECT_GE(wall_springs, 5);
  }
  EXPECT_GT(b->counts().bridges, b->counts().contacts);
  EXPECT_GT(b->counts().wall_contacts, 0);
  cp.stage_index = 1;
  cp.rows_written = 12;
  write_checkpoint(path, cp);

  auto c = make_wet(threads, wall_friction, bridge, disorder);
  c->walls().upper(2).velocity = 0.0;  // the checkpoint, not the scene, decides the wall state
  restore_checkpoint(*c, read_checkpoint(path), path);
  EXPECT_EQ(c->step_count(), 1200);
  // The grid the due re-sorts measure the order against: the last re-sort's, not one
  // of the restored positions.
  expect_same_grid(b->order_grid(), c->order_grid());
  c->run(1800);
  EXPECT_EQ(c->step_count(), a->step_count());
  EXPECT_EQ(bits(c->time()), bits(a->time()));
  // Rebuilds happened after the restore, at other steps than in the uninterrupted run.
  EXPECT_GT(c->neighbor_list().builds(), 3);
  if (disorder > 0.0) {
    // The order stayed within resort_disorder at step 2000 (the cluster hardly mixes).
    EXPECT_EQ(a->resorts(), 1);
    EXPECT_EQ(a->resorts_skipped(), 1);
    EXPECT_EQ(c->resorts(), 0);
    EXPECT_EQ(c->resorts_skipped(), 1);
  } else {
    EXPECT_EQ(a->resorts(), 2);
    EXPECT_EQ(c->resorts(), 1);
  }
  expect_same_particles(a->particles(), c->particles());
  for (int w = 0; w < 6; ++w) {
    EXPECT_EQ(bits(a->walls().walls[w].position), bits(c->walls().walls[w].position)) << w;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(a->walls().walls[w].force[k]), bits(c->walls().walls[w].force[k])) << w;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Threads, ResumeIsBitwise,
                         ::testing::Values(std::make_tuple(1, 0.0, std::string("toroidal"), 0.0),
                                           std::make_tuple(2, 0.0, std::string("toroidal"), 0.0),
                                           std::make_tuple(1, 0.3, std::string("tabulated"), 0.0),
                                           std::make_tuple(2, 0.3, std::string("tabulated"), 0.0),
                                           std::make_tuple(1, 0.0, std::string("toroidal"), 0.005),
                                           std::make_tuple(2, 0.3, std::string("tabulated"), 0.005)),
                         [](const auto& info) {
                           return std::to_string(std::get<0>(info.param)) + "threads_" +
                                  (std::get<1>(info.param) > 0 ? "frictional_walls_" : "smooth_walls_") +
                                  std::get<2>(info.param) + (std::get<3>(info.param) > 0 ? "_adaptive_resort" : "");
                         });
