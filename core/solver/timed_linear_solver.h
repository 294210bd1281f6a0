#pragma once
// A SUNDIALS linear solver that forwards to another one and adds the wall time of its setups
// (factorizations) and solves to a counter, so the statistics can report the linear algebra apart.
#include <sundials/sundials_linearsolver.h>

namespace railflex::solver {

// Wraps `inner` (still owned by the caller, freed after the wrapper); `seconds` must outlive it.
// Free the wrapper with SUNLinSolFree.
SUNLinearSolver makeTimedLinearSolver(SUNLinearSolver inner, double* seconds, SUNContext ctx);

}  // namespace railflex::solver
