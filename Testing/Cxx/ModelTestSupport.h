// SPDX-License-Identifier: AGPL-3.0-or-later
// Helpers shared by the filter tests (FilterTestSupport.h) and the image tests: anchors as VTK
// data and the C-poly / patch ids of a model. Header-only and free of GoogleTest and rendering,
// so that both test executables can use them.
#pragma once

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace crossvol::test
{
/// Anchors as a point set with point data AnchorId.
inline vtkSmartPointer<vtkPolyData> makeAnchors(
  const std::vector<std::array<double, 3>>& positions, const std::vector<long long>& ids)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> anchorIds;
  anchorIds->SetName("AnchorId");
  for (size_t i = 0; i < positions.size(); ++i)
  {
    points->InsertNextPoint(positions[i].data());
    anchorIds->InsertNextValue(static_cast<vtkIdType>(ids[i]));
  }
  auto anchors = vtkSmartPointer<vtkPolyData>::New();
  anchors->SetPoints(points);
  anchors->GetPointData()->AddArray(anchorIds);
  return anchors;
}

/// `count` vertices of the surface by farthest-point sampling from vertex `start` (Euclidean),
/// the way Examples/Python/farthest_point_anchors.py picks anchors.
inline std::vector<std::array<double, 3>> farthestPoints(
  vtkPolyData* surface, int count, vtkIdType start = 0)
{
  const vtkIdType n = surface->GetNumberOfPoints();
  std::vector<double> nearest(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<std::array<double, 3>> chosen;
  vtkIdType next = start;
  for (int k = 0; k < count; ++k)
  {
    std::array<double, 3> p;
    surface->GetPoint(next, p.data());
    chosen.push_back(p);
    for (vtkIdType v = 0; v < n; ++v)
    {
      double q[3];
      surface->GetPoint(v, q);
      nearest[v] = std::min(nearest[v], std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
    }
    next = std::max_element(nearest.begin(), nearest.end()) - nearest.begin();
  }
  return chosen;
}

/// Distinct DomainId values of the cells of one VTK cell type.
inline std::set<vtkIdType> domainsOf(vtkUnstructuredGrid* grid, int cellType)
{
  std::set<vtkIdType> domains;
  vtkDataArray* domain = grid->GetCellData()->GetArray("DomainId");
  for (vtkIdType c = 0; domain && c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) == cellType)
    {
      domains.insert(static_cast<vtkIdType>(domain->GetTuple1(c)));
    }
  }
  return domains;
}
} // namespace crossvol::test
