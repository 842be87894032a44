#include "pendular/walls.hpp"

#include <algorithm>
#include <cmath>

namespace pendular {

WallBox WallBox::cube(const double lo[3], const double hi[3]) {
  WallBox b;
  for (int a = 0; a < 3; ++a) {
    b.walls[2 * a] = Wall{a, -1, lo[a], 0.0, {0, 0, 0}};
    b.walls[2 * a + 1] = Wall{a, +1, hi[a], 0.0, {0, 0, 0}};
  }
  return b;
}

void WallBox::advance(double dt) {
  for (auto& w : walls) w.position += w.velocity * dt;
}

double WallBox::boundary_stress(int axis) const {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const double area = length(b) * length(c);
  // The lower wall is pushed toward -axis (force < 0) and the upper toward +axis.
  return 0.5 * (upper(axis).force[axis] - lower(axis).force[axis]) / area;
}

double WallBox::strain_rate() const {
  double rate = 0.0;
  for (int a = 0; a < 3; ++a)
    if (const double l = length(a); l > 0.0) rate = std::max(rate, std::fabs(upper(a).velocity - lower(a).velocity) / l);
  return rate;
}

}  // namespace pendular
