// SPDX-License-Identifier: AGPL-3.0-or-later
// The triangle of a fixed surface closest to a query point, by a uniform grid of buckets
// (each triangle in every bucket its bounding box overlaps) searched in rings around the
// point's bucket until no nearer triangle can be left. Exact: the same closest distance as
// trying every triangle (tested against brute force).
//
// Why not VTK's locator: the warp's untangling projects its sliding surface points onto the
// target surface after every trial step (TargetSolid::closestBoundaryPoint). On the hand with
// 21 anchors into its bent copy that was 722,027 queries of vtkCellLocator::FindClosestPoint
// on a 33k-triangle surface, about 36 us each: 26 of the untangling's 30 s of local sweeps
// (perf, a counting build; 2026-12-24). A query here visits the triangles of a few buckets.
// Measured with crossvol map (the hand into its bent copy, 287,900 tets): the composed warp's
// sweeps 1.3 ms each instead of 4.6 ms (7,792 sweeps and 73 kicks in 10.1 s, then two Garanzha
// regions), map stage 39.0 -> 19.8 s; without stretching 31.5 -> 8.2 s (0 left after 24 kicks,
// no region); 0 inverted in both, boundary fit 1.1e-16. The closest points agree with VTK's
// up to rounding and ties (which triangle of a shared side), and that alone sends the
// untangling's chaotic sweeps elsewhere (Filters/Core/LocalUntangling.h). The thin-plate
// spline's figures stayed the same, its stage 1.8 -> 1.4 s.
// A bucket, and a triangle, whose bounding box is farther from the query than the best
// triangle so far is skipped (2026-12-24): a surface point near the surface found its triangle
// in its own bucket and then tried every triangle of the 26 around it. The same warp bit for
// bit on that pair, its sweeps and kicks 10.2 -> 4.7 s, map stage 20.0 -> 14.0 s. The skip
// tests (and the rings' end) allow a slack of 1e-9 of the largest coordinate plus a bucket:
// a vertex's floor bucket and the bucket's computed box can disagree by a rounding, and a
// review's probe lost a tie to the higher id without it.
#pragma once

#include "SurfaceGeometry.h"

#include <vector>

namespace crossvol
{
class ClosestTriangleGrid
{
public:
  /// Buckets about `bucketSize` wide over the triangles' bounding box (0: twice the mean edge).
  ClosestTriangleGrid(const std::vector<Vec3>& points,
    const std::vector<Triangle>& triangles,
    double bucketSize = 0);

  struct Closest
  {
    Id triangle = InvalidId; ///< InvalidId when there are no triangles
    TrianglePoint onTriangle;
    double distance2 = 0;
  };
  /// The closest triangle to p and its point there (none for a non-finite p). Thread-safe (no
  /// scratch state). The grid keeps references to `points` and `triangles`: they must outlive it.
  Closest closest(const Vec3& p) const;

private:
  std::array<long, 3> bucketOf(const Vec3& p) const;
  void visitBucket(long i, long j, long k, const Vec3& p, Closest& best) const;
  /// The squared distance beyond which a box holds nothing as near as `best` (with Slack).
  double skipReach2(const Closest& best) const;

  const std::vector<Vec3>& Points;
  const std::vector<Triangle>& Triangles;
  Vec3 Origin{ 0, 0, 0 };
  double Size = 1;
  double Slack = 0; ///< rounding allowance of the skip tests (visitBucket)
  std::array<long, 3> Count{ 1, 1, 1 };
  std::vector<std::size_t> Offsets; ///< per bucket (x fastest), into Entries (one large triangle
                                    ///< can fill every bucket: not Id)
  std::vector<Id> Entries; ///< triangle ids
  std::vector<BoundingBox> TriangleBoxes; ///< per triangle, to skip the far ones cheaply
};
} // namespace crossvol
