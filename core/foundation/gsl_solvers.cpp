#include "pendular/numerics/gsl_solvers.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>

#include "pendular/error.hpp"

namespace pendular::numerics {
namespace {

// GSL's default error handler aborts the process; Pendular reports errors itself.
struct GslHandlerOff {
  GslHandlerOff() { gsl_set_error_handler_off(); }
};
const GslHandlerOff gsl_handler_off;

double trampoline(double x, void* params) {
  return (*static_cast<const std::function<double(double)>*>(params))(x);
}

struct RootDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};
struct MinDeleter {
  void operator()(gsl_min_fminimizer* s) const { gsl_min_fminimizer_free(s); }
};

}  // namespace

RootResult find_root_brent(const std::function<double(double)>& f, double a, double b, double rel_tol,
                           double abs_tol, int max_iterations) {
  RootResult r;
  const double fa = f(a), fb = f(b);
  if (fa == 0.0) return {a, 0, true};
  if (fb == 0.0) return {b, 0, true};
  if (!(fa * fb < 0.0)) throw RunError("root finder: the interval does not bracket a root");
  std::unique_ptr<gsl_root_fsolver, RootDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw RunError("root finder: GSL could not allocate its solver");
  gsl_function fn{&trampoline, const_cast<std::function<double(double)>*>(&f)};
  if (gsl_root_fsolver_set(solver.get(), &fn, std::min(a, b), std::max(a, b)) != GSL_SUCCESS)
    throw RunError("root finder: GSL refused the bracket");
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) break;
    r.x = gsl_root_fsolver_root(solver.get());
    const double lo = gsl_root_fsolver_x_lower(solver.get());
    const double hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(lo, hi, abs_tol, rel_tol) == GSL_SUCCESS) {
      r.converged = true;
      break;
    }
  }
  return r;
}

MinimumResult minimize_brent(const std::function<double(double)>& f, double a, double m, double b,
                             double rel_tol, double abs_tol, int max_iterations) {
  MinimumResult r;
  std::unique_ptr<gsl_min_fminimizer, MinDeleter> solver(gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (!solver) throw RunError("minimiser: GSL could not allocate its solver");
  gsl_function fn{&trampoline, const_cast<std::function<double(double)>*>(&f)};
  if (gsl_min_fminimizer_set(solver.get(), &fn, m, a, b) != GSL_SUCCESS)
    throw RunError("minimiser: the interval does not bracket a minimum");
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    if (gsl_min_fminimizer_iterate(solver.get()) != GSL_SUCCESS) break;
    const double lo = gsl_min_fminimizer_x_lower(solver.get());
    const double hi = gsl_min_fminimizer_x_upper(solver.get());
    if (gsl_min_test_interval(lo, hi, abs_tol, rel_tol) == GSL_SUCCESS) {
      r.converged = true;
      break;
    }
  }
  r.x = gsl_min_fminimizer_x_minimum(solver.get());
  r.fx = gsl_min_fminimizer_f_minimum(solver.get());
  return r;
}

}  // namespace pendular::numerics
