#pragma once
// The time integration slot. One step of the engine is
//   integrator.first_half(); forces(); integrator.second_half();
// so that velocity-Verlet style schemes fit directly.
#include <string>

#include "pendular/particles.hpp"
#include "pendular/plugin.hpp"

namespace pendular {

class Integrator : public Plugin {
 public:
  static constexpr const char* kind = "integrator";
  // Before forces: for velocity Verlet, v += F/m dt/2, x += v dt (and the same for
  // rotation, without orientation tracking: spheres).
  virtual void first_half(Particles& p, double dt) const = 0;
  // After forces: v += F/m dt/2.
  virtual void second_half(Particles& p, double dt) const = 0;
  // False for a scheme that is not the equations of motion (e.g. local damping, for
  // preparation): the run warns when a shearing stage uses one.
  virtual bool physical() const { return true; }
  // For the log: the model and its parameters.
  virtual std::string description() const { return "integrator"; }
};

}  // namespace pendular
