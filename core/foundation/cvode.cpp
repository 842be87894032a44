#include "pendular/numerics/cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <stdexcept>
#include <utility>

namespace pendular::numerics {

struct CvodeIntegrator::Handles {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;

  ~Handles() {
    // CVODE first: it refers to the solvers and the vector, all to the context.
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

// The C callbacks. They never let an exception reach CVODE: it is stored, CVODE is
// told to stop with a negative (unrecoverable) flag, and advance() rethrows it.
// CVODE 6.4's fixed-point (Adams) path treats a failed right-hand side like a
// convergence failure and retries with smaller steps, so the step budget is also cut
// to one: CVODE then returns after the current step instead of creeping on.
struct CvodeCallbacks {
  static int stop(CvodeIntegrator* self) {
    if (!self->callback_error_) self->callback_error_ = std::current_exception();
    CVodeSetMaxNumSteps(self->h_->mem, 1);
    return -1;
  }
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<CvodeIntegrator*>(data);
    if (self->callback_error_) return -1;  // already failed: do not call user code again
    try {
      self->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return 0;
    } catch (...) {
      return stop(self);
    }
  }
  static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    auto* self = static_cast<CvodeIntegrator*>(data);
    if (self->callback_error_) return -1;
    try {
      self->roots_fn_(t, N_VGetArrayPointer(y), g);
      return 0;
    } catch (...) {
      return stop(self);
    }
  }
  // SUNDIALS prints its messages to stderr by default; keep the last one for our
  // own error sentence instead.
  static void errors(int, const char*, const char* function, char* msg, void* data) {
    auto* self = static_cast<CvodeIntegrator*>(data);
    self->last_message_ = std::string(function ? function : "CVODE") + ": " + (msg ? msg : "");
  }
};

CvodeIntegrator::CvodeIntegrator(int n_states, Rhs rhs, CvodeOptions options)
    : h_(std::make_unique<Handles>()), n_(n_states), rhs_(std::move(rhs)), opt_(std::move(options)) {
  if (n_ < 1) throw std::invalid_argument("CvodeIntegrator needs at least one state");
  if (!rhs_) throw std::invalid_argument("CvodeIntegrator needs a right-hand side");
  if (!(opt_.rel_tol > 0.0) || !(opt_.abs_tol > 0.0) || opt_.max_steps < 1 || opt_.max_step < 0.0)
    throw std::invalid_argument("CvodeIntegrator: tolerances must be > 0, max_steps >= 1, max_step >= 0");
  if (SUNContext_Create(nullptr, &h_->ctx) != 0 || !h_->ctx)
    throw CvodeError(opt_.what + ": SUNDIALS could not create its context", CV_MEM_FAIL);
  h_->y = N_VNew_Serial(n_, h_->ctx);
  if (!h_->y) throw CvodeError(opt_.what + ": SUNDIALS could not allocate the state vector", CV_MEM_FAIL);
  N_VConst(0.0, h_->y);
  h_->mem = CVodeCreate(opt_.stiff ? CV_BDF : CV_ADAMS, h_->ctx);
  if (!h_->mem) throw CvodeError(opt_.what + ": CVODE could not allocate its memory", CV_MEM_FAIL);
  check(CVodeSetErrHandlerFn(h_->mem, &CvodeCallbacks::errors, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(h_->mem, &CvodeCallbacks::rhs, 0.0, h_->y), "CVodeInit");
  check(CVodeSetUserData(h_->mem, this), "CVodeSetUserData");
  check(CVodeSStolerances(h_->mem, opt_.rel_tol, opt_.abs_tol), "CVodeSStolerances");
  check(CVodeSetMaxHnilWarns(h_->mem, -1), "CVodeSetMaxHnilWarns");
  if (opt_.max_step > 0.0) check(CVodeSetMaxStep(h_->mem, opt_.max_step), "CVodeSetMaxStep");
  if (opt_.stiff) {
    h_->A = SUNDenseMatrix(n_, n_, h_->ctx);
    if (!h_->A) throw CvodeError(opt_.what + ": SUNDIALS could not allocate the Jacobian matrix", CV_MEM_FAIL);
    h_->ls = SUNLinSol_Dense(h_->y, h_->A, h_->ctx);
    if (!h_->ls) throw CvodeError(opt_.what + ": SUNDIALS could not create the dense linear solver", CV_MEM_FAIL);
    check(CVodeSetLinearSolver(h_->mem, h_->ls, h_->A), "CVodeSetLinearSolver");
  } else {
    // Adams for a non-stiff system: fixed-point iteration, no Jacobian needed.
    h_->nls = SUNNonlinSol_FixedPoint(h_->y, 0, h_->ctx);
    if (!h_->nls) throw CvodeError(opt_.what + ": SUNDIALS could not create the fixed-point solver", CV_MEM_FAIL);
    check(CVodeSetNonlinearSolver(h_->mem, h_->nls), "CVodeSetNonlinearSolver");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::set_roots(int n_roots, RootFunctions g, const std::vector<int>& directions) {
  if (n_roots < 0 || (n_roots > 0 && !g)) throw std::invalid_argument("CvodeIntegrator: bad root functions");
  if (!directions.empty() && static_cast<int>(directions.size()) != n_roots)
    throw std::invalid_argument("CvodeIntegrator: one direction per root function");
  roots_fn_ = std::move(g);
  n_roots_ = n_roots;
  root_info_.assign(n_roots, 0);
  check(CVodeRootInit(h_->mem, n_roots, n_roots > 0 ? &CvodeCallbacks::roots : nullptr), "CVodeRootInit");
  if (n_roots > 0) {
    std::vector<int> dir = directions.empty() ? std::vector<int>(n_roots, 0) : directions;
    check(CVodeSetRootDirection(h_->mem, dir.data()), "CVodeSetRootDirection");
    // A start exactly on a root (masked, see the header) is expected, not a warning.
    check(CVodeSetNoInactiveRootWarn(h_->mem), "CVodeSetNoInactiveRootWarn");
  }
}

void CvodeIntegrator::reset(double t0, const double* y0) {
  double* y = N_VGetArrayPointer(h_->y);
  for (int i = 0; i < n_; ++i) y[i] = y0[i];
  last_message_.clear();
  callback_error_ = nullptr;
  check(CVodeReInit(h_->mem, t0, h_->y), "CVodeReInit");
  t_ = t0;
  root_info_.assign(n_roots_, 0);
  initialised_ = true;
}

const double* CvodeIntegrator::y() const { return N_VGetArrayPointer(h_->y); }

long CvodeIntegrator::steps() const {
  long n = 0;
  if (CVodeGetNumSteps(h_->mem, &n) != CV_SUCCESS) return 0;
  return n;
}

CvodeIntegrator::Result CvodeIntegrator::advance(double t_out) {
  if (!initialised_) throw std::logic_error("CvodeIntegrator::advance called before reset()");
  Result r;
  r.y = N_VGetArrayPointer(h_->y);
  r.t = t_;
  root_info_.assign(n_roots_, 0);
  if (t_out == t_) return r;
  // CVODE's step limit counts per call; the budget is per trajectory (bounded work
  // however often the caller continues past roots).
  const long left = opt_.max_steps - steps();
  if (left < 1)
    throw CvodeError(opt_.what + ": CVODE spent its budget of " + std::to_string(opt_.max_steps) +
                         " steps at t = " + std::to_string(t_) + " (CV_TOO_MUCH_WORK)",
                     CV_TOO_MUCH_WORK);
  check(CVodeSetMaxNumSteps(h_->mem, left), "CVodeSetMaxNumSteps");
  sunrealtype t = t_;
  const int flag = CVode(h_->mem, t_out, h_->y, &t, CV_NORMAL);
  t_ = t;
  r.t = t;
  if (callback_error_) {
    std::exception_ptr e = std::exchange(callback_error_, nullptr);
    std::rethrow_exception(e);
  }
  if (flag < 0) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6g", t_out);  // (std::to_string: "0.000000" at a DEM step's 1e-13 s)
    fail(flag, std::string("integration to t = ") + t);
  }
  if (flag == CV_ROOT_RETURN) {
    r.root_found = true;
    check(CVodeGetRootInfo(h_->mem, root_info_.data()), "CVodeGetRootInfo");
  }
  return r;
}

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag < 0) fail(flag, call);
}

void CvodeIntegrator::fail(int flag, const std::string& during) const {
  char* name = CVodeGetReturnFlagName(flag);
  std::string flag_name = name ? name : std::to_string(flag);
  std::free(name);
  std::string msg = opt_.what + ": CVODE " + during + " failed with " + flag_name;
  if (!last_message_.empty()) msg += " (" + last_message_ + ")";
  throw CvodeError(msg, flag);
}

}  // namespace pendular::numerics
