#pragma once
// What a bridge model gives, checked once before a run uses it (and by `pendular
// bridge`): a plugin's NaN force showed only as a blown-up run hundreds of steps later,
// "reduce the time step", and a repulsive force or a rupture distance beyond the
// grains passed without a word.
#include <string>

#include "pendular/bridge_model.hpp"

namespace pendular {

// Evaluates `model` (prepared) for the smallest, largest and mixed pairs of `radii` at
// the gaps 0 and half the rupture distance. Throws BridgeError naming `who` ("bridge model 'x' (from lib.so)") where a
// rupture distance or a force is not a finite number (or the distance is negative);
// warns once where a force is repulsive (negative: the slot's force is an attractive
// magnitude) or a rupture distance exceeds the pair's radii summed (every neighbour
// within it is bridged: not the pendular state the models describe).
void check_bridge_model(const BridgeModel& model, const std::string& who, const RadiusRange& radii);

}  // namespace pendular
