#include "pendular/particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pendular {

void Particles::add(double x, double y, double z, double r, double density, std::int64_t pid, int ptype) {
  position.x.push_back(x);
  position.y.push_back(y);
  position.z.push_back(z);
  for (Vec3Array* a : {&velocity, &angular_velocity, &force, &torque}) {
    a->x.push_back(0.0);
    a->y.push_back(0.0);
    a->z.push_back(0.0);
  }
  radius.push_back(r);
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inertia.push_back(0.4 * m * r * r);  // solid sphere
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  id.push_back(pid >= 0 ? pid : static_cast<std::int64_t>(radius.size()));
  type.push_back(ptype);
}

void Particles::update_mass(double density) {
  for (size_t i = 0; i < size(); ++i) {
    const double r = radius[i];
    mass[i] = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    inv_mass[i] = 1.0 / mass[i];
    inertia[i] = 0.4 * mass[i] * r * r;
    inv_inertia[i] = 1.0 / inertia[i];
  }
}

void Particles::resize(size_t n) {
  for (Vec3Array* a : {&position, &velocity, &angular_velocity, &force, &torque}) a->resize(n);
  radius.assign(n, 0.0);
  mass.assign(n, 0.0);
  inv_mass.assign(n, 0.0);
  inertia.assign(n, 0.0);
  inv_inertia.assign(n, 0.0);
  id.assign(n, 0);
  type.assign(n, 1);
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<size_t>& order) {
  std::vector<T> out(v.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
// Interleaves the low 21 bits of a, b, c.
std::uint64_t morton(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  auto spread = [](std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  return spread(a) | spread(b) << 1 | spread(c) << 2;
}
}  // namespace

void Particles::permute(const std::vector<size_t>& order) {
  Particles none;
  each_array(*this, none, [&](auto& v, auto&) {
    if (!v.empty()) apply(v, order);  // (full_radius may be empty)
  });
}

SpatialGrid spatial_grid(const Particles& p) {
  SpatialGrid g;
  const size_t n = p.size();
  if (n == 0) return g;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, rmax = 0.0;
  const std::vector<double>* X[3] = {&p.position.x, &p.position.y, &p.position.z};
  for (size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, p.radius[i]);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], (*X[a])[i]);
      hi[a] = std::max(hi[a], (*X[a])[i]);
    }
  }
  // Cubic cells of at most one largest diameter, a power of two of them spanning the
  // longest extent, and that axis in the highest bit of each triple: the curve's first
  // halves are then half-boxes, so the engine's threads, which split the particles
  // along this order, meet at a plane. With cells of one diameter counted from the
  // lowest centre (the order before), the first half of dense10k (18.6 cells wide,
  // the top bit at cell 16) ended in a staircase: at two threads 913 ghosts and 2,253
  // pairs across the split, against 428 and 1,060 at the mid-plane; at four threads
  // 1,896 ghosts against 889.
  std::stable_sort(g.axis, g.axis + 3, [&](int a, int b) { return hi[a] - lo[a] < hi[b] - lo[b]; });
  const double extent = hi[g.axis[2]] - lo[g.axis[2]];
  const double largest_cell = std::max(2.0 * rmax, 1e-300);
  while (g.levels < 21 && std::ldexp(largest_cell, g.levels) < extent) ++g.levels;  // (the code keeps 21 bits)
  g.cell = g.levels > 0 ? extent / std::ldexp(1.0, g.levels) : largest_cell;
  for (int a = 0; a < 3; ++a) g.lo[a] = lo[a];
  return g;
}

std::vector<std::uint64_t> spatial_keys(const Particles& p, const SpatialGrid& g) {
  const size_t n = p.size();
  std::vector<std::uint64_t> key(n);
  const std::vector<double>* X[3] = {&p.position.x, &p.position.y, &p.position.z};
  const double top = std::ldexp(1.0, g.levels) - 1.0;  // the last cell's index
  for (size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    // Clamped in floating point before the conversion (a huge extent or a tiny cell
    // would overflow it, the highest centre falls on the grid's far edge, and a centre
    // that has moved since the grid was made may lie outside it); a centre that is not
    // a number (the health check's to report) in the first cell.
    for (int k = 0; k < 3; ++k) {
      const int a = g.axis[k];
      const double at = ((*X[a])[i] - g.lo[a]) / g.cell;
      c[k] = static_cast<std::uint64_t>(std::clamp(std::isnan(at) ? 0.0 : at, 0.0, top));
    }
    key[i] = morton(c[0], c[1], c[2]);
  }
  return key;
}

std::vector<size_t> spatial_order(const Particles& p, const SpatialGrid& g) {
  const size_t n = p.size();
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  const std::vector<std::uint64_t> key = spatial_keys(p, g);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  return order;
}

std::vector<size_t> spatial_order(const Particles& p) { return spatial_order(p, spatial_grid(p)); }

size_t spatial_descents(const Particles& p, const SpatialGrid& g) {
  const std::vector<std::uint64_t> key = spatial_keys(p, g);
  size_t descents = 0;
  for (size_t i = 1; i < key.size(); ++i) descents += key[i] < key[i - 1];
  return descents;
}

}  // namespace pendular
