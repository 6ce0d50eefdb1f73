#pragma once
// CvodeIntegrator: CVODE (BDF, Newton) behind a small RAII wrapper (STYLE 4).
//
// Contract: the integrator owns the state vector y (this rank's unknowns) and every SUNDIALS
// object (SUNContext, N_Vector, CVODE memory, SUNMatrix, SUNLinearSolver), freed in the
// destructor. It calls an OdeSystem once per evaluation (never per unknown):
//   rhs(t, y, ydot)                 ydot = f(t, y) on this rank's unknowns,
//   jacobian_values(t, y, values)   values of J = df/dy on the fixed CSR pattern (klu, band),
//   jacobian_times(v, Jv)           J v (spgmr, matrix-free),
//   preconditioner_setup(gamma)     factor P ~ I - gamma J (spgmr; columns),
//   preconditioner_solve(r, z)      z = P^-1 r (spgmr, left preconditioning; columns: the
//                                   Newton correction itself).
// `columns` is a matrix-embedded SUNLinearSolver (SUNLINEARSOLVER_MATRIX_EMBEDDED): CVODE
// hands it (I - gamma J) x = b and it solves with P in place of I - gamma J, factored again
// whenever gamma changed or the caller invalidated the factors (invalidate_factors, after a
// change of the forcing that enters P). With P the column blocks this is a modified Newton
// iteration that neglects only the coupling between columns; it needs no SUNMatrix, works on
// serial and parallel vectors alike, and costs O(n) per factorization and per solve.
// advance_to(t) integrates from the current time to exactly t with CVodeSetStopTime(t) and
// CV_NORMAL, so CVODE never steps past a time where the caller changes the forcing.
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

// SUNDIALS handle types (opaque pointers), so that users of this header need no SUNDIALS
// include path.
struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;
struct _SUNContext;

namespace grip::thermal {

enum class LinearSolver { klu, band, spgmr, columns };

/// "klu" | "band" | "spgmr" | "columns" -> LinearSolver; throws InputError otherwise.
LinearSolver parse_linear_solver(const std::string& name);
const char* to_string(LinearSolver s);

/// Fixed sparsity of the Jacobian in compressed sparse rows (0-based, this rank's unknowns).
struct CsrPattern {
  std::vector<int64_t> row_ptr;  ///< size n + 1
  std::vector<int64_t> col;      ///< size nnz, sorted within each row, diagonal included
};

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  virtual void jacobian_values(double t, const double* y, double* values) = 0;
  virtual void jacobian_times(const double* v, double* Jv) = 0;
  virtual void preconditioner_setup(double gamma) = 0;
  virtual void preconditioner_solve(const double* r, double* z) = 0;
};

struct CvodeOptions {
  double rtol = 1e-6;
  /// absolute tolerance of each of this rank's unknowns (CVodeSVtolerances)
  std::vector<double> atol;
  LinearSolver solver = LinearSolver::klu;
  long max_steps = 1000000;  ///< per advance_to call (CVODE's mxstep)
  int krylov_dim = 10;       ///< spgmr: maximum Krylov subspace dimension
};

/// Plain counters of CVODE since construction (summed over reinits, which reset CVODE's own).
struct CvodeStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, lin_setups = 0, lin_iters = 0;
  long lin_conv_fails = 0, prec_evals = 0, prec_solves = 0, jtimes_evals = 0;
  long err_test_fails = 0, nonlin_iters = 0, nonlin_conv_fails = 0;
  int last_order = 0;
  double last_step = 0;        ///< s
  double est_local_error = 0;  ///< weighted RMS norm of CVODE's estimated local error (<= ~1)
  LinearSolver solver = LinearSolver::klu;  ///< the solver actually used (spgmr on > 1 rank)
};

class CvodeIntegrator {
 public:
  /// n_local unknowns on this rank; on more than one rank of comm the vector is
  /// N_Vector_Parallel and the solver must be spgmr (checked). pattern: the Jacobian's CSR
  /// pattern for klu/band (ignored by spgmr); band takes its bandwidths from the pattern.
  CvodeIntegrator(MPI_Comm comm, int64_t n_local, const CvodeOptions& options, OdeSystem& system,
                  const CsrPattern* pattern, double t0, const double* y0);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates to exactly t (stop time t, CV_NORMAL). Throws NumericalFailure on failure.
  void advance_to(double t);
  /// Restarts CVODE (order 1, new initial step) from (t, y): after a change of the state by
  /// the caller (e.g. a new initial field).
  void reinit(double t, const double* y);
  /// columns: the factors of P are stale (the system's column blocks changed); the next
  /// solve factors again. No effect for the other solvers.
  void invalidate_factors() { factored_gamma_ = 0.0; }

  double time() const { return t_; }
  const double* state() const;  ///< this rank's unknowns at time()
  int64_t size() const { return n_; }
  CvodeStats stats() const;
  int bandwidth_upper() const { return mu_; }
  int bandwidth_lower() const { return ml_; }

 private:
  static int rhs_cb(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  static int jac_cb(double t, _generic_N_Vector* y, _generic_N_Vector* fy, _generic_SUNMatrix* J,
                    void* user, _generic_N_Vector*, _generic_N_Vector*, _generic_N_Vector*);
  static int jtimes_cb(_generic_N_Vector* v, _generic_N_Vector* Jv, double t, _generic_N_Vector* y,
                       _generic_N_Vector* fy, void* user, _generic_N_Vector* tmp);
  static int psetup_cb(double t, _generic_N_Vector* y, _generic_N_Vector* fy, int jok, int* jcur,
                       double gamma, void* user);
  static int psolve_cb(double t, _generic_N_Vector* y, _generic_N_Vector* fy, _generic_N_Vector* r,
                       _generic_N_Vector* z, double gamma, double delta, int lr, void* user);
  static int columns_solve_cb(_generic_SUNLinearSolver* S, _generic_SUNMatrix* A,
                              _generic_N_Vector* x, _generic_N_Vector* b, double tol);
  /// CVODE's error handler: keeps the message for grip's own one-line error (CVODE would
  /// print it to stderr, on every rank)
  static void error_cb(int code, const char* module, const char* function, char* msg, void* user);
  void check(int flag, const char* what) const;
  CvodeStats current_stats() const;

  MPI_Comm comm_;
  OdeSystem& system_;
  CvodeOptions options_;
  const CsrPattern* pattern_ = nullptr;
  CvodeStats before_reinit_;        ///< counters accumulated up to the last reinit
  std::vector<double> jac_values_;  ///< scratch for the band fill (nnz of the pattern)
  int64_t n_ = 0;
  int mu_ = 0, ml_ = 0;
  double factored_gamma_ = 0.0;  ///< columns: gamma of the current factors (0: none)
  long factorizations_ = 0;      ///< columns: factorizations of P (counted as lin_setups)
  long block_solves_ = 0;        ///< columns: solves with P (counted as prec_solves)
  double t_ = 0;
  std::string last_error_;  ///< CVODE's message of its last error (error_cb)
  bool parallel_ = false;
  _SUNContext* ctx_ = nullptr;
  _generic_N_Vector* y_ = nullptr;
  _generic_N_Vector* ele_ = nullptr;  ///< scratch for the estimated local error
  _generic_N_Vector* ewt_ = nullptr;  ///< scratch for the error weights
  _generic_SUNMatrix* A_ = nullptr;
  _generic_SUNLinearSolver* LS_ = nullptr;
  void* cvode_ = nullptr;
};

}  // namespace grip::thermal
