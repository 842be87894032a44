#include "pendular/internal_stress.hpp"

namespace pendular {
namespace {
// The term of one particle: (centre - point of action) (x) force on that particle.
void add_outer(Tensor3& t, const Vec3& centre, const Vec3& point, const Vec3& f) {
  t = sum(t, outer({centre[0] - point[0], centre[1] - point[1], centre[2] - point[2]}, f));
}
}  // namespace

Tensor3 StressParts::contact() const { return sum(contact_pairs, contact_walls); }
Tensor3 StressParts::total() const { return sum(contact(), capillary); }
Tensor3 StressParts::pairs() const { return sum(contact_pairs, capillary_pairs); }

StressParts stress_parts(const InteractionState& state) {
  StressParts s;
  for (const auto& r : state.records) {
    if (r.wall()) {
      add_outer(s.contact_walls, r.xi, r.point, r.fc);
      add_outer(s.capillary_walls, r.xi, r.point, r.fw);
      continue;
    }
    // Particle i feels f, particle j feels -f.
    add_outer(s.contact_pairs, r.xi, r.point, r.fc);
    add_outer(s.contact_pairs, r.xj, r.point, negated(r.fc));
    add_outer(s.capillary_pairs, r.xi, r.point, r.fw);
    add_outer(s.capillary_pairs, r.xj, r.point, negated(r.fw));
  }
  const double inv = state.volume > 0 ? 1.0 / state.volume : 0.0;
  s.contact_pairs = scaled(s.contact_pairs, inv);
  s.contact_walls = scaled(s.contact_walls, inv);
  s.capillary_walls = scaled(s.capillary_walls, inv);
  s.capillary_pairs = scaled(s.capillary_pairs, inv);
  s.capillary = sum(s.capillary_pairs, s.capillary_walls);
  return s;
}

}  // namespace pendular
