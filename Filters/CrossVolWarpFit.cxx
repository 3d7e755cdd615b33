// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolWarpFit.h"

#include <vtkCellArray.h>
#include <vtkCellLocator.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace crossvol::vtkbridge
{
double boundingBoxDiagonal(const TetMesh& mesh)
{
  Vec3 low{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  Vec3 high = -1.0 * low;
  for (const Vec3& p : mesh.points())
  {
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  }
  return distance(low, high);
}

double largestAnchorGap(const ModelComplex& source, const ModelComplex& target, const std::vector<Vec3>& warped)
{
  std::map<Id, Id> targetAnchor;
  for (Id v = 0; v < target.mesh.numberOfPoints(); ++v)
  {
    if (target.anchorOfPoint[v] != InvalidId)
    {
      targetAnchor[target.anchorOfPoint[v]] = v;
    }
  }
  double gap = 0;
  for (size_t v = 0; v < warped.size(); ++v)
  {
    const Id a = source.anchorOfPoint[v];
    if (a != InvalidId)
    {
      const auto it = targetAnchor.find(a);
      gap = std::max(gap,
        it == targetAnchor.end() ? std::numeric_limits<double>::infinity()
                                 : distance(warped[v], target.mesh.point(it->second)));
    }
  }
  return gap;
}

double largestBoundaryGap(const TetMesh& sourceMesh, const TetMesh& targetMesh, const std::vector<Vec3>& warped)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(targetMesh.numberOfPoints());
  for (Id v = 0; v < targetMesh.numberOfPoints(); ++v)
  {
    points->SetPoint(v, targetMesh.point(v).data());
  }
  vtkNew<vtkCellArray> triangles;
  for (Id f : targetMesh.boundaryFaces())
  {
    const Triangle tri = targetMesh.orientedBoundaryFace(f);
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  double gap = 0;
  for (Id v : sourceMesh.boundaryVertices())
  {
    double closest[3];
    vtkIdType cell = -1;
    int subId = 0;
    double distance2 = 0;
    locator->FindClosestPoint(warped[v].data(), closest, cell, subId, distance2);
    gap = std::max(gap, std::sqrt(distance2));
  }
  return gap;
}
} // namespace crossvol::vtkbridge
