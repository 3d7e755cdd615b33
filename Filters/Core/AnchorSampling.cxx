// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AnchorSampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
std::vector<Anchor> farthestPointAnchors(const SurfaceMesh& surface, size_t count, Id start)
{
  std::vector<Anchor> anchors;
  if (surface.points.empty())
  {
    return anchors;
  }
  count = std::min(count, surface.points.size());
  std::vector<double> nearest(surface.points.size(), std::numeric_limits<double>::infinity());
  Id next = std::clamp<Id>(start, 0, static_cast<Id>(surface.points.size()) - 1);
  for (size_t k = 0; k < count; ++k)
  {
    anchors.push_back({ static_cast<Id>(k), surface.points[next] });
    for (size_t i = 0; i < surface.points.size(); ++i)
    {
      nearest[i] = std::min(nearest[i], distance(surface.points[i], surface.points[next]));
    }
    next = static_cast<Id>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  }
  return anchors;
}

Vec3 Bend::operator()(const Vec3& p) const
{
  const double t = (p[0] - xMin) / (xMax - xMin);
  const double angle = maxAngle * t * t;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const Vec3 q{ p[0] - xMin, p[1], p[2] };
  return { xMin + c * q[0] - s * q[1], s * q[0] + c * q[1], q[2] };
}

Bend bendAcross(const SurfaceMesh& surface, double maxAngle)
{
  Bend bend;
  bend.xMin = std::numeric_limits<double>::infinity();
  bend.xMax = -bend.xMin;
  for (const Vec3& p : surface.points)
  {
    bend.xMin = std::min(bend.xMin, p[0]);
    bend.xMax = std::max(bend.xMax, p[0]);
  }
  bend.maxAngle = maxAngle;
  return bend;
}
} // namespace crossvol
