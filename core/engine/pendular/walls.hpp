#pragma once
// A box of six rigid, smooth (frictionless) planar walls, normal to the axes. Each
// wall has a position and a velocity that controllers set, and reports the force it
// receives from the particles. Axis 2 (z) is the loading axis (DESIGN.md).
#include <array>
#include <vector>

#include "pendular/parameters.hpp"

namespace pendular {

struct Wall {
  int axis = 0;          // 0 x, 1 y, 2 z
  int side = -1;         // -1: the lower wall (faces +axis), +1: the upper wall (faces -axis)
  double position = 0.0; // coordinate of the plane [m]
  double velocity = 0.0; // along its axis [m/s]
  double force[3] = {0, 0, 0};  // total force the particles exert on the wall this step [N]
};

struct WallBox {
  // Order: x-lower, x-upper, y-lower, y-upper, z-lower, z-upper.
  std::array<Wall, 6> walls;
  bool enabled = true;

  static WallBox cube(const double lo[3], const double hi[3]);
  Wall& lower(int axis) { return walls[2 * axis]; }
  Wall& upper(int axis) { return walls[2 * axis + 1]; }
  const Wall& lower(int axis) const { return walls[2 * axis]; }
  const Wall& upper(int axis) const { return walls[2 * axis + 1]; }
  double length(int axis) const { return upper(axis).position - lower(axis).position; }
  double volume() const { return length(0) * length(1) * length(2); }
  // The box's own strain rate: the largest |dL/dt| / L over the axes [1/s] (the
  // inertial number of a stage that prescribes no rate, a servo consolidation).
  double strain_rate() const;
  // Moves every wall by velocity * dt.
  void advance(double dt);
  // Boundary stress on each axis: mean of the two walls' normal forces over the face
  // area, compression positive.
  double boundary_stress(int axis) const;
};

}  // namespace pendular
