#pragma once
// The force loop's first pass over a particle's neighbour row, in vector registers:
// which entries are within reach (touching, or within a bridge's rupture distance).
// Most entries of a Verlet list are not (the skin keeps them for later steps), and the
// scalar test is a branch the processor cannot predict; here N entries at a time are
// gathered, tested and compressed into a list of the ones in reach.
//
// Vectorised with Google Highway (Debian's libhwy-dev) and dispatched at run time to
// the best instruction set the processor has (AVX-512, AVX2, SSE4, ... or Highway's
// portable 128-bit emulation). The arithmetic is that of the scalar reference, in the
// same order and without contraction into fused multiply-adds (the file is built with
// -ffp-contract=off), so both paths select exactly the same entries.
#include <cstddef>
#include <cstdint>
#include <string>

namespace pendular {

// The inputs of one row: the particles' arrays, particle i's centre and radius, the
// row [begin, end) of the neighbour list (neighbors[e] = j) and, where bridges act, the
// extra reach of each entry (its rupture distance; null: none, contacts only).
struct PairRow {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* radius = nullptr;
  const int* neighbors = nullptr;
  const double* extra_reach = nullptr;
  double xi = 0.0, yi = 0.0, zi = 0.0, ri = 0.0;
  std::int64_t begin = 0, end = 0;
};

// Room beyond a row's length that `selected` must have (vector stores write whole
// registers).
inline constexpr std::size_t kPairSelectSlack = 64;

// The entries e of the row with |x_j - x_i|^2 < (ri + rj + extra_e)^2 (the scalar
// test's `!(d2 >= reach^2)`, NaN included), in row order, into `selected` (room for
// end - begin + kPairSelectSlack); returns how many. Where `touching` is not null, the
// flags of the entries not selected are cleared (they are not in contact).
std::size_t select_in_reach(const PairRow& row, std::int64_t* selected, unsigned char* touching);

// The instruction set the vector kernels run with on this processor (Highway's name:
// "AVX3" = AVX-512, "AVX2", "SSE4", "EMU128", ...).
std::string simd_target();

}  // namespace pendular
