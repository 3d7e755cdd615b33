// SPDX-License-Identifier: AGPL-3.0-or-later
// A compact limited-memory BFGS minimizer (Nocedal & Wright, "Numerical Optimization", algorithms
// 7.4 and 7.5), because Eigen has none and the untangler (Untangling.h) needs one.
//
// Decisions:
// - The two-loop recursion with the usual initial scaling gamma = s.y / y.y of the newest pair;
//   a pair is kept only when s.y > 0 (curvature condition), so the implicit Hessian stays
//   positive definite without a Wolfe line search.
// - Backtracking (Armijo) line search from the unit step, halving; a non-finite energy counts as
//   a failed trial. When no step decreases the energy along the quasi-Newton direction, the
//   history is dropped and steepest descent is tried once before giving up: a stale history is
//   the usual cause.
// - Every loop is bounded: maxIterations iterations, maxLineSearchSteps trials per iteration.
#pragma once

#include <Eigen/Core>

#include <functional>

namespace crossvol
{
/// Energy at x, with its gradient written into `gradient` (already sized like x).
using EnergyAndGradient = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

struct LbfgsOptions
{
  int history = 10;           ///< (s, y) pairs kept
  int maxIterations = 200;
  int maxLineSearchSteps = 40; ///< halvings per iteration
  double gradientTolerance = 1e-8; ///< stop when |g| <= this * max(1, |g0|)
  double energyTolerance = 1e-12;  ///< stop when the relative energy decrease is below this
  double armijo = 1e-4;            ///< sufficient decrease constant c1
};

struct LbfgsResult
{
  int iterations = 0;
  double energy = 0;
  bool converged = false; ///< a tolerance was met (false: iteration bound or no descent step)
};

/// Minimizes from x (updated in place).
LbfgsResult minimizeLbfgs(const EnergyAndGradient& energy, Eigen::VectorXd& x, const LbfgsOptions& options = {});
} // namespace crossvol
