// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Untangling.h"

#include "ExactPredicates.h"
#include "Lbfgs.h"
#include "LocalUntangling.h"
#include "Stopwatch.h"
#include "TetStars.h"
#include "UntanglingEnergy.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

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

bool isSliding(const PointFreedom& freedom)
{
  return freedom.kind == PointFreedom::Line || freedom.kind == PointFreedom::Plane;
}

struct Region
{
  Id free = 0;        ///< free vertices in it
  bool whole = false; ///< it holds everything connected to the inverted tets: no larger region
};

/// Marks in `still` (a copy of `fixed`) every free vertex farther than `rings` rings from the
/// inverted tets as fixed too.
Region freeRegion(const std::vector<Tet>& tets,
  const TetStars& star,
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

/// The free vertices (still[v] == 0) in groups that share no tet, each ascending. No tet's energy
/// depends on two groups, so each group is untangled on its own (see the header).
std::vector<std::vector<Id>> freeGroups(const std::vector<Tet>& tets, const TetStars& star, const std::vector<char>& still)
{
  std::vector<std::vector<Id>> groups;
  std::vector<char> seen(still.size(), 0);
  for (std::size_t seed = 0; seed < still.size(); ++seed)
  {
    if (still[seed] || seen[seed])
    {
      continue;
    }
    std::vector<Id> group{ static_cast<Id>(seed) };
    seen[seed] = 1;
    for (std::size_t k = 0; k < group.size(); ++k)
    {
      const Id v = group[k];
      for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
      {
        for (Id u : tets[star.Tets[i]])
        {
          if (!still[u] && !seen[u])
          {
            seen[u] = 1;
            group.push_back(u);
          }
        }
      }
    }
    std::sort(group.begin(), group.end());
    groups.push_back(std::move(group));
  }
  return groups;
}

/// A group's part of the map on local point ids: the tets with a vertex of the group and their
/// points, the group's points free and the others fixed.
struct MapPart
{
  std::vector<Id> points; ///< local -> global
  std::vector<Tet> tets;
  std::vector<Vec3> reference, positions;
  std::vector<PointFreedom> freedom; ///< the group's points' own, Fixed for the others
};

/// `localOf` (per global point, -1) and `taken` (per tet, 0) are scratch, restored on return.
MapPart partOf(const std::vector<Id>& group, const std::vector<Tet>& tets, const TetStars& star,
  const std::vector<Vec3>& reference, const std::vector<Vec3>& positions, const std::vector<PointFreedom>& freedom,
  const std::vector<char>& still, std::vector<Id>& localOf, std::vector<char>& taken)
{
  MapPart part;
  std::vector<Id> partTets;
  for (Id v : group)
  {
    for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
    {
      const Id t = star.Tets[i];
      if (!taken[t])
      {
        taken[t] = 1;
        partTets.push_back(t);
      }
    }
  }
  std::sort(partTets.begin(), partTets.end()); // the whole map's tet order
  for (Id t : partTets)
  {
    Tet local{};
    for (int k = 0; k < 4; ++k)
    {
      const Id v = tets[t][k];
      if (localOf[v] < 0)
      {
        localOf[v] = static_cast<Id>(part.points.size());
        part.points.push_back(v);
        part.reference.push_back(reference[v]);
        part.positions.push_back(positions[v]);
        part.freedom.push_back(still[v] ? PointFreedom{ PointFreedom::Fixed, { 0, 0, 0 } } : freedom[v]);
      }
      local[k] = localOf[v];
    }
    part.tets.push_back(local);
    taken[t] = 0;
  }
  for (Id v : part.points)
  {
    localOf[v] = -1;
  }
  return part;
}

struct Schedule
{
  int iterations = 0;
  int innerIterations = 0;
  double eps = 0;
  double minDeterminant = 0;
  bool aborted = false;
  bool stalled = false;
};

/// The paper's algorithm on `energy` from x: L-BFGS runs under the eps schedule (see the header).
Schedule runSchedule(UntanglingEnergy& energy, Eigen::VectorXd& x, const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  Schedule run;
  Id bestFolded = 0;
  run.minDeterminant = energy.minDeterminant(x, &bestFolded);
  energy.Eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(run.minDeterminant, 0.0), 2));
  Eigen::VectorXd gradient(x.size());
  const EnergyAndGradient evaluate = [&energy](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return energy(y, g); };
  LbfgsOptions lbfgs;
  lbfgs.maxIterations = options.maxInnerIterations;
  double bestMinimum = run.minDeterminant;
  int lastProgress = 0;
  while (run.iterations < options.maxOuterIterations)
  {
    ++run.iterations;
    // E_prev: the energy before this run at this eps, so that sigma is this run's decrease.
    const double previous = energy(x, gradient);
    run.innerIterations += minimizeLbfgs(evaluate, x, lbfgs).iterations;
    Id folded = 0;
    run.minDeterminant = energy.minDeterminant(x, &folded);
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
    // Stalled: for stallIterations runs neither has the count of folded tets gone below its best
    // nor has D_min risen clearly above its best (while eps is large, the count stays flat and
    // D_min rises; a group that cannot untangle has both flat).
    const bool fewerFolded = folded < bestFolded;
    const bool higherMinimum = run.minDeterminant > bestMinimum + 0.01 * std::max(std::abs(bestMinimum), 1e-4);
    bestFolded = std::min(bestFolded, folded);
    bestMinimum = std::max(bestMinimum, run.minDeterminant);
    if (fewerFolded || higherMinimum)
    {
      lastProgress = run.iterations;
    }
    else if (options.stallIterations > 0 && run.minDeterminant <= 0 &&
      run.iterations - lastProgress >= options.stallIterations)
    {
      run.stalled = true;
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

bool hasFreeVertices(const MapPart& part)
{
  return std::any_of(part.freedom.begin(), part.freedom.end(),
    [](const PointFreedom& f) { return f.kind != PointFreedom::Fixed; });
}

/// One untangling of a part: its moved positions (local ids) and their inverted tets.
struct Attempt
{
  std::vector<Vec3> moved;
  Id inverted = 0;
  double minDeterminant = 0;
  bool aborted = false;
};

Attempt attempt(const MapPart& part, const UntanglingOptions& options, double scale, ReferenceShapes shapes,
  const ProgressCallback& progress, UntanglingReport& report)
{
  UntanglingEnergy energy(part.tets, part.reference, part.positions, part.freedom, options.lambda, scale, shapes);
  Eigen::VectorXd x = energy.coordinates();
  const Schedule run = runSchedule(energy, x, options, progress);
  report.iterations += run.iterations;
  report.innerIterations += run.innerIterations;
  report.finalEps = std::max(report.finalEps, run.eps);
  report.stalled += run.stalled ? 1 : 0;
  Attempt result;
  result.moved = part.positions;
  energy.scatter(x, result.moved);
  result.inverted = countInverted(part.tets, result.moved);
  result.minDeterminant = run.minDeterminant;
  result.aborted = run.aborted;
  return result;
}

/// The group and the sliding points (not yet claimed by another group's retry) on its tets, each
/// of those released from `still` (restoreStill puts them back).
std::vector<Id> withSlidingNeighbours(const std::vector<Id>& group, const std::vector<Tet>& tets,
  const TetStars& star, const std::vector<PointFreedom>& freedom, const std::vector<char>& claimed,
  std::vector<char>& still)
{
  std::vector<Id> wider = group;
  for (Id v : group)
  {
    for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
    {
      for (Id u : tets[star.Tets[i]])
      {
        if (still[u] && isSliding(freedom[u]) && !claimed[u])
        {
          still[u] = 0;
          wider.push_back(u);
        }
      }
    }
  }
  std::sort(wider.begin(), wider.end());
  return wider;
}

/// `moved` (positions of `part`'s points) seen on `wider`, a part that holds `part`: wider's
/// positions where part has no point. `localOf` is scratch, restored on return.
std::vector<Vec3> seenOn(const MapPart& wider, const MapPart& part, const std::vector<Vec3>& moved, std::vector<Id>& localOf)
{
  for (std::size_t v = 0; v < part.points.size(); ++v)
  {
    localOf[part.points[v]] = static_cast<Id>(v);
  }
  std::vector<Vec3> seen = wider.positions;
  for (std::size_t v = 0; v < wider.points.size(); ++v)
  {
    const Id local = localOf[wider.points[v]];
    seen[v] = local >= 0 ? moved[local] : wider.positions[v];
  }
  for (Id v : part.points)
  {
    localOf[v] = -1;
  }
  return seen;
}

void restoreStill(const std::vector<Id>& wider, const std::vector<PointFreedom>& freedom, std::vector<char>& still)
{
  for (Id v : wider)
  {
    still[v] = still[v] || isSliding(freedom[v]);
  }
}
} // namespace

std::string checkUntanglingInput(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom)
{
  const std::size_t n = positions.size();
  if (reference.size() != n || freedom.size() != n)
  {
    return "the reference positions (" + std::to_string(reference.size()) + "), current positions (" +
           std::to_string(n) + ") and fixed flags (" + std::to_string(freedom.size()) + ") differ in size";
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    if ((isSliding(freedom[v]) || freedom[v].kind == PointFreedom::Surface) &&
        !(dot(freedom[v].axis, freedom[v].axis) > 0))
    {
      return "point " + std::to_string(v) + " slides along a zero axis";
    }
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

std::vector<PointFreedom> freedomOfFlags(const std::vector<char>& fixed)
{
  std::vector<PointFreedom> freedom(fixed.size());
  for (std::size_t v = 0; v < fixed.size(); ++v)
  {
    freedom[v].kind = fixed[v] ? PointFreedom::Fixed : PointFreedom::Free;
  }
  return freedom;
}

UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  // A size mismatch is reported by the untangling's own input check.
  return untangle(tets, reference, positions, freedomOfFlags(fixed), options, progress);
}

UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  UntanglingReport report;
  report.error = checkUntanglingInput(tets, reference, positions, freedom);
  const bool onSurface = std::any_of(freedom.begin(),
    freedom.end(),
    [](const PointFreedom& f) { return f.kind == PointFreedom::Surface; });
  if (report.error.empty() && onSurface && !options.surface)
  {
    report.error = "points slide on a surface but no projection is given";
  }
  if (!report.error.empty())
  {
    return report;
  }
  // Held by the regions: fixed, sliding or on a surface. Sliding points move only in the local
  // sweeps and in a group's retry (see the header), surface points only in the local sweeps.
  std::vector<char> fixed(freedom.size(), 0);
  for (std::size_t v = 0; v < freedom.size(); ++v)
  {
    fixed[v] = freedom[v].kind != PointFreedom::Free;
  }
  report.invertedBefore = countInverted(tets, positions);
  report.invertedAfter = report.invertedBefore;
  const TetStars star(tets, positions.size());
  // The cheap local sweeps (LocalUntangling.h), with the sliding points sliding: first, and again
  // before each larger region (a region's untangling changes what they can reach). Progress
  // stays where it is during them (abort only). Returns false when aborted.
  double progressSoFar = 0;
  int localRuns = 0;
  const auto sweepLocally = [&]() {
    if (options.localSweeps <= 0 || report.invertedAfter == 0)
    {
      return true;
    }
    LocalUntanglingOptions localOptions;
    localOptions.maxSweeps = options.localSweeps;
    localOptions.stallSweeps = options.localStallSweeps;
    localOptions.kicks = options.localKicks;
    localOptions.surface = options.surface;
    // Each run its own kicks (see the header): after a run that kept no kick and a region that
    // was not kept, the same seed would repeat the same kicks from the same positions.
    localOptions.kickSeed = options.localKickSeed + static_cast<unsigned>(localRuns++);
    const ProgressCallback localProgress = [&](double) { return !progress || progress(progressSoFar); };
    const LocalUntanglingReport local = untangleLocally(tets, positions, freedom, localOptions, localProgress);
    report.localSweeps += local.sweeps;
    report.localSteps += local.steps;
    report.localKicks += local.kicks;
    report.localKicksKept += local.kicksKept;
    report.localSeconds += local.seconds;
    report.invertedAfter = local.invertedAfter;
    return !local.aborted; // its input was checked above
  };
  if (!sweepLocally())
  {
    report.error = "aborted";
    report.seconds = watch.seconds();
    return report;
  }
  report.invertedAfterLocal = report.invertedAfter;
  // Inverted tets with four held points, which no region can move: counted again after each
  // sweep, which may move their sliding points.
  const auto countHeldInverted = [&]() {
    Id held = 0;
    for (const Tet& t : tets)
    {
      held += (fixed[t[0]] && fixed[t[1]] && fixed[t[2]] && fixed[t[3]] &&
                orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0)
        ? 1
        : 0;
    }
    return held;
  };
  report.invertedFixed = countHeldInverted();
  // Regions of `rings`, 2 `rings`, 4 `rings`, ... rings around the inverted tets, up to the whole
  // map (rings <= 0: the whole map at once). Bounded: the rings double until the region holds
  // everything connected to the inverted tets, at most log2(number of points) + 1 stages.
  int rings = options.rings;
  for (int stage = 0; options.maxRegions >= 0 && report.invertedAfter > report.invertedFixed;
       ++stage)
  {
    progressSoFar = 1.0 - std::ldexp(1.0, -stage);
    if (stage > 0)
    {
      if (!sweepLocally())
      {
        report.error = "aborted";
        break;
      }
      report.invertedFixed = countHeldInverted();
      if (report.invertedAfter <= report.invertedFixed)
      {
        break;
      }
    }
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
    const std::vector<std::vector<Id>> groups = freeGroups(tets, star, still);
    if (groups.empty())
    {
      break;
    }
    const double scale = referenceScale(tets, reference, positions);
    std::vector<Vec3> result = positions;
    std::vector<Id> localOf(positions.size(), -1);
    std::vector<char> taken(tets.size(), 0);
    std::vector<char> claimed(positions.size(), 0); // sliding points a retry of this region moved
    Id done = 0; // free vertices of the groups before this one, for the progress
    report.finalEps = 0;
    report.minDeterminant = std::numeric_limits<double>::infinity();
    report.groups = 0;
    for (const std::vector<Id>& group : groups)
    {
      MapPart part = partOf(group, tets, star, reference, result, freedom, still, localOf, taken);
      const Id invertedInPart = countInverted(part.tets, part.positions);
      if (invertedInPart == 0 || !hasFreeVertices(part))
      {
        done += static_cast<Id>(group.size()); // nothing to untangle here: kept as it is
        continue;
      }
      ++report.groups;
      // Stage s reports over [1 - 2^-s, 1 - 2^-(s+1)]: monotone whatever the number of stages;
      // within it, the groups in proportion to their free vertices.
      const ProgressCallback groupProgress = [&](double fraction) {
        const double inStage = (done + fraction * static_cast<double>(group.size())) / region.free;
        return !progress || progress(1.0 - std::ldexp(1.0, -stage) + std::ldexp(inStage, -(stage + 1)));
      };
      Attempt first = attempt(part, options, scale, ReferenceShapes::Model, groupProgress, report);
      if (!first.aborted && first.inverted > 0 && options.retry)
      {
        // The retry (see the header): regular reference shapes, and the sliding points next to
        // the group free to slide. Its part holds the first's, so both are counted on it.
        std::vector<Id> wider = withSlidingNeighbours(group, tets, star, freedom, claimed, still);
        MapPart widerPart = partOf(wider, tets, star, reference, result, freedom, still, localOf, taken);
        restoreStill(wider, freedom, still);
        const ProgressCallback hold = [&](double) { return groupProgress(1.0); };
        Attempt second = attempt(widerPart, options, scale, ReferenceShapes::Regular, hold, report);
        ++report.retries;
        first.aborted = second.aborted;
        const Id firstInverted = countInverted(widerPart.tets, seenOn(widerPart, part, first.moved, localOf));
        if (second.inverted < firstInverted)
        {
          ++report.retriesKept;
          for (std::size_t v = 0; v < widerPart.points.size(); ++v)
          {
            claimed[widerPart.points[v]] = claimed[widerPart.points[v]] || isSliding(widerPart.freedom[v]);
          }
          part = std::move(widerPart);
          first.moved = std::move(second.moved);
          first.inverted = second.inverted;
          first.minDeterminant = second.minDeterminant;
        }
      }
      done += static_cast<Id>(group.size());
      report.minDeterminant = std::min(report.minDeterminant, first.minDeterminant);
      if (first.aborted)
      {
        report.error = "aborted";
        break;
      }
      // A group's result is kept only when it has fewer inverted tets (never worse than before).
      if (first.inverted < countInverted(part.tets, part.positions))
      {
        for (std::size_t v = 0; v < part.points.size(); ++v)
        {
          if (part.freedom[v].kind != PointFreedom::Fixed)
          {
            result[part.points[v]] = first.moved[v];
          }
        }
      }
    }
    ++report.regions;
    report.movedVertices = region.free;
    report.rings = region.whole ? 0 : rings;
    if (!report.error.empty())
    {
      break;
    }
    const Id after = countInverted(tets, result);
    if (after < report.invertedAfter)
    {
      positions.swap(result);
      report.invertedAfter = after;
    }
    if (region.whole || (options.maxRegions > 0 && report.regions >= options.maxRegions))
    {
      break;
    }
    rings *= 2;
  }
  report.minDeterminant = std::isfinite(report.minDeterminant) ? report.minDeterminant : 0.0;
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
