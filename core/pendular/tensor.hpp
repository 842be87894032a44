#pragma once
// Small fixed-size tensors for the stress and the directional statistics. Index
// order is the paper's: T[a][b] is T_ab; axis 2 (z) is the loading axis ("1" in
// the paper's notation).
#include <array>

namespace pendular {

using Vec3 = std::array<double, 3>;
using Tensor3 = std::array<std::array<double, 3>, 3>;

// p = trace / 3 and the triaxial deviator q = T_zz - (T_xx + T_yy) / 2 (DESIGN.md).
inline double mean_of(const Tensor3& t) { return (t[0][0] + t[1][1] + t[2][2]) / 3.0; }
inline double deviator_of(const Tensor3& t) { return t[2][2] - 0.5 * (t[0][0] + t[1][1]); }
// Degree of anisotropy along the loading axis, A11 - A33 in the paper's notation:
// the axial component minus the mean of the two lateral ones.
inline double anisotropy_of(const Tensor3& t) { return deviator_of(t); }

inline Vec3 negated(const Vec3& v) { return {-v[0], -v[1], -v[2]}; }

inline Tensor3 sum(const Tensor3& a, const Tensor3& b) {
  Tensor3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = a[i][j] + b[i][j];
  return c;
}
inline Tensor3 scaled(const Tensor3& a, double s) {
  Tensor3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = a[i][j] * s;
  return c;
}

}  // namespace pendular
