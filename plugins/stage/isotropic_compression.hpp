#pragma once
// `isotropic-compression`: servo-controlled walls bring the sample to the target
// isotropic stress and hold it until equilibrium: every wall stress within the
// tolerance, unbalanced force ratio and kinetic energy below their thresholds, for
// `hold_samples` consecutive checks. Optionally the friction then changes (paper:
// 0 or 0.9 during preparation, 0.5 for shearing) and the sample re-equilibrates.
#include <optional>
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/stage.hpp"
#include "wall_servo.hpp"

namespace pendular::stage {

class IsotropicCompression : public Stage {
 public:
  explicit IsotropicCompression(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();
  void begin(StageContext& ctx) override;
  void control(StageContext& ctx) override;
  bool done(const StageContext& ctx) const override;
  bool ends_with_next_step(const StageContext& ctx) const override;
  double progress(const StageContext& ctx) const override;
  bool progress_is_exact() const override { return false; }
  long steps_left_at_most(const StageContext& ctx) const override;
  bool bridges() const override { return bridges_; }
  bool moves_walls() const override { return true; }
  StageOutcome outcome(const StageContext& ctx) const override;
  std::string save_state() const override;
  void load_state(const std::string& s) override;

 private:
  bool in_equilibrium(const StageContext& ctx) const;
  double stress_, rate_max_, stress_tol_, ufr_tol_, ke_tol_;
  std::optional<double> friction_, friction_after_;  // absent: no change
  bool change_at_stress_;
  double change_tol_;
  long check_interval_, hold_samples_, max_steps_;
  double smoothing_;
  double integral_steps_;
  double integral_[3] = {0, 0, 0};
  double gain_;
  bool bridges_;
  // State.
  int phase_ = 0;  // 0: first equilibrium, 1: after the friction change, 2: done
  bool friction_at_end_ = false;  // friction_after set at the last step, without an equilibrium
  long held_ = 0, start_step_ = 0;
  double best_error_ = 1.0;
  StressFilter filter_;
};

}  // namespace pendular::stage
