#include "pendular/simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <array>
#include <exception>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <unordered_map>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "pendular/contact_scatter.hpp"
#include "pendular/deep_overlaps.hpp"
#include "pendular/monotonic_clock.hpp"
#include "pendular/pair_geometry.hpp"
#include "pendular/error.hpp"

namespace pendular {
namespace {

// out[k]: the bridge force of pair k at gap k, in vector registers where the model has
// a kernel and `simd` allows it, else by its scalar batch.
inline void bridge_forces(const BridgeModel& model, const BridgePair* const* pairs, const double* gaps, double* out,
                          int count, SimdMode simd) {
  if (count > 0 && !model.vector_force_batch(pairs, gaps, out, count, simd)) model.force_batch(pairs, gaps, out, count);
}

// The largest double d2 >= 0 where holds(d2), for a predicate that holds from 0 up to a
// point and not beyond (a gap computed from d2 grows with it: the square root and the
// subtraction round monotonically), found by bisection on the bit patterns of the
// non-negative doubles (ordered as the values), first within a few units in the last
// place of `estimate`.
template <class Holds>
double largest_holding(double estimate, Holds holds) {
  constexpr std::int64_t kNear = 16;
  const std::int64_t at = std::bit_cast<std::int64_t>(estimate);
  std::int64_t lo = at - kNear, hi = at + kNear;  // holds at lo, not at hi
  if (!(estimate >= 0.0) || lo < 0 || !holds(std::bit_cast<double>(lo))) lo = 0;
  if (!(estimate >= 0.0) || holds(std::bit_cast<double>(hi)))
    hi = std::bit_cast<std::int64_t>(std::numeric_limits<double>::infinity());
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    (holds(std::bit_cast<double>(mid)) ? lo : hi) = mid;
  }
  return std::bit_cast<double>(lo);
}

constexpr int kBuf = 6;  // fx fy fz tx ty tz per particle in the thread buffers
// v resized to `size`; where that outgrows its storage, storage for a quarter more
// (one allocation, not the doubling of a plain resize). The live and spare entry
// arrays trade places at every rebuild and re-sort: sized exactly, the first list one
// entry longer than the first build's moved the whole spare (dense10k wet: 9 MB of
// bridge records, 18 MB newly mapped, 27 ms in the first re-sort's rebuild against
// 0.7 ms for the next).
template <class T>
void resize_with_room(std::vector<T>& v, size_t size) {
  if (v.capacity() < size) v.reserve(size + size / 4);
  v.resize(size);
}

constexpr int kBridgeBuf = 4;  // fx fy fz and +0 per particle in the bridge sums (one 256-bit register)

// The reduction's step for one part's row of sums: its first N values added into s,
// and zeroed for the next step where the summing thread owns the buffer.
template <int N>
inline void take_row(double s[], double* row, bool zero) {
  for (int c = 0; c < N; ++c) s[c] += row[c];
  if (zero)
    for (int c = 0; c < N; ++c) row[c] = 0.0;
}

// Pairs per chunk: enough to amortise the laws' one virtual call per chunk, few
// enough that a chunk's arrays (~12 kB) stay in L1.
constexpr int kChunk = 64;

// The contacts of one chunk between the geometry pass and the force scatter (particle
// pairs and particle-wall pairs, j < 0: wall -1 - j), each with its normal, arms and
// relative velocity: the contact law's batch. Wet, a contact's bridge force is its
// pair's force at D = 0, made once (every particle contact has a bridge: its gap is
// below 0, within any rupture distance; a wall contact has none, and a bridge force of
// 0). The bridges without a contact need no chunk: a block of neighbour entries
// evaluates them where the reach test left them (below), into sums of their own.
// Per-contact arrays that the scatter's kernel reads and writes a whole register at a time.
constexpr int kPadded = kChunk + contact_scatter_padding;
static_assert(kChunk % 16 == 0 && kPadded % 16 == 0, "PairChunk: each array a whole number of lines");
// Every array starts on a cache line (the struct, and each array's size, are whole
// lines): the vector kernels load and store whole 64-byte registers from them, and one
// that straddles two lines costs two. Without the alignment the arrays began 16 bytes
// into a line or not, as the heap gave: 1-3 % of a step from build to build.
struct alignas(64) PairChunk {
  int nc = 0;  // contacts
  bool walls = false;          // whether the contacts include walls' (j < 0)
  // Per contact.
  alignas(64) int i[kChunk], j[kChunk];
  alignas(64) double ai[kPadded], aj[kPadded], n[3][kPadded], overlap[kChunk], v_rel[3][kChunk], fn[kChunk],
      f[3][kPadded];
  const double* constants[kChunk];
  double* history[kChunk];
  // The scatter's per-contact sums (ContactScatterBatch).
  double force[3][kPadded], torque_i[3][kPadded], torque_j[3][kPadded];
  // Bridge forces (wet): contact c's at cbforce[c] (0 for a wall).
  alignas(64) double cbforce[kPadded];
  // Contacts whose history is not advanced (diagnostic evaluations, smooth walls) work
  // on copies here, contact c's at c x the law's history size.
  alignas(64) double scratch[kChunk * PairHistoryRecord::capacity];

  void clear() {  // empty (after a flush, or a chunk dropped on an error)
    nc = 0;
    walls = false;
  }
};

// What each part of a force pass tells the others and the caller, in slots of its own
// kept from pass to pass, each a whole 128-byte block (the adjacent-line prefetcher
// fetches lines in pairs). Made per pass, these were small vectors the caller allocated
// and zeroed and each thread wrote its element of: every pass moved their lines between
// the cores three times (the caller's zeroing, the part's write, the caller's read), a
// remote miss each on distant cores. The flags are written only where they change, so
// that in a pass without an event their lines stay shared by both cores and move not
// at all; the results move once, to the caller.
struct alignas(128) PassFlags {
  std::exception_ptr first_error, pair_error, kick_error;
  unsigned char moved = 0;  // a particle of the part beyond half the skin
};
struct alignas(128) PassResults {
  StepCounts counts;
  std::array<double, 18> wall{};  // 6 walls x 3 force components
  ParticleSums sums;
};
struct PassSlots {
  std::vector<PassFlags> flags;
  std::vector<PassResults> results;
};

// Neighbour entries per reach pass: whole rows// Neighbour entries per reach pass: whole rows (a longer row alone, in blocks). Measured
// on the dense 10k scene against one row per pass: 32 entries 1.045x, 64 1.056x, 128 1.066x;
// 256 against 128 (bench/engine-ab.sh, 9 x 1500 steps), once the wet blocks evaluated
// their bridges in place: dry 1.009, wet 1.018 (fewer, longer bridge batches); 512
// against 256: dry 0.991, wet 1.004.
constexpr int kRowBlock = 256;
static_assert(kRowBlock % pair_geometry_padding == 0 && kRowBlock % bridge_scatter_padding == 0,
              "a block's bridges in whole registers");

}  // namespace

Simulation::Simulation(Particles particles, WallBox walls, const Material& material, SimulationModels models,
                       const CapillaryConditions& capillary, const SimulationOptions& options)
    : p_(std::move(particles)),
      walls_(walls),
      material_(material),
      models_(std::move(models)),
      capillary_(capillary),
      dt_(options.time_step),
      health_interval_(std::max(1, options.health_interval)),
      resort_interval_(std::max(0L, options.resort_interval)),
      resort_disorder_(options.resort_disorder),
      simd_(options.simd),
      bridges_active_(options.bridges_initially_active),
      wall_friction_(options.wall_friction) {
  for (int c = 0; c < 3; ++c) gravity_[c] = options.gravity[c];
  order_grid_ = spatial_grid(p_);
  if (!models_.contact) throw InputError("a scene needs a contact law (contact: model: hertz-mindlin)");
  if (!models_.integrator) throw InputError("a scene needs an integrator (integrator: model: velocity-verlet)");
  if (p_.size() == 0) throw InputError("the scene has no particles");
  if (!(dt_ > 0.0)) throw InputError("time_step must be positive");
  models_.contact->prepare(material_);
  constants_size_ = models_.contact->constants_size();
  history_size_ = models_.contact->history_size();
  if (constants_size_ < 0 || history_size_ < 0 || history_size_ > PairHistoryRecord::capacity)
    throw InputError("the contact law declares " + std::to_string(history_size_) +
                     " doubles of history per contact; the engine's checkpoints hold 0 to " +
                     std::to_string(PairHistoryRecord::capacity));
  min_radius_ = *std::min_element(p_.radius.begin(), p_.radius.end());
  const double max_radius = *std::max_element(p_.radius.begin(), p_.radius.end());
  double mean_d = 0.0;
  for (double r : p_.radius) mean_d += 2.0 * r;
  mean_d /= static_cast<double>(p_.size());

  wet_ = models_.bridge && models_.bridge->wet();
  double range = 0.0;
  if (wet_) {
    RadiusRange radii{min_radius_, max_radius};
    if (options.bridge_radii.max > 0.0) radii = options.bridge_radii;
    models_.bridge->prepare(capillary_, radii);
    bridge_radii_ = radii;
    // The largest rupture distance over the scene's radii (it grows with the radii).
    for (double a : {radii.min, radii.max})
      for (double b : {radii.min, radii.max}) range = std::max(range, models_.bridge->rupture_distance(a, b));
    spdlog::info("wet scene: largest rupture distance {:.4g} m extends the neighbour cutoff", range);
  }
  nlist_.configure(range, options.skin > 0.0 ? options.skin : 0.1 * mean_d);

  // threads: 0 is OpenMP's default count (OMP_NUM_THREADS, else the CPUs); the engine's
  // own team runs them (thread_team.hpp: how its idle threads wait).
#ifdef _OPENMP
  threads_ = options.threads > 0 ? options.threads : omp_get_max_threads();
#else
  threads_ = options.threads > 0 ? options.threads : 1;
#endif
  team_ = std::make_unique<ThreadTeam>(threads_, wait_policy_from_environment());
  // Each thread's pair chunk, made once (not in the team's body: an allocation failing
  // there would leave that thread out of the barriers the others wait at). Each chunk
  // is whole cache lines of its own: one thread's writes never share a line with
  // another's.
  auto chunks = std::make_shared<std::vector<std::unique_ptr<PairChunk>>>();
  for (int t = 0; t < threads_; ++t) chunks->push_back(std::make_unique<PairChunk>());
  pass_chunks_ = chunks;
  auto slots = std::make_shared<PassSlots>();
  slots->flags.resize(static_cast<size_t>(threads_));
  slots->results.resize(static_cast<size_t>(threads_));
  pass_slots_ = slots;
  buffers_.assign(threads_, std::vector<double>(p_.size() * kBuf, 0.0));
  if (wet_) {
    bridge_buffers_.assign(threads_, std::vector<double>(p_.size() * kBridgeBuf + kBridgeBuf, 0.0));
    for (auto& b : bridge_buffers_) {
      void* start = b.data();
      size_t room = b.size() * sizeof(double);
      bridge_rows_.push_back(static_cast<double*>(
          std::align(kBridgeBuf * sizeof(double), p_.size() * kBridgeBuf * sizeof(double), start, room)));
    }
  }
  if (wall_friction_ > 0.0) {
    wall_history_.assign(p_.size() * 6 * history_size_, 0.0);
    wall_touching_.assign(p_.size() * 6, Touch::apart);
  }
  rebuild_neighbors();
  balance_threads();
  if (resort_interval_ > 0) gather_ghosts();  // as every re-sort does (no re-sort: the order stays the scene's)
}

void Simulation::compute_wall_constants() {
  const size_t cs = static_cast<size_t>(constants_size_);
  wall_constants_.resize(p_.size() * cs);
  for (size_t i = 0; i < p_.size(); ++i)
    models_.contact->write_wall_constants(p_.radius[i], p_.mass[i], wall_friction_, &wall_constants_[i * cs]);
}

void Simulation::compute_pair_constants(size_t e, int i, int j) {
  models_.contact->write_pair_constants(p_.radius[i], p_.radius[j], p_.mass[i], p_.mass[j],
                                        &contact_constants_[e * constants_size_]);
  // Bridge constants only while bridges act: a stage without them (radius expansion)
  // may have radii outside the range the bridge model was prepared for.
  if (wet_ && bridges_active_) compute_bridge_pair(e, i, j);
}

void Simulation::compute_bridge_pair(size_t e, int i, int j) {
  bridge_pairs_[e] = models_.bridge->pair(p_.radius[i], p_.radius[j]);
  const double rupture = bridge_pairs_[e].rupture_distance;
  if (!(rupture >= 0.0 && rupture < std::numeric_limits<double>::infinity()))
    throw BridgeError(fmt::format("the bridge model gave the pair of radii {:.6g} m and {:.6g} m the rupture "
                                  "distance {:.6g} m; a rupture distance is a finite length >= 0",
                                  p_.radius[i], p_.radius[j], rupture));
  // The squared distances below which the force loop's gap says contact and bridge
  // (the sum of radii as the loop adds them).
  const double sum_r = p_.radius[i] + p_.radius[j];
  const double reach = sum_r + rupture;
  auto gap_at = [sum_r](double d2) {
    double nrm[3];  // (not needed: the gap is)
    return pair_normal_and_gap(1.0, 0.0, 0.0, d2, sum_r, nrm);
  };
  bridge_reach_[e].contact_d2 = largest_holding(sum_r * sum_r, [&](double d2) { return gap_at(d2) < 0.0; });
  bridge_reach_[e].bridge_d2 = largest_holding(reach * reach, [&](double d2) { return gap_at(d2) <= rupture; });
  // In contact (D < 0) a bridge model evaluates the bridge at D = 0 (BridgeModel::
  // evaluate): the force is the pair's, the same at every step of the contact, made
  // here once, through the step's own batch call (so with its bits).
  const BridgePair* pp = &bridge_pairs_[e];
  const double zero = 0.0;
  bridge_forces(*models_.bridge, &pp, &zero, &bridge_contact_force_[e], 1, simd_);
}

void Simulation::rebuild_neighbors() {
  const std::vector<std::int64_t> old = nlist_.build(p_, step_, team_.get());
  const size_t n = nlist_.entries();
  const int h = history_size_;
  const int cs = constants_size_;
  // The new arrays in the spare storage (every entry is written below), the old ones
  // then kept there.
  EntryArrays& spare = spare_entry_arrays(n);
  std::vector<double>& cc = spare.constants;
  std::vector<double>& hist = spare.history;
  std::vector<Touch>& touch = spare.touching;
  std::vector<BridgePair>& bp = spare.bridge_pairs;
  std::vector<BridgeReach>& br = spare.reach;
  std::vector<double>& bf = spare.contact_force;
  std::swap(cc, contact_constants_);
  std::swap(bp, bridge_pairs_);
  std::swap(br, bridge_reach_);
  std::swap(bf, bridge_contact_force_);
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  entry_row_.resize(n);
  for (size_t i = 0; i + 1 < off.size(); ++i) {
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e) {
      entry_row_[e] = static_cast<int>(i);
      const std::int64_t o = old[e];
      if (o >= 0) {
        for (int k = 0; k < cs; ++k) contact_constants_[e * cs + k] = cc[o * cs + k];
        if (wet_) {
          bridge_pairs_[e] = bp[o];
          bridge_reach_[e] = br[o];
          bridge_contact_force_[e] = bf[o];
        }
        for (int k = 0; k < h; ++k) hist[e * h + k] = history_[o * h + k];
        touch[e] = touching_[o];
      } else {
        for (int k = 0; k < h; ++k) hist[e * h + k] = 0.0;
        touch[e] = Touch::apart;
        if (wet_ && !bridges_active_) {  // (compute_pair_constants makes them while bridges act)
          bridge_pairs_[e] = BridgePair{};
          bridge_reach_[e] = BridgeReach{};
          bridge_contact_force_[e] = 0.0;
        }
        compute_pair_constants(e, static_cast<int>(i), nb[e]);
      }
    }
  }
  std::swap(hist, history_);
  std::swap(touch, touching_);
  // The spare storage made as large as the live arrays, with room to grow, and written
  // once (its pages mapped), so that the next rebuilds and re-sorts allocate nothing.
  resize_with_room(cc, contact_constants_.size());
  resize_with_room(hist, history_.size());
  resize_with_room(touch, touching_.size());
  resize_with_room(bp, bridge_pairs_.size());
  resize_with_room(br, bridge_reach_.size());
  resize_with_room(bf, bridge_contact_force_.size());
  remake_index_state();
}

Simulation::EntryArrays& Simulation::spare_entry_arrays(size_t entries) {
  const size_t bridges = wet_ ? entries : 0;
  resize_with_room(spare_.constants, entries * static_cast<size_t>(constants_size_));
  resize_with_room(spare_.history, entries * static_cast<size_t>(history_size_));
  resize_with_room(spare_.touching, entries);
  resize_with_room(spare_.bridge_pairs, bridges);
  resize_with_room(spare_.reach, bridges);
  resize_with_room(spare_.contact_force, bridges);
  return spare_;
}

void Simulation::remake_index_state() {
  compute_wall_constants();
  update_part_ghosts();
  build_near_wall_list();
}

void Simulation::build_near_wall_list() {
  const double skin = nlist_.skin();
  near_wall_.clear();
  for (size_t i = 0; i < p_.size(); ++i) {
    const double pos[3] = {p_.position.x[i], p_.position.y[i], p_.position.z[i]};
    bool near = false;
    // Within 1.5 skins: between neighbour rebuilds a particle stays within half a skin
    // of where the list was built, so within one skin of where this list is made, and
    // a wall within a quarter skin.
    for (const Wall& w : walls_.walls)
      near |= !((w.side > 0 ? 1.0 : -1.0) * (w.position - pos[w.axis]) - p_.radius[i] >= 1.5 * skin);
    if (near) near_wall_.push_back(static_cast<int>(i));
  }
  for (int w = 0; w < 6; ++w) near_wall_at_[w] = walls_.walls[w].position;
}

void Simulation::balance_threads() {
  const auto& off = nlist_.offsets();
  // Each thread's share of the force loop: equal estimated costs, so that no thread
  // waits long at the barrier. In units of one entry's distance test: a row's own cost
  // (its wall tests) 4, a touching pair (the contact law, the scatter) 8 more. Measured
  // on dense10k at two threads, per step, the two threads' pairs: with a cost of 1 per
  // particle a part's pairs reach (its rows and its ghosts), 382 and 387 us while the
  // parts also summed and kicked their own rows; once the ghosts' sums and kicks moved
  // to the core whose pairs read them most (particle_split_), the first part's pairs
  // took 347 us against 369, and without that cost 355 against 357 (2.35e7
  // particle-steps/s against 2.31e7). The weights are the state's, not timings, so
  // that the split, and with it the results, stay reproducible.
  // And each ghost of a part (a particle beyond its rows that its pairs reach) 4: its
  // state's lines come from the other core's cache and its sum row goes back (session
  // 17, once the parts met at a plane, 428 ghosts on dense10k: with no ghost cost the
  // first part's pairs took 3 us more than the second's on close cores and 12-14 us
  // more on distant ones; labelled rounds of the two-thread speed-up at ghost costs
  // 0 / 2 / 4 / 6: close cores 1.920 / 1.919 / 1.917 / 1.904 over 92 rounds, distant
  // 1.781 / 1.802 / 1.813 / 1.761 over 9).
  constexpr std::int64_t kRowCost = 4, kContactCost = 8, kGhostCost = 4;
  static_assert(kRowCost >= kGhostCost, "a row must add at least the ghost it stops being: the bisection needs costs that grow");
  const size_t np = p_.size();
  std::vector<std::int64_t> cost(np + 1, 0);
  for (size_t i = 0; i < np; ++i) {
    std::int64_t c = kRowCost + (off[i + 1] - off[i]);
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e) c += kContactCost * (touching_[e] == Touch::touching);
    cost[i + 1] = cost[i] + c;
  }
  // A part's cost grows with its rows (a row adds kRowCost at least and turns one ghost
  // at most into a row), so the bound's bisection below holds, and a part's end under
  // a bound is the last row at which its cost is within it.
  const auto& nb = nlist_.neighbors();
  // The first row of the part whose pairs reach j (np: none yet); one part has no ghosts.
  std::vector<size_t> reached_by(threads_ > 1 ? np : 0, np);
  // Rows [b, e) from b on, one row at a time, with their ghosts (the particles >= e that
  // they reach): at(e, cost of rows [b, e)) for each e, until it returns false.
  auto scan_with_ghosts = [&](size_t b, auto&& at) {
    std::int64_t ghosts = 0;
    for (size_t e = b; e < np; ++e) {
      // With row e: e is no ghost of the part, the particles its pairs reach may be.
      std::int64_t g = ghosts - (reached_by[e] == b);
      for (std::int64_t k = off[e]; k < off[e + 1]; ++k) g += reached_by[static_cast<size_t>(nb[k])] != b;
      if (!at(e + 1, cost[e + 1] - cost[b] + kGhostCost * g)) return;
      for (std::int64_t k = off[e]; k < off[e + 1]; ++k) reached_by[static_cast<size_t>(nb[k])] = b;
      ghosts = g;
    }
  };
  // The first part's cost for each end (its start is fixed: one scan, not one per
  // bisection step; with two threads the only scan).
  std::vector<std::int64_t> first_cost;
  if (threads_ > 1) {
    first_cost.assign(np + 1, 0);
    scan_with_ghosts(0, [&](size_t e, std::int64_t c) {
      first_cost[e] = c;
      return true;
    });
  }
  // The parts of rows [b, e) greedily under a cost bound, each of one row at least: the
  // splits, or none where `threads_` parts do not cover the rows.
  auto split_under = [&](std::int64_t bound, std::vector<size_t>& split) {
    split.assign(static_cast<size_t>(threads_) + 1, np);
    split[0] = 0;
    size_t b = 0;
    for (int t = 0; t < threads_ && b < np; ++t) {
      size_t e = b + 1;
      if (t + 1 == threads_) {  // the last part's pairs stay within its rows: no ghosts
        e = static_cast<size_t>(std::upper_bound(cost.begin() + static_cast<std::ptrdiff_t>(b) + 1, cost.end(),
                                                 cost[b] + bound) - cost.begin()) - 1;
      } else if (b == 0) {
        e = static_cast<size_t>(std::upper_bound(first_cost.begin() + 1, first_cost.end(), bound) -
                                first_cost.begin()) - 1;
      } else {
        std::fill(reached_by.begin() + static_cast<std::ptrdiff_t>(b), reached_by.end(), np);
        scan_with_ghosts(b, [&](size_t end, std::int64_t c) {
          if (c > bound) return false;
          e = end;
          return true;
        });
      }
      e = std::max(e, b + 1);
      split[t + 1] = e;
      b = e;
    }
    return b == np;
  };
  // The least bound that `threads_` parts meet: bisection, from the mean part's cost
  // without ghosts (no split does better).
  std::int64_t lo = cost[np] / threads_, hi = cost[np] + kGhostCost * static_cast<std::int64_t>(np);
  std::vector<size_t> split;
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (split_under(mid, split))
      hi = mid;
    else
      lo = mid + 1;
  }
  split_under(hi, split);
  force_split_ = split;
  update_part_ghosts();
}

bool Simulation::adopt_force_split(const std::vector<size_t>& split) {
  bool fits = split.size() == static_cast<size_t>(threads_) + 1 && split.front() == 0 && split.back() == p_.size();
  for (size_t t = 1; fits && t < split.size(); ++t) fits = split[t - 1] <= split[t];
  if (!fits) return false;
  force_split_ = split;
  update_part_ghosts();
  return true;
}

void Simulation::update_part_ghosts() {
  // The particles each part's pairs reach beyond its rows (part_ghosts_): only those
  // and its rows of its buffer are zeroed and summed (the rest stays zero).
  if (force_split_.size() != static_cast<size_t>(threads_) + 1 || force_split_.back() != p_.size()) {
    // No split yet (the first build) or one of another particle count: an even one.
    force_split_.resize(static_cast<size_t>(threads_) + 1);
    for (int t = 0; t < threads_; ++t) even_range(p_.size(), threads_, t, force_split_[t], force_split_[t + 1]);
  }
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  part_ghosts_.assign(static_cast<size_t>(threads_), {});
  std::vector<unsigned char> seen;
  for (int t = 0; t + 1 < threads_; ++t) {  // the last part's pairs stay within its rows (j > i)
    const size_t end = force_split_[t + 1];
    seen.assign(p_.size(), 0);
    for (std::int64_t e = off[force_split_[t]]; e < off[end]; ++e)
      if (static_cast<size_t>(nb[e]) >= end) seen[nb[e]] = 1;
    for (size_t j = end; j < p_.size(); ++j)
      if (seen[j]) part_ghosts_[t].push_back(static_cast<int>(j));
  }
  // The threads' buffers all zero: each step zeroes only the rows it knows another
  // thread read last step (the reduction zeroes the rest of its own as it reads them),
  // and the rows and the ghosts change here.
  for (auto& b : buffers_) std::fill(b.begin(), b.end(), 0.0);
  for (auto& b : bridge_buffers_) std::fill(b.begin(), b.end(), 0.0);
  particle_split_ = force_split_;
  for (int t = 1; t < threads_; ++t) {
    const size_t b = force_split_[t], next = force_split_[t + 1];
    const size_t even = p_.size() * static_cast<size_t>(t) / static_cast<size_t>(threads_);
    // As many rows as part t - 1 has ghosts among part t's rows (gather_ghosts puts
    // them first; the rebuilds between re-sorts change a few).
    const std::vector<int>& g = part_ghosts_[t - 1];
    const size_t ghosts = static_cast<size_t>(std::lower_bound(g.begin(), g.end(), static_cast<int>(next)) -
                                              std::lower_bound(g.begin(), g.end(), static_cast<int>(b)));
    if (even > b) particle_split_[t] = std::min(even, b + ghosts);
    particle_split_[t] = std::max(particle_split_[t], particle_split_[t - 1]);
  }
}

double Simulation::order_disorder() const {
  const size_t n = p_.size();
  if (n < 2) return 0.0;
  // Each part after the first has its ghosts first (gather_ghosts): one descent of the
  // order's own where the rest of the part begins.
  const size_t own = threads_ > 1 && resort_interval_ > 0 ? static_cast<size_t>(threads_ - 1) : 0;
  const size_t descents = spatial_descents(p_, order_grid_);
  return static_cast<double>(descents > own ? descents - own : 0) / static_cast<double>(n - 1);
}

void Simulation::resort_particles() {
  ++resorts_;
  order_grid_ = spatial_grid(p_);
  apply_particle_order(spatial_order(p_, order_grid_));
}

bool Simulation::gather_ghosts() {
  // Each part's rows with the ghosts of earlier parts first (in their order), then the
  // rest: the particles another core reads each step then share a few cache lines at
  // the front of the rows (on dense10k at two threads ~110 lines per array in place of
  // several hundred), and their moves to and from that core cost as many. The split
  // stays: every pair keeps the part of its lower index, so the parts keep their pairs
  // and their ghosts.
  if (threads_ < 2) return false;
  const size_t n = p_.size();
  std::vector<unsigned char> ghost(n, 0);
  for (const auto& g : part_ghosts_)
    for (const int j : g) ghost[j] = 1;
  std::vector<size_t> order;
  order.reserve(n);
  for (int t = 0; t < threads_; ++t) {
    for (size_t i = force_split_[t]; i < force_split_[t + 1]; ++i)
      if (ghost[i]) order.push_back(i);
    for (size_t i = force_split_[t]; i < force_split_[t + 1]; ++i)
      if (!ghost[i]) order.push_back(i);
  }
  if (!apply_particle_order(order)) return false;
  // No new build: the renumbered list is the one a build at these positions makes
  // (the build just before saw the same positions; renumber() sorts the rows as a
  // build merges them and moves the reference positions with their particles), and
  // apply_particle_order carried every entry's state. What remains is what hangs on
  // the particles' indices. (A second build cost a two-thread re-sort half its time.)
  const auto& off = nlist_.offsets();
  for (size_t i = 0; i < n; ++i)
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e) entry_row_[e] = static_cast<int>(i);
  remake_index_state();
  return true;
}

bool Simulation::apply_particle_order(const std::vector<size_t>& order) {
  const size_t n = p_.size();
  bool same = true;
  for (size_t k = 0; k < n && same; ++k) same = order[k] == k;
  if (same) return false;
  std::vector<int> new_index(n);
  for (size_t k = 0; k < n; ++k) new_index[order[k]] = static_cast<int>(k);
  // The particles' arrays in the new order into the spare storage kept from the last
  // re-order, each thread a range of new indices, then swapped: no allocation, and
  // each core writes the lines its part will use (a re-order at two threads spent most
  // of its time taking the other core's half of every array into this one: dense10k,
  // 1.2 ms for each of a re-sort's two re-orders against 0.15 at one thread).
  Particles::each_array(p_, spare_particles_, [&](auto& live, auto& spare) { spare.resize(live.size()); });
  run_ranges(team_.get(), n, [&](int, size_t b, size_t e) {
    Particles::each_array(p_, spare_particles_, [&](auto& live, auto& spare) {
      if (live.empty()) return;  // (full_radius of a scene read from a file)
      for (size_t k = b; k < e; ++k) spare[k] = live[order[k]];
    });
  });
  Particles::each_array(p_, spare_particles_, [](auto& live, auto& spare) { live.swap(spare); });
  const size_t h = static_cast<size_t>(history_size_);
  if (!wall_touching_.empty()) {
    // Frictional walls: six histories per particle move with it.
    std::vector<double> wh(wall_history_.size());
    std::vector<Touch> wt(wall_touching_.size());
    for (size_t k = 0; k < n; ++k) {
      const size_t o = order[k];
      std::copy_n(&wall_touching_[o * 6], 6, &wt[k * 6]);
      std::copy_n(wall_history_.begin() + static_cast<std::ptrdiff_t>(o * 6 * h), 6 * h,
                  wh.begin() + static_cast<std::ptrdiff_t>(k * 6 * h));
    }
    wall_history_.swap(wh);
    wall_touching_.swap(wt);
  }
  // Per-pair state follows the renumbered list. A pair whose order flipped (the old i
  // is now the higher index) has its constants written again for the new order and
  // its history negated: history is stored for (lower, higher) index as the tangential
  // spring of the lower relative to the higher (as checkpoints store it by id).
  const NeighborList::Renumbering r = nlist_.renumber(new_index, team_.get());
  const size_t m = r.from.size();
  const size_t cs = static_cast<size_t>(constants_size_);
  // The new arrays in the spare storage (every entry is written), the old ones then
  // kept there.
  EntryArrays& spare = spare_entry_arrays(m);
  std::vector<double>& cc = spare.constants;
  std::vector<double>& hist = spare.history;
  std::vector<Touch>& touch = spare.touching;
  std::vector<BridgePair>& bp = spare.bridge_pairs;
  std::vector<BridgeReach>& br = spare.reach;
  std::vector<double>& bf = spare.contact_force;
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  run_ranges(team_.get(), n, [&](int, size_t row_begin, size_t row_end) {
    for (size_t i = row_begin; i < row_end; ++i) {
      for (std::int64_t e = off[i]; e < off[i + 1]; ++e) {
        const size_t o = static_cast<size_t>(r.from[e]);
        const bool flip = r.flipped[e];
        const size_t ue = static_cast<size_t>(e);
        if (flip)
          models_.contact->write_pair_constants(p_.radius[i], p_.radius[nb[e]], p_.mass[i], p_.mass[nb[e]], &cc[ue * cs]);
        else
          std::copy_n(&contact_constants_[o * cs], cs, &cc[ue * cs]);
        for (size_t k = 0; k < h; ++k) hist[ue * h + k] = flip ? -history_[o * h + k] : history_[o * h + k];
        touch[ue] = touching_[o];
        if (!bp.empty()) bp[ue] = bridge_pairs_[o];
        if (!br.empty()) br[ue] = bridge_reach_[o];  // (r_i + r_j is r_j + r_i, bit for bit)
        if (!bf.empty()) bf[ue] = bridge_contact_force_[o];
      }
    }
  });
  contact_constants_.swap(cc);
  history_.swap(hist);
  touching_.swap(touch);
  bridge_pairs_.swap(bp);
  bridge_reach_.swap(br);
  bridge_contact_force_.swap(bf);
  return true;
}

void Simulation::set_material(const Material& m) {
  material_ = m;
  models_.contact->prepare(material_);
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  for (size_t i = 0; i + 1 < off.size(); ++i)
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e)
      models_.contact->write_pair_constants(p_.radius[i], p_.radius[nb[e]], p_.mass[i], p_.mass[nb[e]],
                                            &contact_constants_[e * constants_size_]);
  compute_wall_constants();
  // The forces of the last step stay valid for the next half kick; the new material
  // acts from the next force computation.
}

void Simulation::refresh_particles() {
  min_radius_ = *std::min_element(p_.radius.begin(), p_.radius.end());
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  for (size_t i = 0; i + 1 < off.size(); ++i)
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e) compute_pair_constants(e, static_cast<int>(i), nb[e]);
  rebuild_neighbors();
  balance_threads();
  forces_valid_ = false;
  sums_ = ParticleSums{};  // the radii changed
}

void Simulation::set_bridges_active(bool active) {
  if (wet_ && active && !bridges_active_) {
    bridges_active_ = true;
    const auto& off = nlist_.offsets();
    const auto& nb = nlist_.neighbors();
    for (size_t i = 0; i + 1 < off.size(); ++i)
      for (std::int64_t e = off[i]; e < off[i + 1]; ++e) compute_bridge_pair(e, static_cast<int>(i), nb[e]);
  }
  bridges_active_ = active;
}

bool Simulation::compute_forces(bool update_history, const Integrator* kick, bool first_half) {
  const bool records = want_interactions_;
  const bool smooth_walls = !(wall_friction_ > 0.0);
  // Smooth walls in a step (the positions within half the skin of the neighbour
  // list's): only the particles near a wall can touch one. The list is made again
  // where a wall has moved a quarter of the skin since it was made.
  const bool use_near_wall = smooth_walls && walls_.enabled && kick != nullptr;
  if (use_near_wall) {
    bool moved = false;
    for (int w = 0; w < 6; ++w)
      moved |= !(std::fabs(walls_.walls[w].position - near_wall_at_[w]) < 0.25 * nlist_.skin());
    if (moved) build_near_wall_list();
  }

  std::vector<std::vector<Interaction>> thread_records(records ? threads_ : 0);
  const bool sums = kick && keep_sums_;
  bool stopped = false;
  auto& chunks = *static_cast<std::vector<std::unique_ptr<PairChunk>>*>(pass_chunks_.get());
  PassSlots& slots = *static_cast<PassSlots*>(pass_slots_.get());
  PassFlags* const flags = slots.flags.data();
  PassResults* const results = slots.results.data();

  // The work is split into threads_ parts, each with its own buffer, counts and
  // records, summed in part order (one part per thread of the engine's team; the loops
  // over parts would take several per thread and give the same sums).
  team_->run([&](int tid) {
    const double t_entry = time_phases_ ? monotonic_us() : 0.0;
    const int team = threads_;
    // The pair loop's inputs, declared here: the body's own locals (in registers),
    // not the caller's through the body's references (reloaded after every store a
    // char might alias: 2-4 % of a one-thread step).
    const int h = history_size_;
    const int cs = constants_size_;
    const bool wet = wet_ && bridges_active_;
    const ContactLaw& law = *models_.contact;
    const BridgeModel* bridge = wet ? models_.bridge.get() : nullptr;
    const auto& off = nlist_.offsets();
    const auto& nb = nlist_.neighbors();
    const double* x = p_.position.x.data();
    const double* y = p_.position.y.data();
    const double* z = p_.position.z.data();
    const double* vx = p_.velocity.x.data();
    const double* vy = p_.velocity.y.data();
    const double* vz = p_.velocity.z.data();
    const double* wx = p_.angular_velocity.x.data();
    const double* wy = p_.angular_velocity.y.data();
    const double* wz = p_.angular_velocity.z.data();
    const double* rad = p_.radius.data();
    const double* pair_constants = contact_constants_.data();
    const double* wall_constants = wall_constants_.data();
    // Raw pointers in locals: the loops store bytes (touching flags), which may alias
    // anything reachable through `this` or through the team's body's references;
    // locals keep the compiler from reloading every vector's data pointer after each
    // such store.
    const std::int64_t* offsets = off.data();
    const int* neighbors = nb.data();
    const int* entry_row = entry_row_.data();
    const BridgePair* bridge_pairs = bridge_pairs_.data();
    const BridgeReach* bridge_reach = bridge_reach_.data();
    const double* bridge_contact_force = bridge_contact_force_.data();
    double* history = history_.data();
    Touch* touching = touching_.data();
    double* wall_history = wall_history_.data();
    Touch* wall_touching = wall_touching_.data();
    const double dt = dt_;
    const SimdMode simd = simd_;
    const int* near_wall = near_wall_.data();
    const size_t near_count = near_wall_.size();
    // The bridge records' second line, where the model reads past the first (a
    // tabulated series of more than seven terms, the toroidal model's solve).
    const bool prefetch_second_line = bridge && bridge->record_bytes_per_evaluation() > 64;
    // The contact forces and torques of a chunk of particle contacts in vector registers
    // where that pays; elsewhere the scalar loop that also takes walls and records.
    const bool vector_scatter =
        simd == SimdMode::always || (simd == SimdMode::automatic && contact_scatter_vector_pays());

    // The region's own copy: the parameter is shared with the team through a pointer
    // (the lambda's reference capture), and the reach passes reloaded it after every
    // flag they store.
    const bool keep_history = update_history;
    // Simulation::time_phases: the phases' ends on this thread's clock.
    const bool timing = time_phases_ && first_half;
    double t_start = timing ? monotonic_us() : 0.0, t_first = t_start, t_first_wait = t_start, t_pairs = t_start,
           t_pairs_wait = t_start;
    // The first half of the step (a particle_local integrator: the caller's step)
    // over each part's rows, and the skin test; a particle beyond half the skin stops
    // the pass before the pairs (all threads alike), for the caller to rebuild the
    // list. One run of the team per step, not two: each is one more meeting of the
    // threads.
    // This thread's parts' flags from the last pass cleared, written only where set.
    for (int q = tid; q < threads_; q += team) {
      PassFlags& f = flags[q];
      if (f.first_error) f.first_error = nullptr;
      if (f.pair_error) f.pair_error = nullptr;
      if (f.kick_error) f.kick_error = nullptr;
    }
    if (first_half) {
      for (int q = tid; q < threads_; q += team) {
        try {
          kick->first_half(p_, dt, particle_split_[q], particle_split_[q + 1]);
          const unsigned char moved = nlist_.moved_beyond_skin(p_, particle_split_[q], particle_split_[q + 1]) ? 1 : 0;
          if (flags[q].moved != moved) flags[q].moved = moved;
        } catch (...) {
          flags[q].first_error = std::current_exception();
        }
      }
      if (timing) t_first = monotonic_us();
      team_->barrier(tid);
      if (timing) t_first_wait = monotonic_us();
    }
    bool stop = false;
    for (int q = 0; first_half && q < threads_; ++q) stop = stop || flags[q].moved || flags[q].first_error;
    if (tid == 0) stopped = stop;
    if (!stop) {
      int part = tid;
      double* buf = nullptr;
      double* bbuf = nullptr;  // the part's bridge sums (wet)
      StepCounts cnt;
      std::array<double, 18> wall_f{};
      std::vector<Interaction>* rec = nullptr;
      PairChunk& ch = *chunks[static_cast<size_t>(tid)];
      ch.clear();  // (kept from the last step: empty unless that step failed mid-chunk)
      double* const scratch = ch.scratch;

      // A particle's contact with wall w into the chunk (the particle pairs' are staged
      // below): the geometry as for a particle pair, with the wall as j at the contact
      // point (arm 0), moving at `vw`, not rotating. `hist` is the stored history (null:
      // none kept), `fresh` whether the contact just formed.
      // The lambdas take the pair loop's read-only inputs by value: captured by
      // reference, a variable has its address taken, the team's body shares it through
      // a pointer, and the pair loop reloads it after every store of a pointer or an int
      // (which might alias it), twice per pair.
      auto add_wall = [&, vx, vy, vz, wx, wy, wz, h, update_history](int i, int w, double gap, const double nrm[3], double ai, const double vw[3],
                          const double* constants, double* hist, bool fresh) {
        const double aj = 0.0, wj[3] = {0.0, 0.0, 0.0};
        const int c = ch.nc++;
        ch.walls = true;
        ch.i[c] = i;
        ch.j[c] = -1 - w;
        ch.ai[c] = ai;
        ch.aj[c] = aj;
        for (int a = 0; a < 3; ++a) ch.n[a][c] = nrm[a];
        ch.cbforce[c] = 0.0;  // no bridge with a wall
        ch.overlap[c] = -gap;
        // Velocity of i relative to the wall at the point of action, rotation included.
        const double wi[3] = {wx[i], wy[i], wz[i]};
        const double arm_i[3] = {ai * nrm[0], ai * nrm[1], ai * nrm[2]};
        const double arm_j[3] = {-aj * nrm[0], -aj * nrm[1], -aj * nrm[2]};
        double ci[3], cj[3];
        cross(wi, arm_i, ci);
        cross(wj, arm_j, cj);
        ch.v_rel[0][c] = vx[i] + ci[0] - vw[0] - cj[0];
        ch.v_rel[1][c] = vy[i] + ci[1] - vw[1] - cj[1];
        ch.v_rel[2][c] = vz[i] + ci[2] - vw[2] - cj[2];
        ch.constants[c] = constants;
        double* work = &scratch[static_cast<size_t>(c) * h];
        if (hist && update_history) {
          if (fresh)
            for (int q = 0; q < h; ++q) hist[q] = 0.0;
          work = hist;
        } else {
          for (int q = 0; q < h; ++q) work[q] = (hist && !fresh) ? hist[q] : 0.0;
        }
        ch.history[c] = work;
      };

      // An interaction's record (diagnostic evaluations only).
      auto record = [&, x, y, z](int i, int j, double gap, const double nrm[3], double ai, const double fc[3],
                                 const double fw[3], bool contact, bool has_bridge) {
        Interaction it;
        it.i = i;
        it.j = j;
        it.gap = gap;
        it.contact = contact;
        it.bridge = has_bridge;
        const double pos_i[3] = {x[i], y[i], z[i]};
        for (int a = 0; a < 3; ++a) {
          it.normal[a] = nrm[a];
          it.point[a] = pos_i[a] + ai * nrm[a];
          it.contact_force[a] = fc[a];
          it.capillary_force[a] = fw[a];
        }
        rec->push_back(it);
      };
      // The chunk's laws, one call each, then the forces and torques into the buffers
      // in pair order (so a fixed thread count gives identical sums).
      auto flush_chunk = [&, bridge, dt, simd, smooth_walls, vector_scatter]() {
        if (ch.nc > 0) {
          ContactBatch b;
          b.size = ch.nc;
          b.dt = dt;
          b.overlap = ch.overlap;
          for (int c = 0; c < 3; ++c) {
            b.n[c] = ch.n[c];
            b.v_rel[c] = ch.v_rel[c];
            b.f[c] = ch.f[c];
          }
          b.constants = ch.constants;
          b.history = ch.history;
          b.fn = ch.fn;
          b.simd = simd;
          law.compute_batch(b);
        }
        if (ch.walls || rec || !vector_scatter) {
          for (int c = 0; c < ch.nc; ++c) {
            const int i = ch.i[c], j = ch.j[c];
            const double nrm[3] = {ch.n[0][c], ch.n[1][c], ch.n[2][c]};
            double fc[3] = {ch.f[0][c], ch.f[1][c], ch.f[2][c]}, fw[3] = {0, 0, 0};
            double* bi = buf + static_cast<size_t>(i) * kBuf;
            cnt.contact_force_sum += std::fabs(ch.fn[c]);
            if (j < 0) {
              // A wall: smooth (the paper) keeps the normal component only.
              const int w = -1 - j;
              const int axis = walls_.walls[w].axis;
              if (smooth_walls)
                for (int a = 0; a < 3; ++a)
                  if (a != axis) fc[a] = 0.0;
              const double arm_i[3] = {ch.ai[c] * nrm[0], ch.ai[c] * nrm[1], ch.ai[c] * nrm[2]};
              double t[3];
              cross(arm_i, fc, t);
              for (int a = 0; a < 3; ++a) {
                bi[a] += fc[a];
                bi[3 + a] += t[a];
                wall_f[3 * w + a] -= fc[a];
              }
              ++cnt.wall_contacts;
            } else {
              double* bj = buf + static_cast<size_t>(j) * kBuf;
              ++cnt.contacts;
              if (bridge) {
                // Eq. (1): attractive, along the line of centres, at max(D, 0).
                const double f = ch.cbforce[c];
                for (int a = 0; a < 3; ++a) fw[a] = f * nrm[a];
                ++cnt.bridges;
              }
              double force[3], ti[3], tj[3];
              contact_sums(nrm, fc, fw, ch.ai[c], ch.aj[c], force, ti, tj);
              for (int a = 0; a < 3; ++a) {
                bi[3 + a] += ti[a];
                bj[3 + a] += tj[a];
              }
              for (int a = 0; a < 3; ++a) {
                bi[a] += force[a];
                bj[a] -= force[a];
              }
            }
            if (rec) record(i, j, -ch.overlap[c], nrm, ch.ai[c], fc, fw, true, bridge && j >= 0);
          }
        } else {
          // Particle contacts only: their forces and torques for the whole chunk in vector
          // registers, then added to the buffers in contact order (the same sums).
          ContactScatterBatch sb;
          sb.size = ch.nc;
          for (int a = 0; a < 3; ++a) {
            sb.n[a] = ch.n[a];
            sb.f[a] = ch.f[a];
            sb.force[a] = ch.force[a];
            sb.torque_i[a] = ch.torque_i[a];
            sb.torque_j[a] = ch.torque_j[a];
          }
          sb.ai = ch.ai;
          sb.aj = ch.aj;
          if (bridge) sb.bridge_force = ch.cbforce;
          contact_scatter_vector(sb, false);
          for (int c = 0; c < ch.nc; ++c) {
            double* bi = buf + static_cast<size_t>(ch.i[c]) * kBuf;
            double* bj = buf + static_cast<size_t>(ch.j[c]) * kBuf;
            for (int a = 0; a < 3; ++a) {
              bi[3 + a] += ch.torque_i[a][c];
              bj[3 + a] += ch.torque_j[a][c];
            }
            for (int a = 0; a < 3; ++a) {
              bi[a] += ch.force[a][c];
              bj[a] -= ch.force[a][c];
            }
            cnt.contact_force_sum += std::fabs(ch.fn[c]);
          }
          cnt.contacts += ch.nc;
          if (bridge) cnt.bridges += ch.nc;  // the contacts' bridges
        }
        ch.clear();
      };
      // A model that fails (a bridge model's solver, a run-time plugin) must not throw
      // out of the parallel region (std::terminate): the thread keeps its first failure,
      // drops the chunk, and the step ends with that error, in thread order.
      auto flush = [&]() {
        if (flags[part].pair_error) {
          ch.clear();
          return;
        }
        try {
          flush_chunk();
        } catch (...) {
          flags[part].pair_error = std::current_exception();
          ch.clear();
        }
      };

      // Pair entry e (i, j at gap `gap`, unit normal from i to j) into contact slot c;
      // the caller decides whether the contact claims the slot (`contact`: the flag to
      // keep). Contact point / gap mid-point: r_i + D/2 from centre i along n (DESIGN.md).
      auto stage_contact = [&, vx, vy, vz, wx, wy, wz, rad, pair_constants, history, touching, cs, h, update_history](
                               int c, std::int64_t e, int i, int j, double gap, const double nrm[3], bool contact)
                               __attribute__((always_inline)) {
        const bool fresh = touching[e] == Touch::apart;
        if (update_history) touching[e] = Touch(contact);
        const double ai = rad[i] + 0.5 * gap, aj = rad[j] + 0.5 * gap;
        ch.i[c] = i;
        ch.j[c] = j;
        ch.ai[c] = ai;
        ch.aj[c] = aj;
        for (int a = 0; a < 3; ++a) ch.n[a][c] = nrm[a];
        ch.overlap[c] = -gap;
        // Velocity of i relative to j at the point of action, rotation included.
        const double vi[3] = {vx[i], vy[i], vz[i]}, spin_i[3] = {wx[i], wy[i], wz[i]};
        const double vj[3] = {vx[j], vy[j], vz[j]}, wj[3] = {wx[j], wy[j], wz[j]};
        const double arm_i[3] = {ai * nrm[0], ai * nrm[1], ai * nrm[2]};
        const double arm_j[3] = {-aj * nrm[0], -aj * nrm[1], -aj * nrm[2]};
        double ci[3], cj[3];
        cross(spin_i, arm_i, ci);
        cross(wj, arm_j, cj);
        ch.v_rel[0][c] = vi[0] + ci[0] - vj[0] - cj[0];
        ch.v_rel[1][c] = vi[1] + ci[1] - vj[1] - cj[1];
        ch.v_rel[2][c] = vi[2] + ci[2] - vj[2] - cj[2];
        ch.constants[c] = pair_constants + e * cs;
        double* hist = history + e * h;
        if (update_history) {
          if (contact && fresh)
            for (int r = 0; r < h; ++r) hist[r] = 0.0;
          ch.history[c] = hist;
        } else {
          double* work = &scratch[static_cast<size_t>(c) * h];
          for (int r = 0; r < h; ++r) work[r] = fresh ? 0.0 : hist[r];
          ch.history[c] = work;
        }
      };

      for (part = tid; part < threads_; part += team) {
        // The buffer is zero but for the rows another thread summed last step (the
        // reduction zeroes the rows of its own buffer as it reads them): the ghosts, and
        // the leading rows the particle split gives the thread before. Zeroed here, by
        // the core that writes them next.
        auto zero_rows_read_elsewhere = [&](double* rows, size_t stride) {
          std::fill(rows + force_split_[part] * stride, rows + particle_split_[part] * stride, 0.0);
          for (const int g : part_ghosts_[part]) std::fill_n(rows + static_cast<size_t>(g) * stride, stride, 0.0);
        };
        buf = buffers_[part].data();
        zero_rows_read_elsewhere(buf, kBuf);
        if (bridge) {
          bbuf = bridge_rows_[part];
          zero_rows_read_elsewhere(bbuf, kBridgeBuf);
        }
        cnt = StepCounts{};
        wall_f = {};
        rec = records ? &thread_records[part] : nullptr;
        // The part's rows in batches of whole rows, at most kRowBlock entries (a longer
        // row alone, a block at a time): first the reach test over a block's entries,
        // then the pairs in reach. Neither pass jumps on a pair's outcome (an entry in
        // reach, a contact, a bridge is kept by advancing a count), so out-of-order
        // execution overlaps pairs instead of restarting at every mispredicted branch:
        // ~55 % of a dense sample's entries are in reach, a coin toss for the predictor.
        // And the passes run over several rows at once: a loop's exit is mispredicted
        // once per batch, not twice per row (rows hold 4 entries on average).
        const size_t part_end = force_split_[part + 1];
        for (size_t i0 = force_split_[part], i1 = i0; i0 < part_end; i0 = i1) {
          const std::int64_t batch_begin = offsets[i0];
          i1 = i0 + 1;
          while (i1 < part_end && offsets[i1 + 1] - batch_begin <= kRowBlock) ++i1;
          for (std::int64_t e0 = batch_begin, e_end = offsets[i1]; e0 < e_end; e0 += kRowBlock) {
            const int m = static_cast<int>(std::min<std::int64_t>(kRowBlock, e_end - e0));
            std::int64_t sel[kRowBlock];
            int si[kRowBlock];
            alignas(64) double sdx[kRowBlock], sdy[kRowBlock], sdz[kRowBlock], sd2[kRowBlock], ssum[kRowBlock];
            // Entry e (row i) into selection slot q (kept where the caller's count advances).
            auto select = [&](int q, std::int64_t e, int i, double dx, double dy, double dz, double d2, double sum_r) {
              sel[q] = e;
              si[q] = i;
              sdx[q] = dx;
              sdy[q] = dy;
              sdz[q] = dz;
              sd2[q] = d2;
              ssum[q] = sum_r;
            };
            // The selected pair q's gap, and its unit normal from i to j.
            auto geometry = [&](int q, double nrm[3]) {
              return pair_normal_and_gap(sdx[q], sdy[q], sdz[q], sd2[q], ssum[q], nrm);
            };
            if (!bridge) {
              // Dry: in reach is in contact, up to rounding (decided below, from the gap).
              int ns = 0;
              for (int q = 0; q < m; ++q) {
                const std::int64_t e = e0 + q;
                const int i = entry_row[e], j = neighbors[e];
                const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
                const double d2 = dx * dx + dy * dy + dz * dz;
                const double sum_r = rad[i] + rad[j];
                const bool in_reach = d2 < sum_r * sum_r;
                select(ns, e, i, dx, dy, dz, d2, sum_r);
                ns += in_reach;
                // Out of reach: no contact now (a pair in reach is set below).
                if (keep_history)  // as a bitwise and: a select here compiles to a jump per entry
                  touching[e] = Touch(static_cast<unsigned char>(touching[e]) & static_cast<unsigned char>(in_reach));
              }
              for (int q = 0; q < ns; ++q) {
                const std::int64_t e = sel[q];
                const int j = neighbors[e];
                double nrm[3];
                const double gap = geometry(q, nrm);
                const bool contact = gap < 0.0;  // not: in reach by rounding only
                // The next contact slot is filled whether or not the pair touches, and
                // only a contact claims it: no jump on the outcome.
                const int c = ch.nc;
                stage_contact(c, e, si[q], j, gap, nrm, contact);
                ch.nc = c + contact;
                if (ch.nc == kChunk) flush();
              }
              continue;
            }
            // Wet: the reach test also sorts the pairs in reach into contacts and bridges
            // without a contact, so that each kind has a pass of its own and a bridge
            // without a contact costs its geometry and its force only (no relative
            // velocity, history or contact slot). The selection holds the bridges from
            // its front (slots 0, 1, ..., in pair order) and the contacts from its back
            // (slots m-1, m-2, ...): each in one run of slots, the bridges' as the vector
            // kernels read them, in place. In reach is a bridge: the entry's
            // squared-distance thresholds (BridgeReach) give the verdicts of the gap the
            // passes compute, sqrt(d2) - (r_i + r_j): < 0 a contact, <= the rupture
            // distance a bridge, each in one comparison.
            int ncq = 0, noq = 0;
            for (int q = 0; q < m; ++q) {
              const std::int64_t e = e0 + q;
              const int i = entry_row[e], j = neighbors[e];
              const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
              const double d2 = dx * dx + dy * dy + dz * dz;
              const double sum_r = rad[i] + rad[j];
              const BridgeReach reach = bridge_reach[e];
              const bool in_reach = d2 <= reach.bridge_d2;
              const bool contact = d2 <= reach.contact_d2;  // (a contact has its bridge: within reach)
              // An entry out of reach fills the next bridge slot, which the next bridge
              // takes again: the two runs never meet (ncq + noq < m until the last).
              select(contact ? m - 1 - ncq : noq, e, i, dx, dy, dz, d2, sum_r);
              ncq += contact;
              noq += in_reach && !contact;
              // Not a contact now: apart (a contact's flag is set by its pass, which
              // reads the old one first).
              if (keep_history)
                touching[e] = Touch(static_cast<unsigned char>(touching[e]) & static_cast<unsigned char>(contact));
            }
            // The bridges' records and particles j, for their pass after the contacts':
            // fetch the lines the model reads (the rupture distance and 7 series terms
            // share the first) now.
            alignas(64) const BridgePair* pairs[kRowBlock];
            int sj[kRowBlock];
            for (int q = 0; q < noq; ++q) {
              const std::int64_t e = sel[q];
              pairs[q] = bridge_pairs + e;
              sj[q] = neighbors[e];
              const char* record = reinterpret_cast<const char*>(pairs[q]);
              __builtin_prefetch(record);
              if (prefetch_second_line) __builtin_prefetch(record + 64);
            }
            // The contacts, in pair order, each with its bridge's force in contact: the
            // pair's force at D = 0, no evaluation, no record to fetch.
            for (int k = 0; k < ncq; ++k) {
              const int q = m - 1 - k;
              const std::int64_t e = sel[q];
              double nrm[3];
              const double gap = geometry(q, nrm);
              const int c = ch.nc;
              stage_contact(c, e, si[q], neighbors[e], gap, nrm, true);
              ch.cbforce[c] = bridge_contact_force[e];
              ch.nc = c + 1;
              if (ch.nc == kChunk) flush();
            }
            if (noq > 0 && !flags[part].pair_error) {
              // The bridges without a contact, where the reach test put them: their
              // normals and gaps in place, their forces, a register of pairs at a time,
              // and their sums (Eq. (1): along the line of centres, no torque). The
              // kernels' padding lanes reach into the contacts' slots, done with.
              try {
                PairGeometryBatch g;
                g.size = noq;
                g.d[0] = sdx;
                g.d[1] = sdy;
                g.d[2] = sdz;
                g.d2_gap = sd2;
                g.sum_r = ssum;
                pair_geometry(g, simd);
                alignas(64) double force[kRowBlock];
                bridge_forces(*bridge, pairs, sd2, force, noq, simd);
                BridgeScatterBatch bs;
                bs.size = noq;
                bs.i = si;
                bs.j = sj;
                bs.n[0] = sdx;
                bs.n[1] = sdy;
                bs.n[2] = sdz;
                bs.force = force;
                bs.buffer = bbuf;
                bs.stride = kBridgeBuf;
                bridge_scatter(bs, simd);
                for (int q = 0; rec && q < noq; ++q) {
                  const double nrm[3] = {sdx[q], sdy[q], sdz[q]}, zero[3] = {0, 0, 0};
                  const double fw[3] = {force[q] * nrm[0], force[q] * nrm[1], force[q] * nrm[2]};
                  record(si[q], sj[q], sd2[q], nrm, rad[si[q]] + 0.5 * sd2[q], zero, fw, false, true);
                }
                cnt.bridges += noq;
              } catch (...) {
                flags[part].pair_error = std::current_exception();
              }
            }
          }
        }
        // Planar walls, through the same geometry: the wall is the pair's j, moving
        // along its axis, not rotating; smooth (the paper) unless wall_friction > 0.
        // After all the part's pairs: each particle's buffer sums its pairs, then its
        // walls, as when each row was followed by its walls (no later row reaches a lower
        // index), and the chunks of pairs do not depend on where rows or batches begin
        // (entries out of reach, which a list rebuilt elsewhere has others of).
        flush();
        // The six gaps first, and whether a particle touches any wall, without a jump per
        // wall: ~4 in 5 particles of a dense sample touch none. The distance from the
        // centre to a plane, toward the wall, is a signed difference: exact.
        double wall_at[6], wall_sign[6];
        int wall_axis[6];
        for (int w = 0; w < 6; ++w) {
          wall_at[w] = walls_.walls[w].position;
          wall_sign[w] = walls_.walls[w].side > 0 ? 1.0 : -1.0;
          wall_axis[w] = walls_.walls[w].axis;
        }
        auto walls_of = [&](int i) {
          const double ri = rad[i];
          const double pos_i[3] = {x[i], y[i], z[i]};
          double gaps[6];
          bool any = false;
          for (int w = 0; w < 6; ++w) {
            gaps[w] = wall_sign[w] * (wall_at[w] - pos_i[wall_axis[w]]) - ri;
            any |= !(gaps[w] >= 0.0);
          }
          if (!any && smooth_walls) return;  // frictional walls also clear the flags of walls not touched
          for (int w = 0; w < 6; ++w) {
            const Wall& wall = walls_.walls[w];
            const double gap = gaps[w];
            const size_t wi = static_cast<size_t>(i) * 6 + w;
            if (gap >= 0.0) {
              if (!smooth_walls && update_history) wall_touching[wi] = Touch::apart;
              continue;
            }
            double nrm[3] = {0, 0, 0}, vw[3] = {0, 0, 0};
            nrm[wall.axis] = wall.side > 0 ? 1.0 : -1.0;
            vw[wall.axis] = wall.velocity;
            double* hist = nullptr;
            bool fresh = true;
            if (!smooth_walls) {
              hist = wall_history + wi * h;
              fresh = wall_touching[wi] == Touch::apart;
              if (update_history) wall_touching[wi] = Touch::touching;
            }
            add_wall(i, w, gap, nrm, ri + 0.5 * gap, vw, wall_constants + static_cast<size_t>(i) * cs, hist, fresh);
            if (ch.nc == kChunk) flush();
          }
        };
        if (walls_.enabled && use_near_wall) {
          // The particles near a wall (the same ones touch, in the same order).
          const int* first = std::lower_bound(near_wall, near_wall + near_count, static_cast<int>(force_split_[part]));
          const int* last = std::lower_bound(first, near_wall + near_count, static_cast<int>(part_end));
          for (const int* it = first; it != last; ++it) walls_of(*it);
        } else if (walls_.enabled) {
          for (size_t ii = force_split_[part]; ii < part_end; ++ii) walls_of(static_cast<int>(ii));
        }
        flush();
        // The records in one order whatever the blocks (the bridges of a block are
        // recorded when it is done, the contacts when their chunk is): by pair, i then j
        // (a wall's j is -1 - w), so that the statistics made from them sum them alike
        // in a run and in its resumed copy.
        if (rec)
          std::sort(rec->begin(), rec->end(),
                    [](const Interaction& a, const Interaction& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
        results[part].counts = cnt;
        results[part].wall = wall_f;
      }
      if (timing) t_pairs = monotonic_us();

      // Deterministic reduction: each particle sums the part buffers in part order; then
      // (a particle_local integrator) the second half kick of the same particles, while
      // their forces are in cache.
      team_->barrier(tid);
      if (timing) t_pairs_wait = monotonic_us();
      bool failed = false;
      const bool wet_pass = bridge != nullptr;  // the bridges without a contact have sums of their own
      for (int t = 0; t < threads_; ++t) failed = failed || flags[t].pair_error;
      std::vector<const int*> ghost(static_cast<size_t>(threads_)), ghost_end(static_cast<size_t>(threads_));
      const double* mass = p_.mass.data();
      double* fx = p_.force.x.data();
      double* fy = p_.force.y.data();
      double* fz = p_.force.z.data();
      double* tx = p_.torque.x.data();
      double* ty = p_.torque.y.data();
      double* tz = p_.torque.z.data();
      for (int q = tid; q < threads_; q += team) {
        // The thread's particles (particle_split_): the force parts' rows among them,
        // each summed as its part sums it.
        const size_t plo = particle_split_[q], phi = particle_split_[q + 1];
        for (part = 0; part < threads_; ++part) {
          // The part's own rows: their sums are in this core's cache, and so are the
          // positions and velocities its pairs read most (kicked here).
          const size_t lo = std::max(force_split_[part], plo), hi = std::min(force_split_[part + 1], phi);
          if (lo >= hi) continue;
          // Where each earlier part's ghosts enter these rows (the later parts' pairs
          // never reach a lower index).
          for (int t = 0; t < part; ++t) {
            const auto& g = part_ghosts_[t];
            ghost[t] = std::lower_bound(g.data(), g.data() + g.size(), static_cast<int>(lo));
            ghost_end[t] = g.data() + g.size();
          }
          double* const own_buf = buffers_[part].data();
          double* const own_bridge = wet_pass ? bridge_rows_[part] : nullptr;
          const bool own_part = part == q;
          // Row ii: the part's own sums added to those of the earlier parts (s, and sb of
          // the bridges without a contact), then into the particle's force and torque
          // (and gravity).
          auto finish_row = [&](size_t ii, double s[kBuf], double sb[3]) {
            take_row<kBuf>(s, own_buf + ii * kBuf, own_part);
            if (own_bridge) {
              take_row<3>(sb, own_bridge + ii * kBridgeBuf, own_part);
              for (int c = 0; c < 3; ++c) s[c] += sb[c];
            }
            const double m = mass[ii];
            fx[ii] = s[0] + m * gravity_[0];
            fy[ii] = s[1] + m * gravity_[1];
            fz[ii] = s[2] + m * gravity_[2];
            tx[ii] = s[3];
            ty[ii] = s[4];
            tz[ii] = s[5];
          };
          for (size_t ii = lo; ii < hi;) {
            // The next row an earlier part's pairs reached (its ghost); the rows before it
            // hold this part's sums only, summed in a loop of their own (no test per part).
            size_t next = hi;
            for (int t = 0; t < part; ++t)
              if (ghost[t] != ghost_end[t]) next = std::min(next, static_cast<size_t>(*ghost[t]));
            for (; ii < next; ++ii) {
              double s[kBuf] = {0, 0, 0, 0, 0, 0}, sb[3] = {0, 0, 0};
              finish_row(ii, s, sb);
            }
            if (ii == hi) break;
            // In part order, the parts whose pairs reached ii (a part adds nothing else:
            // leaving out its zeros changes no sum); the contacts' sums, then (wet) the
            // bridges' without a contact.
            double s[kBuf] = {0, 0, 0, 0, 0, 0}, sb[3] = {0, 0, 0};
            for (int t = 0; t < part; ++t) {
              if (ghost[t] == ghost_end[t] || static_cast<size_t>(*ghost[t]) != ii) continue;
              ++ghost[t];
              // (this thread's own buffer: zeroed for the next step)
              take_row<kBuf>(s, buffers_[t].data() + ii * kBuf, t == q);
              if (wet_pass) take_row<3>(sb, bridge_rows_[t] + ii * kBridgeBuf, t == q);
            }
            finish_row(ii, s, sb);
            ++ii;
          }
        }
        const size_t lo = plo, hi = phi;
        if (kick && !failed) {
          try {
            kick->second_half(p_, dt, lo, hi);
            if (sums) results[q].sums = sum_particles(lo, hi);  // the step's final velocities, in cache
          } catch (...) {
            flags[q].kick_error = std::current_exception();
          }
        }
      }
      if (timing && static_cast<size_t>(tid) < phase_times_.size()) {
        ThreadPhaseTimes& pt = phase_times_[static_cast<size_t>(tid)];
        pt.first_half += t_first - t_start;
        pt.prologue += t_start - t_entry;
        pt.entry = t_entry;
        pt.wait_first += t_first_wait - t_first;
        pt.pairs += t_pairs - t_first_wait;
        pt.wait_pairs += t_pairs_wait - t_pairs;
        const double t_sums = monotonic_us();
        pt.sums += t_sums - t_pairs_wait;
        ++pt.steps;
        if (pt.per_step.size() + 3 <= pt.per_step.capacity()) {  // within what time_phases reserved: no allocation
          pt.per_step.push_back(static_cast<float>(t_first - t_start));
          pt.per_step.push_back(static_cast<float>(t_pairs - t_first_wait));
          pt.per_step.push_back(static_cast<float>(t_sums - t_pairs_wait));
        }
      }
    }
  });

  if (time_phases_ && first_half)
    for (size_t t = 1; t < phase_times_.size(); ++t) phase_times_[t].start_lag += phase_times_[t].entry - phase_times_[0].entry;
  for (int t = 0; first_half && t < threads_; ++t)
    if (flags[t].first_error) std::rethrow_exception(flags[t].first_error);
  if (stopped) return false;
  for (int t = 0; t < threads_; ++t)
    if (flags[t].pair_error) std::rethrow_exception(flags[t].pair_error);
  for (int t = 0; kick && t < threads_; ++t)
    if (flags[t].kick_error) std::rethrow_exception(flags[t].kick_error);
  if (sums) {
    // In part order: the same sums for a fixed thread count.
    sums_ = ParticleSums{};
    for (int t = 0; t < threads_; ++t) {
      const ParticleSums& s = results[t].sums;
      sums_.kinetic_energy += s.kinetic_energy;
      sums_.net_force += s.net_force;
      sums_.solid_volume += s.solid_volume;
    }
  }
  counts_ = StepCounts{};
  for (auto& w : walls_.walls) w.force[0] = w.force[1] = w.force[2] = 0.0;
  for (int t = 0; t < threads_; ++t) {
    const PassResults& r = results[t];
    counts_.contacts += r.counts.contacts;
    counts_.bridges += r.counts.bridges;
    counts_.wall_contacts += r.counts.wall_contacts;
    counts_.contact_force_sum += r.counts.contact_force_sum;
    for (int w = 0; w < 6; ++w)
      for (int c = 0; c < 3; ++c) walls_.walls[w].force[c] += r.wall[3 * w + c];
  }
  interactions_.clear();
  if (records) {
    for (auto& r : thread_records) interactions_.insert(interactions_.end(), r.begin(), r.end());
    want_interactions_ = false;
  }
  forces_valid_ = true;
  return true;
}

void Simulation::evaluate_forces() {
  with_evaluated_forces([] {});
}

void Simulation::with_evaluated_forces(const std::function<void()>& use) {
  const Vec3Array f = p_.force, t = p_.torque;
  const WallBox w = walls_;
  const StepCounts c = counts_;
  const bool valid = forces_valid_;
  const bool recording = want_interactions_;
  auto restore = [&] {
    p_.force = f;
    p_.torque = t;
    walls_ = w;
    counts_ = c;
    forces_valid_ = valid;  // the forces put back are as (in)valid as before
  };
  try {
    compute_forces(false);
    if (recording) interactions_step_ = -1;  // a diagnostic evaluation's records
    use();
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

void Simulation::step() {
  const bool recording = want_interactions_;
  step_body();
  // The records, if asked for, came from this step's own evaluation.
  if (recording && !want_interactions_) interactions_step_ = step_;
}

void Simulation::step_body() {
  if (!forces_valid_) {
    // Keep a pending request for interaction records for the step's own evaluation.
    const bool want = want_interactions_;
    compute_forces(true);
    want_interactions_ = want;
  }
  const Integrator& integrator = this->integrator();
  // The re-sort falls on fixed steps (not on the skin's rebuilds), so that a run
  // resumed from a checkpoint re-sorts at the same steps as the uninterrupted run and
  // sums its forces in the same order: bit for bit.
  bool resort_due = resort_interval_ > 0 && step_ > 0 && step_ % resort_interval_ == 0;
  // Only where the particles' order has fallen behind the curve of the last re-sort
  // (SimulationOptions::resort_disorder; the positions at the step's start and the
  // grid kept in checkpoints: a resumed run decides as the uninterrupted one did). A
  // sample that hardly moves (a consolidated packing, the fixed-wall benchmark) keeps
  // its order for many intervals, a shearing one re-sorts as fast as its particles
  // leave their cells: each re-sort costs a neighbour rebuild and, at two threads,
  // three re-orders of every array (dense10k: ~7 ms, 1.6 % of a two-thread step at
  // every 1000 steps).
  if (resort_due && resort_disorder_ > 0.0 && !(order_disorder() >= resort_disorder_)) {
    resort_due = false;
    ++resorts_skipped_;
  }
  if (integrator.whole_step()) {
    if (integrator.frictionless_only() && (material_.friction > 0.0 || wall_friction_ > 0.0)) {
      std::ostringstream os;
      os << "integrator " << integrator.description()
         << " integrates frictionless scenes only (a contact's tangential spring is a history, not a state of its "
            "ODE), but material.friction = "
         << material_.friction << " and wall_friction = " << wall_friction_
         << "; allowed: both 0 (and no stage friction above 0), or integrator velocity-verlet";
      throw InputError(os.str());
    }
    // The scheme's own sub-step evaluations: no history advanced, no records taken.
    struct Field final : ForceField {
      Simulation* sim;
      void evaluate(Particles&) override { sim->compute_forces(false); }
    } field;
    field.sim = this;
    const bool want = want_interactions_;
    want_interactions_ = false;
    integrator.advance(p_, dt_, field);
    want_interactions_ = want;
    walls_.advance(dt_);
    update_neighbors(resort_due, nlist_.needs_rebuild(p_));
    compute_forces(true);  // the step's end: history advanced once, records if asked
  } else if (integrator.particle_local() && !resort_due) {
    // The first half step, the skin test and the forces with the second half kick in
    // one parallel pass; where a particle moved beyond half the skin, the pass stops
    // before the pairs and the forces follow the rebuild.
    walls_.advance(dt_);
    if (!compute_forces(true, &integrator, true)) {
      update_neighbors(false, true);
      compute_forces(true, &integrator);
    }
  } else if (integrator.particle_local()) {
    // A re-sort is due: the first half step in one parallel pass, the re-sort, then
    // the forces with the second half kick.
    std::vector<std::exception_ptr> errors(threads_);
    team_->run([&](int tid) {
      for (int part = tid; part < threads_; part += threads_) {
        try {
          integrator.first_half(p_, dt_, particle_split_[part], particle_split_[part + 1]);  // as the force pass's kick
        } catch (...) {
          errors[part] = std::current_exception();
        }
      }
    });
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
    walls_.advance(dt_);
    update_neighbors(true, false);
    compute_forces(true, &integrator);
  } else {
    integrator.first_half(p_, dt_);
    walls_.advance(dt_);
    update_neighbors(resort_due, nlist_.needs_rebuild(p_));
    compute_forces(true);
    integrator.second_half(p_, dt_);
  }
  time_ += dt_;
  ++step_;
  if (keep_sums_) {
    if (!integrator.particle_local() || integrator.whole_step()) sums_ = sum_particles(0, p_.size());
    sums_.step = step_;
  }
  if (step_ % health_interval_ == 0) check_health();
}

void Simulation::update_neighbors(bool resort, bool moved) {
  if (resort) {
    resort_particles();
    rebuild_neighbors();
    balance_threads();
    gather_ghosts();
  } else if (moved) {
    rebuild_neighbors();
  }
}

long Simulation::idle_sleeps() const { return team_->sleeps(); }

void Simulation::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

std::vector<PairHistoryRecord> Simulation::export_contact_history() const {
  std::vector<PairHistoryRecord> out;
  const int h = history_size_;
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  for (size_t i = 0; i + 1 < off.size(); ++i) {
    for (std::int64_t e = off[i]; e < off[i + 1]; ++e) {
      if (touching_[e] == Touch::apart) continue;
      PairHistoryRecord r;
      r.id_i = p_.id[i];
      r.id_j = p_.id[nb[e]];
      for (int k = 0; k < h; ++k) r.history[k] = history_[e * h + k];
      out.push_back(r);
    }
  }
  if (wall_friction_ > 0.0) {
    for (size_t i = 0; i < p_.size(); ++i)
      for (int w = 0; w < 6; ++w) {
        const size_t wi = i * 6 + w;
        if (wall_touching_[wi] == Touch::apart) continue;
        PairHistoryRecord r;
        r.id_i = p_.id[i];
        r.id_j = -1 - w;
        for (int k = 0; k < h; ++k) r.history[k] = wall_history_[wi * h + k];
        out.push_back(r);
      }
  }
  return out;
}

void Simulation::import_contact_history(const std::vector<PairHistoryRecord>& records) {
  const int h = history_size_;
  std::unordered_map<std::int64_t, int> index;
  for (size_t i = 0; i < p_.size(); ++i) index[p_.id[i]] = static_cast<int>(i);
  std::fill(touching_.begin(), touching_.end(), Touch::apart);
  std::fill(history_.begin(), history_.end(), 0.0);
  const auto& off = nlist_.offsets();
  const auto& nb = nlist_.neighbors();
  for (const auto& r : records) {
    auto it = index.find(r.id_i);
    if (it == index.end()) throw RunError("checkpoint: contact history names particle id " + std::to_string(r.id_i) + ", which the scene does not have");
    const int i = it->second;
    if (r.id_j < 0) {
      if (r.id_j < -6) throw RunError("checkpoint: contact history names wall " + std::to_string(-1 - r.id_j) + "; walls are 0 to 5");
      if (wall_friction_ <= 0.0) continue;
      const size_t wi = static_cast<size_t>(i) * 6 + static_cast<size_t>(-1 - r.id_j);
      wall_touching_[wi] = Touch::touching;
      for (int k = 0; k < h; ++k) wall_history_[wi * h + k] = r.history[k];
      continue;
    }
    auto jt = index.find(r.id_j);
    if (jt == index.end()) throw RunError("checkpoint: contact history names particle id " + std::to_string(r.id_j) + ", which the scene does not have");
    int a = i, b = jt->second;
    if (a > b) std::swap(a, b);
    bool found = false;
    for (std::int64_t e = off[a]; e < off[a + 1] && !found; ++e) {
      if (nb[e] != b) continue;
      touching_[e] = Touch::touching;
      // History is stored for the (lower index, higher index) orientation; a pair
      // exported with the other orientation reverses its sign.
      const double sign = (p_.id[a] == r.id_i) ? 1.0 : -1.0;
      for (int k = 0; k < h; ++k) history_[e * h + k] = sign * r.history[k];
      found = true;
    }
    if (!found) throw RunError("checkpoint: touching pair " + std::to_string(r.id_i) + "-" + std::to_string(r.id_j) + " is not within the neighbour cutoff of the restored positions");
  }
}

ParticleSums Simulation::sum_particles(size_t lo, size_t hi) const {
  ParticleSums s;
  const double* vx = p_.velocity.x.data();
  const double* vy = p_.velocity.y.data();
  const double* vz = p_.velocity.z.data();
  const double* wx = p_.angular_velocity.x.data();
  const double* wy = p_.angular_velocity.y.data();
  const double* wz = p_.angular_velocity.z.data();
  const double* fx = p_.force.x.data();
  const double* fy = p_.force.y.data();
  const double* fz = p_.force.z.data();
  for (size_t i = lo; i < hi; ++i) {
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
    const double w2 = wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i];
    s.kinetic_energy += 0.5 * p_.mass[i] * v2 + 0.5 * p_.inertia[i] * w2;
    s.net_force += std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]);
    s.solid_volume += sphere_volume(p_.radius[i]);
  }
  return s;
}

double Simulation::kinetic_energy() const { return sum_particles(0, p_.size()).kinetic_energy; }

void Simulation::check_health() const {
  // A particle that moves more than half its radius in one step has left the regime
  // where contacts are resolved: the run has blown up (or the time step is too large).
  const double vmax = 0.5 * min_radius_ / dt_;
  for (size_t i = 0; i < p_.size(); ++i) {
    const double vals[6] = {p_.position.x[i], p_.position.y[i], p_.position.z[i],
                            p_.velocity.x[i], p_.velocity.y[i], p_.velocity.z[i]};
    bool finite = true;
    for (double v : vals) finite = finite && std::isfinite(v);
    const double speed = std::sqrt(vals[3] * vals[3] + vals[4] * vals[4] + vals[5] * vals[5]);
    if (!finite || speed > vmax) {
      std::ostringstream os;
      os << "the run blew up at step " << step_ << " (t = " << time_ << " s): particle " << p_.id[i] << " (index " << i
         << ") has " << (finite ? "speed " + std::to_string(speed) + " m/s, more than half its radius per step"
                                : std::string("a non-finite position or velocity"))
         << "; reduce the time step or check the forces";
      throw BlowUpError(os.str());
    }
  }
}

}  // namespace pendular
