#pragma once
// Chebyshev series on [0, 1]: f(u) ~ sum_m c_m T_m(2 u - 1), interpolating f at the
// Chebyshev points of the first kind. Used for per-pair one-dimensional curves (a
// bridge's force as a function of u = sqrt(1 - D / D_rupture), which is smooth in u
// where it has a square-root singularity in D): N terms cost N evaluations of the
// source once, then about 2 N flops per evaluation (Clenshaw's recurrence, which is
// as stable as the Chebyshev basis itself, where a conversion to monomials would
// lose digits as the degree grows).
#include <cmath>
#include <numbers>
#include <vector>

namespace pendular::numerics {

// The k-th of n Chebyshev points of the first kind on [0, 1], k = 0..n-1, from u = 1
// down to u = 0 (neither end is a node).
inline double chebyshev_node(int k, int n) {
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (k + 0.5) / n));
}

// Coefficients c[0..n-1] of the interpolant through values[k] = f(chebyshev_node(k, n))
// (the discrete cosine transform of the values), its n x n cosines computed once: a
// fit is made per pair entering a neighbour list, where n^2 cosines per fit would cost
// more than the n evaluations of the source.
class ChebyshevFit {
 public:
  explicit ChebyshevFit(int n = 0) : n_(n), w_(static_cast<size_t>(n) * n), nodes_(n) {
    for (int k = 0; k < n; ++k) nodes_[k] = chebyshev_node(k, n);
    for (int m = 0; m < n; ++m)
      for (int k = 0; k < n; ++k)
        w_[static_cast<size_t>(m) * n + k] =
            std::cos(std::numbers::pi * m * (k + 0.5) / n) * (m == 0 ? 1.0 : 2.0) / n;
  }
  int terms() const { return n_; }
  double node(int k) const { return nodes_[k]; }
  void fit(const double* values, double* c) const {
    for (int m = 0; m < n_; ++m) {
      const double* w = &w_[static_cast<size_t>(m) * n_];
      double s = 0.0;
      for (int k = 0; k < n_; ++k) s += w[k] * values[k];
      c[m] = s;
    }
  }

 private:
  int n_;
  std::vector<double> w_;
  std::vector<double> nodes_;
};

// The series at u in [0, 1] (Clenshaw). N > 0: the term count known at compile time
// (the recurrence unrolled, for per-step loops); the same arithmetic either way, so
// both give the same value bit for bit. Each step adds c_m - b_{k+2}, known a step
// early, to 2 x b_{k+1}: a multiplication and one addition on the recurrence's path
// where (2 x b_{k+1} - b_{k+2}) + c_m had two (the per-step series is latency-bound).
template <int N = 0>
inline double chebyshev_value(const double* c, int n, double u) {
  const int terms = N > 0 ? N : n;
  const double x = 2.0 * u - 1.0, x2 = 2.0 * x;
  double b1 = 0.0, b2 = 0.0;
  for (int m = terms - 1; m >= 1; --m) {
    const double b0 = x2 * b1 + (c[m] - b2);
    b2 = b1;
    b1 = b0;
  }
  return x * b1 + (c[0] - b2);
}

// The series' derivative d/du at u in [0, 1]: T_m'(x) = m U_{m-1}(x), summed by
// Clenshaw's recurrence for the U polynomials (whose sum is b_0), times dx/du = 2.
inline double chebyshev_derivative(const double* c, int n, double u) {
  const double x2 = 2.0 * (2.0 * u - 1.0);
  double b1 = 0.0, b2 = 0.0;
  for (int k = n - 2; k >= 0; --k) {
    const double b0 = x2 * b1 - b2 + (k + 1) * c[k + 1];
    b2 = b1;
    b1 = b0;
  }
  return 2.0 * b1;
}

}  // namespace pendular::numerics
