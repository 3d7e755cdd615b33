// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Lbfgs.h"

#include <cmath>
#include <algorithm>
#include <deque>
#include <vector>

namespace crossvol
{
namespace
{
struct CurvaturePair
{
  Eigen::VectorXd s; ///< step
  Eigen::VectorXd y; ///< gradient change
  double rho = 0;    ///< 1 / (s.y)
};

/// -H g by the two-loop recursion over the stored pairs (newest last).
Eigen::VectorXd searchDirection(const std::deque<CurvaturePair>& pairs, const Eigen::VectorXd& gradient)
{
  Eigen::VectorXd q = gradient;
  std::vector<double> alpha(pairs.size());
  for (std::size_t k = pairs.size(); k-- > 0;)
  {
    alpha[k] = pairs[k].rho * pairs[k].s.dot(q);
    q -= alpha[k] * pairs[k].y;
  }
  if (!pairs.empty())
  {
    const CurvaturePair& newest = pairs.back();
    q *= newest.s.dot(newest.y) / newest.y.squaredNorm();
  }
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const double beta = pairs[k].rho * pairs[k].y.dot(q);
    q += (alpha[k] - beta) * pairs[k].s;
  }
  return -q;
}
} // namespace

LbfgsResult minimizeLbfgs(const EnergyAndGradient& energy, Eigen::VectorXd& x, const LbfgsOptions& options)
{
  LbfgsResult result;
  Eigen::VectorXd gradient(x.size());
  result.energy = energy(x, gradient);
  if (x.size() == 0 || !std::isfinite(result.energy))
  {
    return result;
  }
  const double gradientStop = options.gradientTolerance * std::max(1.0, gradient.norm());
  std::deque<CurvaturePair> pairs;
  Eigen::VectorXd trial(x.size());
  Eigen::VectorXd trialGradient(x.size());
  while (result.iterations < options.maxIterations)
  {
    if (gradient.norm() <= gradientStop)
    {
      result.converged = true;
      break;
    }
    ++result.iterations;
    bool stepped = false;
    // Quasi-Newton direction first; when no step along it decreases the energy, drop the history
    // and try steepest descent (a unit-length first step) once.
    for (int attempt = 0; attempt < 2 && !stepped; ++attempt)
    {
      Eigen::VectorXd direction = searchDirection(pairs, gradient);
      if (pairs.empty() || direction.dot(gradient) >= 0)
      {
        pairs.clear();
        direction = -gradient / gradient.norm();
        attempt = 1; // steepest descent is the last resort
      }
      const double slope = direction.dot(gradient);
      double step = 1.0;
      for (int k = 0; k < options.maxLineSearchSteps && !stepped; ++k, step *= 0.5)
      {
        trial = x + step * direction;
        const double e = energy(trial, trialGradient);
        if (!(std::isfinite(e) && e <= result.energy + options.armijo * step * slope))
        {
          continue;
        }
        CurvaturePair pair{ trial - x, trialGradient - gradient, 0.0 };
        const double sy = pair.s.dot(pair.y);
        if (sy > 1e-16 * pair.s.norm() * pair.y.norm())
        {
          pair.rho = 1.0 / sy;
          pairs.push_back(std::move(pair));
          if (static_cast<int>(pairs.size()) > options.history)
          {
            pairs.pop_front();
          }
        }
        const double decrease = result.energy - e;
        x.swap(trial);
        gradient.swap(trialGradient);
        result.energy = e;
        stepped = true;
        if (decrease <= options.energyTolerance * std::max(1.0, std::abs(e)))
        {
          result.converged = true;
          return result;
        }
      }
      if (!stepped)
      {
        pairs.clear();
      }
    }
    if (!stepped)
    {
      break; // no descent step at all: x is as good as this line search gets
    }
  }
  return result;
}
} // namespace crossvol
