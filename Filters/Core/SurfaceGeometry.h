// SPDX-License-Identifier: AGPL-3.0-or-later
// Small geometric helpers over triangle surfaces: bounding boxes, closest points, inside tests.
// Used to classify anchors against a surface before meshing.
#pragma once

#include "SurfaceMesh.h"

#include <string>

namespace crossvol
{
struct BoundingBox
{
  Vec3 min{ 0, 0, 0 };
  Vec3 max{ 0, 0, 0 };
  double diagonal() const { return distance(min, max); }
};

/// Bounding box of `points` (all zero when empty).
BoundingBox boundingBox(const std::vector<Vec3>& points);

/// The point of triangle (a, b, c) closest to p, with its barycentric coordinates (which are
/// exactly 0 on the sides and exactly 1 at a corner the closest point is, so callers can tell a
/// corner, a side and the interior apart).
struct TrianglePoint
{
  Vec3 point{ 0, 0, 0 };
  std::array<double, 3> barycentric{ 0, 0, 0 };
};
TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance from p to segment (a, b).
double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b);

/// The triangle of `surface` closest to p (brute force with bounding-box rejection: surfaces
/// here have thousands of triangles and there are tens of anchors).
struct SurfacePoint
{
  Id triangle = InvalidId;
  double distance = 0.0;
  TrianglePoint closest;
};
SurfacePoint closestPointOnSurface(const SurfaceMesh& surface, const Vec3& p);

/// Generalized winding number of a closed, consistently oriented surface around p: about +-1
/// inside (the sign follows the orientation), about 0 outside. Robust near the surface and
/// free of the degenerate cases of ray casting; O(triangles).
double windingNumber(const SurfaceMesh& surface, const Vec3& p);

/// Absolute volume enclosed by a closed, consistently oriented surface.
double enclosedVolume(const SurfaceMesh& surface);

/// "(x, y, z)" with %g, for messages.
std::string formatPoint(const Vec3& p);
} // namespace crossvol
