// SPDX-License-Identifier: AGPL-3.0-or-later
// Gauss-Seidel sweeps on two threads: a sweep's points in colour classes whose points share no
// tet, so that the points of one class can move at the same time (each step reads only its own
// star, which no other point of its class is in). Used by the local shape sweeps
// (LocalShapeImprovement.h) and the local untangling sweeps (LocalUntangling.h).
//
// Decisions:
// - Greedy colouring in the order the points are given: the classes, and so a sweep's result,
//   do not depend on the thread count (the sweeps' tests check that).
// - Threads per class only where a class has enough points to pay for starting them (64 per
//   thread, forEachPoint): a small sweep runs on the calling thread alone.
#pragma once

#include "MachineThreads.h"
#include "TetStars.h"
#include "Types.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace crossvol
{
/// `points` in colour classes (see above), each in the order given. `colour` is scratch, one
/// entry per point of the mesh, all -1 on entry and on return.
std::vector<std::vector<Id>> independentClasses(const std::vector<Id>& points,
  const std::vector<Tet>& tets,
  const TetStars& star,
  std::vector<int>& colour);

/// Runs visitOne(v) for every point of `points` on up to `threads` threads (one thread per 64
/// points at most); returns the sum of its results. visitOne must only write what belongs to v.
template<typename Visitor>
std::pair<Id, Id> forEachPoint(const std::vector<Id>& points,
  std::size_t threads,
  const Visitor& visitOne)
{
  threads = std::max<std::size_t>(1, std::min(threads, points.size() / 64 + 1));
  std::vector<std::pair<Id, Id>> sums(threads, { 0, 0 });
  runInParts(threads,
    [&](std::size_t part, std::size_t parts)
    {
      for (std::size_t i = part; i < points.size(); i += parts)
      {
        const std::pair<Id, Id> r = visitOne(points[i]);
        sums[part].first += r.first;
        sums[part].second += r.second;
      }
    });
  std::pair<Id, Id> total{ 0, 0 };
  for (const auto& sum : sums)
  {
    total.first += sum.first;
    total.second += sum.second;
  }
  return total;
}
} // namespace crossvol
