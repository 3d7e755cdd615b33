// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MapQuality.h"

#include "ExactPredicates.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace crossvol
{
namespace
{
Eigen::Matrix3d edgeMatrix(const std::vector<Vec3>& points, const Tet& t)
{
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 d = points[t[i + 1]] - points[t[0]];
    m.col(i) = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  return m;
}
} // namespace

MapQuality measureMap(const std::vector<Vec3>& source, const std::vector<Vec3>& mapped, const std::vector<Tet>& tets)
{
  MapQuality quality;
  quality.l2Stretch.assign(tets.size(), 0.0);
  quality.inverted.assign(tets.size(), 0);
  double sourceVolume = 0, mappedVolume = 0;
  for (const Tet& t : tets)
  {
    sourceVolume += std::abs(edgeMatrix(source, t).determinant()) / 6.0;
    mappedVolume += std::abs(edgeMatrix(mapped, t).determinant()) / 6.0;
  }
  // Equal volumes: the mapped solid scaled by (source / mapped)^(1/3).
  const double scale = mappedVolume > 0 ? std::cbrt(sourceVolume / mappedVolume) : 1.0;
  double weighted = 0, weight = 0;
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    const Tet& t = tets[k];
    const bool wasPositive = orientation(source[t[0]], source[t[1]], source[t[2]], source[t[3]]) > 0;
    const bool isPositive = orientation(mapped[t[0]], mapped[t[1]], mapped[t[2]], mapped[t[3]]) > 0;
    quality.inverted[k] = (wasPositive && !isPositive) ? 1 : 0;
    quality.invertedTets += quality.inverted[k];
    const Eigen::Matrix3d s = edgeMatrix(source, t);
    const double volume = std::abs(s.determinant()) / 6.0;
    if (volume == 0)
    {
      quality.l2Stretch[k] = std::numeric_limits<double>::infinity();
      continue;
    }
    const Eigen::Matrix3d jacobian = scale * edgeMatrix(mapped, t) * s.inverse();
    quality.l2Stretch[k] = jacobian.norm() / std::sqrt(3.0);
    if (!quality.inverted[k])
    {
      weighted += volume * quality.l2Stretch[k];
      weight += volume;
      quality.l2StretchMax = std::max(quality.l2StretchMax, quality.l2Stretch[k]);
    }
  }
  quality.l2StretchMean = weight > 0 ? weighted / weight : 0;
  return quality;
}
} // namespace crossvol
