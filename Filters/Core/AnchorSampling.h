// SPDX-License-Identifier: AGPL-3.0-or-later
// Spreading anchors over a surface, and bending a shape into a deformed copy: the inputs of
// examples, tests and benchmarks (a model pair with corresponding anchors).
#pragma once

#include "AnchorSet.h"
#include "SurfaceMesh.h"

#include <vector>

namespace crossvol
{
/// Farthest-point sampling (Euclidean) of the surface's vertices, starting at vertex `start`:
/// ids 0..count-1; positions are exact surface vertices. Same as
/// Examples/Python/farthest_point_anchors.py.
std::vector<Anchor> farthestPointAnchors(const SurfaceMesh& surface, size_t count, Id start = 0);

/// A smooth bend: each point rotates about the z-parallel axis through (xMin, 0, 0) by
/// maxAngle * t^2 radians, t = (x - xMin) / (xMax - xMin) over the given x range. Points map to
/// points, so anchors on surface vertices stay on the bent surface's vertices.
struct Bend
{
  double xMin = 0;
  double xMax = 1;
  double maxAngle = 0.6;
  Vec3 operator()(const Vec3& p) const;
};

/// The bend spanning the surface's x range.
Bend bendAcross(const SurfaceMesh& surface, double maxAngle);
} // namespace crossvol
