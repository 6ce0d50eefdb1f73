// CvodeIntegrator: see cvode_integrator.hpp for the contract.
#include "thermal/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_parallel.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip::thermal {

LinearSolver parse_linear_solver(const std::string& name) {
  if (name == "klu") return LinearSolver::klu;
  if (name == "band") return LinearSolver::band;
  if (name == "spgmr") return LinearSolver::spgmr;
  if (name == "columns") return LinearSolver::columns;
  throw InputError("thermal.cvode.linear_solver: expected klu, band, spgmr or columns (got " +
                   name + ")");
}

const char* to_string(LinearSolver s) {
  switch (s) {
    case LinearSolver::klu:
      return "klu";
    case LinearSolver::band:
      return "band";
    case LinearSolver::spgmr:
      return "spgmr";
    case LinearSolver::columns:
      return "columns";
  }
  return "?";
}

namespace {
CvodeIntegrator& self(void* user) {
  return *static_cast<CvodeIntegrator*>(user);
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(MPI_Comm comm, int64_t n_local, const CvodeOptions& options,
                                 OdeSystem& system, const CsrPattern* pattern, double t0,
                                 const double* y0)
    : comm_(comm), system_(system), options_(options), pattern_(pattern), n_(n_local), t_(t0) {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  parallel_ = size > 1;
  const bool matrix_free =
      options_.solver == LinearSolver::spgmr || options_.solver == LinearSolver::columns;
  if (parallel_ && !matrix_free)
    throw InputError(std::string("thermal.cvode.linear_solver: ") + to_string(options_.solver) +
                     " needs one rank (serial N_Vector); use spgmr or columns on " +
                     std::to_string(size) + " ranks");
  if (!matrix_free && pattern_ == nullptr)
    throw InputError("CvodeIntegrator: klu and band need the Jacobian pattern");

  check(SUNContext_Create(parallel_ ? static_cast<void*>(&comm_) : nullptr, &ctx_),
        "SUNContext_Create");
  if (parallel_) {
    int64_t n_global = 0;
    MPI_Allreduce(&n_, &n_global, 1, MPI_INT64_T, MPI_SUM, comm_);
    if (n_global == 0) throw InputError("CvodeIntegrator: no unknowns on any rank");
    y_ = N_VNew_Parallel(comm_, n_, n_global, ctx_);
  } else {
    y_ = N_VNew_Serial(n_, ctx_);
  }
  if (y_ == nullptr) throw NumericalFailure("CvodeIntegrator: N_Vector allocation failed");
  if (n_ > 0) std::copy(y0, y0 + n_, N_VGetArrayPointer(y_));
  ele_ = N_VClone(y_);
  ewt_ = N_VClone(y_);

  cvode_ = CVodeCreate(CV_BDF, ctx_);
  if (cvode_ == nullptr) throw NumericalFailure("CvodeIntegrator: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(cvode_, &CvodeIntegrator::error_cb, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode_, &CvodeIntegrator::rhs_cb, t0, y_), "CVodeInit");
  check(CVodeSetUserData(cvode_, this), "CVodeSetUserData");
  if (static_cast<int64_t>(options_.atol.size()) != n_)
    throw InputError("CvodeIntegrator: atol needs one value per unknown");
  {
    N_Vector abstol = N_VClone(y_);
    if (n_ > 0) std::copy(options_.atol.begin(), options_.atol.end(), N_VGetArrayPointer(abstol));
    const int flag = CVodeSVtolerances(cvode_, options_.rtol, abstol);  // CVODE keeps a copy
    N_VDestroy(abstol);
    check(flag, "CVodeSVtolerances");
  }
  check(CVodeSetMaxNumSteps(cvode_, options_.max_steps), "CVodeSetMaxNumSteps");

  switch (options_.solver) {
    case LinearSolver::klu: {
      const int64_t nnz = pattern_->row_ptr.back();
      A_ = SUNSparseMatrix(n_, n_, nnz, CSR_MAT, ctx_);
      std::copy(pattern_->row_ptr.begin(), pattern_->row_ptr.end(),
                SUNSparseMatrix_IndexPointers(A_));
      std::copy(pattern_->col.begin(), pattern_->col.end(), SUNSparseMatrix_IndexValues(A_));
      LS_ = SUNLinSol_KLU(y_, A_, ctx_);
      // AMD (0): the pattern is structurally symmetric; SUNDIALS' default COLAMD fills more
      if (LS_ != nullptr) check(SUNLinSol_KLUSetOrdering(LS_, 0), "SUNLinSol_KLUSetOrdering");
      break;
    }
    case LinearSolver::band: {
      for (int64_t i = 0; i < n_; ++i)
        for (int64_t p = pattern_->row_ptr[i]; p < pattern_->row_ptr[i + 1]; ++p) {
          const int64_t j = pattern_->col[p];
          mu_ = std::max<int>(mu_, static_cast<int>(j - i));
          ml_ = std::max<int>(ml_, static_cast<int>(i - j));
        }
      jac_values_.assign(pattern_->row_ptr.back(), 0.0);
      A_ = SUNBandMatrix(n_, mu_, ml_, ctx_);
      LS_ = SUNLinSol_Band(y_, A_, ctx_);
      break;
    }
    case LinearSolver::spgmr:
      LS_ = SUNLinSol_SPGMR(y_, SUN_PREC_LEFT, options_.krylov_dim, ctx_);
      break;
    case LinearSolver::columns:
      // a matrix-embedded solver: CVODE calls only its solve (no lsetup, no solution scaling),
      // which takes the current gamma from CVODE itself
      LS_ = SUNLinSolNewEmpty(ctx_);
      if (LS_ != nullptr) {
        LS_->content = this;
        LS_->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; };
        LS_->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
        LS_->ops->solve = &CvodeIntegrator::columns_solve_cb;
      }
      break;
  }
  if (LS_ == nullptr || (!matrix_free && A_ == nullptr))
    throw NumericalFailure("CvodeIntegrator: linear solver allocation failed");
  check(CVodeSetLinearSolver(cvode_, LS_, A_), "CVodeSetLinearSolver");
  if (options_.solver == LinearSolver::spgmr) {
    check(CVodeSetJacTimes(cvode_, nullptr, &CvodeIntegrator::jtimes_cb), "CVodeSetJacTimes");
    check(CVodeSetPreconditioner(cvode_, &CvodeIntegrator::psetup_cb, &CvodeIntegrator::psolve_cb),
          "CVodeSetPreconditioner");
  } else if (options_.solver != LinearSolver::columns) {
    check(CVodeSetJacFn(cvode_, &CvodeIntegrator::jac_cb), "CVodeSetJacFn");
  }
}

CvodeIntegrator::~CvodeIntegrator() {
  if (cvode_ != nullptr) CVodeFree(&cvode_);
  if (LS_ != nullptr) {
    if (options_.solver == LinearSolver::columns) {
      SUNLinSolFreeEmpty(LS_);  // content is this integrator, not owned
    } else {
      SUNLinSolFree(LS_);
    }
  }
  if (A_ != nullptr) SUNMatDestroy(A_);
  if (ewt_ != nullptr) N_VDestroy(ewt_);
  if (ele_ != nullptr) N_VDestroy(ele_);
  if (y_ != nullptr) N_VDestroy(y_);
  if (ctx_ != nullptr) SUNContext_Free(&ctx_);
}

void CvodeIntegrator::error_cb(int code, const char*, const char* function, char* msg, void* user) {
  if (code < 0)
    static_cast<CvodeIntegrator*>(user)->last_error_ = std::string(function) + ": " + msg;
}

void CvodeIntegrator::check(int flag, const char* what) const {
  if (flag < 0)
    throw NumericalFailure(fmt::format(
        "thermal: {} failed (CVODE flag {}{}{}) at t = {:.6e} s of the thermal integration", what,
        flag, last_error_.empty() ? "" : ", ", last_error_, t_));
}

const double* CvodeIntegrator::state() const {
  return N_VGetArrayPointer(y_);
}

void CvodeIntegrator::advance_to(double t) {
  if (!(t > t_)) return;
  // The stop time is set on every call: CVODE then lands exactly on t and never evaluates the
  // right-hand side beyond it, where the caller's forcing is not yet known.
  check(CVodeSetStopTime(cvode_, t), "CVodeSetStopTime");
  double t_reached = t_;
  const int flag = CVode(cvode_, t, y_, &t_reached, CV_NORMAL);
  if (flag < 0) {
    t_ = t_reached;
    check(flag, "CVode");
  }
  t_ = t;  // CV_TSTOP_RETURN: y is the solution at t exactly
}

void CvodeIntegrator::reinit(double t, const double* y) {
  if (n_ > 0 && y != N_VGetArrayPointer(y_)) std::copy(y, y + n_, N_VGetArrayPointer(y_));
  before_reinit_ = stats();
  t_ = t;
  check(CVodeReInit(cvode_, t, y_), "CVodeReInit");
}

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s = current_stats();
  const CvodeStats& b = before_reinit_;
  s.steps += b.steps, s.rhs_evals += b.rhs_evals, s.jac_evals += b.jac_evals;
  s.lin_setups += b.lin_setups, s.lin_iters += b.lin_iters, s.lin_conv_fails += b.lin_conv_fails;
  s.prec_evals += b.prec_evals, s.prec_solves += b.prec_solves;
  s.jtimes_evals += b.jtimes_evals, s.err_test_fails += b.err_test_fails;
  s.nonlin_iters += b.nonlin_iters, s.nonlin_conv_fails += b.nonlin_conv_fails;
  if (options_.solver == LinearSolver::columns) {
    // CVODE counts no setups of a matrix-embedded solver: the solver's own counts, from
    // construction
    s.lin_setups = factorizations_;
    s.prec_solves = block_solves_;
  }
  return s;
}

CvodeStats CvodeIntegrator::current_stats() const {
  CvodeStats s;
  s.solver = options_.solver;
  CVodeGetNumSteps(cvode_, &s.steps);
  CVodeGetNumRhsEvals(cvode_, &s.rhs_evals);
  CVodeGetNumLinSolvSetups(cvode_, &s.lin_setups);
  CVodeGetNumErrTestFails(cvode_, &s.err_test_fails);
  CVodeGetNumNonlinSolvIters(cvode_, &s.nonlin_iters);
  CVodeGetNumNonlinSolvConvFails(cvode_, &s.nonlin_conv_fails);
  CVodeGetNumJacEvals(cvode_, &s.jac_evals);
  CVodeGetNumLinIters(cvode_, &s.lin_iters);
  CVodeGetNumLinConvFails(cvode_, &s.lin_conv_fails);
  CVodeGetNumPrecEvals(cvode_, &s.prec_evals);
  CVodeGetNumPrecSolves(cvode_, &s.prec_solves);
  CVodeGetNumJtimesEvals(cvode_, &s.jtimes_evals);
  CVodeGetLastOrder(cvode_, &s.last_order);
  CVodeGetLastStep(cvode_, &s.last_step);
  if (s.steps > 0 && CVodeGetEstLocalErrors(cvode_, ele_) == CV_SUCCESS &&
      CVodeGetErrWeights(cvode_, ewt_) == CV_SUCCESS)
    s.est_local_error = N_VWrmsNorm(ele_, ewt_);
  return s;
}

int CvodeIntegrator::rhs_cb(double t, N_Vector y, N_Vector ydot, void* user) {
  self(user).system_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int CvodeIntegrator::jac_cb(double t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector,
                            N_Vector, N_Vector) {
  CvodeIntegrator& me = self(user);
  const CsrPattern& P = *me.pattern_;
  if (me.options_.solver == LinearSolver::klu) {
    // CVODE hands back the same matrix; the pattern is rewritten in case a matrix operation
    // changed it (SUNMatScaleAddI keeps it when the diagonal is present, which it is).
    std::copy(P.row_ptr.begin(), P.row_ptr.end(), SUNSparseMatrix_IndexPointers(J));
    std::copy(P.col.begin(), P.col.end(), SUNSparseMatrix_IndexValues(J));
    me.system_.jacobian_values(t, N_VGetArrayPointer(y), SUNSparseMatrix_Data(J));
    return 0;
  }
  me.system_.jacobian_values(t, N_VGetArrayPointer(y), me.jac_values_.data());
  SUNMatZero(J);
  for (int64_t i = 0; i < me.n_; ++i)
    for (int64_t p = P.row_ptr[i]; p < P.row_ptr[i + 1]; ++p)
      SM_ELEMENT_B(J, i, P.col[p]) = me.jac_values_[p];
  return 0;
}

int CvodeIntegrator::jtimes_cb(N_Vector v, N_Vector Jv, double, N_Vector, N_Vector, void* user,
                               N_Vector) {
  self(user).system_.jacobian_times(N_VGetArrayPointer(v), N_VGetArrayPointer(Jv));
  return 0;
}

int CvodeIntegrator::psetup_cb(double, N_Vector, N_Vector, int jok, int* jcur, double gamma,
                               void* user) {
  // J is constant (the model is linear in T): only gamma changes, the block factors are
  // recomputed from the exact column blocks every time.
  self(user).system_.preconditioner_setup(gamma);
  *jcur = jok ? SUNFALSE : SUNTRUE;
  return 0;
}

int CvodeIntegrator::columns_solve_cb(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b,
                                      double) {
  CvodeIntegrator& me = *static_cast<CvodeIntegrator*>(S->content);
  double gamma = 0;
  if (CVodeGetCurrentGamma(me.cvode_, &gamma) != CV_SUCCESS) return SUNLS_MEM_NULL;
  if (gamma != me.factored_gamma_) {
    me.system_.preconditioner_setup(gamma);
    me.factored_gamma_ = gamma;
    ++me.factorizations_;
  }
  me.system_.preconditioner_solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  ++me.block_solves_;
  return SUNLS_SUCCESS;
}

int CvodeIntegrator::psolve_cb(double, N_Vector, N_Vector, N_Vector r, N_Vector z, double, double,
                               int, void* user) {
  self(user).system_.preconditioner_solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  return 0;
}

}  // namespace grip::thermal
