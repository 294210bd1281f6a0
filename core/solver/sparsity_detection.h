#pragma once
// Estimates the structural sparsity of df/dx by probing, for problems that cannot state it: entry
// (i, j) is kept when perturbing x_j changes f_i at any of the probe states. Numerical, so an entry
// that happens to vanish at every probe is missed; the Jacobian on the pattern is then approximate,
// which costs Newton iterations (and triggers refreshes) but not accuracy: the corrector still solves
// the exact equations. Entries through switching forces that are inactive at every probe (a bump stop
// not yet in contact, a lifted wheel) are such a case.
#include <Eigen/Core>

#include "core/solver/integrator.h"
#include "core/solver/sparsity.h"

namespace railflex::solver {

// Probes at x and at `extra_probes` pseudo-random states near it (relative perturbation 1e-3 of each
// component, at least 1e-6); n + 1 evaluations per probe state.
SparsityPattern detectSparsity(int n, const RhsFunction& rhs, double t, const Eigen::VectorXd& x, int extra_probes = 2);

}  // namespace railflex::solver
