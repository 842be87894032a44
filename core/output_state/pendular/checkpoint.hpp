#pragma once
// Checkpoints: everything a run needs to continue bit for bit where it stopped.
//
// A checkpoint holds the full particle arrays, the walls, the material, the clock, the
// tangential history of every touching pair, and what the run driver adds: the stage
// it was in, that stage's own serialised state, the rows of timeseries.csv written so
// far and a fingerprint of the resolved configuration (resuming with another config
// is refused by the driver).
//
// File format (version 4; versions 2 and 3, without the elapsed times or the thread split, are read too), all integers and doubles little-endian, doubles as their
// exact IEEE-754 bits:
//   "PENDCKPT" (8 bytes) | u32 format version | u32 0 | u64 payload bytes |
//   u32 CRC-32 (IEEE, as zlib) of the payload | u32 0 | payload
// A file is written to PATH.tmp.PID (unique per process), fsync'ed, renamed over PATH and the directory
// fsync'ed: a kill at any moment leaves either the old or the new complete file.
//
// Taking a checkpoint: call capture_checkpoint() between two step() calls, after a
// step (the forces in the particle arrays then belong to the current positions and
// contact history). Not between refresh_particles() and the next step(): the engine
// then has no valid forces, and the restored run would skip the force computation the
// uninterrupted run does at its next step.
#include <cstdint>
#include <string>
#include <vector>

#include "pendular/material.hpp"
#include "pendular/measurements.hpp"
#include "pendular/particles.hpp"
#include "pendular/simulation.hpp"
#include "pendular/walls.hpp"

namespace pendular {

inline constexpr std::uint32_t kCheckpointFormatVersion = 5;
// The oldest version read: version 2 lacks the elapsed times (read as unknown).
inline constexpr std::uint32_t kCheckpointOldestReadVersion = 2;

// One row of the shearing curve (summary.json's peak and critical state), at full
// precision: kept in the checkpoint so that a resumed run never re-reads its CSV.
struct CurvePoint {
  double axial_strain = 0.0, q = 0.0, void_ratio = 0.0;
};

struct Checkpoint {
  Particles particles;
  WallBox walls;
  Material material;
  double time = 0.0;
  long step = 0;
  bool bridges_active = true;
  std::vector<PairHistoryRecord> history;
  // Set by the run driver:
  int stage_index = 0;
  std::string stage_state;        // opaque, serialised by the stage plugin
  long rows_written = 0;          // data rows of timeseries.csv written so far
  std::string scene_fingerprint;  // see config_fingerprint()
  // The runner's own record (version 2): the start step of the current stage, the
  // measures of the state at this step (the engine's contact counts are not restored,
  // so measure_state() right after a restore would read 0 contacts), the shearing
  // curve so far and the ends of the stages done, as the JSON of summary.json.
  long stage_start_step = 0;
  StateMeasures measures;
  std::vector<CurvePoint> curve;
  std::string stage_ends_json = "[]";
  // Version 3: the wall-clock and CPU seconds the run has cost up to this checkpoint,
  // over all its invocations, so that summary.json's wall_time_s and cpu_time_s of a
  // resumed run are those of the whole run (work lost after the last checkpoint and
  // redone is counted once). Negative: unknown (a version-2 file).
  double elapsed_wall_s = 0.0;
  double elapsed_cpu_s = 0.0;
  // Version 4: the engine's split of the force loop among its threads
  // (Simulation::force_split), which sets the order forces are summed in: a restored
  // run uses the uninterrupted run's split and so continues bit for bit. Empty:
  // unknown (an older file; the restored run balances its threads afresh).
  std::vector<std::uint64_t> force_split;
  // Version 5: the curve's grid of the engine's last re-sort (Simulation::order_grid),
  // against which it decides whether a due re-sort is made: a restored run re-sorts at
  // the uninterrupted run's steps. False: unknown (an older file).
  bool has_order_grid = false;
  SpatialGrid order_grid;
  std::uint32_t format_version = kCheckpointFormatVersion;  // of the file it was read from
};

// Everything the simulation knows; stage_index, stage_state, rows_written and
// scene_fingerprint are left for the caller.
Checkpoint capture_checkpoint(const Simulation& sim);

// Puts the checkpoint's state into a simulation built from the same scene (the same
// particle ids in the same order; radii and masses may differ, e.g. after radius
// expansion). `source` names the checkpoint in error messages (its file).
// Throws RunError when the particle count or ids do not match.
void restore_checkpoint(Simulation& sim, const Checkpoint& cp, const std::string& source = "checkpoint");

// Atomic write (PATH.tmp.PID, fsync, rename, fsync of the directory); RunError on failure.
void write_checkpoint(const std::string& path, const Checkpoint& cp);
// RunError, one sentence naming the path, for a missing or unreadable file, a wrong
// magic, another format version, a truncated file or a bad checksum.
Checkpoint read_checkpoint(const std::string& path);


// FNV-1a 64 of a text (e.g. config.resolved.yaml), as 16 lowercase hex digits.
std::string config_fingerprint(const std::string& text);
// CRC-32 (IEEE 802.3 polynomial, the value zlib.crc32 gives).
std::uint32_t crc32(const void* data, size_t size);

}  // namespace pendular
