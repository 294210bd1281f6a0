#include "core/solver/sundials_resources.h"

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/solver/timed_linear_solver.h"

namespace railflex::solver {

SundialsResources::SundialsResources() {
  if (SUNContext_Create(nullptr, &ctx_) < 0 || !ctx_) throw SystemError("SUNDIALS: cannot create a context");
}

SundialsResources::~SundialsResources() {
  if (timed_) SUNLinSolFree(timed_);
  if (inner_) SUNLinSolFree(inner_);
  if (A_) SUNMatDestroy(A_);
  for (N_Vector v : vectors_) N_VDestroy(v);
  SUNContext_Free(&ctx_);
}

N_Vector SundialsResources::newVector(int n, const Eigen::VectorXd* values) {
  N_Vector v = N_VNew_Serial(n, ctx_);
  if (!v) throw SystemError(fmt::format("SUNDIALS: cannot allocate a vector of {} entries", n));
  vectors_.push_back(v);
  if (values) {
    for (int i = 0; i < n; ++i) NV_Ith_S(v, i) = (*values)[i];
  } else {
    N_VConst(0.0, v);
  }
  return v;
}

SUNLinearSolver SundialsResources::adoptLinearSolver(SUNMatrix A, SUNLinearSolver inner, double* seconds) {
  // Owned at once, so that they are freed even when the checks below throw.
  A_ = A;
  inner_ = inner;
  if (!A_ || !inner_) throw SystemError("SUNDIALS: cannot create the Jacobian matrix or its linear solver");
  timed_ = makeTimedLinearSolver(inner_, seconds, ctx_);
  if (!timed_) throw SystemError("SUNDIALS: cannot create the timed linear solver");
  return timed_;
}

}  // namespace railflex::solver
