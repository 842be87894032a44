#include "pendular/internal_stress.hpp"

#include <cmath>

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

namespace {
// One record's terms of Eq. (4), not yet divided by V.
void add_record(StressParts& s, const InteractionRecord& r) {
  if (r.wall()) {
    add_outer(s.contact_walls, r.xi, r.point, r.fc);
    add_outer(s.capillary_walls, r.xi, r.point, r.fw);
    return;
  }
  // Particle i feels f, particle j feels -f.
  add_outer(s.contact_pairs, r.xi, r.point, r.fc);
  add_outer(s.contact_pairs, r.xj, r.point, negated(r.fc));
  add_outer(s.capillary_pairs, r.xi, r.point, r.fw);
  add_outer(s.capillary_pairs, r.xj, r.point, negated(r.fw));
}

// The sums divided by V, and the capillary part assembled.
StressParts per_volume(StressParts s, double volume) {
  const double inv = volume > 0 ? 1.0 / volume : 0.0;
  s.contact_pairs = scaled(s.contact_pairs, inv);
  s.contact_walls = scaled(s.contact_walls, inv);
  s.capillary_walls = scaled(s.capillary_walls, inv);
  s.capillary_pairs = scaled(s.capillary_pairs, inv);
  s.capillary = sum(s.capillary_pairs, s.capillary_walls);
  return s;
}

bool finite(const Tensor3& t) {
  for (const auto& row : t)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

bool finite(const StressParts& s) {
  return finite(s.contact_pairs) && finite(s.contact_walls) && finite(s.capillary) && finite(s.total());
}
}  // namespace

StressParts stress_parts(const InteractionState& state) {
  StressParts s;
  for (const auto& r : state.records) add_record(s, r);
  return per_volume(s, state.volume);
}

std::optional<size_t> first_nonfinite_stress_record(const InteractionState& state) {
  if (finite(stress_parts(state))) return std::nullopt;
  // Once a sum is infinite or NaN it stays so: the first row after which it is.
  StressParts s;
  for (size_t k = 0; k < state.records.size(); ++k) {
    add_record(s, state.records[k]);
    if (!finite(per_volume(s, state.volume))) return k;
  }
  return state.records.empty() ? std::nullopt : std::optional<size_t>(state.records.size() - 1);
}

}  // namespace pendular
