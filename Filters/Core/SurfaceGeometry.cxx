// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SurfaceGeometry.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace crossvol
{
BoundingBox boundingBox(const std::vector<Vec3>& points)
{
  BoundingBox box;
  if (points.empty())
  {
    return box;
  }
  box.min = box.max = points[0];
  for (const Vec3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      box.min[k] = std::min(box.min[k], p[k]);
      box.max[k] = std::max(box.max[k], p[k]);
    }
  }
  return box;
}

TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  // Ericson, Real-Time Collision Detection, 5.1.5: find the Voronoi region of p among the
  // triangle's corners, sides and interior. Corner and side regions return exact zeros.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return { a, { 1, 0, 0 } };
  }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return { b, { 0, 1, 0 } };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return { a + v * ab, { 1 - v, v, 0 } };
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return { c, { 0, 0, 1 } };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return { a + w * ac, { 1 - w, 0, w } };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { b + w * (c - b), { 0, 1 - w, w } };
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return { a + v * ab + w * ac, { 1 - v - w, v, w } };
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

namespace
{
/// Distance from p to the bounding box of the triangle: a lower bound of its distance to the
/// triangle, cheap enough to skip most triangles.
double distanceToTriangleBox(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  double d2 = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double lo = std::min({ a[k], b[k], c[k] }), hi = std::max({ a[k], b[k], c[k] });
    const double gap = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0.0);
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}
} // namespace

SurfacePoint closestPointOnSurface(const SurfaceMesh& surface, const Vec3& p)
{
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (Id t = 0; t < static_cast<Id>(surface.triangles.size()); ++t)
  {
    const Triangle& tri = surface.triangles[t];
    const Vec3 &a = surface.points[tri[0]], &b = surface.points[tri[1]],
               &c = surface.points[tri[2]];
    if (distanceToTriangleBox(p, a, b, c) >= best.distance)
    {
      continue;
    }
    const TrianglePoint closest = closestPointOnTriangle(p, a, b, c);
    const double d = distance(p, closest.point);
    if (d < best.distance)
    {
      best = { t, d, closest };
    }
  }
  return best;
}

double windingNumber(const SurfaceMesh& surface, const Vec3& p)
{
  // Sum of the signed solid angles of the triangles seen from p (Van Oosterom and Strackee 1983),
  // divided by 4 pi.
  double total = 0;
  for (const Triangle& tri : surface.triangles)
  {
    const Vec3 a = surface.points[tri[0]] - p, b = surface.points[tri[1]] - p,
               c = surface.points[tri[2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double numerator = dot(a, cross(b, c));
    const double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  constexpr double Pi = 3.14159265358979323846;
  return total / (4.0 * Pi);
}

double enclosedVolume(const SurfaceMesh& surface)
{
  double sixTimesVolume = 0;
  for (const Triangle& tri : surface.triangles)
  {
    sixTimesVolume +=
      dot(surface.points[tri[0]], cross(surface.points[tri[1]], surface.points[tri[2]]));
  }
  return std::fabs(sixTimesVolume) / 6.0;
}

std::string formatPoint(const Vec3& p)
{
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%g, %g, %g)", p[0], p[1], p[2]);
  return buffer;
}
} // namespace crossvol
