#pragma once
// The DEM engine: one scene's particles, walls and models, advanced step by step.
//
//   positions -> neighbour list (cell list + Verlet skin; cutoff: contact, or contact
//   + the largest rupture distance when a bridge model is active) -> pair geometry ->
//   contact law (D < 0) + bridge model (D <= D_rupture, force at max(D, 0)) -> forces,
//   torques, interaction records -> integrator; walls move with their velocities.
//
// Pair constants (contact moduli, the bridge's rupture distance) are computed once
// per pair when it enters the neighbour list; contact history survives rebuilds.
// The laws are called per chunk of pairs (ContactLaw::compute_batch,
// BridgeModel::force_batch), never per pair through a virtual call; particle pairs
// and particle-wall pairs share one geometry and one chunk.
// The force loop runs on the engine's threads (thread_team.hpp) with per-thread
// accumulation buffers reduced in thread order, so results are identical from run to
// run for a fixed thread count.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/contact_law.hpp"
#include "pendular/integrator.hpp"
#include "pendular/interaction.hpp"
#include "pendular/material.hpp"
#include "pendular/neighbor_list.hpp"
#include "pendular/particles.hpp"
#include "pendular/simd.hpp"
#include "pendular/thread_team.hpp"
#include "pendular/walls.hpp"

namespace pendular {

struct SimulationModels {
  std::unique_ptr<ContactLaw> contact;
  std::unique_ptr<BridgeModel> bridge;  // null or `none`: a dry scene
  std::unique_ptr<Integrator> integrator;
};

struct SimulationOptions {
  double time_step = 0.0;    // [s]
  double skin = 0.0;         // Verlet skin [m]; 0: 0.1 x the mean diameter
  int threads = 0;           // the engine's threads; 0: OpenMP's default count (OMP_NUM_THREADS, else the CPUs)
  int health_interval = 100; // steps between NaN / runaway checks
  double wall_friction = 0.0; // 0: smooth walls (the paper); > 0 keeps tangential history per particle-wall
  double gravity[3] = {0.0, 0.0, 0.0};  // body acceleration [m/s^2]; the paper has none
  // Radii the bridge model is prepared for (tables); empty (0, 0): the particles' own.
  // A scene that grows its radii passes the full-size range.
  RadiusRange bridge_radii;
  // Whether bridges act from the start (set_bridges_active changes it later). A scene
  // whose particles will still grow starts without, so that no bridge is asked about
  // radii outside bridge_radii.
  bool bridges_initially_active = true;
  // Steps between re-sorts of the particles along the space-filling curve (with a
  // neighbour rebuild), so that a sample that deforms keeps neighbours in space close
  // in memory; 0: never (the order the scene was loaded in stays).
  long resort_interval = 1000;
  // A due re-sort is made only where the order has fallen behind the curve by at least
  // this fraction (spatial_disorder: neighbouring places in memory whose curve keys
  // descend); below it the step goes on without one (nor its neighbour rebuild). 0:
  // every resort_interval steps.
  double resort_disorder = 0.005;
  // The vector force kernels (Highway, the best instruction set present: the contact
  // laws that have one, pendular/simd.hpp); false: the scalar reference loops. Both
  // give the same forces, bit for bit.
  SimdMode simd = SimdMode::automatic;
};

// The tangential history of one touching pair, keyed by particle ids, for checkpoints.
struct PairHistoryRecord {
  // The most history doubles a checkpoint holds per contact (a law declaring more is
  // refused at setup until the checkpoint format grows).
  static constexpr int capacity = 3;
  std::int64_t id_i = 0, id_j = 0;  // id_i < id_j; id_j < 0: wall -1 - w (frictional walls)
  double history[capacity] = {0, 0, 0};
};

// Sums over the particles of the state after a step, for the run's measures (void
// ratio, kinetic energy, unbalanced force): the engine's threads take them in their
// last pass over their particles, so the run's per-step measures cost no serial pass.
struct ParticleSums {
  long step = -1;              // the step they describe; -1: none yet
  double kinetic_energy = 0.0; // translational + rotational [J]
  double net_force = 0.0;      // sum of |F_i| [N]
  double solid_volume = 0.0;   // sum of 4/3 pi r_i^3 [m^3]
};

struct StepCounts {
  long contacts = 0;        // particle-particle contacts
  long bridges = 0;         // particle-particle bridges
  long wall_contacts = 0;
  double contact_force_sum = 0.0;  // sum of |normal contact force| over all contacts, walls included [N]
};

class Simulation {
 public:
  Simulation(Particles particles, WallBox walls, const Material& material, SimulationModels models,
             const CapillaryConditions& capillary, const SimulationOptions& options);

  void step();
  void run(long steps);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  WallBox& walls() { return walls_; }
  const WallBox& walls() const { return walls_; }
  const Material& material() const { return material_; }
  double time() const { return time_; }
  long step_count() const { return step_; }
  int threads() const { return threads_; }
  WaitPolicy wait_policy() const { return team_->policy(); }
  // Whether the vector kernels run (SimulationOptions::simd).
  SimdMode simd() const { return simd_; }
  double time_step() const { return dt_; }
  bool wet() const { return wet_; }
  const StepCounts& counts() const { return counts_; }
  const NeighborList& neighbor_list() const { return nlist_; }
  // Re-sorts along the space-filling curve so far (SimulationOptions::resort_interval).
  long resorts() const { return resorts_; }
  // Due re-sorts not made: the order was within SimulationOptions::resort_disorder.
  long resorts_skipped() const { return resorts_skipped_; }
  // The curve's grid of the last re-sort (the scene's positions at construction before
  // any): the order's disorder is measured against it. Kept in checkpoints, so that a
  // resumed run re-sorts at the steps the uninterrupted one did.
  const SpatialGrid& order_grid() const { return order_grid_; }
  // The fraction of neighbouring places in memory whose particles are out of the
  // curve's order on that grid (spatial_descents, less the one descent of each thread's
  // ghosts gathered first): what a due re-sort compares with resort_disorder.
  double order_disorder() const;
  void adopt_order_grid(const SpatialGrid& grid) { order_grid_ = grid; }
  // Times the engine's idle threads went to sleep (ThreadTeam::sleeps).
  long idle_sleeps() const;
  const BridgeModel* bridge_model() const { return wet_ ? models_.bridge.get() : nullptr; }
  // The radii the bridge model was prepared for (wet scenes).
  const RadiusRange& bridge_radii() const { return bridge_radii_; }
  const ContactLaw& contact_law() const { return *models_.contact; }
  // The integrator of the steps to come: `stage_integrator` (owned by the caller, which
  // keeps it alive while it is in use), or the scene's own for null. A run driver sets
  // it per stage (stages[i].integrator: local damping for preparation, say).
  void use_integrator(const Integrator* stage_integrator) { integrator_override_ = stage_integrator; }
  const Integrator& integrator() const { return integrator_override_ ? *integrator_override_ : *models_.integrator; }

  // Material change between stages (e.g. friction 0.9 -> 0.5): the contact law is
  // prepared again and every pair's constants recomputed; history is kept.
  void set_material(const Material& m);
  // After radii or masses changed (radius expansion): pair constants and the
  // neighbour list are rebuilt.
  void refresh_particles();
  // Turn capillary bridges on or off (a stage may start wet); no effect on a dry scene.
  void set_bridges_active(bool active);
  bool bridges_active() const { return wet_ && bridges_active_; }

  // Ask for interaction records from the next force computation: call before step();
  // the records then describe the state at the end of that step.
  void request_interactions() { want_interactions_ = true; }
  const std::vector<Interaction>& interactions() const { return interactions_; }
  // Forces (and records, if requested) of the current positions without advancing
  // time or the contact history: for diagnostics and tests.
  // The particles' forces and torques, the wall forces and the counts are left as
  // they were, so a diagnostic evaluation never changes the trajectory.
  void evaluate_forces();
  // The same evaluation, with `use` called while its forces, torques, wall forces and
  // counts are the simulation's (a snapshot that writes them beside its records), then
  // put back as they were.
  void with_evaluated_forces(const std::function<void()>& use);
  // The step whose own force evaluation took interactions(): its forces are the ones
  // the run applied (velocity Verlet's damping at the half-step velocity); -1 where
  // the records are of a diagnostic evaluation, at the end-of-step state.
  long interactions_step() const { return interactions_step_; }

  double kinetic_energy() const;  // translational + rotational [J]
  // Throws RunError naming the step, the time and the particle where a position or a
  // velocity is not finite, or a particle moves more than half its radius in a step
  // (the engine itself checks every health_interval steps; the runner before each row
  // and checkpoint it writes).
  void check_health() const;
  // The sums of the state after the last step(), taken only while asked for
  // (keep_particle_sums: the run driver, which measures every step, asks; a bench does
  // not); their `step` is step_count() when they describe the current state (not after
  // a restore or a change of radii by hand, nor while not kept).
  void keep_particle_sums(bool keep) {
    keep_sums_ = keep;
    sums_ = ParticleSums{};
  }
  const ParticleSums& particle_sums() const { return sums_; }
  // Wall-clock time per thread of the fused step's phases (the steps a particle_local
  // integrator takes in one parallel pass), for benchmarks: off by default; when on, a
  // clock read at each phase's end. first_half: the first half step and the skin test;
  // pairs: the pair loop and the walls; sums: the force sums and the second half kick;
  // wait_*: at the barrier after each. Microseconds, summed over `steps`.
  // One line each (alignas): each thread adds to its own at the end of every step.
  // prologue: the body's set-up before its first phase; start_lag: how long after the
  // first thread's body this one's began (entry: the last step's start, for it).
  // per_step (time_phases' second argument, up to that many steps): also each step's
  // first_half, pairs and sums in turn, so that what the threads' unequal phases cost a
  // step (each phase ends at a meeting, which waits for the slowest) can be told from
  // what each phase costs on average (bench_dem_throughput --phases: phase_imbalance).
  struct alignas(64) ThreadPhaseTimes {
    double first_half = 0.0, wait_first = 0.0, pairs = 0.0, wait_pairs = 0.0, sums = 0.0;
    double prologue = 0.0, start_lag = 0.0, entry = 0.0;
    long steps = 0;
    std::vector<float> per_step;  // first_half, pairs, sums of each timed step (us)
  };
  void time_phases(bool on, size_t per_step = 0) {
    time_phases_ = on;
    phase_times_.assign(static_cast<size_t>(threads_), ThreadPhaseTimes{});
    for (auto& pt : phase_times_) pt.per_step.reserve(3 * per_step);
  }
  const std::vector<ThreadPhaseTimes>& phase_times() const { return phase_times_; }
  // The sums of particles [lo, hi) as they are now (their `step` is -1).
  ParticleSums sum_particles(size_t lo, size_t hi) const;

  // Checkpoint support: the history of every touching pair, and its restoration into a
  // simulation built from the same particles (matched by ids). Together with the
  // particle arrays, wall states and the clock this reproduces the run bit for bit.
  std::vector<PairHistoryRecord> export_contact_history() const;
  void import_contact_history(const std::vector<PairHistoryRecord>& records);
  void set_clock(double time, long step) {
    time_ = time;
    step_ = step;
    sums_ = ParticleSums{};  // the sums of a step this clock did not make
  }
  // After the particle arrays were restored with their forces and torques (and the
  // walls with theirs): use them for the next half kick instead of recomputing, which
  // would advance the contact history a second time.
  void adopt_restored_forces() { forces_valid_ = true; }
  // The force loop's split among the threads: particle ranges [split[t], split[t+1]).
  // Set when the engine is made, at re-sorts and at refresh_particles (fixed steps, so
  // that the summation order, and with it every result, depends on the step alone), and
  // kept in checkpoints. adopt_force_split takes a checkpoint's where it fits (as many
  // threads and particles, increasing); returns whether it did.
  const std::vector<size_t>& force_split() const { return force_split_; }
  bool adopt_force_split(const std::vector<size_t>& split);

 private:
  void step_body();  // step() but for the bookkeeping of its records
  void rebuild_neighbors();
  // Re-orders the particles along the space-filling curve, with every per-particle and
  // per-pair state, and renumbers the neighbour list to match (rebuild_neighbors next).
  void resort_particles();
  // The particles in `order` (order[k]: the old index of the new k-th), with every
  // per-particle and per-pair state; false where it is the present one. The neighbour
  // list is renumbered, not rebuilt.
  bool apply_particle_order(const std::vector<size_t>& order);
  // At two threads and more, after a split: each part's rows with the earlier parts'
  // ghosts first (fewer cache lines cross between cores each step); rebuilds the
  // list. False where the order was already so.
  bool gather_ghosts();
  // The neighbour list for the step's new positions: re-sorted and rebuilt when a
  // re-sort is due, rebuilt when a particle moved beyond half the skin.
  void update_neighbors(bool resort, bool moved);
  // Balances the force loop's split among the threads for the current list and
  // contacts (the engine's own estimate of each row's cost, not timings).
  void balance_threads();
  // The particles beyond each part's rows that its pairs reach, after every rebuild.
  void update_part_ghosts();
  // update_history: advance the tangential springs (a real step) or work on copies.
  // kick: a particle_local() integrator whose second half step each thread applies to
  // its own particles right after their forces are summed (null: none).
  // first_half: also the first half step of `kick` and the skin test before the pairs;
  // returns false, having computed no forces, where a particle moved beyond half the
  // skin (the caller rebuilds the list and calls again without it).
  bool compute_forces(bool update_history, const Integrator* kick = nullptr, bool first_half = false);
  void compute_pair_constants(size_t entry, int i, int j);
  // Entry e's bridge pair, its reach and its force in contact (the arrays kept together).
  void compute_bridge_pair(size_t e, int i, int j);
  void compute_wall_constants();

  Particles p_;
  WallBox walls_;
  Material material_;
  SimulationModels models_;
  const Integrator* integrator_override_ = nullptr;
  CapillaryConditions capillary_;
  double dt_ = 0.0;
  double time_ = 0.0;
  long step_ = 0;
  int threads_ = 1;
  std::unique_ptr<ThreadTeam> team_;  // threads_ threads, made once
  // The force pass's pair chunk per thread (simulation.cpp's PairChunk), made with the
  // team.
  std::shared_ptr<void> pass_chunks_;
  int health_interval_ = 100;
  long resort_interval_ = 0;
  double resort_disorder_ = 0.0;
  SimdMode simd_ = SimdMode::automatic;
  long resorts_ = 0;
  long resorts_skipped_ = 0;
  SpatialGrid order_grid_;
  // The force loop's share of each thread, as particle ranges [split[t], split[t+1])
  // balanced by neighbour entries (set at every rebuild): a static split keeps the
  // summation order, and so the results, fixed for a fixed thread count.
  std::vector<size_t> force_split_;
  // ... and the particles beyond its rows that its pairs reach (ghosts), ascending: of
  // its buffer only its rows and these are zeroed and summed, so that another core
  // reads (and this one then takes back) only the cache lines that carry a force.
  std::vector<std::vector<int>> part_ghosts_;
  // The per-particle phases' share of each thread (the first half step, the skin test,
  // the force sums and the second half kick): the force split, with each boundary moved
  // up into the run of the earlier part's ghosts at the front of the later part's rows,
  // as far as equal particle counts ask (the rows another core's pairs reached cost a
  // transfer whichever thread sums and kicks them). The sums per particle are the same
  // whichever thread makes them.
  std::vector<size_t> particle_split_;
  double min_radius_ = 0.0;
  bool wet_ = false;
  bool bridges_active_ = true;
  bool want_interactions_ = false;
  long interactions_step_ = -1;
  bool forces_valid_ = false;

  NeighborList nlist_;
  int constants_size_ = 0;  // the contact law's doubles of constants per pair
  int history_size_ = 0;    // ... and of history per contact
  // Per neighbour-list entry (aligned with nlist_.neighbors()).
  std::vector<double> contact_constants_;  // constants_size_ per entry
  std::vector<int> entry_row_;             // the entry's row: its particle i
  std::vector<double> history_;            // history_size_ per entry
  // In contact at the last step. An enumeration, not a character type: a store through
  // unsigned char may alias any object, and the force loop's flag stores then made the
  // compiler reload every pointer it had in registers after each pair (2-3 % of a step).
  enum class Touch : unsigned char { apart = 0, touching = 1 };
  std::vector<Touch> touching_;
  std::vector<BridgePair> bridge_pairs_;
  // Each entry's reach apart from its BridgePair (the pair loop tests every entry's, and
  // a BridgePair with its per-pair series is several cache lines): the largest squared
  // distances at which the gap the force loop computes from them, sqrt(d2) - (r_i + r_j)
  // (pair_normal_and_gap), is below 0 (a contact) and within the rupture distance (a
  // bridge). The loop compares d2 with them: one comparison each, exactly the gap's
  // verdict, no square root, no rounding margin.
  struct BridgeReach {
    double contact_d2 = -1.0;  // -1: never (no bridge made for the pair)
    double bridge_d2 = -1.0;
  };
  std::vector<BridgeReach> bridge_reach_;
  // Each entry's bridge force in contact: the force at D = 0 (made with the pair).
  std::vector<double> bridge_contact_force_;
  // The per-entry arrays' previous storage, kept from one neighbour rebuild or re-sort
  // to the next, which make the new arrays in it and leave the old ones here: no
  // allocation, no page faults, no zeroing of a wet scene's 192-byte bridge records
  // (~9 MB for 10,000 particles) at each (measured: 3 % of a wet step).
  struct EntryArrays {
    std::vector<double> constants, history, contact_force;
    std::vector<BridgeReach> reach;
    std::vector<Touch> touching;
    std::vector<BridgePair> bridge_pairs;
  } spare_;
  // The spare storage sized for `entries` neighbour entries (bridge arrays in a wet
  // scene only), for a rebuild or a re-sort to make its arrays in.
  EntryArrays& spare_entry_arrays(size_t entries);
  // The particles' arrays before the last re-order (apply_particle_order writes the next
  // order into them).
  Particles spare_particles_;
  // What hangs on the particles' indices beyond the per-entry state: the wall
  // constants, the parts' ghosts (and the particle split), the near-wall list.
  void remake_index_state();
  // Frictional walls only: tangential history per particle and wall.
  double wall_friction_ = 0.0;
  std::vector<double> wall_constants_;  // constants_size_ per particle (one set for all six walls)
  std::vector<double> wall_history_;
  std::vector<Touch> wall_touching_;
  // The particles that may touch a wall before the next rebuild, in index order: those
  // within the skin of a wall when the list was made (a particle moves at most half the
  // skin between neighbour rebuilds), made again with the neighbour list and when a
  // wall has moved a quarter of the skin since. Smooth walls only visit these.
  std::vector<int> near_wall_;
  double near_wall_at_[6] = {0, 0, 0, 0, 0, 0};  // the walls' positions when it was made
  void build_near_wall_list();
  double gravity_[3] = {0.0, 0.0, 0.0};
  // Per-thread accumulation buffers: force xyz, torque xyz for each particle.
  std::vector<std::vector<double>> buffers_;
  // Wet only: per-thread sums of the bridges without a contact, force xyz and a lane of
  // +0 per particle (rows of four, each on a 32-byte boundary: bridge_rows_[t] is
  // bridge_buffers_[t]'s first aligned double). Kept apart from the contacts' sums so
  // that each receives its pairs in pair order, however the blocks of neighbour
  // entries fall: the bridges of a block are summed when the block is done, the
  // contacts when their chunk is.
  std::vector<std::vector<double>> bridge_buffers_;
  std::vector<double*> bridge_rows_;
  std::vector<Interaction> interactions_;
  StepCounts counts_;
  ParticleSums sums_;
  bool keep_sums_ = false;
  bool time_phases_ = false;
  std::vector<ThreadPhaseTimes> phase_times_;
  // The force pass's slots per part (simulation.cpp's PassSlots: its flags, errors and
  // results), made with the team and kept from pass to pass.
  std::shared_ptr<void> pass_slots_;
  // (Last: a member added among the hot ones above moves them in their cache lines.)
  RadiusRange bridge_radii_;
};

}  // namespace pendular
