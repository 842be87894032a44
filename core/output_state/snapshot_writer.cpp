#include "pendular/snapshot_writer.hpp"

#include <cstdio>
#include <filesystem>

#include "pendular/atomic_file.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/measurements.hpp"

namespace fs = std::filesystem;

namespace pendular {

SnapshotWriter::SnapshotWriter(const std::string& out_dir, const StatisticsSet& statistics, bool resume,
                               double resume_time)
    : out_dir_(out_dir), statistics_(statistics), pvd_((fs::path(out_dir) / "snapshots.pvd").string()) {
  fs::create_directories(fs::path(out_dir) / "snapshots");
  if (resume) pvd_.load_existing(resume_time);
}

void SnapshotWriter::write(Simulation& sim, const std::string& tag) {
  // One evaluation for everything a snapshot holds (its records, the statistics made
  // from them and the particles' forces): the step's own where it took records (the
  // forces the run applied, and the timeseries row of that step), else one evaluation
  // of the state now, whose forces the particles carry while it is written (a
  // re-evaluation's records beside the step's forces differed by 3 % in an impact:
  // velocity Verlet's damping uses the half-step velocity, the state the end-of-step one).
  if (sim.interactions_step() == sim.step_count()) {
    write_evaluated(sim, tag);
  } else {
    sim.request_interactions();
    sim.with_evaluated_forces([&] { write_evaluated(sim, tag); });
  }
}

void SnapshotWriter::write_evaluated(Simulation& sim, const std::string& tag) {
  const auto& recs = sim.interactions();
  char name[64];
  std::snprintf(name, sizeof name, "%s_%010ld", tag.c_str(), sim.step_count());
  const fs::path base = fs::path(out_dir_) / "snapshots" / name;
  // The saved state for `pendular sff`, and the modules' tensors beside it.
  InteractionState state = interaction_state(sim);
  state.source = base.string() + kInteractionsSuffix;
  write_interactions_csv(state.source, state);
  std::vector<NamedTensor> tensors;
  if (!statistics_.empty()) {
    const auto results = statistics_.compute(state);
    write_file_atomically(base.string() + kStatisticsSuffix, statistics_.json(state, results) + "\n", false);
    tensors = statistics_.tensors(results);
  }
  write_particles_vtu(base.string() + kParticlesSuffix, sim, contact_coordination(recs, sim.particles().size()), tensors);
  write_network_vtu(base.string() + kNetworkSuffix, sim, recs);
  pvd_.add(sim.time(), "snapshots/" + std::string(name) + kParticlesSuffix, 0);
  pvd_.add(sim.time(), "snapshots/" + std::string(name) + kNetworkSuffix, 1);
}

}  // namespace pendular
