#include "core/solver/ida_integrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

#include <ida/ida.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/solver/fd_jacobian.h"
#include "core/solver/sundials_resources.h"

namespace railflex::solver {

namespace {

constexpr const char* kWhere = "IDA integrator";
constexpr double kDefaultDeltaCj = 0.25;  // IDA's default: refactor when cj changed by a factor outside [0.6, 1.67]
constexpr double kFixedStepDeltaCj = 1e-6;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class IdaIntegrator final : public Integrator {
 public:
  // Exactly one of `rhs` (ODE form) and `residual` (DAE form) is set.
  IdaIntegrator(int n, RhsFunction rhs, ResidualFunction residual, SparsityPattern pattern,
                const std::vector<bool>& differential, const IntegratorSettings& s, double t0,
                const Eigen::VectorXd& x0, const Eigen::VectorXd* xdot0, const IdaOptions& opt)
      : n_(n), rhs_(std::move(rhs)), residual_(std::move(residual)), settings_(s), options_(opt), t_(t0), t_prev_(t0) {
    if (n <= 0 || x0.size() != n) throw SystemError(fmt::format("{}: state size {} != {}", kWhere, x0.size(), n));
    if (!(s.max_step > 0) || !(s.rtol > 0) || !(s.atol > 0)) {
      throw SystemError(fmt::format("{}: max_step, rtol and atol must be positive", kWhere));
    }
    if (opt.max_order < 1 || opt.max_order > 5) {
      throw SystemError(fmt::format("{}: max_order {} outside 1..5", kWhere, opt.max_order));
    }
    if (!differential.empty() && static_cast<int>(differential.size()) != n) {
      throw SystemError(fmt::format("{}: {} differential flags for {} unknowns", kWhere, differential.size(), n));
    }
    x_.setZero(n);
    f_.setZero(n);
    xdot_p_.setZero(n);
    fd_ = FdJacobian(pattern, fdIncrementScale(s));
    setUpMatrixPattern(pattern.withDiagonal());

    createIda(n, differential, s, t0, x0, xdot0, opt);
  }

  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  double step() override {
    if (t_ >= settings_.end_time) return t_;
    const auto start = std::chrono::steady_clock::now();
    pending_ = nullptr;
    double t_reached = t_;
    const int flag = IDASolve(mem_.get(), settings_.end_time, &t_reached, yy_, yp_, IDA_ONE_STEP);
    solver_seconds_ += secondsSince(start);
    if (flag < 0) {
      if (pending_) std::rethrow_exception(pending_);
      throw NumericalError(t_reached, kWhere, describeFailure(flag));
    }
    t_prev_ = t_;
    t_ = t_reached;
    if (options_.fixed_step && t_ < settings_.end_time) {
      double h = 0;
      IDAGetLastStep(mem_.get(), &h);
      if (std::abs(h / settings_.max_step - 1.0) > 1e-9) {
        throw NumericalError(
            t_, kWhere,
            fmt::format("the fixed step {:.3g} s could not be kept (IDA took {:.3g} s)", settings_.max_step, h));
      }
    }
    return t_;
  }

  void interpolate(double t, Eigen::VectorXd& x) const override {
    x.resize(n_);
    if (IDAGetDky(mem_.get(), t, 0, dky_) != IDA_SUCCESS) {
      for (int i = 0; i < n_; ++i) x[i] = NV_Ith_S(yy_, i);
      return;
    }
    for (int i = 0; i < n_; ++i) x[i] = NV_Ith_S(dky_, i);
  }

  double time() const override { return t_; }

  double nextStep() const override {
    double h = 0;
    IDAGetCurrentStep(mem_.get(), &h);
    return h;
  }

  SolverStats stats() const override {
    SolverStats s;
    long v = 0;
    IDAGetNumSteps(mem_.get(), &v), s.steps = v;
    IDAGetNumErrTestFails(mem_.get(), &v), s.rejected_steps = v;
    IDAGetNumNonlinSolvIters(mem_.get(), &v), s.newton_iterations = v;
    IDAGetNumNonlinSolvConvFails(mem_.get(), &v), s.newton_failures = v;
    IDAGetNumResEvals(mem_.get(), &v);
    s.rhs_evaluations = v + initial_evaluations_ + jacobian_rhs_evaluations_;
    s.jacobian_rhs_evaluations = jacobian_rhs_evaluations_;
    s.jacobian_evaluations = jacobian_evaluations_;
    IDAGetNumLinSolvSetups(mem_.get(), &v), s.factorizations = v;
    IDAGetLastStep(mem_.get(), &s.last_step);
    s.rhs_seconds = rhs_seconds_;
    s.solver_seconds = solver_seconds_ - rhs_seconds_;
    s.jacobian_seconds = jacobian_seconds_;
    s.linear_solver_seconds = linear_solver_seconds_;
    return s;
  }

 private:
  void createIda(int n, const std::vector<bool>& differential, const IntegratorSettings& s, double t0,
                 const Eigen::VectorXd& x0, const Eigen::VectorXd* xdot0, const IdaOptions& opt) {
    SUNContext ctx = sundials_.context();
    yy_ = sundials_.newVector(n, &x0);
    yp_ = sundials_.newVector(n);
    dky_ = sundials_.newVector(n);
    if (xdot0) {
      if (xdot0->size() != n)
        throw SystemError(fmt::format("{}: x'0 has {} entries, not {}", kWhere, xdot0->size(), n));
      for (int i = 0; i < n; ++i) NV_Ith_S(yp_, i) = (*xdot0)[i];
    } else {
      x_ = x0;
      if (!evalRhs(t0, x_, f_)) throw NumericalError(t0, kWhere, "the initial rates are not finite");
      ++initial_evaluations_;
      for (int i = 0; i < n; ++i) NV_Ith_S(yp_, i) = f_[i];
    }

    mem_.reset(IDACreate(ctx));
    if (!mem_) throw SystemError("IDA: cannot allocate the integrator");
    void* mem = mem_.get();
    check(IDAInit(mem, &IdaIntegrator::residualCallback, t0, yy_, yp_), "IDAInit");
    check(IDASetUserData(mem, this), "IDASetUserData");
    // Failures reach the caller as exceptions with the reason; IDA's own printing would only duplicate them.
    check(IDASetErrHandlerFn(
              mem, [](int, const char*, const char*, char*, void*) {}, nullptr),
          "IDASetErrHandlerFn");
    check(IDASetStopTime(mem, s.end_time), "IDASetStopTime");
    check(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
    check(IDASetMaxOrd(mem, opt.max_order), "IDASetMaxOrd");
    if (opt.fixed_step) {
      check(IDASStolerances(mem, 1.0, 1.0), "IDASStolerances");
      check(IDASetInitStep(mem, s.max_step), "IDASetInitStep");
      check(IDASetNonlinConvCoef(mem, 1e-9), "IDASetNonlinConvCoef");
      check(IDASetMaxNonlinIters(mem, 12), "IDASetMaxNonlinIters");
      delta_cj_ = kFixedStepDeltaCj;
    } else {
      check(IDASStolerances(mem, s.rtol, s.atol), "IDASStolerances");
      if (opt.initial_step > 0) check(IDASetInitStep(mem, opt.initial_step), "IDASetInitStep");
    }
    check(IDASetMaxStep(mem, s.max_step), "IDASetMaxStep");
    check(IDASetDeltaCjLSetup(mem, delta_cj_), "IDASetDeltaCjLSetup");
    if (!differential.empty()) {
      N_Vector id = sundials_.newVector(n);
      for (int i = 0; i < n; ++i) NV_Ith_S(id, i) = differential[i] ? 1.0 : 0.0;
      check(IDASetId(mem, id), "IDASetId");
    }

    SUNLinearSolver ls = nullptr;
    if (opt.linear_solver == IdaLinearSolver::kKlu) {
      A_ = SUNSparseMatrix(n, n, static_cast<sunindextype>(matrix_rows_.size()), CSC_MAT, ctx);
      if (A_) restoreSparseStructure();
      ls = sundials_.adoptLinearSolver(A_, A_ ? SUNLinSol_KLU(yy_, A_, ctx) : nullptr, &linear_solver_seconds_);
    } else {
      A_ = SUNDenseMatrix(n, n, ctx);
      ls = sundials_.adoptLinearSolver(A_, A_ ? SUNLinSol_Dense(yy_, A_, ctx) : nullptr, &linear_solver_seconds_);
    }
    check(IDASetLinearSolver(mem, ls, A_), "IDASetLinearSolver");
    check(IDASetJacFn(mem, &IdaIntegrator::jacobianCallback), "IDASetJacFn");
  }

  // Matrix structure: the pattern with the diagonal; where each finite-difference entry and each
  // diagonal entry lives in the SUNDIALS matrix data (column-major dense or CSC sparse).
  void setUpMatrixPattern(const SparsityPattern& m) {
    const bool sparse = options_.linear_solver == IdaLinearSolver::kKlu;
    matrix_column_start_.assign(m.columnStart().begin(), m.columnStart().end());
    matrix_rows_.assign(m.rows().begin(), m.rows().end());
    auto index = [&](int row, int column) -> long {
      if (!sparse) return row + static_cast<long>(column) * n_;
      const auto first = m.rows().begin() + m.columnStart()[column],
                 last = m.rows().begin() + m.columnStart()[column + 1];
      return std::lower_bound(first, last, row) - m.rows().begin();
    };
    const SparsityPattern& p = fd_.pattern();
    entry_index_.resize(p.rows().size());
    for (int j = 0; j < n_; ++j)
      for (int k = p.columnStart()[j]; k < p.columnStart()[j + 1]; ++k) entry_index_[k] = index(p.rows()[k], j);
    diagonal_index_.resize(n_);
    for (int j = 0; j < n_; ++j) diagonal_index_[j] = index(j, j);
  }

  // IDA zeroes the matrix (structure included, for CSC) before every Jacobian call.
  void restoreSparseStructure() {
    std::copy(matrix_column_start_.begin(), matrix_column_start_.end(), SM_INDEXPTRS_S(A_));
    std::copy(matrix_rows_.begin(), matrix_rows_.end(), SM_INDEXVALS_S(A_));
  }

  static int residualCallback(double t, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
    auto* self = static_cast<IdaIntegrator*>(user);
    Eigen::Map<const Eigen::VectorXd> x(NV_DATA_S(yy), self->n_), xdot(NV_DATA_S(yp), self->n_);
    Eigen::Map<Eigen::VectorXd> r(NV_DATA_S(rr), self->n_);
    const auto start = std::chrono::steady_clock::now();
    try {
      if (self->rhs_) {
        self->rhs_(t, x, r);
        r = xdot - r;
      } else {
        self->residual_(t, x, xdot, r);
      }
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;  // unrecoverable: the exception is rethrown from step()
    }
    self->rhs_seconds_ += secondsSince(start);
    return r.allFinite() ? 0 : 1;  // non-finite: recoverable, IDA retries with a smaller step
  }

  static int jacobianCallback(double t, double cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J, void* user,
                              N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<IdaIntegrator*>(user);
    const auto start = std::chrono::steady_clock::now();
    const double rhs_before = self->rhs_seconds_;
    int flag = 0;
    try {
      flag = self->formNewtonMatrix(t, cj, yy, yp, rr, J);
    } catch (...) {
      self->pending_ = std::current_exception();
      flag = -1;
    }
    self->jacobian_seconds_ += secondsSince(start) - (self->rhs_seconds_ - rhs_before);
    return flag;
  }

  // dF/dx + cj dF/dx' into J. ODE form: cj I - df/dx with df/dx reused while only cj changed.
  int formNewtonMatrix(double t, double cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J) {
    std::copy(NV_DATA_S(yy), NV_DATA_S(yy) + n_, x_.data());
    Eigen::Map<const Eigen::VectorXd> xdot(NV_DATA_S(yp), n_), r(NV_DATA_S(rr), n_);
    bool fresh = !rhs_ || needsFreshJacobian(cj);
    if (fresh) {
      const long evaluations_before = evaluations_;
      bool ok;
      if (rhs_) {
        ok = evalRhs(t, x_, f_) &&
             fd_.evaluate(x_, f_, [&](const Eigen::VectorXd& x_p, const Eigen::VectorXd&, Eigen::VectorXd& f_p) {
               return evalRhs(t, x_p, f_p);
             });
      } else {
        f_ = r;
        ok = fd_.evaluate(x_, f_, [&](const Eigen::VectorXd& x_p, const Eigen::VectorXd& dx, Eigen::VectorXd& r_p) {
          xdot_p_ = xdot + cj * dx;
          return evalResidual(t, x_p, xdot_p_, r_p);
        });
      }
      jacobian_rhs_evaluations_ += evaluations_ - evaluations_before;
      if (!ok) return 1;  // recoverable: IDA cuts the step
      ++jacobian_evaluations_;
      long steps = 0, failures = 0;
      IDAGetNumSteps(mem_.get(), &steps);
      IDAGetNumNonlinSolvConvFails(mem_.get(), &failures);
      steps_at_jacobian_ = steps;
      failures_at_jacobian_ = failures;
      jacobian_valid_ = true;
    }
    cj_matrix_ = cj;
    const auto& values = fd_.values();
    if (options_.linear_solver == IdaLinearSolver::kKlu) restoreSparseStructure();
    double* data = options_.linear_solver == IdaLinearSolver::kKlu ? SM_DATA_S(J) : SM_DATA_D(J);
    const long count = options_.linear_solver == IdaLinearSolver::kKlu ? static_cast<long>(matrix_rows_.size())
                                                                       : static_cast<long>(n_) * n_;
    std::fill(data, data + count, 0.0);
    if (rhs_) {
      for (int j = 0; j < n_; ++j) data[diagonal_index_[j]] = cj;
      for (size_t k = 0; k < values.size(); ++k) data[entry_index_[k]] -= values[k];
    } else {
      for (size_t k = 0; k < values.size(); ++k) data[entry_index_[k]] = values[k];
    }
    return 0;
  }

  // IDA sets up the Newton matrix when cj left the band [(1-d)/(1+d), (1+d)/(1-d)] of its value at the
  // last setup, or when Newton failed with a stale matrix. Only the first case keeps df/dx.
  bool needsFreshJacobian(double cj) const {
    if (!jacobian_valid_) return true;
    long steps = 0, failures = 0;
    IDAGetNumSteps(mem_.get(), &steps);
    IDAGetNumNonlinSolvConvFails(mem_.get(), &failures);
    if (failures > failures_at_jacobian_) return true;
    if (steps - steps_at_jacobian_ >= options_.max_jacobian_age) return true;
    const double ratio = cj / cj_matrix_;
    const double low = (1 - delta_cj_) / (1 + delta_cj_), high = 1 / low;
    const bool cj_changed = ratio < low * (1 + 1e-10) || ratio > high * (1 - 1e-10);
    return !cj_changed;
  }

  bool evalRhs(double t, const Eigen::VectorXd& x, Eigen::VectorXd& f) {
    const auto start = std::chrono::steady_clock::now();
    rhs_(t, x, f);
    rhs_seconds_ += secondsSince(start);
    ++evaluations_;
    return f.allFinite();
  }

  bool evalResidual(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, Eigen::VectorXd& r) {
    const auto start = std::chrono::steady_clock::now();
    residual_(t, x, xdot, r);
    rhs_seconds_ += secondsSince(start);
    ++evaluations_;
    return r.allFinite();
  }

  static std::string describeFailure(int flag) {
    switch (flag) {
      case IDA_TOO_MUCH_WORK:
        return "too many steps without reaching the output time";
      case IDA_TOO_MUCH_ACC:
        return "the requested accuracy cannot be reached (tolerances too tight)";
      case IDA_ERR_FAIL:
        return "repeated error-test failures (step size at its minimum)";
      case IDA_CONV_FAIL:
        return "the Newton iteration does not converge (stiff or discontinuous forces)";
      case IDA_RES_FAIL:
        return "the force evaluation failed";
      case IDA_REP_RES_ERR:
        return "the forces are not finite (NaN or infinite) even at small steps";
      case IDA_LSETUP_FAIL:
        return "the Jacobian or its factorization failed (singular system)";
      case IDA_LSOLVE_FAIL:
        return "the linear solve failed";
      default:
        return fmt::format("IDA error {}: {}", flag, IDAGetReturnFlagName(flag));
    }
  }

  void check(int flag, const char* what) {
    if (flag < 0) throw SystemError(fmt::format("IDA: {} failed with error {}", what, flag));
  }

  int n_;
  RhsFunction rhs_;
  ResidualFunction residual_;
  IntegratorSettings settings_;
  IdaOptions options_;
  double t_, t_prev_;
  double delta_cj_ = kDefaultDeltaCj;
  struct FreeIda {
    void operator()(void* mem) const { IDAFree(&mem); }
  };
  SundialsResources sundials_;  // declared before mem_: freed after it
  std::unique_ptr<void, FreeIda> mem_;
  N_Vector yy_ = nullptr, yp_ = nullptr, dky_ = nullptr;  // owned by sundials_
  SUNMatrix A_ = nullptr;                                 // owned by sundials_
  // Finite-difference Jacobian and where its entries go in the matrix.
  FdJacobian fd_;
  std::vector<sunindextype> matrix_column_start_, matrix_rows_;
  std::vector<long> entry_index_, diagonal_index_;
  Eigen::VectorXd x_, f_, xdot_p_;
  bool jacobian_valid_ = false;
  double cj_matrix_ = 1;
  long steps_at_jacobian_ = 0, failures_at_jacobian_ = 0;
  // Statistics beyond IDA's own.
  long evaluations_ = 0, initial_evaluations_ = 0, jacobian_rhs_evaluations_ = 0, jacobian_evaluations_ = 0;
  double rhs_seconds_ = 0, solver_seconds_ = 0, jacobian_seconds_ = 0, linear_solver_seconds_ = 0;
  std::exception_ptr pending_;
};

}  // namespace

std::unique_ptr<Integrator> makeIdaIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                              const Eigen::VectorXd& x0, const IdaOptions& options) {
  if (!problem.rhs) throw SystemError("IDA integrator: no right-hand side");
  return std::make_unique<IdaIntegrator>(problem.n, problem.rhs, ResidualFunction{}, jacobianPattern(problem),
                                         std::vector<bool>{}, settings, t0, x0, nullptr, options);
}

std::unique_ptr<Integrator> makeIdaIntegrator(const DaeProblem& problem, const IntegratorSettings& settings, double t0,
                                              const Eigen::VectorXd& x0, const Eigen::VectorXd& xdot0,
                                              const IdaOptions& options) {
  if (!problem.residual) throw SystemError("IDA integrator: no residual function");
  SparsityPattern pattern = problem.jacobian_pattern ? problem.jacobian_pattern() : SparsityPattern::dense(problem.n);
  if (pattern.size() != problem.n) {
    throw SystemError(
        fmt::format("IDA integrator: Jacobian pattern of size {} for {} unknowns", pattern.size(), problem.n));
  }
  return std::make_unique<IdaIntegrator>(problem.n, RhsFunction{}, problem.residual, std::move(pattern),
                                         problem.differential, settings, t0, x0, &xdot0, options);
}

}  // namespace railflex::solver
