// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LocalUntangling.h"

#include "ExactPredicates.h"
#include "IndependentPoints.h"
#include "MaxMinProgram.h"
#include "Stopwatch.h"
#include "TetStars.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace crossvol
{
namespace
{
/// A step never ends closer than this to another point of the star (over the mean distance).
constexpr double CollapseGap = 1e-3;
/// Halvings of a step that ends too close or, projected, no better (then it is dropped).
constexpr int MaxStepHalvings = 10;

bool isInverted(const Tet& t, const std::vector<Vec3>& p)
{
  return orientation(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0;
}

Vec3 normalized(const Vec3& a)
{
  return (1.0 / std::sqrt(dot(a, a))) * a;
}

/// An orthonormal basis of the directions a point may move in; its size is the unknowns.
std::vector<Vec3> directionsOf(const PointFreedom& freedom)
{
  switch (freedom.kind)
  {
    case PointFreedom::Fixed:
      return {};
    case PointFreedom::Line:
      return { normalized(freedom.axis) };
    case PointFreedom::Plane:
    case PointFreedom::Surface:
    {
      const Vec3 n = normalized(freedom.axis);
      // Any unit vector not parallel to n, then Gram-Schmidt.
      const Vec3 seed = std::abs(n[0]) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
      const Vec3 u = normalized(seed - dot(seed, n) * n);
      return { u, cross(n, u) };
    }
    case PointFreedom::Free:
    default:
      return { Vec3{ 1, 0, 0 }, Vec3{ 0, 1, 0 }, Vec3{ 0, 0, 1 } };
  }
}

/// 6 x the signed volume of tet t as an affine function of the position x of its vertex at
/// `slot`: dot(gradient, x - base).
struct VolumeFunction
{
  Vec3 gradient;
  Vec3 base;
};

VolumeFunction volumeOf(const Tet& t, int slot, const std::vector<Vec3>& p)
{
  // V(q0, q1, q2, q3) = (q3 - q0) . ((q1 - q0) x (q2 - q0)) / 6 is affine in q3; moving the
  // vertex to slot 3 by one swap flips the sign (no swap when it is there already).
  std::array<Vec3, 4> q{ p[t[0]], p[t[1]], p[t[2]], p[t[3]] };
  std::swap(q[slot], q[3]);
  const double sign = slot == 3 ? 1.0 : -1.0;
  return { sign * cross(q[1] - q[0], q[2] - q[0]), q[0] };
}

/// Where v is among t's four points.
int slotOf(const Tet& t, Id v)
{
  int slot = 0;
  while (t[slot] != v)
  {
    ++slot;
  }
  return slot;
}

/// What a step at v needs to know about its star.
struct Star
{
  Vec3 x0;                 ///< v's position
  std::vector<Id> around;  ///< the star's other points
  double meanDistance = 0; ///< from x0 to them
  double nearestDistance = std::numeric_limits<double>::infinity(); ///< to the nearest apart
  double current = 0;      ///< 6 x the smallest volume now
  /// Per star tet (in the star's order): its volume as an affine function of v's position. The
  /// other points stay put during a step (a parallel sweep's colour class shares no tet), so
  /// they are set up once per step, not per trial position.
  std::vector<VolumeFunction> volumes;
};

/// 6 x the smallest signed volume of the star with its point at x.
double smallestStarVolume(const Star& star, const Vec3& x)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (const VolumeFunction& f : star.volumes)
  {
    smallest = std::min(smallest, dot(f.gradient, x - f.base));
  }
  return smallest;
}

/// Fills `star` for point v (its vectors are reused by the caller across steps).
void starOf(Id v,
  const std::vector<Tet>& tets,
  const TetStars& stars,
  const std::vector<Vec3>& positions,
  Star& star)
{
  star.x0 = positions[v];
  star.around.clear();
  star.volumes.clear();
  star.meanDistance = 0;
  star.nearestDistance = std::numeric_limits<double>::infinity();
  for (Id i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
  {
    const Tet& t = tets[stars.Tets[i]];
    star.volumes.push_back(volumeOf(t, slotOf(t, v), positions));
    for (Id u : t)
    {
      if (u != v)
      {
        star.around.push_back(u);
      }
    }
  }
  std::sort(star.around.begin(), star.around.end());
  star.around.erase(std::unique(star.around.begin(), star.around.end()), star.around.end());
  for (Id u : star.around)
  {
    const double d = norm(positions[u] - star.x0);
    star.meanDistance += d / static_cast<double>(star.around.size());
    // Coincident points (a dead end a kick must be able to leave) do not count.
    star.nearestDistance = d > 0 ? std::min(star.nearestDistance, d) : star.nearestDistance;
  }
  star.current = smallestStarVolume(star, star.x0);
}

/// The max-min step of the star's point in the span of `directions` within its box (none when
/// it is no better), then shortened (halved, at most MaxStepHalvings times) until it ends off
/// every other point of the star and, projected by `project`, still raises the smallest volume
/// (see the header). Returns whether it found one: `x` and `value` (6 x the new smallest volume).
bool candidateStep(const Star& star,
  const std::vector<Vec3>& directions,
  double box,
  const SurfaceProjection* project,
  const std::vector<Vec3>& positions,
  Vec3& x,
  double& value)
{
  const double h = box * star.meanDistance;
  const int k = static_cast<int>(directions.size());
  thread_local std::vector<MaxMinRow> rows; // scratch, reused across steps on this thread
  rows.clear();
  for (const VolumeFunction& f : star.volumes)
  {
    MaxMinRow row;
    for (int j = 0; j < k; ++j)
    {
      row.a[j] = h * dot(f.gradient, directions[j]);
    }
    row.b = dot(f.gradient, star.x0 - f.base);
    rows.push_back(row);
  }
  const MaxMinResult best = maximizeMinimum(rows, k);
  if (!best.ok || !(best.value > star.current))
  {
    return false;
  }
  Vec3 step{ 0, 0, 0 };
  for (int j = 0; j < k; ++j)
  {
    step = step + (h * best.s[j]) * directions[j];
  }
  const double gap = CollapseGap * star.meanDistance;
  const auto nearest = [&](const Vec3& y)
  {
    double closest = std::numeric_limits<double>::infinity();
    for (Id u : star.around)
    {
      closest = std::min(closest, norm(positions[u] - y));
    }
    return closest;
  };
  const bool apartBefore = nearest(star.x0) > gap;
  thread_local std::vector<Vec3> unused; // the projection's normals, not needed here
  for (int halving = 0; halving <= MaxStepHalvings; ++halving, step = 0.5 * step)
  {
    x = project ? (*project)(star.x0 + step, unused) : star.x0 + step;
    if (apartBefore && !(nearest(x) > gap))
    {
      continue;
    }
    // Without the projection any shorter step raises it too: the smallest volume is concave.
    value = smallestStarVolume(star, x);
    if (value > star.current)
    {
      return true;
    }
  }
  return false;
}

/// One local step at v: the max-min position in its box, or v's own when that is no better.
/// A Surface point (`project` set) tries the plane of each normal the projection gives at its
/// position (inside a triangle its plane; at a side or corner each triangle's there and their
/// mean), each step projected onto the surface, and takes the best. Returns whether v moved.
bool step(Id v,
  const std::vector<Tet>& tets,
  const TetStars& stars,
  const std::vector<Vec3>& directions,
  double box,
  const SurfaceProjection* project,
  std::vector<Vec3>& positions)
{
  thread_local Star star; // scratch, reused across steps on this thread
  starOf(v, tets, stars, positions, star);
  if (!(star.meanDistance > 0))
  {
    return false;
  }
  Vec3 x{ 0, 0, 0 }, bestX{ 0, 0, 0 };
  double value = 0, bestValue = -std::numeric_limits<double>::infinity();
  bool moved = false;
  if (!project)
  {
    moved = candidateStep(star, directions, box, nullptr, positions, bestX, bestValue);
  }
  else
  {
    thread_local std::vector<Vec3> normals; // reused, as the star
    (*project)(star.x0, normals);
    for (const Vec3& normal : normals)
    {
      if (dot(normal, normal) > 0 &&
          candidateStep(star,
            directionsOf({ PointFreedom::Surface, normal }),
            box,
            project,
            positions,
            x,
            value) &&
          value > bestValue)
      {
        moved = true;
        bestX = x;
        bestValue = value;
      }
    }
  }
  if (moved)
  {
    positions[v] = bestX;
  }
  return moved;
}
/// A uniform number in [-1, 1) from `random` (the same sequence on every platform, unlike
/// std::uniform_real_distribution).
double uniformSigned(std::mt19937& random)
{
  return (static_cast<double>(random()) + 0.5) / 2147483648.0 - 1.0;
}

/// The movable points of the tets `invertedTets`, ascending and each once: what a sweep steps
/// and a kick shifts. `mark` is scratch, all 0 on entry and on return.
std::vector<Id> movablePointsOf(const std::vector<Id>& invertedTets,
  const std::vector<Tet>& tets,
  const std::vector<std::vector<Vec3>>& directions,
  std::vector<char>& mark)
{
  std::vector<Id> points;
  for (Id t : invertedTets)
  {
    for (Id v : tets[t])
    {
      if (!directions[v].empty() && !mark[v])
      {
        mark[v] = 1;
        points.push_back(v);
      }
    }
  }
  for (Id v : points)
  {
    mark[v] = 0;
  }
  std::sort(points.begin(), points.end());
  return points;
}

/// A kick (see the header): shifts each of `points` at random, each coordinate by up to `size`
/// times its mean distance to its star but at most `nearestShare` of its distance to the
/// nearest point of its star; sliding points within their line or plane, surface points in the
/// tangent plane of their first normal and then onto the surface.
void kick(const std::vector<Id>& points,
  const std::vector<Tet>& tets,
  const TetStars& stars,
  const std::vector<std::vector<Vec3>>& directions,
  const std::vector<PointFreedom>& freedom,
  const SurfaceProjection& surface,
  double size,
  double nearestShare,
  std::mt19937& random,
  std::vector<Vec3>& positions)
{
  std::vector<Vec3> normals;
  for (Id v : points)
  {
    Star star;
    starOf(v, tets, stars, positions, star);
    const double reach = std::min(size * star.meanDistance, nearestShare * star.nearestDistance);
    Vec3 shift{ 0, 0, 0 };
    for (const Vec3& direction : directions[v])
    {
      shift = shift + (reach * uniformSigned(random)) * direction;
    }
    if (freedom[v].kind != PointFreedom::Surface)
    {
      positions[v] = positions[v] + shift;
      continue;
    }
    // In the tangent plane at the point's current place (its freedom's axis is the normal at
    // its input position), then onto the surface.
    surface(positions[v], normals);
    const Vec3 n = !normals.empty() && dot(normals[0], normals[0]) > 0
                     ? normalized(normals[0])
                     : normalized(freedom[v].axis);
    positions[v] = surface(positions[v] + shift - dot(shift, n) * n, normals);
  }
}
} // namespace

LocalUntanglingReport untangleLocally(const std::vector<Tet>& tets,
  std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom,
  const LocalUntanglingOptions& options,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  LocalUntanglingReport report;
  if (freedom.size() != positions.size())
  {
    report.error = "the positions (" + std::to_string(positions.size()) + ") and freedoms (" +
      std::to_string(freedom.size()) + ") differ in size";
    return report;
  }
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    if (!std::isfinite(positions[v][0] + positions[v][1] + positions[v][2]))
    {
      report.error = "point " + std::to_string(v) + " has a non-finite position";
      return report;
    }
  }
  if (!(options.kickSize >= 0) || !(options.kickNearestShare >= 0))
  {
    report.error = "the kick size and nearest share must not be negative";
    return report;
  }
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    for (Id v : tets[k])
    {
      if (v < 0 || static_cast<std::size_t>(v) >= positions.size())
      {
        report.error = "tet " + std::to_string(k) + " has point " + std::to_string(v) + ", out of range";
        return report;
      }
    }
  }
  for (std::size_t v = 0; v < freedom.size(); ++v)
  {
    if (freedom[v].kind == PointFreedom::Surface &&
        (!options.surface || !(dot(freedom[v].axis, freedom[v].axis) > 0)))
    {
      report.error = "point " + std::to_string(v) +
                     (options.surface ? " slides on a surface with a zero normal"
                                      : " slides on a surface but no projection is given");
      return report;
    }
  }
  const TetStars stars(tets, positions.size());
  std::vector<std::vector<Vec3>> directions(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    directions[v] = directionsOf(freedom[v]);
  }
  std::vector<char> inverted(tets.size(), 0);
  std::vector<Id> invertedTets;
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    inverted[t] = isInverted(tets[t], positions) ? 1 : 0;
    if (inverted[t])
    {
      invertedTets.push_back(static_cast<Id>(t));
    }
  }
  Id count = static_cast<Id>(invertedTets.size());
  report.invertedBefore = count;
  Id bestCount = count;
  std::vector<Vec3> best = positions;
  int lastBest = 0;   // the sweep of the latest new best
  int roundStart = 0; // the sweep the current round (the first, or a kick's) started after
  int keptKick = 0;   // the latest kick whose round found a new best
  // A kick's round: the fewest inverted tets it has had, and the sweep that reached them.
  Id roundLeast = count;
  int roundLastLeast = 0;

  std::mt19937 random(options.kickSeed);
  const double sweepBound =
    static_cast<double>(options.maxSweeps) * (1 + std::max(options.kicks, 0));
  std::vector<char> active(positions.size(), 0);
  std::vector<char> listed(tets.size(), 0);
  // The parallel sweeps' scratch (IndependentPoints.h).
  const std::size_t threads = threadsToUse(options.threads);
  std::vector<int> colour(positions.size(), -1);
  std::vector<char> moved(positions.size(), 0);
  // The inverted tets are among `touched`: the list is rebuilt from it.
  const auto listInverted = [&](const std::vector<Id>& touched)
  {
    invertedTets.clear();
    for (Id t : touched)
    {
      if (inverted[t] && !listed[t])
      {
        listed[t] = 1;
        invertedTets.push_back(t);
      }
    }
    for (Id t : invertedTets)
    {
      listed[t] = 0;
    }
  };
  // Recounts the tets around point v after it moved; they join `touched`.
  const auto recountAround = [&](Id v, std::vector<Id>& touched)
  {
    for (Id i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
    {
      const Id t = stars.Tets[i];
      const char now = isInverted(tets[t], positions) ? 1 : 0;
      count += now - inverted[t];
      inverted[t] = now;
      touched.push_back(t);
    }
  };
  while (count > 0)
  {
    const int inRound = report.sweeps - roundStart;
    const bool roundAtItsBound =
      inRound >= options.maxSweeps ||
      report.sweeps - std::max(lastBest, roundStart) >= options.stallSweeps;
    const bool roundStalledOnItself = options.roundStallSweeps > 0 && report.kicks > 0 &&
                                      report.sweeps - roundLastLeast >= options.roundStallSweeps;
    if (roundAtItsBound || roundStalledOnItself)
    {
      report.roundsCutShort += roundAtItsBound ? 0 : 1;
      if (report.kicks >= options.kicks)
      {
        break;
      }
      // A kick from the best positions (see the header): back to them, then the shift.
      ++report.kicks;
      std::vector<Id> touched = invertedTets;
      for (std::size_t v = 0; v < positions.size(); ++v)
      {
        if (!(positions[v] == best[v]))
        {
          positions[v] = best[v];
          recountAround(static_cast<Id>(v), touched);
        }
      }
      listInverted(touched);
      const std::vector<Id> shifted = movablePointsOf(invertedTets, tets, directions, active);
      kick(shifted,
        tets,
        stars,
        directions,
        freedom,
        options.surface,
        options.kickSize,
        // Gentle and plain kicks by turns (see the header): the first, third, ... kick is capped
        // by the nearest point's distance.
        report.kicks % 2 == 1 ? options.kickNearestShare : std::numeric_limits<double>::infinity(),
        random,
        positions);
      touched = invertedTets;
      for (Id v : shifted)
      {
        recountAround(v, touched);
      }
      listInverted(touched);
      roundStart = report.sweeps;
      roundLeast = count;
      roundLastLeast = report.sweeps;
      continue;
    }
    if (progress && !progress(static_cast<double>(report.sweeps) / sweepBound))
    {
      report.aborted = true;
      break;
    }
    ++report.sweeps;
    // This sweep's vertices: the movable ones of the inverted tets, in id order.
    const std::vector<Id> sweep = movablePointsOf(invertedTets, tets, directions, active);
    std::vector<Id> touched = invertedTets;
    const auto stepOne = [&](Id v)
    {
      const bool onSurface = freedom[v].kind == PointFreedom::Surface;
      return step(v,
        tets,
        stars,
        directions[v],
        options.box,
        onSurface ? &options.surface : nullptr,
        positions);
    };
    // The moved points' tets are recounted after their steps (a step reads positions only).
    const auto recountMoved = [&](const std::vector<Id>& points)
    {
      for (Id v : points)
      {
        if (moved[v])
        {
          moved[v] = 0;
          ++report.steps;
          recountAround(v, touched);
        }
      }
    };
    if (static_cast<Id>(sweep.size()) < ParallelSweepPoints)
    {
      for (Id v : sweep)
      {
        moved[v] = stepOne(v) ? 1 : 0;
      }
      recountMoved(sweep);
    }
    else
    {
      // One colour class after the other (IndependentPoints.h); the projection onto the target
      // surface need not be thread-safe (SurfaceProjection, Untangling.h), so a class's Surface
      // points step on this thread after its other points.
      for (const std::vector<Id>& group : independentClasses(sweep, tets, stars, colour))
      {
        std::vector<Id> inside, onSurface;
        for (Id v : group)
        {
          (freedom[v].kind == PointFreedom::Surface ? onSurface : inside).push_back(v);
        }
        forEachPoint(inside,
          threads,
          [&](Id v) -> std::pair<Id, Id>
          {
            moved[v] = stepOne(v) ? 1 : 0;
            return { 0, 0 };
          });
        for (Id v : onSurface)
        {
          moved[v] = stepOne(v) ? 1 : 0;
        }
        recountMoved(group);
      }
    }
    listInverted(touched);
    if (count < roundLeast)
    {
      roundLeast = count;
      roundLastLeast = report.sweeps;
    }
    if (count < bestCount)
    {
      // A kick is kept when its round finds a new best (counted once per round).
      report.kicksKept += report.kicks > keptKick ? 1 : 0;
      keptKick = report.kicks;
      bestCount = count;
      // A new best is the round's progress too (a kick may have started it below the best).
      roundLeast = std::min(roundLeast, count);
      roundLastLeast = report.sweeps;
      best = positions;
      lastBest = report.sweeps;
    }
  }
  if (bestCount < count)
  {
    positions.swap(best);
  }
  report.invertedAfter = std::min(bestCount, count);
  report.seconds = watch.seconds();
  return report;
}
} // namespace crossvol
