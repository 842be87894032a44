#pragma once
// LAMMPS / LIGGGHTS data files for spheres: `atom_style sphere` (LAMMPS) and
// `atom_style granular` (LIGGGHTS), which share one column order.
//
//   Atoms # sphere        id type diameter density x y z [ix iy iz]
//   Velocities            id vx vy vz wx wy wz
//
// Header lines: `N atoms`, `N atom types`, `xlo xhi`, `ylo yhi`, `zlo zhi`; zero
// topology counts (`0 bonds`, ...) are accepted, tilt factors (`xy xz yz`) are not.
// `Masses`, `Pair Coeffs` and `PairIJ Coeffs` sections are skipped (a sphere's mass
// comes from its diameter and density). The first line is the title; `#` starts a
// comment anywhere else. Values are taken as SI (LAMMPS `units si`).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pendular/particles.hpp"

namespace pendular {

struct DataFile {
  Particles particles;          // sorted by id; ids and types as in the file; mass from diameter and density
  std::vector<double> density;  // kg/m^3, per particle, in the order of `particles`
  std::vector<std::array<int, 3>> image;  // image flags per particle (0 0 0 when the file has none)
  double lo[3] = {0.0, 0.0, 0.0};         // box bounds, m
  double hi[3] = {0.0, 0.0, 0.0};
  int atom_types = 0;
  std::string atom_style;  // the style comment after `Atoms` ("sphere", "granular"), empty when none
  std::string title;       // the first line
  bool has_velocities = false;
};

// Reads a data file. Throws InputError naming the file, the line number, the text and
// what was expected for every malformed line, and a clear InputError for a missing
// Atoms section, an atom count that does not match the header, duplicate ids, atom
// types out of range, non-positive diameters or densities, and a missing box.
DataFile read_lammps_data(const std::string& path);

// Writes `Atoms # sphere` (and `Velocities` when asked) with every value in full
// precision (%.17g), so that read_lammps_data gives the same particles back bit for
// bit. LAMMPS (atom_style sphere) and LIGGGHTS (atom_style granular) both read it.
// The file appears atomically: it is written to path + ".tmp", then renamed.
// Throws RunError when the file cannot be written, InputError for inconsistent input
// (a density that is not positive, ids that are not positive or not unique, a type < 1).
void write_lammps_data(const std::string& path, const Particles& particles, const double lo[3], const double hi[3],
                       double density, bool velocities = true);
void write_lammps_data(const std::string& path, const Particles& particles, const double lo[3], const double hi[3],
                       const std::vector<double>& density, bool velocities = true);
// Writes back what read_lammps_data gave (its densities and image flags).
void write_lammps_data(const std::string& path, const DataFile& data, bool velocities = true);

}  // namespace pendular
