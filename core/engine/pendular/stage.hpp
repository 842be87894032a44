#pragma once
// The stage slot: one step of a test protocol (radius expansion, isotropic
// compression, triaxial compression, ...), chosen by name in the `stages:` list of a
// scene. The runner calls begin() once when the stage starts, control() before every
// step (wall velocities, radius growth, friction changes), and done() after it.
#include <string>
#include <utility>
#include <vector>

#include "pendular/measurements.hpp"
#include "pendular/plugin.hpp"
#include "pendular/simulation.hpp"

namespace pendular {

// How a stage ended, for its entry in summary.json ("target_reached", and "why_not"
// where it was not): e.g. a consolidation that its step budget stopped before
// equilibrium. A study names such a case's stage in its reason.
struct StageOutcome {
  bool target_reached = true;
  std::string why_not;
  // Figures of how well the stage held its controls, written into its entry as they
  // are named (e.g. a servo's stress error), and a warning the runner logs once with
  // the stage's name where one of them is poor ("" when none).
  std::vector<std::pair<std::string, double>> figures;
  std::string warning;
};

struct StageContext {
  Simulation& sim;  // generated packings: sim.particles().full_radius, the radii to grow to
  double density = 0.0;
  // Measures of the current state, refreshed by the runner before control().
  StateMeasures now;
};

class Stage : public Plugin {
 public:
  static constexpr const char* kind = "stage";

  virtual void begin(StageContext& ctx) = 0;
  virtual void control(StageContext& ctx) = 0;
  virtual bool done(const StageContext& ctx) const = 0;
  // Called after control(): whether done() will hold after the step about to be taken.
  // The runner then asks that step for its interaction records, so that the stage's
  // end (its last row, its end snapshot, the next stage's first row) holds the forces
  // the run applied, as every other row does. false where a stage cannot tell: its end
  // is then evaluated again, with the damping at the end-of-step velocities, which
  // moves the boundary stress by ~1e-4 while the walls move (and mixes two evaluations
  // in the row: the step's boundary stress beside the re-evaluated internal stress).
  virtual bool ends_with_next_step(const StageContext&) const { return false; }
  // Fraction of the stage done, for progress and ETA.
  virtual double progress(const StageContext& ctx) const = 0;
  // Whether progress() measures the work done (steps, strain) rather than estimating
  // it (a servo's distance to its target, which may go back): for an estimate the
  // runner shows the largest value reached and an ETA from steps_left_at_most().
  virtual bool progress_is_exact() const { return true; }
  // The steps the stage may still take at most (its step budget); -1: no budget.
  virtual long steps_left_at_most(const StageContext&) const { return -1; }
  // Whether the stage shears the sample: its rows make the stress-strain curve of
  // summary.json (peak and critical state), and its start is sampled finer.
  virtual bool is_shearing() const { return false; }
  // Whether the stage moves the walls (a servo): it needs them enabled.
  virtual bool moves_walls() const { return false; }
  // Whether capillary bridges act during this stage.
  virtual bool bridges() const = 0;
  // Strains relative to the stage's start (0 where a stage does not load axially).
  virtual double axial_strain(const StageContext&) const { return 0.0; }
  virtual double volumetric_strain(const StageContext&) const { return 0.0; }
  // The axial strain rate the stage imposes, for the inertial number [1/s]; 0: none
  // (the run then takes the walls' own, WallBox::strain_rate).
  virtual double strain_rate() const { return 0.0; }
  // The axial strain over which a shearing stage brings its rate in from rest (0: the
  // full rate from its first step, which sends a stress wave through the sample): what
  // summary.json's check of an early peak needs to know.
  virtual double ramp_strain() const { return 0.0; }
  // How the stage ended (called once done() is true). Default: as it meant to.
  virtual StageOutcome outcome(const StageContext&) const { return {}; }
  // The controller's state, for checkpoints (text, the stage's own format).
  virtual std::string save_state() const = 0;
  virtual void load_state(const std::string& state) = 0;
};

}  // namespace pendular
