#pragma once
// `triaxial-compression`: the axial (z) walls move at a constant strain rate while the
// lateral (x, y) walls are servo-controlled to keep the lateral total stress constant;
// suction constant; up to a maximum axial strain (the paper goes to the critical
// state, at least 30 %). Strains are measured from the stage's start, compression
// positive: axial (L0 - L) / L0, volumetric (V0 - V) / V0.
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/stage.hpp"
#include "wall_servo.hpp"

namespace pendular::stage {

class TriaxialCompression : public Stage {
 public:
  explicit TriaxialCompression(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();
  void begin(StageContext& ctx) override;
  void control(StageContext& ctx) override;
  bool done(const StageContext& ctx) const override;
  bool ends_with_next_step(const StageContext& ctx) const override;
  double progress(const StageContext& ctx) const override;
  StageOutcome outcome(const StageContext& ctx) const override;
  bool bridges() const override { return bridges_; }
  bool moves_walls() const override { return true; }
  double axial_strain(const StageContext& ctx) const override;
  double volumetric_strain(const StageContext& ctx) const override;
  double strain_rate() const override { return rate_; }
  double ramp_strain() const override { return 0.5 * rate_ * ramp_time_; }
  bool is_shearing() const override { return true; }
  std::string save_state() const override;
  void load_state(const std::string& s) override;

 private:
  double lateral_stress_, rate_, max_strain_, lateral_rate_max_;
  bool bridges_;
  double smoothing_;
  double gain_;
  double integral_steps_;
  double integral_[2] = {0, 0};
  double l0_ = 0.0, v0_ = 0.0;
  // The ramp: the axial rate rises linearly in time from 0 to rate_ over ramp_time_
  // (= 2 ramp_strain / rate, so that the ramp ends at ramp_strain), from t0_.
  double ramp_time_ = 0.0, t0_ = 0.0;
  StressFilter filter_;
  // (l0 - L_z) / l0 of a wall box (0 before begin()): the stage's axial strain.
  double axial_strain_of(const WallBox& walls) const;
  // The lateral stress held, over the stage's steps: the sum and the largest magnitude
  // of (sigma_r - target) / target, sigma_r the mean of the two lateral walls' stress.
  double lateral_error_sum_ = 0.0, lateral_error_max_ = 0.0, lateral_error_steps_ = 0.0;
};

}  // namespace pendular::stage
