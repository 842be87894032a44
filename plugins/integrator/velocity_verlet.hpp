#pragma once
// `velocity-verlet`: the kick-drift-kick velocity Verlet scheme (LIGGGHTS' nve/sphere):
//   first_half:  v += F/m dt/2,  x += v dt,  w += T/I dt/2
//   second_half: v += F/m dt/2,  w += T/I dt/2
// Second order in dt for position-dependent forces; velocity-dependent forces (contact
// damping) are evaluated with the half-step velocity, as in LIGGGHTS.
#include <vector>

#include "pendular/integrator.hpp"
#include "pendular/parameters.hpp"

namespace pendular::integrator {

class VelocityVerlet : public Integrator {
 public:
  explicit VelocityVerlet(const ParameterSet&) {}
  static std::string summary();
  static std::vector<ParameterSpec> parameters() { return {}; }

  void first_half(Particles& p, double dt) const override;
  void second_half(Particles& p, double dt) const override;
  bool particle_local() const override { return true; }
  void first_half(Particles& p, double dt, size_t begin, size_t end) const override;
  void second_half(Particles& p, double dt, size_t begin, size_t end) const override;
  std::string description() const override { return "velocity-verlet"; }
};

}  // namespace pendular::integrator
