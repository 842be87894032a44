#pragma once
// What every interaction leaves behind for the statistics modules, so that they
// never recompute forces. Filled only on steps where a module asked for it.
namespace pendular {

struct Interaction {
  int i = 0;
  int j = 0;                  // particle index, or -1 - w for wall w (0..5)
  double normal[3];           // unit vector from i to j (to the wall)
  double point[3];            // point of action: contact point, or the mid-point of the gap
  double contact_force[3];    // on i from j; 0 if not in contact
  double capillary_force[3];  // on i from j; 0 without a bridge
  double gap = 0.0;           // D = |x_j - x_i| - r_i - r_j
  bool contact = false;
  bool bridge = false;
};

}  // namespace pendular
