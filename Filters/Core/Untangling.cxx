// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Untangling.h"

#include "ExactPredicates.h"
#include "Lbfgs.h"
#include "Stopwatch.h"
#include "UntanglingEnergy.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace crossvol
{
namespace
{
Id countInverted(const std::vector<Tet>& tets, const std::vector<Vec3>& positions)
{
  Id inverted = 0;
  for (const Tet& t : tets)
  {
    inverted += orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0 ? 1 : 0;
  }
  return inverted;
}

std::string checkInput(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed)
{
  const std::size_t n = positions.size();
  if (reference.size() != n || fixed.size() != n)
  {
    return "the reference positions (" + std::to_string(reference.size()) + "), current positions (" +
           std::to_string(n) + ") and fixed flags (" + std::to_string(fixed.size()) + ") differ in size";
  }
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    const Tet& t = tets[k];
    for (Id v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        return "tet " + std::to_string(k) + " has point " + std::to_string(v) + ", out of range";
      }
    }
    if (orientation(reference[t[0]], reference[t[1]], reference[t[2]], reference[t[3]]) <= 0)
    {
      return "reference tet " + std::to_string(k) + " is not positive: it defines no shape";
    }
    for (Id v : t)
    {
      if (!std::isfinite(positions[v][0] + positions[v][1] + positions[v][2]))
      {
        return "point " + std::to_string(v) + " has a non-finite position";
      }
    }
  }
  return {};
}

/// The tets around each vertex (CSR), for growing regions.
struct VertexTets
{
  VertexTets(const std::vector<Tet>& tets, std::size_t points)
    : Offsets(points + 1, 0)
  {
    for (const Tet& t : tets)
    {
      for (Id v : t)
      {
        ++this->Offsets[v + 1];
      }
    }
    for (std::size_t v = 0; v < points; ++v)
    {
      this->Offsets[v + 1] += this->Offsets[v];
    }
    this->Tets.resize(this->Offsets.back());
    std::vector<Id> next(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::size_t k = 0; k < tets.size(); ++k)
    {
      for (Id v : tets[k])
      {
        this->Tets[next[v]++] = static_cast<Id>(k);
      }
    }
  }
  std::vector<Id> Offsets;
  std::vector<Id> Tets;
};

struct Region
{
  Id free = 0;        ///< free vertices in it
  bool whole = false; ///< it holds everything connected to the inverted tets: no larger region
};

/// Marks in `still` (a copy of `fixed`) every free vertex farther than `rings` rings from the
/// inverted tets as fixed too.
Region freeRegion(const std::vector<Tet>& tets,
  const VertexTets& star,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  int rings,
  std::vector<char>& still)
{
  std::vector<int> depth(positions.size(), -1);
  std::vector<Id> front;
  for (const Tet& t : tets)
  {
    if (orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0)
    {
      for (Id v : t)
      {
        if (depth[v] < 0)
        {
          depth[v] = 0;
          front.push_back(v);
        }
      }
    }
  }
  int ring = 1;
  for (; ring <= rings && !front.empty(); ++ring)
  {
    std::vector<Id> next;
    for (Id v : front)
    {
      for (Id k = star.Offsets[v]; k < star.Offsets[v + 1]; ++k)
      {
        for (Id u : tets[star.Tets[k]])
        {
          if (depth[u] < 0)
          {
            depth[u] = ring;
            next.push_back(u);
          }
        }
      }
    }
    front.swap(next);
  }
  Region region;
  region.whole = front.empty();
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    still[v] = fixed[v] || depth[v] < 0;
    region.free += still[v] ? 0 : 1;
  }
  return region;
}

struct Schedule
{
  int iterations = 0;
  int innerIterations = 0;
  double eps = 0;
  double minDeterminant = 0;
  bool aborted = false;
};

/// The paper's algorithm on `energy` from x: L-BFGS runs under the eps schedule (see the header).
Schedule runSchedule(UntanglingEnergy& energy, Eigen::VectorXd& x, const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  Schedule run;
  run.minDeterminant = energy.minDeterminant(x);
  energy.Eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(run.minDeterminant, 0.0), 2));
  Eigen::VectorXd gradient(x.size());
  const EnergyAndGradient evaluate = [&energy](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return energy(y, g); };
  LbfgsOptions lbfgs;
  lbfgs.maxIterations = options.maxInnerIterations;
  while (run.iterations < options.maxOuterIterations)
  {
    ++run.iterations;
    // E_prev: the energy before this run at this eps, so that sigma is this run's decrease.
    const double previous = energy(x, gradient);
    run.innerIterations += minimizeLbfgs(evaluate, x, lbfgs).iterations;
    run.minDeterminant = energy.minDeterminant(x);
    const double e = energy(x, gradient);
    // Shrink eps in step with the energy's relative decrease.
    const double sigma = std::max(1.0 - e / previous, 0.1);
    const double mu = (1.0 - sigma) * chi(run.minDeterminant, energy.Eps);
    energy.Eps = run.minDeterminant < mu ? 2.0 * std::sqrt(mu * (mu - run.minDeterminant)) : 1e-10;
    if (!progress(static_cast<double>(run.iterations) / options.maxOuterIterations))
    {
      run.aborted = true;
      break;
    }
    const bool converged = std::abs(previous - e) / e < options.energyTolerance;
    // Without polishing, a foldover-free map in the barrier regime (eps at its floor) is done.
    if (run.minDeterminant > 0 && (converged || (!options.polish && energy.Eps <= 1e-10)))
    {
      break;
    }
  }
  run.eps = energy.Eps;
  return run;
}
} // namespace

UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  UntanglingReport report;
  report.error = checkInput(tets, reference, positions, fixed);
  if (!report.error.empty())
  {
    return report;
  }
  for (const Tet& t : tets)
  {
    const bool isInverted = orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0;
    report.invertedBefore += isInverted ? 1 : 0;
    report.invertedFixed += (isInverted && fixed[t[0]] && fixed[t[1]] && fixed[t[2]] && fixed[t[3]]) ? 1 : 0;
  }
  report.invertedAfter = report.invertedBefore;
  const VertexTets star(tets, positions.size());
  // Regions of `rings`, 2 `rings`, 4 `rings`, ... rings around the inverted tets, up to the whole
  // map (rings <= 0: the whole map at once). Bounded: the rings double until the region holds
  // everything connected to the inverted tets, at most log2(number of points) + 1 stages.
  int rings = options.rings;
  for (int stage = 0; report.invertedAfter > report.invertedFixed; ++stage)
  {
    std::vector<char> still = fixed;
    Region region;
    if (rings > 0 && rings < static_cast<int>(positions.size()))
    {
      region = freeRegion(tets, star, positions, fixed, rings, still);
    }
    else
    {
      region.free = static_cast<Id>(std::count(fixed.begin(), fixed.end(), 0));
      region.whole = true;
    }
    UntanglingEnergy energy(tets, reference, positions, still, options.lambda);
    if (!energy.hasFreeVertices())
    {
      break;
    }
    // Stage s reports over [1 - 2^-s, 1 - 2^-(s+1)]: monotone whatever the number of stages.
    const ProgressCallback stageProgress = [&](double fraction) {
      return !progress || progress(1.0 - std::ldexp(1.0, -stage) + std::ldexp(fraction, -(stage + 1)));
    };
    Eigen::VectorXd x = energy.coordinates();
    const Schedule run = runSchedule(energy, x, options, stageProgress);
    ++report.regions;
    report.iterations += run.iterations;
    report.innerIterations += run.innerIterations;
    report.finalEps = run.eps;
    report.minDeterminant = run.minDeterminant;
    report.movedVertices = region.free;
    report.rings = region.whole ? 0 : rings;
    if (run.aborted)
    {
      report.error = "aborted";
      break;
    }
    // Keep the stage's result only when it has fewer inverted tets (never worse than the input).
    std::vector<Vec3> result = positions;
    energy.scatter(x, result);
    const Id after = countInverted(tets, result);
    if (after < report.invertedAfter)
    {
      positions.swap(result);
      report.invertedAfter = after;
    }
    if (region.whole)
    {
      break;
    }
    rings *= 2;
  }
  report.seconds = watch.seconds();
  return report;
}


UntanglingReport untangle(const TetMesh& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  return untangle(reference.tets(), reference.points(), positions, fixed, options, progress);
}
} // namespace crossvol
