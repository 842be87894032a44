#include "pendular/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "pendular/error.hpp"
#include "pendular/thread_team.hpp"

namespace pendular {

bool NeighborList::needs_rebuild(const Particles& p) const { return moved_beyond_skin(p, 0, p.size()); }

bool NeighborList::moved_beyond_skin(const Particles& p, size_t begin, size_t end) const {
  if (reference_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const double* x = p.position.x.data();
  const double* y = p.position.y.data();
  const double* z = p.position.z.data();
  const double* rx = reference_.x.data();
  const double* ry = reference_.y.data();
  const double* rz = reference_.z.data();
  bool any = false;
  for (size_t i = begin; i < end; ++i) {
    const double dx = x[i] - rx[i], dy = y[i] - ry[i], dz = z[i] - rz[i];
    any |= dx * dx + dy * dy + dz * dz > limit2;
  }
  return any;
}

NeighborList::Renumbering NeighborList::renumber(const std::vector<int>& new_index, ThreadTeam* team) {
  Renumbering r;
  const size_t n = rows();
  if (n == 0 || new_index.size() != n) return r;
  // Counting sort of the entries by their new lower index, then each row by its new
  // higher index: the rows come out sorted, as build() merges them.
  std::vector<std::int64_t> count(n + 1, 0);
  for (size_t i = 0; i < n; ++i)
    for (std::int64_t e = offsets_[i]; e < offsets_[i + 1]; ++e)
      ++count[static_cast<size_t>(std::min(new_index[i], new_index[neighbors_[e]])) + 1];
  for (size_t i = 0; i < n; ++i) count[i + 1] += count[i];
  const size_t m = neighbors_.size();
  std::vector<int> nb(m);
  r.from.assign(m, -1);
  r.flipped.assign(m, 0);
  {
    std::vector<std::int64_t> fill(count.begin(), count.end() - 1);
    for (size_t i = 0; i < n; ++i)
      for (std::int64_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
        const int a = new_index[i], b = new_index[neighbors_[e]];
        const std::int64_t k = fill[static_cast<size_t>(std::min(a, b))]++;
        nb[k] = std::max(a, b);
        r.from[k] = e;
        r.flipped[k] = a > b;
      }
  }
  // Each row sorted by its new higher index, on the team's threads (each a range of
  // rows, with one set of row buffers: three allocations per row were most of a
  // re-sort's renumbering).
  run_ranges(team, n, [&](int, size_t row_begin, size_t row_end) {
    std::vector<std::int64_t> idx;
    std::vector<int> row_nb;
    std::vector<std::int64_t> row_from;
    std::vector<unsigned char> row_flip;
    for (size_t i = row_begin; i < row_end; ++i) {
      const std::int64_t b = count[i], e = count[i + 1];
      if (e - b < 2) continue;
      idx.resize(static_cast<size_t>(e - b));
      for (std::int64_t k = b; k < e; ++k) idx[k - b] = k;
      std::sort(idx.begin(), idx.end(), [&](std::int64_t u, std::int64_t v) { return nb[u] < nb[v]; });
      row_nb.resize(idx.size());
      row_from.resize(idx.size());
      row_flip.resize(idx.size());
      for (size_t k = 0; k < idx.size(); ++k) {
        row_nb[k] = nb[idx[k]];
        row_from[k] = r.from[idx[k]];
        row_flip[k] = r.flipped[idx[k]];
      }
      std::copy(row_nb.begin(), row_nb.end(), nb.begin() + b);
      std::copy(row_from.begin(), row_from.end(), r.from.begin() + b);
      std::copy(row_flip.begin(), row_flip.end(), r.flipped.begin() + b);
    }
  });
  offsets_ = std::move(count);
  neighbors_ = std::move(nb);
  // The reference positions follow their particles (the skin test stays as it was).
  if (reference_.size() == n) {
    Vec3Array ref;
    ref.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const size_t k = static_cast<size_t>(new_index[i]);
      ref.x[k] = reference_.x[i];
      ref.y[k] = reference_.y[i];
      ref.z[k] = reference_.z[i];
    }
    reference_ = std::move(ref);
  }
  return r;
}

std::optional<size_t> first_non_finite(const Particles& p) {
  const double* pos[3] = {p.position.x.data(), p.position.y.data(), p.position.z.data()};
  for (size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(pos[0][i]) || !std::isfinite(pos[1][i]) || !std::isfinite(pos[2][i]) ||
        !std::isfinite(p.radius[i]))
      return i;
  return std::nullopt;
}

std::vector<std::int64_t> NeighborList::build(const Particles& p, long step, ThreadTeam* team) {
  const size_t n = p.size();
  ++builds_;
  // A position that is not a number has no cell; name it before anything indexes with it.
  if (const auto bad = first_non_finite(p)) {
    const size_t i = *bad;
    std::ostringstream os;
    os << "the run blew up" << (step >= 0 ? " at step " + std::to_string(step) : std::string()) << ": particle "
       << p.id[i] << " (index " << i << ") has a non-finite position (" << p.position.x[i] << ", " << p.position.y[i]
       << ", " << p.position.z[i] << ") m or radius " << p.radius[i]
       << " m at the neighbour-list build; reduce the time step or check the forces";
    throw BlowUpError(os.str());
  }
  // Cells at least as wide as the largest interaction distance.
  double r_max = 0.0, lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const double* pos[3] = {p.position.x.data(), p.position.y.data(), p.position.z.data()};
  for (size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pos[a][i]);
      hi[a] = std::max(hi[a], pos[a][i]);
    }
  }
  const double cell = std::max(2.0 * r_max + range_ + skin_, 1e-300);
  if (!std::isfinite(cell)) {
    std::ostringstream os;
    os << "the neighbour search has a cutoff that is not finite (largest radius " << r_max << " m, interaction range "
       << range_ << " m, skin " << skin_ << " m); the bridge model or the particle sizes gave no usable distance";
    throw RunError(os.str());
  }
  // The number of cells per axis is computed in floating point and bounded before any
  // conversion to int (a tiny cell or a huge extent would overflow it), and the total
  // is bounded by the particle count: a sparse or far-flung set gets wider cells, which
  // is still exact (a cell is never narrower than the cutoff), only slower.
  const double max_cells = std::max(64.0, 8.0 * static_cast<double>(n));
  double want[3], total = 1.0;
  for (int a = 0; a < 3; ++a) {
    want[a] = std::clamp(std::floor((hi[a] - lo[a]) / cell) + 1.0, 1.0, 1024.0);
    if (!std::isfinite(want[a])) want[a] = 1024.0;
    total *= want[a];
  }
  const double shrink = total > max_cells ? std::cbrt(max_cells / total) : 1.0;
  int dims[3];
  double width[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = static_cast<int>(std::max(1.0, std::floor(want[a] * shrink)));
    const double w = (hi[a] - lo[a]) / dims[a];
    width[a] = std::isfinite(w) ? std::max(cell, w) : std::numeric_limits<double>::infinity();
  }
  const size_t ncells = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<int> cell_of(n), count(ncells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(std::clamp(std::floor((pos[a][i] - lo[a]) / width[a]), 0.0, dims[a] - 1.0));
    cell_of[i] = (c[2] * dims[1] + c[1]) * dims[0] + c[0];
    ++count[cell_of[i] + 1];
  }
  for (size_t c = 0; c < ncells; ++c) count[c + 1] += count[c];
  std::vector<int> sorted(n);
  {
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = static_cast<int>(i);
  }
  // Rows: for each i, every j > i in the 27 neighbouring cells within the cutoff; on
  // the team's threads, each its own range of rows into its own array, joined in row
  // order (the list is the same whatever the threads).
  const int parts = team ? team->size() : 1;
  std::vector<std::vector<int>> part_neighbors(static_cast<size_t>(parts));
  std::vector<std::int64_t> new_offsets(n + 1, 0);  // each row's length first, then the offsets
  run_ranges(team, n, [&](int t, size_t b, size_t e) {
    std::vector<int>& out = part_neighbors[static_cast<size_t>(t)];
    out.reserve(neighbors_.size() / static_cast<size_t>(parts) + (e - b) + 16);
    std::vector<int> row;
    for (size_t i = b; i < e; ++i) {
      row.clear();
      const int ci = cell_of[i];
      const int cx = ci % dims[0], cy = (ci / dims[0]) % dims[1], cz = ci / (dims[0] * dims[1]);
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= dims[2]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= dims[1]) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = cx + dx;
            if (x < 0 || x >= dims[0]) continue;
            const int c = (z * dims[1] + y) * dims[0] + x;
            for (int k = count[c]; k < count[c + 1]; ++k) {
              const int j = sorted[k];
              if (j <= static_cast<int>(i)) continue;
              const double cut = p.radius[i] + p.radius[j] + range_ + skin_;
              const double ddx = pos[0][j] - pos[0][i], ddy = pos[1][j] - pos[1][i], ddz = pos[2][j] - pos[2][i];
              if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut) row.push_back(j);
            }
          }
        }
      }
      std::sort(row.begin(), row.end());
      out.insert(out.end(), row.begin(), row.end());
      new_offsets[i + 1] = static_cast<std::int64_t>(row.size());
    }
  });
  for (size_t i = 0; i < n; ++i) new_offsets[i + 1] += new_offsets[i];
  std::vector<int> new_neighbors;
  new_neighbors.reserve(static_cast<size_t>(new_offsets[n]));
  for (const auto& part : part_neighbors) new_neighbors.insert(new_neighbors.end(), part.begin(), part.end());
  // Map each new entry to the old entry of the same pair (rows are sorted: merge).
  std::vector<std::int64_t> old_index(new_neighbors.size(), -1);
  if (offsets_.size() == n + 1) {
    run_ranges(team, n, [&](int, size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        std::int64_t a = offsets_[i], ae = offsets_[i + 1];
        for (std::int64_t k = new_offsets[i]; k < new_offsets[i + 1]; ++k) {
          while (a < ae && neighbors_[a] < new_neighbors[k]) ++a;
          if (a < ae && neighbors_[a] == new_neighbors[k]) old_index[k] = a;
        }
      }
    });
  }
  offsets_ = std::move(new_offsets);
  neighbors_ = std::move(new_neighbors);
  reference_ = p.position;
  return old_index;
}

}  // namespace pendular
