// SPDX-License-Identifier: AGPL-3.0-or-later
// Helpers for the filter tests: data paths, pipelines with error capture, model inspection.
#pragma once

#include "ModelTestSupport.h" // makeAnchors, farthestPoints, domainsOf
#include "Types.h"

#include <vtkSmartPointer.h>

#include <array>
#include <set>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkCrossVolPatchDecomposition;
class vtkCrossVolPeeler;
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
/// A model grid: the surface meshed with the anchors by vtkCrossVolTetGenMesher (errors fail
/// the test).
vtkSmartPointer<vtkUnstructuredGrid> meshModel(vtkPolyData* surface,
  const std::vector<std::array<double, 3>>& anchors, const std::vector<long long>& ids, vtkIdType tets = 3000);

/// A surface and its anchors bent by crossvol::Bend across the surface's x range (what
/// crossvol::bendAcross gives): the deformed copy of a model pair, anchors still on its vertices.
struct BentCopy
{
  vtkSmartPointer<vtkPolyData> surface;
  std::vector<std::array<double, 3>> anchors;
};
BentCopy bentCopy(vtkPolyData* surface, const std::vector<std::array<double, 3>>& anchors, double maxAngle);

/// A model decomposed against a template: its boundary (vtkCrossVolPatchDecomposition), then its
/// volume (vtkCrossVolPeeler), both reading the template from the same port.
struct DecompositionPipeline
{
  DecompositionPipeline();
  ~DecompositionPipeline();
  void connect(vtkUnstructuredGrid* model, vtkAlgorithmOutput* psi);
  vtkSmartPointer<vtkCrossVolPatchDecomposition> patches;
  vtkSmartPointer<vtkCrossVolPeeler> peeler;
};

/// Updates the algorithm, returning the error messages it raised (empty when none).
std::vector<std::string> updateCollectingErrors(vtkAlgorithm* algorithm);
/// The same for the messages of another event (vtkCommand::WarningEvent, ...).
std::vector<std::string> updateCollecting(vtkAlgorithm* algorithm, unsigned long event);
/// Appends every progress value the algorithm reports (its ProgressEvents) to `values`, which
/// must outlive the algorithm's updates.
void recordProgress(vtkAlgorithm* algorithm, std::vector<double>& values);

/// The grid's VTK_TETRA cells as core tets (point ids), in cell order.
std::vector<Tet> tetsOf(vtkUnstructuredGrid* grid);
/// Number of tets / of points with AnchorId >= 0 / of tets with non-positive exact orientation.
long long countTets(vtkUnstructuredGrid* grid);
long long countAnchors(vtkUnstructuredGrid* grid);
long long countNonPositiveTets(vtkUnstructuredGrid* grid);
/// The position of the vertex carrying anchor `id` (throws when absent or repeated).
std::array<double, 3> anchorPosition(vtkUnstructuredGrid* grid, long long id);
} // namespace crossvol::test
