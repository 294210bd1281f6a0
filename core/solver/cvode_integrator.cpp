#include "core/solver/cvode_integrator.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/solver/sundials_resources.h"

namespace railflex::solver {

namespace {

constexpr double kQuietFirstStep = 1e-6;  // [s]

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(int n, RhsFunction rhs, const IntegratorSettings& s, double t0, const Eigen::VectorXd& x0)
      : n_(n), rhs_(std::move(rhs)), t_(t0) {
    if (n <= 0 || x0.size() != n) throw SystemError(fmt::format("CVODE: state size {} != {}", x0.size(), n));
    y_ = sundials_.newVector(n, &x0);
    dky_ = sundials_.newVector(n);
    mem_.reset(CVodeCreate(CV_BDF, sundials_.context()));
    if (!mem_) throw SystemError("CVODE: cannot allocate the integrator");
    void* mem = mem_.get();
    check(CVodeInit(mem, &CvodeIntegrator::rhsCallback, t0, y_), "CVodeInit");
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSStolerances(mem, s.rtol, s.atol), "CVodeSStolerances");
    check(CVodeSetMaxStep(mem, s.max_step), "CVodeSetMaxStep");
    check(CVodeSetStopTime(mem, s.end_time), "CVodeSetStopTime");
    check(CVodeSetMaxNumSteps(mem, 1000000), "CVodeSetMaxNumSteps");
    if (s.quiet_start) {
      // A start at rest (docs/integrators.md, "A start at rest"). CVODE takes its first step from the second
      // derivative at t0, next to nothing there: the long step passes its error test but sets the contact
      // modes ringing (1.2 kN of lateral force in a bogie's steady curve, at rtol 1e-6 and 1e-10); it starts
      // at 1 us instead and grows by up to 10x per step. And on the quiet solution BDF climbs to order 5 and
      // long steps, where its stability region leaves out the lightly damped contact modes near the imaginary
      // axis: they grow until the error test catches them (the same bogie's wheel lifted after 9.5 s); the
      // stability limit detection (STALD) lowers the order when that starts.
      check(CVodeSetInitStep(mem, std::min(kQuietFirstStep, s.max_step)), "CVodeSetInitStep");
      check(CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet");
    }
    SUNMatrix A = SUNDenseMatrix(n, n, sundials_.context());
    SUNLinearSolver ls =
        sundials_.adoptLinearSolver(A, SUNLinSol_Dense(y_, A, sundials_.context()), &linear_solver_seconds_);
    check(CVodeSetLinearSolver(mem, ls, A), "CVodeSetLinearSolver");
  }

  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  double step() override {
    const auto start = std::chrono::steady_clock::now();
    double t_reached = t_;
    const int flag = CVode(mem_.get(), t_ + 1.0, y_, &t_reached, CV_ONE_STEP);
    solver_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (flag < 0) {
      throw NumericalError(t_reached, "CVODE BDF integrator", describeFailure(flag));
    }
    t_ = t_reached;
    return t_;
  }

  void interpolate(double t, Eigen::VectorXd& x) const override {
    x.resize(n_);
    if (CVodeGetDky(mem_.get(), t, 0, dky_) != CV_SUCCESS) {
      for (int i = 0; i < n_; ++i) x[i] = NV_Ith_S(y_, i);
      return;
    }
    for (int i = 0; i < n_; ++i) x[i] = NV_Ith_S(dky_, i);
  }

  double time() const override { return t_; }

  double nextStep() const override {
    double h = 0;
    CVodeGetCurrentStep(mem_.get(), &h);
    return h;
  }

  SolverStats stats() const override {
    SolverStats s;
    long v = 0;
    CVodeGetNumSteps(mem_.get(), &v), s.steps = v;
    CVodeGetNumErrTestFails(mem_.get(), &v), s.rejected_steps = v;
    CVodeGetNumNonlinSolvIters(mem_.get(), &v), s.newton_iterations = v;
    CVodeGetNumNonlinSolvConvFails(mem_.get(), &v), s.newton_failures = v;
    long rhs = 0, rhs_jac = 0;
    CVodeGetNumRhsEvals(mem_.get(), &rhs);
    CVodeGetNumLinRhsEvals(mem_.get(), &rhs_jac);
    s.rhs_evaluations = rhs + rhs_jac;
    s.jacobian_rhs_evaluations = rhs_jac;
    CVodeGetNumJacEvals(mem_.get(), &v), s.jacobian_evaluations = v;
    CVodeGetNumLinSolvSetups(mem_.get(), &v), s.factorizations = v;
    CVodeGetLastStep(mem_.get(), &s.last_step);
    s.rhs_seconds = rhs_seconds_;
    s.solver_seconds = solver_seconds_ - rhs_seconds_;
    s.linear_solver_seconds = linear_solver_seconds_;  // CVODE's own Jacobian time is not separable
    return s;
  }

 private:
  static int rhsCallback(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    const auto start = std::chrono::steady_clock::now();
    Eigen::Map<const Eigen::VectorXd> x(NV_DATA_S(y), self->n_);
    Eigen::Map<Eigen::VectorXd> xd(NV_DATA_S(ydot), self->n_);
    try {
      self->rhs_(t, x, xd);
    } catch (...) {
      return -1;  // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL
    }
    self->rhs_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return xd.allFinite() ? 0 : 1;  // non-finite values: recoverable, CVODE retries with a smaller step
  }

  static std::string describeFailure(int flag) {
    switch (flag) {
      case CV_TOO_MUCH_WORK:
        return "too many steps without reaching the output time";
      case CV_TOO_MUCH_ACC:
        return "the requested accuracy cannot be reached (tolerances too tight)";
      case CV_ERR_FAILURE:
        return "repeated error-test failures (step size at its minimum)";
      case CV_CONV_FAILURE:
        return "the Newton iteration does not converge (stiff or discontinuous forces)";
      case CV_RHSFUNC_FAIL:
        return "the force evaluation failed";
      case CV_REPTD_RHSFUNC_ERR:
        return "the forces are not finite (NaN or infinite) even at small steps";
      case CV_LSETUP_FAIL:
        return "the Jacobian factorization failed (singular system)";
      default:
        return fmt::format("CVODE error {}: {}", flag, CVodeGetReturnFlagName(flag));
    }
  }

  void check(int flag, const char* what) {
    if (flag < 0) throw SystemError(fmt::format("CVODE: {} failed with error {}", what, flag));
  }

  struct FreeCvode {
    void operator()(void* mem) const { CVodeFree(&mem); }
  };

  int n_;
  RhsFunction rhs_;
  double t_;
  SundialsResources sundials_;  // declared before mem_: freed after it
  std::unique_ptr<void, FreeCvode> mem_;
  N_Vector y_ = nullptr, dky_ = nullptr;  // owned by sundials_
  double rhs_seconds_ = 0;
  double linear_solver_seconds_ = 0;
  double solver_seconds_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> makeCvodeIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                                const Eigen::VectorXd& x0) {
  return std::make_unique<CvodeIntegrator>(n, std::move(rhs), settings, t0, x0);
}

}  // namespace railflex::solver
