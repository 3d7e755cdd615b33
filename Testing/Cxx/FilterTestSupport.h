// SPDX-License-Identifier: AGPL-3.0-or-later
// Helpers for the filter tests: data paths, pipelines with error capture, model inspection.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace crossvol::test
{
std::string meshPath(const std::string& name);
std::string examplePath(const std::string& name);
/// A unique path in the test's temporary directory.
std::string temporaryPath(const std::string& name);
void writeText(const std::string& path, const std::string& text);

vtkSmartPointer<vtkPolyData> readOff(const std::string& path);
/// A polydata from explicit points and triangles.
vtkSmartPointer<vtkPolyData> makeSurface(
  const std::vector<std::array<double, 3>>& points, const std::vector<std::array<int, 3>>& triangles);
/// The closed unit cube [0,1]^3 as 12 outward triangles.
vtkSmartPointer<vtkPolyData> unitCube();
/// Anchors as a point set with point data AnchorId.
vtkSmartPointer<vtkPolyData> makeAnchors(const std::vector<std::array<double, 3>>& positions,
  const std::vector<long long>& ids);

/// Updates the algorithm, returning the error messages it raised (empty when none).
std::vector<std::string> updateCollectingErrors(vtkAlgorithm* algorithm);

/// Number of tets / of points with AnchorId >= 0 / of tets with non-positive exact orientation.
long long countTets(vtkUnstructuredGrid* grid);
long long countAnchors(vtkUnstructuredGrid* grid);
long long countNonPositiveTets(vtkUnstructuredGrid* grid);
/// The position of the vertex carrying anchor `id` (throws when absent or repeated).
std::array<double, 3> anchorPosition(vtkUnstructuredGrid* grid, long long id);
} // namespace crossvol::test
