#pragma once
// Cell list + Verlet list with a skin. The list is a half list (j > i) in CSR form,
// each row sorted by j, so that per-pair data (contact history, pair constants) can be
// carried across rebuilds by merging the old and new rows. Rebuilt when any particle
// has moved more than half the skin since the last build.
#include <cstdint>
#include <optional>
#include <vector>

#include "pendular/particles.hpp"

namespace pendular {

class ThreadTeam;

// The first particle whose position or radius is not finite, if any: the check the
// neighbour-list build makes, for a blow-up detector that wants it every step.
std::optional<size_t> first_non_finite(const Particles& p);

class NeighborList {
 public:
  // A pair (i, j) is listed when |x_j - x_i| < r_i + r_j + interaction_range + skin.
  // interaction_range: 0 for a dry scene (contact only), the largest rupture distance
  // for a wet one.
  void configure(double interaction_range, double skin) {
    range_ = interaction_range;
    skin_ = skin;
  }
  double skin() const { return skin_; }
  double interaction_range() const { return range_; }

  bool needs_rebuild(const Particles& p) const;
  // Whether any of particles [begin, end) has moved more than half the skin since the
  // last build (true for all of them if the particle count changed): needs_rebuild's
  // test on one thread's share.
  bool moved_beyond_skin(const Particles& p, size_t begin, size_t end) const;
  // Builds the list; returns for every new entry the index of the same pair in the
  // previous list, or -1 if the pair is new. Throws RunError naming the particle (and
  // `step`, when given) if a position or radius is not finite, and for a cutoff that is
  // not finite; any finite positions and sizes are indexed without overflow. With a
  // team, its threads build the rows (each a range of them): the same list.
  std::vector<std::int64_t> build(const Particles& p, long step = -1, ThreadTeam* team = nullptr);

  // The particles were re-ordered (new index new_index[i] for old index i): the list
  // is renumbered in place, each row sorted again, so that the next build() maps its
  // pairs to these entries. Returns, for each renumbered entry, the entry it was
  // (from[k]) and whether the pair's order flipped (the old i is now the higher index).
  struct Renumbering {
    std::vector<std::int64_t> from;
    std::vector<unsigned char> flipped;
  };
  // With a team, its threads sort the rows (each a range of them): the same result.
  Renumbering renumber(const std::vector<int>& new_index, ThreadTeam* team = nullptr);

  size_t rows() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  size_t entries() const { return neighbors_.size(); }
  const std::vector<std::int64_t>& offsets() const { return offsets_; }
  const std::vector<int>& neighbors() const { return neighbors_; }
  long builds() const { return builds_; }

 private:
  double range_ = 0.0, skin_ = 0.0;
  std::vector<std::int64_t> offsets_;
  std::vector<int> neighbors_;
  Vec3Array reference_;  // positions at the last build
  long builds_ = 0;
};

}  // namespace pendular
