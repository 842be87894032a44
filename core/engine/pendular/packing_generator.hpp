#pragma once
// Random sequential addition of spheres into a cubic box: radii drawn from a uniform
// diameter distribution, placed at reduced size (initial_scale x the drawn radius) so
// that no two overlap, ready for radius expansion. The box side follows from the
// particle count and the solid fraction the particles would have at full size.
#include <cstdint>
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/particles.hpp"

namespace pendular {

struct GeneratedPacking {
  Particles particles;            // at reduced radii
  std::vector<double> full_radius;  // the drawn radii, per particle
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

// `particles: {generate: ...}` parameters: count, diameter_min, diameter_max,
// solid_fraction (at full size, sets the box), initial_scale, seed.
std::vector<ParameterSpec> generator_parameters();
// Refuses (InputError naming `where`) a particle count whose run this machine cannot
// hold: its physical memory / kRunBytesPerParticle, with the limit in the sentence.
inline constexpr double kRunBytesPerParticle = 2048.0;
void refuse_unaffordable_count(long long count, const InputLocation& where);
// Throws InputError if the particles cannot be placed (the initial scale is too large
// for the box).
GeneratedPacking generate_packing(const ParameterSet& p, double density);

}  // namespace pendular
