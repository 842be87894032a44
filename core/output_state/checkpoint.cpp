#include "pendular/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unordered_map>
#include <vector>

#include "pendular/atomic_file.hpp"
#include "pendular/error.hpp"

namespace pendular {
namespace {

constexpr char kMagic[8] = {'P', 'E', 'N', 'D', 'C', 'K', 'P', 'T'};
constexpr size_t kHeaderSize = 8 + 4 + 4 + 8 + 4 + 4;

// ---- little-endian encoding -------------------------------------------------------

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int b = 0; b < 4; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  }
  void u64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u64(s.size());
    out_.append(s);
  }
  void doubles(const std::vector<double>& v) {
    for (double d : v) f64(d);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const unsigned char* p, size_t n, const std::string& path) : p_(p), left_(n), path_(path) {}
  std::uint8_t u8() {
    need(1);
    const std::uint8_t v = p_[0];
    advance(1);
    return v;
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int b = 0; b < 4; ++b) v |= static_cast<std::uint32_t>(p_[b]) << (8 * b);
    advance(4);
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(p_[b]) << (8 * b);
    advance(8);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(reinterpret_cast<const char*>(p_), static_cast<size_t>(n));
    advance(static_cast<size_t>(n));
    return s;
  }
  void doubles(std::vector<double>& v, size_t n) {
    need_items(n, 8);
    v.resize(n);
    for (size_t k = 0; k < n; ++k) v[k] = f64();
  }
  // A count read from the file must fit into what is left (a corrupt count must not
  // make us allocate terabytes).
  void need_items(std::uint64_t count, size_t item_bytes) {
    if (count > left_ / item_bytes) fail();
  }
  size_t left() const { return left_; }
  [[noreturn]] void fail() const {
    throw RunError("checkpoint " + path_ + " is corrupt: its payload ends before the data it declares");
  }
  [[noreturn]] void invalid(const std::string& what) const { throw RunError("checkpoint " + path_ + " is corrupt: " + what); }

 private:
  void need(std::uint64_t n) const {
    if (n > left_) fail();
  }
  void advance(size_t n) {
    p_ += n;
    left_ -= n;
  }
  const unsigned char* p_;
  size_t left_;
  const std::string& path_;
};

// ---- payload ------------------------------------------------------------------------

// A new field in these types must be added to the payload (and the format version
// bumped); these fail the build until it is.
// Particles::full_radius (the 23rd array) is not in the payload: the scene has it, and
// restore_checkpoint keeps the scene's.
static_assert(sizeof(Particles) == 23 * sizeof(std::vector<double>), "checkpoint: Particles changed");
static_assert(sizeof(Material) == 5 * sizeof(double), "checkpoint: Material changed");
static_assert(sizeof(Wall) == 2 * sizeof(int) + 5 * sizeof(double), "checkpoint: Wall changed");
static_assert(sizeof(StateMeasures) == 14 * sizeof(double) + 2 * sizeof(long), "checkpoint: StateMeasures changed");
static_assert(sizeof(CurvePoint) == 3 * sizeof(double), "checkpoint: CurvePoint changed");
static_assert(sizeof(PairHistoryRecord) == 2 * sizeof(std::int64_t) + 3 * sizeof(double),
              "checkpoint: PairHistoryRecord changed");

// The particle arrays in file order (P: Particles or const Particles).
template <class P>
auto vec_fields(P& p) {
  return std::array{&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque};
}
template <class P>
auto scalar_fields(P& p) {
  return std::array{&p.radius, &p.mass, &p.inv_mass, &p.inertia, &p.inv_inertia};
}

// The doubles of StateMeasures in file order (M: StateMeasures or const StateMeasures).
template <class M>
auto measure_fields(M& m) {
  return std::array{&m.volume, &m.solid_volume, &m.void_ratio, &m.sigma[0], &m.sigma[1], &m.sigma[2], &m.sigma_a,
                    &m.sigma_r, &m.p, &m.q, &m.kinetic_energy, &m.unbalanced_force_ratio, &m.omega_s, &m.omega_w};
}
std::string encode_payload(const Checkpoint& cp) {
  const Particles& p = cp.particles;
  const size_t n = p.size();
  bool consistent = p.id.size() == n && p.type.size() == n;
  for (const Vec3Array* v : vec_fields(p)) consistent = consistent && v->x.size() == n && v->y.size() == n && v->z.size() == n;
  for (const std::vector<double>* v : scalar_fields(p)) consistent = consistent && v->size() == n;
  if (!consistent) throw RunError("checkpoint: the particle arrays have different lengths; nothing was written");

  Writer w;
  w.bytes().reserve(n * (20 * 8 + 8 + 4) + cp.history.size() * 40 + cp.stage_state.size() + 1024);
  w.u64(n);
  for (const Vec3Array* v : vec_fields(p)) {
    w.doubles(v->x);
    w.doubles(v->y);
    w.doubles(v->z);
  }
  for (const std::vector<double>* v : scalar_fields(p)) w.doubles(*v);
  for (std::int64_t id : p.id) w.i64(id);
  for (int t : p.type) w.i32(t);

  w.u8(cp.walls.enabled ? 1 : 0);
  for (const Wall& wall : cp.walls.walls) {
    w.i32(wall.axis);
    w.i32(wall.side);
    w.f64(wall.position);
    w.f64(wall.velocity);
    for (double f : wall.force) w.f64(f);
  }

  const Material& m = cp.material;
  w.u32(5);  // number of material values, in this order:
  w.f64(m.density);
  w.f64(m.youngs_modulus);
  w.f64(m.poisson_ratio);
  w.f64(m.restitution);
  w.f64(m.friction);

  w.f64(cp.time);
  w.i64(cp.step);
  w.u8(cp.bridges_active ? 1 : 0);
  w.u64(cp.history.size());
  for (const auto& r : cp.history) {
    w.i64(r.id_i);
    w.i64(r.id_j);
    for (double h : r.history) w.f64(h);
  }
  w.i32(cp.stage_index);
  w.str(cp.stage_state);
  w.i64(cp.rows_written);
  w.str(cp.scene_fingerprint);
  // Version 2: the runner's record.
  w.i64(cp.stage_start_step);
  for (const double* v : measure_fields(cp.measures)) w.f64(*v);
  w.i64(cp.measures.contacts);
  w.i64(cp.measures.bridges);
  w.u64(cp.curve.size());
  for (const CurvePoint& c : cp.curve) {
    w.f64(c.axial_strain);
    w.f64(c.q);
    w.f64(c.void_ratio);
  }
  w.str(cp.stage_ends_json);
  // Version 3: the run's cost so far.
  w.f64(cp.elapsed_wall_s);
  w.f64(cp.elapsed_cpu_s);
  // Version 4: the thread split.
  w.u64(cp.force_split.size());
  for (std::uint64_t v : cp.force_split) w.u64(v);
  // Version 5: the curve's grid of the last re-sort.
  for (double v : cp.order_grid.lo) w.f64(v);
  w.f64(cp.order_grid.cell);
  for (int a : cp.order_grid.axis) w.i32(a);
  w.i32(cp.order_grid.levels);
  return std::move(w.bytes());
}

Checkpoint decode_payload(Reader& r, std::uint32_t version) {
  Checkpoint cp;
  cp.format_version = version;
  const std::uint64_t n64 = r.u64();
  // 20 doubles, an id and a type per particle.
  r.need_items(n64, 20 * 8 + 8 + 4);
  const size_t n = static_cast<size_t>(n64);
  Particles& p = cp.particles;
  for (Vec3Array* v : vec_fields(p)) {
    r.doubles(v->x, n);
    r.doubles(v->y, n);
    r.doubles(v->z, n);
  }
  for (std::vector<double>* v : scalar_fields(p)) r.doubles(*v, n);
  p.id.resize(n);
  for (auto& id : p.id) id = r.i64();
  p.type.resize(n);
  for (auto& t : p.type) t = r.i32();

  cp.walls.enabled = r.u8() != 0;
  for (Wall& wall : cp.walls.walls) {
    wall.axis = r.i32();
    wall.side = r.i32();
    wall.position = r.f64();
    wall.velocity = r.f64();
    for (double& f : wall.force) f = r.f64();
  }

  if (r.u32() != 5) r.fail();
  Material& m = cp.material;
  m.density = r.f64();
  m.youngs_modulus = r.f64();
  m.poisson_ratio = r.f64();
  m.restitution = r.f64();
  m.friction = r.f64();

  cp.time = r.f64();
  cp.step = static_cast<long>(r.i64());
  cp.bridges_active = r.u8() != 0;
  const std::uint64_t nh = r.u64();
  r.need_items(nh, 5 * 8);
  cp.history.resize(static_cast<size_t>(nh));
  for (auto& h : cp.history) {
    h.id_i = r.i64();
    h.id_j = r.i64();
    for (double& v : h.history) v = r.f64();
  }
  cp.stage_index = r.i32();
  cp.stage_state = r.str();
  cp.rows_written = static_cast<long>(r.i64());
  cp.scene_fingerprint = r.str();
  cp.stage_start_step = static_cast<long>(r.i64());
  for (double* v : measure_fields(cp.measures)) *v = r.f64();
  cp.measures.contacts = static_cast<long>(r.i64());
  cp.measures.bridges = static_cast<long>(r.i64());
  const std::uint64_t nc = r.u64();
  r.need_items(nc, 3 * 8);
  cp.curve.resize(static_cast<size_t>(nc));
  for (CurvePoint& c : cp.curve) {
    c.axial_strain = r.f64();
    c.q = r.f64();
    c.void_ratio = r.f64();
  }
  cp.stage_ends_json = r.str();
  if (version >= 3) {
    cp.elapsed_wall_s = r.f64();
    cp.elapsed_cpu_s = r.f64();
  } else {
    cp.elapsed_wall_s = cp.elapsed_cpu_s = -1.0;  // unknown
  }
  if (version >= 4) {
    const std::uint64_t ns = r.u64();
    r.need_items(ns, 8);
    cp.force_split.resize(static_cast<size_t>(ns));
    for (std::uint64_t& v : cp.force_split) v = r.u64();
  }
  cp.has_order_grid = version >= 5;
  if (cp.has_order_grid) {
    SpatialGrid& g = cp.order_grid;
    for (double& v : g.lo) v = r.f64();
    g.cell = r.f64();
    for (int& a : g.axis) a = r.i32();
    g.levels = r.i32();
    // A permutation of the three axes, a finite cell, at most the 21 levels the keys hold.
    int seen = 0;
    for (int a : g.axis) seen |= (a >= 0 && a < 3) ? 1 << a : 8;
    bool finite = std::isfinite(g.cell) && g.cell > 0.0;
    for (double v : g.lo) finite = finite && std::isfinite(v);
    if (seen != 7 || !finite || g.levels < 0 || g.levels > 21)
      r.invalid("its curve grid (axes " + std::to_string(g.axis[0]) + " " + std::to_string(g.axis[1]) + " " +
                std::to_string(g.axis[2]) + ", levels " + std::to_string(g.levels) +
                ") is none a re-sort makes (the axes 0, 1, 2 once each, a finite cell above 0, 0 to 21 levels)");
  }
  return cp;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

// ---- checksums ----------------------------------------------------------------------

std::uint32_t crc32(const void* data, size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xffu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string config_fingerprint(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;  // FNV 64 prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_checkpoint(const std::string& path, const Checkpoint& cp) {
  const std::string payload = encode_payload(cp);
  Writer h;
  h.bytes().append(kMagic, sizeof kMagic);
  h.u32(kCheckpointFormatVersion);
  h.u32(0);
  h.u64(payload.size());
  h.u32(crc32(payload.data(), payload.size()));
  h.u32(0);
  std::string& file = h.bytes();
  file += payload;
  write_file_atomically(path, file, true);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw RunError("checkpoint " + path + " does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError("checkpoint " + path + " is a directory, not a checkpoint file; allowed: the checkpoint.bin a run "
                     "wrote (move the directory away, or run with --force to start again).");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunError("checkpoint " + path + " cannot be opened: " + errno_text());
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw RunError("checkpoint " + path + " cannot be read: " + errno_text());
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  if (file.size() < sizeof kMagic || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    throw RunError("checkpoint " + path + " is not a Pendular checkpoint (it does not start with PENDCKPT)");
  if (file.size() < kHeaderSize)
    throw RunError("checkpoint " + path + " is truncated: " + std::to_string(file.size()) +
                   " bytes, shorter than its header");
  Reader header(bytes + sizeof kMagic, kHeaderSize - sizeof kMagic, path);
  const std::uint32_t version = header.u32();
  header.u32();
  const std::uint64_t payload_size = header.u64();
  const std::uint32_t checksum = header.u32();
  if (version < kCheckpointOldestReadVersion || version > kCheckpointFormatVersion)
    throw RunError("checkpoint " + path + " has format version " + std::to_string(version) +
                   "; this program reads versions " + std::to_string(kCheckpointOldestReadVersion) + " to " +
                   std::to_string(kCheckpointFormatVersion) + " only");
  const size_t have = file.size() - kHeaderSize;
  if (payload_size > have)
    throw RunError("checkpoint " + path + " is truncated: its payload has " + std::to_string(have) + " of " +
                   std::to_string(payload_size) + " bytes");
  if (payload_size < have)
    throw RunError("checkpoint " + path + " is corrupt: " + std::to_string(have - payload_size) +
                   " bytes follow the declared payload");
  if (crc32(bytes + kHeaderSize, have) != checksum)
    throw RunError("checkpoint " + path + " is corrupt: its CRC-32 checksum does not match its contents");
  Reader r(bytes + kHeaderSize, have, path);
  Checkpoint cp = decode_payload(r, version);
  if (r.left() != 0) r.fail();
  return cp;
}

// ---- simulation state ---------------------------------------------------------------

Checkpoint capture_checkpoint(const Simulation& sim) {
  Checkpoint cp;
  cp.particles = sim.particles();
  cp.walls = sim.walls();
  cp.material = sim.material();
  cp.time = sim.time();
  cp.step = sim.step_count();
  cp.bridges_active = sim.bridges_active();
  cp.history = sim.export_contact_history();
  cp.force_split.assign(sim.force_split().begin(), sim.force_split().end());
  cp.order_grid = sim.order_grid();
  cp.has_order_grid = true;
  return cp;
}

void restore_checkpoint(Simulation& sim, const Checkpoint& cp, const std::string& source) {
  Particles& p = sim.particles();
  const Particles& q = cp.particles;
  if (q.size() != p.size())
    throw RunError("checkpoint " + source + " holds " + std::to_string(q.size()) + " particles but the scene has " +
                   std::to_string(p.size()) + "; it belongs to another scene");
  // The engine re-sorts its particles as the sample deforms, so the checkpoint holds
  // them in the order of its step: the scene's particles are put in that order by id
  // first (with what the checkpoint does not hold, the full radii).
  std::unordered_map<std::int64_t, size_t> index_of;
  index_of.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i) index_of.emplace(p.id[i], i);
  std::vector<size_t> order(p.size());
  std::vector<unsigned char> taken(p.size(), 0);
  for (size_t k = 0; k < q.size(); ++k) {
    const auto it = index_of.find(q.id[k]);
    if (it == index_of.end() || taken[it->second])
      throw RunError("checkpoint " + source + " has particle id " + std::to_string(q.id[k]) + " at index " +
                     std::to_string(k) + (it == index_of.end() ? ", which the scene does not have" : " twice") +
                     "; it belongs to another scene");
    taken[it->second] = 1;
    order[k] = it->second;
  }
  p.permute(order);
  // Every array, forces and torques included: the next half kick uses them.
  std::vector<double> full_radius = std::move(p.full_radius);
  p = q;
  p.full_radius = std::move(full_radius);

  WallBox& walls = sim.walls();
  walls.enabled = cp.walls.enabled;
  for (size_t w = 0; w < walls.walls.size(); ++w) {
    walls.walls[w].position = cp.walls.walls[w].position;
    walls.walls[w].velocity = cp.walls.walls[w].velocity;
    for (int c = 0; c < 3; ++c) walls.walls[w].force[c] = cp.walls.walls[w].force[c];
  }
  sim.set_material(cp.material);
  sim.set_clock(cp.time, cp.step);
  sim.set_bridges_active(cp.bridges_active);
  // Pair constants and the neighbour list of the restored radii and positions, then the
  // history into the new list, then the restored forces (refresh invalidated them).
  sim.refresh_particles();
  sim.import_contact_history(cp.history);
  // The uninterrupted run's thread split, where it fits this run (same threads and
  // particles); else the split refresh_particles made.
  sim.adopt_force_split(std::vector<size_t>(cp.force_split.begin(), cp.force_split.end()));
  // The grid the uninterrupted run measures its order's disorder against (an older
  // file: the grid of the restored positions, so the next due re-sort may differ).
  if (cp.has_order_grid) sim.adopt_order_grid(cp.order_grid);
  sim.adopt_restored_forces();
}

}  // namespace pendular
