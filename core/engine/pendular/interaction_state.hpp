#pragma once
// One state as the statistics modules see it: the interacting pairs (and
// particle-wall contacts) with their positions, radii and forces, the volume and the
// number of particles. Built from a live simulation, or read from an interactions CSV
// (Pendular's snapshots, or another code's pair dump converted to that format), so
// that the same analysis runs on both.
//
// Interactions CSV: comment lines `# V = <m^3>` (required), `# N = <particles>`
// (optional; else the number of distinct particle indices), optionally
// `# boundary_stress = sxx syy szz` [Pa], each at most once; any other one-word
// `# key = value` is refused (a comment without '=', or with more than one word
// before its first '=', is free text); then a header naming
// each column once, at least
//   i, j, xi, yi, zi, xj, yj, zj, ri, rj, in_contact, fcx, fcy, fcz, fwx, fwy, fwz
// (fc, fw: contact and capillary force on i from j [N]); j < 0 marks a wall, whose
// point of action is in the columns px, py, pz. Columns may come in any order; every
// row has one cell per column, empty where unused (px, py, pz of a pair; xj, yj,
// zj, rj of a wall). Refused: no rows, an index that is not a whole number in
// 0..N-1 (N <= 1e8), i = j, a pair whose centres coincide, a wall contact acting
// at the centre, in_contact other than 0 or 1, one interaction listed twice, one
// particle given two centres or radii (beyond 1e-9 of its radius), a stress (Eq. 4)
// that overflows. Warned about, once each with the count and the first line: rows with
// in_contact = 0 and a contact force, and rows with in_contact = 1 at a gap.
#include <any>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pendular/tensor.hpp"

namespace pendular {

class Simulation;

struct InteractionRecord {
  long i = 0;
  long j = 0;        // particle index, or < 0 for a wall
  Vec3 xi{}, xj{};   // centres (xj unused for a wall)
  double ri = 0.0, rj = 0.0;
  Vec3 point{};      // point of action: contact point, or mid-point of the gap
  bool in_contact = false;
  bool bridge = false;
  Vec3 fc{};         // contact force on i from j [N]
  Vec3 fw{};         // capillary force on i from j [N]
  bool wall() const { return j < 0; }
};

struct InteractionState {
  double volume = 0.0;        // enclosed by the walls [m^3]
  long particle_count = 0;
  std::vector<InteractionRecord> records;
  std::optional<Tensor3> boundary_stress;  // from the walls, where known (diagonal)
  std::string source;         // where it came from, for messages
  // What several statistics modules derive from the same records (the directional
  // samples of Appendix 2, say), by name: made by the first module that needs it, so a
  // row with six modules builds it once. Valid while the records stay as they are.
  mutable std::map<std::string, std::any> shared;
};

// The state of `sim` after a force evaluation that recorded interactions
// (Simulation::request_interactions before step() or evaluate_forces()).
InteractionState interaction_state(const Simulation& sim);

// Point of action of a particle pair (DESIGN.md): R_i + D/2 from centre i along the
// line of centres, for a contact (mid-point of the overlap) and a gap alike.
Vec3 pair_point_of_action(const Vec3& xi, const Vec3& xj, double ri, double rj);

void write_interactions_csv(const std::string& path, const InteractionState& state);
// Throws InputError naming the file, the line and what is wrong.
InteractionState read_interactions_csv(const std::string& path);

}  // namespace pendular
