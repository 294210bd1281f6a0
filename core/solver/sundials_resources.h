#pragma once
// The SUNDIALS objects an integrator owns (context, state vectors, Jacobian matrix, linear solver with
// its timing wrapper), freed in the right order when the holder goes, also when an integrator's
// constructor throws half-way. The integrator memory itself (CVODE or IDA) is freed by the integrator
// before this holder (declare the holder first).
#include <vector>

#include <Eigen/Core>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace railflex::solver {

class SundialsResources {
 public:
  SundialsResources();
  ~SundialsResources();
  SundialsResources(const SundialsResources&) = delete;
  SundialsResources& operator=(const SundialsResources&) = delete;

  SUNContext context() const { return ctx_; }
  // A new serial vector of n entries, freed with the holder. Throws SystemError when out of memory.
  N_Vector newVector(int n, const Eigen::VectorXd* values = nullptr);
  // Takes ownership of the matrix and linear solver (both must be non-null) and wraps the solver so that
  // its setup and solve times add to `*seconds` (timed_linear_solver.h). Returns the wrapper.
  SUNLinearSolver adoptLinearSolver(SUNMatrix A, SUNLinearSolver inner, double* seconds);
  SUNMatrix matrix() const { return A_; }
  SUNLinearSolver linearSolver() const { return timed_; }

 private:
  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> vectors_;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver inner_ = nullptr, timed_ = nullptr;
};

}  // namespace railflex::solver
