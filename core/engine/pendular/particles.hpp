#pragma once
// Spheres in structure-of-arrays storage: one contiguous array per component, so
// that the force and integration loops stream through memory and vectorise.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pendular {

struct Vec3Array {
  std::vector<double> x, y, z;
  void resize(size_t n, double v = 0.0) {
    x.assign(n, v);
    y.assign(n, v);
    z.assign(n, v);
  }
  size_t size() const { return x.size(); }
  void zero() {
    std::fill(x.begin(), x.end(), 0.0);
    std::fill(y.begin(), y.end(), 0.0);
    std::fill(z.begin(), z.end(), 0.0);
  }
};

struct Particles {
  Vec3Array position, velocity, angular_velocity, force, torque;
  std::vector<double> radius, mass, inv_mass, inertia, inv_inertia;
  std::vector<std::int64_t> id;  // as read from a data file (1-based in LAMMPS files)
  std::vector<int> type;
  // A generated packing's radii at full size, which radius expansion grows the radii
  // to (empty for a scene read from a data file). Kept here so that it follows its
  // particles through every re-ordering; not part of a checkpoint (the scene has it).
  std::vector<double> full_radius;

  size_t size() const { return radius.size(); }
  // Appends a sphere at rest; mass and moment of inertia from the density.
  void add(double x, double y, double z, double r, double density, std::int64_t id = -1, int type = 1);
  // Recomputes mass and inertia from the radii (after radius expansion).
  void update_mass(double density);
  void resize(size_t n);
  // Reorders every array: new index k holds the particle that was at order[k].
  void permute(const std::vector<size_t>& order);
  // f(a's array, b's same array) for every per-particle array (Vec3Array components one
  // by one): the one list of them, for whatever works on all (permute, and the engine's
  // re-order on its threads).
  template <class F>
  static void each_array(Particles& a, Particles& b, F&& f) {
    Vec3Array Particles::*vec3[] = {&Particles::position, &Particles::velocity, &Particles::angular_velocity,
                                    &Particles::force, &Particles::torque};
    for (auto m : vec3) {
      f((a.*m).x, (b.*m).x);
      f((a.*m).y, (b.*m).y);
      f((a.*m).z, (b.*m).z);
    }
    std::vector<double> Particles::*scalars[] = {&Particles::radius, &Particles::mass, &Particles::inv_mass,
                                                 &Particles::inertia, &Particles::inv_inertia,
                                                 &Particles::full_radius};
    for (auto m : scalars) f(a.*m, b.*m);
    f(a.id, b.id);
    f(a.type, b.type);
  }
};

// An order of the particles along a Morton (Z-order) curve of cubic cells at most one
// largest diameter wide, a power of two of them across the longest extent, that axis in
// each triple's highest bit: neighbours in space become neighbours in memory, so the
// force loop's gathers of x_j, v_j, w_j hit the cache (a data file's id order is
// typically random in space), and the curve's halves are half-boxes (its quarters boxes too),
// so the engine's threads, which split the particles along it, meet at planes.
std::vector<size_t> spatial_order(const Particles& p);

// The curve's grid for particles where they are now: spatial_order's cells (the
// lowest centre, the cell width, the axes by extent and the cells across the longest).
struct SpatialGrid {
  double lo[3] = {0.0, 0.0, 0.0};
  double cell = 1.0;
  int axis[3] = {0, 1, 2};  // shortest extent first: the last is each triple's top bit
  int levels = 0;           // 2^levels cells across the longest extent
};
SpatialGrid spatial_grid(const Particles& p);

// Each particle's key on the curve of grid g (spatial_order sorts by the keys on
// spatial_grid(p), stably); a centre outside the grid in its nearest cell.
std::vector<std::uint64_t> spatial_keys(const Particles& p, const SpatialGrid& g);

// spatial_order on grid g (the keys' stable sort).
std::vector<size_t> spatial_order(const Particles& p, const SpatialGrid& g);

// How far the particles' order in memory has fallen behind the curve of grid g (the
// grid of the last sort): how many of the n - 1 neighbouring places in memory hold keys
// that descend. 0 right after the sort; each particle that has since left its cell
// adds one or two. (Against the grid of the last sort, not the grid of now: in a cube
// the longest extent changes axis as the sample deforms, and nearly every key with it.)
size_t spatial_descents(const Particles& p, const SpatialGrid& g);

}  // namespace pendular
