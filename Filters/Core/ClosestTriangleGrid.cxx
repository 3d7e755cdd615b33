// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ClosestTriangleGrid.h"

#include <algorithm>
#include <cmath>

namespace crossvol
{
ClosestTriangleGrid::ClosestTriangleGrid(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles,
  double bucketSize)
  : Points(points)
  , Triangles(triangles)
{
  if (triangles.empty())
  {
    Offsets.assign(2, 0);
    return;
  }
  std::vector<Vec3> used;
  double edges = 0;
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      used.push_back(points[t[k]]);
      edges += distance(points[t[k]], points[t[(k + 1) % 3]]);
    }
  }
  const BoundingBox box = boundingBox(used);
  Size = bucketSize > 0 ? bucketSize : 2 * edges / (3.0 * static_cast<double>(triangles.size()));
  // At most about 2M buckets, whatever the surface (a long thin one with tiny triangles).
  const double extent =
    std::max({ box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2], 1e-300 });
  Size = std::max(Size, extent / 128);
  if (!(Size > 0))
  {
    Size = 1;
  }
  Origin = box.min;
  // Far above the rounding of any coordinate here and of a bucket's corner (see visitBucket).
  double largest = 0;
  for (int d = 0; d < 3; ++d)
  {
    largest = std::max({ largest, std::abs(box.min[d]), std::abs(box.max[d]) });
  }
  Slack = 1e-9 * (largest + Size);
  for (int d = 0; d < 3; ++d)
  {
    Count[d] = std::max<long>(1, static_cast<long>(std::ceil((box.max[d] - box.min[d]) / Size)));
  }
  const long buckets = Count[0] * Count[1] * Count[2];
  std::vector<std::size_t> counts(static_cast<std::size_t>(buckets) + 1, 0);
  // Two passes over each triangle's overlapped buckets: count, then fill (CSR).
  const auto forEachBucket = [&](const Triangle& t, const auto& visit)
  {
    std::array<long, 3> low = bucketOf(points[t[0]]), high = low;
    for (int k = 1; k < 3; ++k)
    {
      const std::array<long, 3> b = bucketOf(points[t[k]]);
      for (int d = 0; d < 3; ++d)
      {
        low[d] = std::min(low[d], b[d]);
        high[d] = std::max(high[d], b[d]);
      }
    }
    for (long k = low[2]; k <= high[2]; ++k)
    {
      for (long j = low[1]; j <= high[1]; ++j)
      {
        for (long i = low[0]; i <= high[0]; ++i)
        {
          visit((k * Count[1] + j) * Count[0] + i);
        }
      }
    }
  };
  for (const Triangle& t : triangles)
  {
    forEachBucket(t, [&](long b) { ++counts[static_cast<std::size_t>(b) + 1]; });
  }
  for (std::size_t b = 1; b < counts.size(); ++b)
  {
    counts[b] += counts[b - 1];
  }
  Offsets = counts;
  TriangleBoxes.reserve(triangles.size());
  for (const Triangle& t : triangles)
  {
    BoundingBox b{ points[t[0]], points[t[0]] };
    for (int k = 1; k < 3; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        b.min[d] = std::min(b.min[d], points[t[k]][d]);
        b.max[d] = std::max(b.max[d], points[t[k]][d]);
      }
    }
    TriangleBoxes.push_back(b);
  }
  Entries.resize(Offsets.back());
  for (Id t = 0; t < static_cast<Id>(triangles.size()); ++t)
  {
    forEachBucket(
      triangles[t], [&](long b) { Entries[counts[static_cast<std::size_t>(b)]++] = t; });
  }
}

namespace
{
/// Squared distance from p to the axis-aligned box [low, high] (0 inside).
double boxDistance2(const Vec3& p, const Vec3& low, const Vec3& high)
{
  double d2 = 0;
  for (int d = 0; d < 3; ++d)
  {
    const double gap = p[d] < low[d] ? low[d] - p[d] : p[d] > high[d] ? p[d] - high[d] : 0.0;
    d2 += gap * gap;
  }
  return d2;
}
} // namespace

std::array<long, 3> ClosestTriangleGrid::bucketOf(const Vec3& p) const
{
  std::array<long, 3> b{};
  for (int d = 0; d < 3; ++d)
  {
    const double x = std::floor((p[d] - Origin[d]) / Size);
    b[d] = std::clamp<long>(static_cast<long>(std::clamp(x, -1.0, 1e9)), 0, Count[d] - 1);
  }
  return b;
}

double ClosestTriangleGrid::skipReach2(const Closest& best) const
{
  const double reach = std::sqrt(best.distance2) + Slack;
  return reach * reach;
}

void ClosestTriangleGrid::visitBucket(long i, long j, long k, const Vec3& p, Closest& best) const
{
  // A triangle's closest point to p lies in its bounding box and so in one of the buckets the
  // triangle is listed in, at least that bucket's box distance from p: a bucket, or a
  // triangle, whose box is farther than the best so far holds nothing nearer, nor a tie. In
  // floating point a vertex's bucket (floor) and the bucket's box (Origin + i Size) can
  // disagree by a rounding, and so can a computed closest point and its triangle's box: only
  // boxes farther than the best by more than Slack are skipped.
  double reach2 = best.triangle != InvalidId ? skipReach2(best) : 0.0; // again on a new best
  const auto beyondBest = [&](const Vec3& low, const Vec3& high)
  { return best.triangle != InvalidId && boxDistance2(p, low, high) > reach2; };
  const Vec3 low{ Origin[0] + i * Size, Origin[1] + j * Size, Origin[2] + k * Size };
  if (beyondBest(low, low + Vec3{ Size, Size, Size }))
  {
    return;
  }
  const std::size_t b = static_cast<std::size_t>((k * Count[1] + j) * Count[0] + i);
  for (std::size_t e = Offsets[b]; e < Offsets[b + 1]; ++e)
  {
    const Id t = Entries[e];
    if (t == best.triangle)
    {
      continue;
    }
    if (beyondBest(TriangleBoxes[t].min, TriangleBoxes[t].max))
    {
      continue;
    }
    const Triangle& v = Triangles[t];
    const TrianglePoint q = closestPointOnTriangle(p, Points[v[0]], Points[v[1]], Points[v[2]]);
    const Vec3 d = q.point - p;
    const double d2 = dot(d, d);
    if (!std::isfinite(d2))
    {
      continue; // a degenerate triangle's NaN must not become the best
    }
    // Ties go to the lower triangle id, so the result does not depend on the visiting order.
    if (best.triangle == InvalidId || d2 < best.distance2 ||
        (d2 == best.distance2 && t < best.triangle))
    {
      best.triangle = t;
      best.onTriangle = q;
      best.distance2 = d2;
      reach2 = skipReach2(best);
    }
  }
}

ClosestTriangleGrid::Closest ClosestTriangleGrid::closest(const Vec3& p) const
{
  Closest best;
  if (Triangles.empty() || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    return best;
  }
  const std::array<long, 3> c = bucketOf(p);
  // Distance from p to the grid's box (0 inside): a point outside is at least that far from
  // every bucket, and ring r's buckets are at least (r - 1) buckets beyond p's own.
  const Vec3 gridEnd{
    Origin[0] + Count[0] * Size, Origin[1] + Count[1] * Size, Origin[2] + Count[2] * Size
  };
  const double outside2 = boxDistance2(p, Origin, gridEnd);
  const long rings = std::max({ Count[0], Count[1], Count[2] });
  for (long r = 0; r <= rings; ++r)
  {
    // Every bucket of ring r and beyond is at least r - 1 bucket widths from p along some axis
    // (p lies in, or is clamped to, bucket c), beyond p's distance to the grid's box.
    if (best.triangle != InvalidId)
    {
      // With the skip tests' rounding allowance (visitBucket).
      const double bound = r > 0 ? (r - 1) * Size : 0.0;
      if (bound * bound + outside2 > skipReach2(best))
      {
        break;
      }
    }
    // Ring r clipped to the grid: where j or k is on the ring every i, else only its two ends.
    const long k0 = std::max(0L, c[2] - r), k1 = std::min(Count[2] - 1, c[2] + r);
    const long j0 = std::max(0L, c[1] - r), j1 = std::min(Count[1] - 1, c[1] + r);
    const long i0 = std::max(0L, c[0] - r), i1 = std::min(Count[0] - 1, c[0] + r);
    for (long k = k0; k <= k1; ++k)
    {
      for (long j = j0; j <= j1; ++j)
      {
        if (std::abs(j - c[1]) == r || std::abs(k - c[2]) == r)
        {
          for (long i = i0; i <= i1; ++i)
          {
            visitBucket(i, j, k, p, best);
          }
          continue;
        }
        if (c[0] - r >= 0)
        {
          visitBucket(c[0] - r, j, k, p, best);
        }
        if (c[0] + r < Count[0])
        {
          visitBucket(c[0] + r, j, k, p, best);
        }
      }
    }
  }
  return best;
}
} // namespace crossvol
