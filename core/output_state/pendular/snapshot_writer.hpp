#pragma once
// The ParaView snapshots of `pendular run` (snapshots/, snapshots.pvd): particles and
// contact network as VTU, the saved interactions for `pendular sff`, and the
// statistics modules' tensors beside them.
#include <string>

#include "pendular/simulation.hpp"
#include "pendular/statistics_set.hpp"
#include "pendular/vtk_output.hpp"

namespace pendular {

// The endings of the files a snapshot writes in snapshots/ after its TAG_STEP name (the
// saved interactions, the statistics, particles and network): what --force removes
// there, and nothing else (clear_run_outputs).
inline constexpr const char* kInteractionsSuffix = "_interactions.csv";
inline constexpr const char* kStatisticsSuffix = "_statistics.json";
inline constexpr const char* kParticlesSuffix = "_particles.vtu";
inline constexpr const char* kNetworkSuffix = "_network.vtu";
inline constexpr const char* kSnapshotFileSuffixes[] = {kInteractionsSuffix, kStatisticsSuffix, kParticlesSuffix,
                                                        kNetworkSuffix};

class SnapshotWriter {
 public:
  // `resume_time`: a resumed run keeps the collection's entries up to this time.
  SnapshotWriter(const std::string& out_dir, const StatisticsSet& statistics, bool resume, double resume_time);
  // Files TAG_STEP_*: the state now, from the step's own records where it took them
  // (request_interactions() before the step), else from one evaluation of the state
  // now, without changing the trajectory.
  void write(Simulation& sim, const std::string& tag);

 private:
  void write_evaluated(Simulation& sim, const std::string& tag);
  std::string out_dir_;
  const StatisticsSet& statistics_;
  PvdCollection pvd_;
};

}  // namespace pendular
