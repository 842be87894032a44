#include "pendular/tensor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace pendular {
namespace {
// Tensor3 is row-major, three contiguous rows of three doubles.
using Matrix = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
static_assert(sizeof(Tensor3) == 9 * sizeof(double), "Tensor3 must be 9 contiguous doubles");
Eigen::Map<const Matrix> view(const Tensor3& t) { return Eigen::Map<const Matrix>(t[0].data()); }
Eigen::Map<Matrix> view(Tensor3& t) { return Eigen::Map<Matrix>(t[0].data()); }
}  // namespace

Tensor3 sum(const Tensor3& a, const Tensor3& b) {
  Tensor3 c;
  view(c) = view(a) + view(b);
  return c;
}

Tensor3 outer(const Vec3& a, const Vec3& b) {
  Tensor3 c;
  view(c).noalias() = Eigen::Map<const Eigen::Vector3d>(a.data()) * Eigen::Map<const Eigen::Vector3d>(b.data()).transpose();
  return c;
}

double quadratic_form(const Tensor3& t, const Vec3& n) {
  const Eigen::Map<const Eigen::Vector3d> v(n.data());
  return v.dot(view(t) * v);
}

Tensor3 scaled(const Tensor3& a, double s) {
  Tensor3 c;
  view(c) = view(a) * s;
  return c;
}

Tensor3 transposed(const Tensor3& a) {
  Tensor3 c;
  view(c) = view(a).transpose();
  return c;
}

Tensor3 times_transposed(const Tensor3& a, const Tensor3& b) {
  Tensor3 c;
  view(c).noalias() = view(a) * view(b).transpose();
  return c;
}

Tensor3 symmetric_part(const Tensor3& a) {
  Tensor3 c;
  view(c) = 0.5 * (view(a) + view(a).transpose());
  return c;
}

PrincipalAxes principal_axes(const Tensor3& a) {
  const Matrix s = 0.5 * (view(a) + view(a).transpose());
  // The iterative (QR) solver, not computeDirect(): the closed form loses digits on
  // nearly equal values, which a stress near the isotropic state has.
  const Eigen::SelfAdjointEigenSolver<Matrix> solver(s);
  PrincipalAxes p;
  if (solver.info() != Eigen::Success) {  // only for non-finite input
    const double nan = std::nan("");
    p.values = {nan, nan, nan};
    for (auto& row : p.directions) row = {nan, nan, nan};
    return p;
  }
  // Eigen gives the values in increasing order: reverse them, major first.
  for (int k = 0; k < 3; ++k) {
    const int e = 2 - k;
    p.values[k] = solver.eigenvalues()(e);
    Eigen::Vector3d n = solver.eigenvectors().col(e).normalized();
    // A direction is only defined up to sign: fix it so that output is reproducible.
    for (int axis : {2, 1, 0})
      if (n(axis) != 0.0) {
        if (n(axis) < 0.0) n = -n;
        break;
      }
    for (int c = 0; c < 3; ++c) p.directions[k][c] = n(c);
  }
  return p;
}

double major_angle_from_z_deg(const PrincipalAxes& axes) {
  const double scale = std::max({std::fabs(axes.values[0]), std::fabs(axes.values[1]), std::fabs(axes.values[2])});
  if (!std::isfinite(scale) || !(axes.values[0] - axes.values[1] > 1e-9 * scale)) return std::nan("");
  const double nz = std::min(1.0, std::fabs(axes.directions[0][2]));
  return std::acos(nz) * 180.0 / std::numbers::pi;
}

}  // namespace pendular
