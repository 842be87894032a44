#include "pendular/internal_stress.hpp"

namespace pendular {
namespace {
// The term of one particle: (centre - point of action) (x) force on that particle.
void add_outer(Tensor3& t, const Vec3& centre, const Vec3& point, const Vec3& f) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) t[a][b] += (centre[a] - point[a]) * f[b];
}
}  // namespace

Tensor3 StressParts::contact() const { return sum(contact_pairs, contact_walls); }
Tensor3 StressParts::total() const { return sum(contact(), capillary); }
Tensor3 StressParts::pairs() const { return sum(contact_pairs, capillary); }

StressParts stress_parts(const InteractionState& state) {
  StressParts s;
  for (const auto& r : state.records) {
    if (r.wall()) {
      add_outer(s.contact_walls, r.xi, r.point, r.fc);
      continue;
    }
    // Particle i feels f, particle j feels -f.
    add_outer(s.contact_pairs, r.xi, r.point, r.fc);
    add_outer(s.contact_pairs, r.xj, r.point, negated(r.fc));
    add_outer(s.capillary, r.xi, r.point, r.fw);
    add_outer(s.capillary, r.xj, r.point, negated(r.fw));
  }
  const double inv = state.volume > 0 ? 1.0 / state.volume : 0.0;
  s.contact_pairs = scaled(s.contact_pairs, inv);
  s.contact_walls = scaled(s.contact_walls, inv);
  s.capillary = scaled(s.capillary, inv);
  return s;
}

}  // namespace pendular
