#pragma once
// The one place Pendular talks to GSL's one-dimensional solvers (RAII, GSL's abort
// handler switched off, failures returned, not printed).
#include <functional>

namespace pendular::numerics {

struct RootResult {
  double x = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Brent's bracketing method on [a, b]; f(a) and f(b) must have opposite signs (or
// one be zero). Stops when the bracket is narrower than abs_tol + rel_tol |x|.
RootResult find_root_brent(const std::function<double(double)>& f, double a, double b, double rel_tol,
                           double abs_tol, int max_iterations);

struct MinimumResult {
  double x = 0.0;
  double fx = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Brent's minimiser on [a, b] from a point m with f(m) < f(a) and f(m) < f(b).
MinimumResult minimize_brent(const std::function<double(double)>& f, double a, double m, double b,
                             double rel_tol, double abs_tol, int max_iterations);

}  // namespace pendular::numerics
