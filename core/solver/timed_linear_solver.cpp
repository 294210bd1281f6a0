#include "core/solver/timed_linear_solver.h"

#include <chrono>

namespace railflex::solver {

namespace {

struct TimedContent {
  SUNLinearSolver inner;
  double* seconds;
};

TimedContent& content(SUNLinearSolver s) {
  return *static_cast<TimedContent*>(s->content);
}

class Stopwatch {
 public:
  explicit Stopwatch(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

SUNLinearSolver_Type getType(SUNLinearSolver s) {
  return SUNLinSolGetType(content(s).inner);
}
SUNLinearSolver_ID getId(SUNLinearSolver s) {
  return SUNLinSolGetID(content(s).inner);
}
int initialize(SUNLinearSolver s) {
  return SUNLinSolInitialize(content(s).inner);
}
int setup(SUNLinearSolver s, SUNMatrix A) {
  Stopwatch watch(content(s).seconds);
  return SUNLinSolSetup(content(s).inner, A);
}
int solve(SUNLinearSolver s, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  Stopwatch watch(content(s).seconds);
  return SUNLinSolSolve(content(s).inner, A, x, b, tol);
}
sunindextype lastFlag(SUNLinearSolver s) {
  return SUNLinSolLastFlag(content(s).inner);
}
int space(SUNLinearSolver s, long* real_words, long* int_words) {
  return SUNLinSolSpace(content(s).inner, real_words, int_words);
}
int freeWrapper(SUNLinearSolver s) {
  if (!s) return 0;
  delete static_cast<TimedContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return 0;
}

}  // namespace

SUNLinearSolver makeTimedLinearSolver(SUNLinearSolver inner, double* seconds, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->content = new TimedContent{inner, seconds};
  s->ops->gettype = getType;
  s->ops->getid = getId;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = lastFlag;
  s->ops->space = space;
  s->ops->free = freeWrapper;
  return s;
}

}  // namespace railflex::solver
