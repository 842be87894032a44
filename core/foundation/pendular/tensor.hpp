#pragma once
// Small fixed-size tensors for the stress and the directional statistics. Index
// order is the paper's: T[a][b] is T_ab; axis 2 (z) is the loading axis ("1" in
// the paper's notation).
//
// The algebra is Eigen's (core/foundation/tensor.cpp maps these arrays onto Eigen::Matrix3d);
// the types stay plain arrays so that the plugin interface does not depend on Eigen.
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

Tensor3 sum(const Tensor3& a, const Tensor3& b);
// a (x) b, (a b)_ij = a_i b_j.
Tensor3 outer(const Vec3& a, const Vec3& b);
// n . T . n = T_ij n_i n_j.
double quadratic_form(const Tensor3& t, const Vec3& n);
Tensor3 scaled(const Tensor3& a, double s);
Tensor3 transposed(const Tensor3& a);
// (A B^T)_ij = A_im B_jm: the joint tensor D_im G_jm of Eq. (11).
Tensor3 times_transposed(const Tensor3& a, const Tensor3& b);
// (A + A^T) / 2. Eq. (4)'s stress and G^sf are not symmetric; their principal axes
// are those of this part.
Tensor3 symmetric_part(const Tensor3& a);

// Principal values and directions of the symmetric part of a tensor, major (largest,
// i.e. most compressive for a stress: compression is positive here) first. Row k of
// `directions` is the unit direction of values[k], signed so that its z component is
// >= 0 (then y, then x, where z is zero). Where two values are equal their directions
// are any orthonormal pair of that plane.
struct PrincipalAxes {
  Vec3 values{};
  Tensor3 directions{};
};
PrincipalAxes principal_axes(const Tensor3& a);

// The angle in degrees, 0..90, between the major principal direction and the z
// (loading) axis; NaN where the two largest values are equal to 1e-9 of the largest
// magnitude, so that the major direction is undefined (e.g. an isotropic tensor).
double major_angle_from_z_deg(const PrincipalAxes& axes);

}  // namespace pendular
