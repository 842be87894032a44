#pragma once
// Eq. (4): the stress inside the walls from the interaction forces,
//   sigma_ij = (1/V) sum over interactions, over each of its particles, v_i f_j,
// v from the point of action to the particle's centre and f the force on that
// particle. Not symmetrised. The one implementation: the runner's timeseries columns
// and the statistics modules both call it.
#include <cstddef>
#include <optional>

#include "pendular/interaction_state.hpp"
#include "pendular/tensor.hpp"

namespace pendular {

// Eq. (4) with the particle-wall terms held apart: the pair statistics (and so the
// SFF relationship) describe the pair terms only.
//
// Capillary forces on wall rows: the paper's walls (and Pendular's) are smooth and
// dry, so a Pendular state never has one; a state from another code may. Eq. (4)
// sums every force on the particles inside the walls, so they are counted in the
// capillary part (`capillary` includes `capillary_walls`), never dropped.
struct StressParts {
  Tensor3 contact_pairs{};    // particle-particle contact terms
  Tensor3 contact_walls{};    // particle-wall contact terms
  Tensor3 capillary_pairs{};  // particle-particle capillary terms
  Tensor3 capillary_walls{};  // particle-wall capillary terms (zero in Pendular's runs)
  Tensor3 capillary{};        // capillary_pairs + capillary_walls
  Tensor3 contact() const;    // pairs + walls
  Tensor3 total() const;      // contact + capillary
  Tensor3 pairs() const;      // particle-particle part of the total
};
StressParts stress_parts(const InteractionState& state);

// The record (an index into state.records) after which Eq. (4) summed so far is no
// longer finite in some part; none when the whole sum is finite. Finite forces can
// overflow it (1e308 N x 1e-5 m / 1e-12 m^3): the interactions CSV reader names the row.
std::optional<size_t> first_nonfinite_stress_record(const InteractionState& state);

}  // namespace pendular
