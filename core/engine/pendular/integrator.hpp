#pragma once
// The time integration slot. One step of the engine is
//   integrator.first_half(); forces(); integrator.second_half();
// so that velocity-Verlet style schemes fit directly. A scheme that needs the forces
// at states of its own choosing (an adaptive ODE solver: `cvode`) says whole_step()
// and gets advance() in place of the three, with a ForceField to ask.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "pendular/particles.hpp"
#include "pendular/plugin.hpp"

namespace pendular {

// The forces at the state a whole-step integrator puts in the particles.
class ForceField {
 public:
  virtual ~ForceField() = default;
  // Fills p.force and p.torque (gravity included) for the positions and velocities
  // now in p, without advancing any contact history.
  virtual void evaluate(Particles& p) = 0;
};

class Integrator : public Plugin {
 public:
  static constexpr const char* kind = "integrator";
  // Before forces: for velocity Verlet, v += F/m dt/2, x += v dt (and the same for
  // rotation, without orientation tracking: spheres).
  virtual void first_half(Particles& p, double dt) const = 0;
  // After forces: v += F/m dt/2.
  virtual void second_half(Particles& p, double dt) const = 0;
  // True for a scheme whose half steps move each particle from its own state and force
  // alone (velocity Verlet, local damping). The engine then calls the range forms
  // below from its threads, each on its own particles [begin, end), inside its force
  // pass: no serial pass over the particles per half step, and the second half kick
  // runs on data the force reduction has just put in cache. Results are those of the
  // whole-array forms bit for bit (the same arithmetic per particle).
  virtual bool particle_local() const { return false; }
  virtual void first_half(Particles& p, double dt, size_t begin, size_t end) const {
    (void)p, (void)dt, (void)begin, (void)end;
    throw std::logic_error("Integrator::first_half(range) called on a scheme that is not particle_local()");
  }
  virtual void second_half(Particles& p, double dt, size_t begin, size_t end) const {
    (void)p, (void)dt, (void)begin, (void)end;
    throw std::logic_error("Integrator::second_half(range) called on a scheme that is not particle_local()");
  }
  // False for a scheme that is not the equations of motion (e.g. local damping, for
  // preparation): the run warns when a shearing stage uses one.
  virtual bool physical() const { return true; }
  // True for a scheme that advances the whole step itself from forces it asks for;
  // the engine then calls advance(p, dt, forces) and not first_half / second_half.
  // Walls are held where they are during the step and moved after it.
  virtual bool whole_step() const { return false; }
  virtual void advance(Particles& p, double dt, ForceField& forces) const {
    (void)p, (void)dt, (void)forces;
    throw std::logic_error("Integrator::advance called on a scheme that is not whole_step()");
  }
  // True for a scheme that cannot carry a contact's tangential history through its
  // own sub-steps (the history is not a state of its ODE): the engine refuses it
  // where friction acts.
  virtual bool frictionless_only() const { return false; }
  // For the log: the model and its parameters.
  virtual std::string description() const { return "integrator"; }
};

}  // namespace pendular
