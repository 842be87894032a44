#pragma once
// Snapshots for ParaView: VTK XML UnstructuredGrid files (.vtu, ASCII, doubles with 17
// significant digits so that values read back exactly) and a .pvd collection that lists
// every snapshot with its time, so ParaView opens the series as one time-dependent
// source. Every file is replaced atomically (PATH.tmp + rename): a viewer or a killed
// run never sees half a file.
#include <cstddef>
#include <string>
#include <vector>

#include "pendular/interaction.hpp"
#include "pendular/simulation.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular {

// One vertex per particle at its centre. Point data: id, radius, velocity,
// angular_velocity, force, coordination (particle-particle contacts per particle;
// `coordination` must have one entry per particle, or be empty to leave it out).
// In ParaView: Glyph filter, "Sphere", scale array "radius", scale factor 2.
// `field_data`: the statistics modules' tensors, as FieldData arrays of one tuple
// (components row-major), beside TIME and STEP.
void write_particles_vtu(const std::string& path, const Simulation& sim, const std::vector<int>& coordination,
                         const std::vector<NamedTensor>& field_data = {});

// The force network: the particle centres as points (index = particle index) and one
// line cell per particle-particle interaction (wall interactions are skipped). Cell
// data: contact and bridge (0/1), contact_force and capillary_force (magnitudes [N]),
// normal_contact_force (-f_contact . n with n from i to j: compression positive [N])
// and gap (D [m]).
void write_network_vtu(const std::string& path, const Simulation& sim, const std::vector<Interaction>& interactions);

// Particle-particle contacts per particle, from interaction records.
std::vector<int> contact_coordination(const std::vector<Interaction>& interactions, size_t particles);

// A .pvd file listing snapshots. Each add() rewrites it atomically.
class PvdCollection {
 public:
  struct Entry {
    double time = 0.0;
    int part = 0;      // datasets of one time with different parts form one multiblock
    std::string file;  // as written into the .pvd: relative to the .pvd's folder
  };

  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  // Reads the entries of an existing .pvd at `path` (a resumed run), dropping those
  // later than `up_to_time`; no file: no entries. RunError on a file it cannot parse.
  void load_existing(double up_to_time);
  // `file`: a path relative to the .pvd's folder (it is written as given).
  void add(double time, const std::string& file, int part = 0);
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }

 private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace pendular
