#include "pendular/bridge_model_checks.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "pendular/error.hpp"

namespace pendular {

void check_bridge_model(const BridgeModel& model, const std::string& who, const RadiusRange& radii) {
  bool warned_sign = false, warned_reach = false;
  const double pairs[3][2] = {{radii.min, radii.min}, {radii.min, radii.max}, {radii.max, radii.max}};
  for (const auto& r : pairs) {
    const BridgePair pair = model.pair(r[0], r[1]);
    const double reach = pair.rupture_distance;
    if (!std::isfinite(reach) || reach < 0.0) {
      std::ostringstream os;
      os << who << " gave the rupture distance " << reach << " m for R1 = " << r[0]
         << " m, R2 = " << r[1] << " m; allowed: a finite distance >= 0";
      throw BridgeError(os.str());
    }
    if (!warned_reach && reach > r[0] + r[1]) {
      spdlog::warn("{} gives a rupture distance of {:.4g} m for R1 = {:.4g} m, R2 = {:.4g} m, more than the "
                   "radii summed: every neighbour within it is bridged (the pendular state's bridges rupture well "
                   "within a grain), and the neighbour search grows with it",
                   who, reach, r[0], r[1]);
      warned_reach = true;
    }
    for (const double gap : {0.0, 0.5 * reach}) {
      const BridgeState st = model.evaluate(pair, gap);
      if (!st.exists) continue;
      if (!std::isfinite(st.force)) {
        std::ostringstream os;
        os << who << " gave the force " << st.force << " N at the gap " << gap
           << " m for R1 = " << r[0] << " m, R2 = " << r[1] << " m; allowed: a finite attractive magnitude";
        throw BridgeError(os.str());
      }
      if (!warned_sign && st.force < 0.0) {
        spdlog::warn("{} gives a repulsive force ({:.4g} N at the gap {:.4g} m for R1 = {:.4g} m, "
                     "R2 = {:.4g} m): the bridge slot's force is an attractive magnitude (>= 0), so this pushes "
                     "the grains apart",
                     who, st.force, gap, r[0], r[1]);
        warned_sign = true;
      }
    }
  }
}

}  // namespace pendular
