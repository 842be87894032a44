#pragma once
// `radius-expansion`: grows the generated (reduced) radii to their drawn sizes inside
// fixed walls, with the preparation friction (0: dense, 0.9: loose), then lets the
// packing relax. Paper: "the particles are expanded gradually to the target size".
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/stage.hpp"

namespace pendular::stage {

class RadiusExpansion : public Stage {
 public:
  explicit RadiusExpansion(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();
  void begin(StageContext& ctx) override;
  void control(StageContext& ctx) override;
  bool done(const StageContext& ctx) const override;
  bool ends_with_next_step(const StageContext& ctx) const override;
  double progress(const StageContext& ctx) const override;
  long steps_left_at_most(const StageContext& ctx) const override;
  // Not reached where the particles at full size overlap deeply (more than 5 % of the
  // smaller radius): a box too small for them at this solid fraction, a growth too
  // fast or undamped; the next stage would start from forces Hertz-Mindlin is not for.
  StageOutcome outcome(const StageContext& ctx) const override;
  bool bridges() const override { return bridges_; }
  std::string save_state() const override;
  void load_state(const std::string& s) override;

 private:
  void apply_scale(StageContext& ctx, double scale) const;
  double friction_;
  long growth_steps_, update_interval_, relax_steps_;
  bool bridges_;
  double scale0_ = 1.0;
  long start_step_ = 0;
};

}  // namespace pendular::stage
