// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeshQuality.h"

#include "ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
double dihedralAngleDegrees(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  // Angle between the projections of c and d onto the plane orthogonal to the edge (a, b).
  const Vec3 axis = b - a;
  const double axisLength2 = dot(axis, axis);
  auto project = [&](const Vec3& p) {
    const Vec3 v = p - a;
    return v - (dot(v, axis) / axisLength2) * axis;
  };
  const Vec3 u = project(c);
  const Vec3 w = project(d);
  const double cosine = dot(u, w) / (norm(u) * norm(w));
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI;
}

double shapeQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 edges[6] = { b - a, c - a, d - a, c - b, d - b, d - c };
  double sum = 0;
  for (const Vec3& e : edges)
  {
    sum += dot(e, e);
  }
  const double rms = std::sqrt(sum / 6.0);
  const double volume = dot(cross(b - a, c - a), d - a) / 6.0;
  return rms > 0 ? 6.0 * std::sqrt(2.0) * volume / (rms * rms * rms) : 0.0;
}

MeshQualityReport measureQuality(const TetMesh& mesh)
{
  MeshQualityReport report;
  report.tets = mesh.numberOfTets();
  report.minDihedralDegrees = std::numeric_limits<double>::infinity();
  report.maxDihedralDegrees = 0;
  for (const Tet& t : mesh.tets())
  {
    const Vec3* p[4] = { &mesh.point(t[0]), &mesh.point(t[1]), &mesh.point(t[2]), &mesh.point(t[3]) };
    if (orientation(*p[0], *p[1], *p[2], *p[3]) <= 0)
    {
      ++report.nonPositiveTets;
    }
    report.volume += signedVolume(*p[0], *p[1], *p[2], *p[3]);
    for (const auto& edge : TetEdgeVertices)
    {
      // The two vertices not on the edge span its two faces.
      int others[2];
      int k = 0;
      for (int v = 0; v < 4; ++v)
      {
        if (v != edge[0] && v != edge[1])
        {
          others[k++] = v;
        }
      }
      const double angle = dihedralAngleDegrees(*p[edge[0]], *p[edge[1]], *p[others[0]], *p[others[1]]);
      report.minDihedralDegrees = std::min(report.minDihedralDegrees, angle);
      report.maxDihedralDegrees = std::max(report.maxDihedralDegrees, angle);
    }
  }
  if (report.tets == 0)
  {
    report.minDihedralDegrees = 0;
  }
  return report;
}
} // namespace crossvol
