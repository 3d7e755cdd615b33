// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolMapFit.h"

#include "SurfaceGeometry.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>

namespace crossvol::vtkbridge
{
namespace
{
/// A closest point with a barycentric coordinate at most this is on the triangle's side or
/// corner (closestBoundaryPoint).
constexpr double OnTriangleSide = 1e-9;
} // namespace

TargetSolid::TargetSolid(const TetMesh& target, bool withInsideTest)
  : Diagonal(boundingBox(target.points()).diagonal())
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(target.numberOfPoints());
  for (Id v = 0; v < target.numberOfPoints(); ++v)
  {
    points->SetPoint(v, target.point(v).data());
  }
  vtkNew<vtkCellArray> triangles;
  this->VertexNormals.assign(static_cast<std::size_t>(target.numberOfPoints()), Vec3{ 0, 0, 0 });
  for (Id f : target.boundaryFaces())
  {
    const Triangle tri = target.orientedBoundaryFace(f);
    this->SurfaceTriangles.push_back(tri);
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    triangles->InsertNextCell(3, ids);
    // Twice the area times the unit normal: area-weighted.
    const Vec3 normal = cross(
      target.point(tri[1]) - target.point(tri[0]), target.point(tri[2]) - target.point(tri[0]));
    for (Id v : tri)
    {
      this->VertexNormals[v] = this->VertexNormals[v] + normal;
    }
    const double length = norm(normal);
    this->TriangleNormals.push_back(length > 0 ? (1.0 / length) * normal : normal);
  }
  this->Surface->SetPoints(points);
  this->Surface->SetPolys(triangles);
  this->Surface->BuildLinks(); // each point's triangles, for the normals at a side or corner
  this->SurfacePoints = target.points();
  this->Grid = std::make_unique<ClosestTriangleGrid>(this->SurfacePoints, this->SurfaceTriangles);
  if (!withInsideTest)
  {
    return;
  }
  this->Tets->SetPoints(points);
  this->Tets->Allocate(target.numberOfTets());
  for (const Tet& t : target.tets())
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    this->Tets->InsertNextCell(VTK_TETRA, 4, ids);
  }
  this->TetLocator->SetDataSet(this->Tets);
  this->TetLocator->BuildLocator();
}

TargetSolid::~TargetSolid() = default;

double TargetSolid::distanceToBoundary(const Vec3& p) const
{
  return std::sqrt(this->Grid->closest(p).distance2);
}

Vec3 TargetSolid::closestBoundaryPoint(const Vec3& p, std::vector<Vec3>& normals) const
{
  const ClosestTriangleGrid::Closest found = this->Grid->closest(p);
  const Vec3 closest = found.onTriangle.point;
  const vtkIdType cell = found.triangle;
  normals.clear();
  if (cell < 0)
  {
    return closest;
  }
  // The grid's own arrays: the same ids and coordinates as the Surface's cell (built together).
  const Triangle& ids = this->SurfaceTriangles[cell];
  Vec3 corner[3];
  for (int k = 0; k < 3; ++k)
  {
    corner[k] = this->SurfacePoints[ids[k]];
  }
  // Barycentric coordinates of the closest point: sub-triangle areas along the normal.
  const Vec3 n = cross(corner[1] - corner[0], corner[2] - corner[0]);
  const double area = dot(n, n);
  normals.push_back(this->TriangleNormals[cell]);
  if (!(area > 0))
  {
    return closest;
  }
  double weights[3];
  for (int k = 0; k < 3; ++k)
  {
    weights[k] = dot(cross(corner[(k + 1) % 3] - closest, corner[(k + 2) % 3] - closest), n) / area;
  }
  if (std::min({ weights[0], weights[1], weights[2] }) > OnTriangleSide)
  {
    return closest; // inside the triangle: its plane, in which a step needs no projection
  }
  // On a side the triangles of both its corners (the two across it); at a corner all of its.
  std::vector<Id> around;
  bool first = true;
  for (int k = 0; k < 3; ++k)
  {
    if (!(weights[k] > OnTriangleSide))
    {
      continue;
    }
    vtkNew<vtkIdList> cells;
    this->Surface->GetPointCells(ids[k], cells);
    std::vector<Id> at(cells->begin(), cells->end());
    std::sort(at.begin(), at.end());
    std::vector<Id> common;
    if (first)
    {
      common.swap(at);
    }
    else
    {
      std::set_intersection(
        around.begin(), around.end(), at.begin(), at.end(), std::back_inserter(common));
    }
    around.swap(common);
    first = false;
  }
  Vec3 mean{ 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    const Vec3& vertexNormal = this->VertexNormals[ids[k]];
    mean = mean + (std::max(weights[k], 0.0) / norm(vertexNormal)) * vertexNormal;
  }
  for (Id t : around)
  {
    if (t != cell)
    {
      normals.push_back(this->TriangleNormals[t]);
    }
  }
  normals.push_back(mean);
  return closest;
}

bool TargetSolid::isOutside(const Vec3& p, double tolerance) const
{
  if (this->Tets->GetNumberOfCells() == 0)
  {
    return false; // built without the inside test
  }
  double x[3] = { p[0], p[1], p[2] };
  double pcoords[3], weights[4];
  int subId = 0;
  const bool held = this->TetLocator->FindCell(x, 0.0, this->Cell, subId, pcoords, weights) >= 0;
  return !held && this->distanceToBoundary(p) > tolerance;
}

double largestAnchorGap(const ModelComplex& source, const ModelComplex& target, const std::vector<Vec3>& warped)
{
  std::map<Id, Vec3> targetAnchor;
  for (Id v = 0; v < target.mesh.numberOfPoints(); ++v)
  {
    if (target.anchorOfPoint[v] != InvalidId)
    {
      targetAnchor[target.anchorOfPoint[v]] = target.mesh.point(v);
    }
  }
  double gap = 0;
  for (std::size_t v = 0; v < warped.size(); ++v)
  {
    if (source.anchorOfPoint[v] == InvalidId)
    {
      continue;
    }
    const auto it = targetAnchor.find(source.anchorOfPoint[v]);
    gap = std::max(gap, it == targetAnchor.end() ? std::numeric_limits<double>::infinity() : distance(warped[v], it->second));
  }
  return gap;
}

double largestBoundaryGap(const TetMesh& source, const TargetSolid& target, const std::vector<Vec3>& warped)
{
  double gap = 0;
  for (Id v : source.boundaryVertices())
  {
    gap = std::max(gap, target.distanceToBoundary(warped[v]));
  }
  return gap;
}

double outsideShare(const TargetSolid& target, const std::vector<Vec3>& warped, double tolerance)
{
  if (warped.empty())
  {
    return 0.0;
  }
  const auto outside = std::count_if(
    warped.begin(), warped.end(), [&](const Vec3& p) { return target.isOutside(p, tolerance); });
  return static_cast<double>(outside) / static_cast<double>(warped.size());
}

void writeWarpedGrid(vtkUnstructuredGrid* sourceGrid, const std::vector<Vec3>& sourcePoints,
  const std::vector<Vec3>& warped, vtkUnstructuredGrid* output)
{
  const vtkIdType n = static_cast<vtkIdType>(warped.size());
  output->CopyStructure(sourceGrid);
  output->GetPointData()->PassData(sourceGrid->GetPointData());
  output->GetCellData()->PassData(sourceGrid->GetCellData());
  vtkNew<vtkPoints> warpedPoints;
  warpedPoints->SetDataTypeToDouble();
  warpedPoints->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> sourcePosition;
  sourcePosition->SetName("SourcePosition");
  sourcePosition->SetNumberOfComponents(3);
  sourcePosition->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    warpedPoints->SetPoint(v, warped[v].data());
    sourcePosition->SetTypedTuple(v, sourcePoints[v].data());
  }
  output->SetPoints(warpedPoints);
  output->GetPointData()->AddArray(sourcePosition);
}
} // namespace crossvol::vtkbridge
