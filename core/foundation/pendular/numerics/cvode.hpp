#pragma once
// The one place Pendular talks to SUNDIALS CVODE (initial value problems y' = f(t, y),
// optionally stopped at roots of g(t, y)). RAII owner of the SUNDIALS context, the
// state vector, the CVODE memory and its nonlinear/linear solver objects. SUNDIALS'
// own messages are captured, never printed; every failure becomes a CvodeError (a
// RunError) whose sentence names what was integrated, the CVODE flag and its message.
//
// Callbacks must not let exceptions cross the C code: an exception thrown by the
// right-hand side or the root function is caught in the callback, CVODE is told to
// stop (non-zero return flag) and the exception is rethrown from advance().
//
// Not thread-safe: one integrator per thread (construction costs a few allocations;
// reset() reuses them).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pendular/error.hpp"

namespace pendular::numerics {

// A CVODE failure; flag() is the CVODE return flag (CV_TOO_MUCH_WORK, ...).
class CvodeError : public RunError {
 public:
  CvodeError(const std::string& what, int flag) : RunError(what), flag_(flag) {}
  int flag() const { return flag_; }

 private:
  int flag_;
};

struct CvodeOptions {
  double rel_tol = 1e-8;    // relative tolerance on every state
  double abs_tol = 1e-12;   // absolute tolerance on every state (scale states to O(1))
  long max_steps = 100000;  // internal steps allowed between two reset() calls
  double max_step = 0.0;    // largest step size; 0: no limit
  bool stiff = false;       // false: Adams + fixed-point iteration; true: BDF + Newton, dense LU
  std::string what = "an ODE system";  // what is integrated, for error messages
};

class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  using RootFunctions = std::function<void(double t, const double* y, double* g)>;

  // `n_states` states evolving by `rhs`; reset() must be called before advance().
  CvodeIntegrator(int n_states, Rhs rhs, CvodeOptions options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Stop at roots of `n_roots` functions g_i(t, y). directions[i] = +1: only where g_i
  // rises through zero, -1: only where it falls, 0 (or directions empty): both. A root
  // function that is exactly zero at the initial point is ignored until it moves away
  // from zero (CVODE's rule), so a start on a root is not reported.
  void set_roots(int n_roots, RootFunctions g, const std::vector<int>& directions = {});

  // Starts a new trajectory at (t0, y0); y0 holds n_states values. Resets the step
  // budget (options.max_steps).
  void reset(double t0, const double* y0);

  struct Result {
    double t = 0.0;            // where the integration stopped
    const double* y = nullptr;  // the state there (valid until the next call)
    bool root_found = false;   // stopped at a root (see roots()) before t_out
  };

  // Integrates towards t_out; returns at t_out or at the first root on the way. Call
  // again with the same t_out to continue past a root. Throws CvodeError on failure
  // (including the step budget spent), or the exception a callback threw.
  Result advance(double t_out);

  // After a root return: for each root function, +1 (found rising), -1 (falling), 0.
  const std::vector<int>& roots() const { return root_info_; }

  int size() const { return n_; }
  double t() const { return t_; }
  const double* y() const;
  long steps() const;  // internal steps since reset()

 private:
  friend struct CvodeCallbacks;  // the C callbacks (cvode.cpp)
  void check(int flag, const char* call) const;
  [[noreturn]] void fail(int flag, const std::string& during) const;

  struct Handles;  // the SUNDIALS objects
  std::unique_ptr<Handles> h_;
  int n_ = 0;
  Rhs rhs_;
  RootFunctions roots_fn_;
  int n_roots_ = 0;
  std::vector<int> root_info_;
  CvodeOptions opt_;
  double t_ = 0.0;
  bool initialised_ = false;
  std::exception_ptr callback_error_;
  std::string last_message_;
};

}  // namespace pendular::numerics
