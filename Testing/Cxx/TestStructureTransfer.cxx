// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkCrossVolStructureTransfer: structures carried through a warp. On an affine warp of the unit
// cube the answer is known exactly (inside points, and outside points under both policies); on
// the sphere warped into its bent copy (BentSphereWarp.h) the source mesh's own vertices must
// land on their warped positions, and a shrunken copy of the boundary must go inside the target
// with its triangles' orientation kept and agree with a brute-force evaluation of the map.
#include "BentSphereWarp.h"
#include "FilterTestSupport.h"

#include "ExactPredicates.h"
#include "SurfaceGeometry.h"

#include "vtkCrossVolStructureTransfer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <regex>

using namespace crossvol::test;

namespace
{
using Point = std::array<double, 3>;

/// The affine map of the cube tests (any invertible one will do).
Point affine(const Point& x)
{
  return { 0.5 + 1.2 * x[0] + 0.3 * x[1], -1.0 - 0.1 * x[0] + 0.9 * x[1] + 0.2 * x[2],
    2.0 + 0.05 * x[0] + 1.1 * x[2] };
}

/// What the warp grid of the cube tests lacks or carries.
struct CubeWarpOptions
{
  bool tets = true;
  int sourceComponents = 3; ///< 0: no SourcePosition array
};

/// The unit cube cut into the 6 tets around its diagonal 0-6 (Kuhn), plus one boundary
/// triangle (models carry patch faces too, which the transfer must ignore); points moved by
/// `affine`, SourcePosition the cube's positions.
vtkSmartPointer<vtkUnstructuredGrid> cubeWarp(const CubeWarpOptions& options = {})
{
  const Point corners[8] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  auto index = [&corners](const Point& p) {
    return static_cast<vtkIdType>(std::find(corners, corners + 8, p) - corners);
  };
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> source;
  source->SetName("SourcePosition");
  source->SetNumberOfComponents(std::max(options.sourceComponents, 1));
  for (const Point& corner : corners)
  {
    points->InsertNextPoint(affine(corner).data());
    source->InsertNextTuple(corner.data());
  }
  grid->SetPoints(points);
  if (options.sourceComponents > 0)
  {
    grid->GetPointData()->AddArray(source);
  }
  const vtkIdType face[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, face);
  std::array<int, 3> axes{ 0, 1, 2 };
  do
  {
    Point p{ 0, 0, 0 };
    vtkIdType ids[4] = { 0, 0, 0, 6 };
    for (int k = 0; k < 2; ++k)
    {
      p[axes[k]] = 1;
      ids[k + 1] = index(p);
    }
    if (options.tets)
    {
      grid->InsertNextCell(VTK_TETRA, 4, ids);
    }
  } while (std::next_permutation(axes.begin(), axes.end()));
  return grid;
}

/// A polydata of the points, with one triangle on the first three, point data "Tag" (the point
/// index) and cell data "Label".
vtkSmartPointer<vtkPolyData> structureOf(const std::vector<Point>& positions)
{
  auto structure = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tag;
  tag->SetName("Tag");
  for (const Point& p : positions)
  {
    tag->InsertNextValue(static_cast<double>(points->InsertNextPoint(p.data())));
  }
  structure->SetPoints(points);
  structure->GetPointData()->AddArray(tag);
  vtkNew<vtkCellArray> polys;
  const vtkIdType triangle[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, triangle);
  structure->SetPolys(polys);
  vtkNew<vtkDoubleArray> label;
  label->SetName("Label");
  label->InsertNextValue(7);
  structure->GetCellData()->AddArray(label);
  return structure;
}

double fieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetTuple1(0) : -1.0;
}

double distance(const Point& a, const Point& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

Point pointOf(vtkPointSet* data, vtkIdType p)
{
  Point x;
  data->GetPoint(p, x.data());
  return x;
}

void expectOneErrorMatching(const std::vector<std::string>& errors, const std::string& pattern)
{
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? std::string("no error") : errors.front());
  EXPECT_TRUE(std::regex_search(errors.front(), std::regex(pattern, std::regex::icase)))
    << "error '" << errors.front() << "' does not match '" << pattern << "'";
}

/// The surface as a core SurfaceMesh (for the winding number).
crossvol::SurfaceMesh surfaceMeshOf(vtkPolyData* surface)
{
  crossvol::SurfaceMesh mesh;
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    mesh.points.push_back(pointOf(surface, p));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    mesh.triangles.push_back({ static_cast<crossvol::Id>(ids->GetId(0)),
      static_cast<crossvol::Id>(ids->GetId(1)), static_cast<crossvol::Id>(ids->GetId(2)) });
  }
  return mesh;
}
} // namespace

TEST(StructureTransfer, AffineWarpIsReproducedAndTheStructureKept)
{
  // Inside points, including cube corners, an edge and a face point, and the cube's diagonal
  // (on all six tets).
  const std::vector<Point> inside = { { 0.2, 0.3, 0.4 }, { 0.9, 0.1, 0.05 }, { 0.5, 0.5, 0.5 },
    { 1, 1, 1 }, { 0, 0, 0 }, { 1, 0.25, 0 }, { 0.3, 0.6, 1 }, { 0.75, 0.75, 0.75 } };
  vtkNew<vtkCrossVolStructureTransfer> transfer;
  transfer->SetInputData(structureOf(inside));
  transfer->SetWarpData(cubeWarp());
  std::vector<double> progress;
  recordProgress(transfer, progress);
  const std::vector<std::string> errors = updateCollectingErrors(transfer);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  // The type and the structure are kept.
  vtkPolyData* output = vtkPolyData::SafeDownCast(transfer->GetOutput());
  ASSERT_NE(output, nullptr) << transfer->GetOutput()->GetClassName();
  ASSERT_EQ(output->GetNumberOfPoints(), static_cast<vtkIdType>(inside.size()));
  ASSERT_EQ(output->GetNumberOfPolys(), 1);
  ASSERT_NE(output->GetPointData()->GetArray("Tag"), nullptr);
  ASSERT_NE(output->GetCellData()->GetArray("Label"), nullptr);
  EXPECT_EQ(output->GetCellData()->GetArray("Label")->GetTuple1(0), 7);
  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 0);
  EXPECT_EQ(transfer->GetUnlocatedPoints(), 0);
  vtkDataArray* located = output->GetPointData()->GetArray("Located");
  vtkDataArray* source = output->GetPointData()->GetArray("SourcePosition");
  ASSERT_NE(located, nullptr);
  ASSERT_NE(source, nullptr);
  for (size_t p = 0; p < inside.size(); ++p)
  {
    const vtkIdType v = static_cast<vtkIdType>(p);
    EXPECT_EQ(located->GetTuple1(v), 1) << "point " << p;
    EXPECT_EQ(output->GetPointData()->GetArray("Tag")->GetTuple1(v), static_cast<double>(p));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(source->GetComponent(v, k), inside[p][k]);
    }
    EXPECT_LE(distance(pointOf(output, v), affine(inside[p])), 1e-12) << "point " << p;
  }
}

TEST(StructureTransfer, PointOutsideTheSourceFollowsThePolicy)
{
  const std::vector<Point> points = { { 0.2, 0.3, 0.4 }, { 0.6, 0.1, 0.3 }, { 0.5, 0.5, 0.9 },
    { 1.5, 0.5, -0.25 } };
  const Point projected{ 1, 0.5, 0 }; // the closest point of the cube to the last one

  vtkNew<vtkCrossVolStructureTransfer> strict; // ErrorOnOutside, the default
  strict->SetInputData(structureOf(points));
  strict->SetWarpData(cubeWarp());
  expectOneErrorMatching(updateCollectingErrors(strict), "1 of 4 structure points.*no source tet");
  vtkPointSet* output = strict->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 4);
  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 1);
  EXPECT_EQ(strict->GetUnlocatedPoints(), 1);
  EXPECT_EQ(output->GetPointData()->GetArray("Located")->GetTuple1(3), 0);
  EXPECT_EQ(output->GetPointData()->GetArray("Located")->GetTuple1(0), 1);
  EXPECT_EQ(pointOf(output, 3), points[3]); // kept where it was
  EXPECT_LE(distance(pointOf(output, 0), affine(points[0])), 1e-12);

  vtkNew<vtkCrossVolStructureTransfer> clamped;
  clamped->SetOutsidePolicyToClampToNearestTet();
  clamped->SetInputData(structureOf(points));
  clamped->SetWarpData(cubeWarp());
  const std::vector<std::string> errors = updateCollectingErrors(clamped);
  EXPECT_TRUE(errors.empty()) << errors.front();
  output = clamped->GetOutput();
  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 1);
  EXPECT_EQ(output->GetPointData()->GetArray("Located")->GetTuple1(3), 0);
  EXPECT_LE(distance(pointOf(output, 3), affine(projected)), 1e-12);
  for (vtkIdType v = 0; v < 3; ++v)
  {
    EXPECT_LE(distance(pointOf(output, v), affine(points[v])), 1e-12) << "point " << v;
  }
}

TEST(StructureTransfer, LocationToleranceTakesPointsJustOutside)
{
  // Beyond the cube's face x = 1 by 2e-4 and 5e-3: barycentric -2e-4 and -5e-3 in the tets on
  // that face (the cube's edges have length 1).
  const std::vector<Point> points = { { 0.2, 0.3, 0.4 }, { 1.0002, 0.5, 0.3 }, { 1.005, 0.5, 0.3 } };
  vtkNew<vtkCrossVolStructureTransfer> transfer;
  transfer->SetLocationTolerance(1e-3);
  transfer->SetInputData(structureOf(points));
  transfer->SetWarpData(cubeWarp());
  expectOneErrorMatching(updateCollectingErrors(transfer), "1 of 3 structure points");
  vtkPointSet* output = transfer->GetOutput();
  vtkDataArray* located = output->GetPointData()->GetArray("Located");
  EXPECT_EQ(located->GetTuple1(1), 1);
  EXPECT_EQ(located->GetTuple1(2), 0);
  // Its coordinates clamped to the tet: mapped from a point of the face, within its offset of
  // the projection (1, 0.5, 0.3).
  EXPECT_LE(distance(pointOf(output, 1), affine({ 1, 0.5, 0.3 })), 1e-3);
  EXPECT_EQ(pointOf(output, 2), points[2]);
}

TEST(StructureTransfer, BadInputIsAnErrorWithAnEmptyOutput)
{
  const std::vector<Point> points = { { 0.2, 0.3, 0.4 }, { 0.6, 0.1, 0.3 }, { 0.5, 0.5, 0.9 } };
  auto expectFails = [](vtkPolyData* structure, vtkUnstructuredGrid* warp, const std::string& pattern) {
    vtkNew<vtkCrossVolStructureTransfer> transfer;
    if (structure)
    {
      transfer->SetInputData(structure);
    }
    if (warp)
    {
      transfer->SetWarpData(warp);
    }
    expectOneErrorMatching(updateCollectingErrors(transfer), pattern);
    ASSERT_NE(transfer->GetOutput(), nullptr);
    EXPECT_EQ(transfer->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(transfer->GetOutput()->GetNumberOfCells(), 0);
  };
  expectFails(nullptr, cubeWarp(), "the structure \\(port 0\\) is missing or has no points");
  vtkNew<vtkPolyData> empty;
  expectFails(empty, cubeWarp(), "the structure \\(port 0\\) is missing or has no points");
  expectFails(structureOf(points), nullptr, "the warp \\(port 1\\) is missing or empty");
  expectFails(structureOf(points), cubeWarp({ true, 0 }), "no point-data array 'SourcePosition'");
  expectFails(structureOf(points), cubeWarp({ true, 2 }), "'SourcePosition' of 3 components");
  expectFails(structureOf(points), cubeWarp({ false, 3 }), "the warp \\(port 1\\) has no tetrahedra");
}

TEST(StructureTransfer, SourceMeshVerticesLandOnTheirWarpedPositions)
{
  BentSphereWarp pair(CROSSVOL_TEST_MESH_DIR);
  pair.warp->Update();
  ASSERT_EQ(pair.warp->GetInvertedTets(), 0);
  // The source model itself (a grid with tets, patch triangles, curve lines, anchor vertices) as
  // the structure: it stays a grid with the same cells, and its points become the warp's.
  vtkUnstructuredGrid* source = pair.sourcePeeler->GetOutput();
  vtkNew<vtkCrossVolStructureTransfer> transfer;
  transfer->SetInputConnection(pair.sourcePeeler->GetOutputPort());
  transfer->SetWarpConnection(pair.warp->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(transfer);
  ASSERT_TRUE(errors.empty()) << errors.front();
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::SafeDownCast(transfer->GetOutput());
  ASSERT_NE(output, nullptr);
  ASSERT_EQ(output->GetNumberOfCells(), source->GetNumberOfCells());
  ASSERT_EQ(output->GetNumberOfPoints(), source->GetNumberOfPoints());
  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 0);
  ASSERT_NE(output->GetPointData()->GetArray("AnchorId"), nullptr);
  double largest = 0;
  double moved = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    largest = std::max(largest, distance(pointOf(output, v), pointOf(pair.warp->GetOutput(), v)));
    moved = std::max(moved, distance(pointOf(output, v), pointOf(source, v)));
  }
  std::cout << "source vertices: largest distance to their warped positions " << largest
            << " (largest move " << moved << ")\n";
  EXPECT_LE(largest, 1e-12);
  EXPECT_GT(moved, 0.05); // the bend really moves them (sphere.off has radius 0.5)
}

TEST(StructureTransfer, ShrunkenBoundaryGoesInsideTheTargetUnflipped)
{
  BentSphereWarp pair(CROSSVOL_TEST_MESH_DIR);
  pair.warp->Update();
  ASSERT_EQ(pair.warp->GetInvertedTets(), 0);
  vtkSmartPointer<vtkPolyData> inner = scaledAboutCentroid(pair.sphere, 0.6);

  // Next to each triangle, a probe point off its front side at the distance of its size: a map
  // that keeps orientation keeps every probe on the front of the image triangle.
  vtkNew<vtkPoints> probePoints;
  probePoints->SetDataTypeToDouble();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < inner->GetNumberOfCells(); ++c)
  {
    inner->GetCellPoints(c, ids);
    const Point a = pointOf(inner, ids->GetId(0));
    const Point b = pointOf(inner, ids->GetId(1));
    const Point d = pointOf(inner, ids->GetId(2));
    const Point u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const Point w{ d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    Point n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double length = std::hypot(n[0], n[1], n[2]); // twice the area
    const double offset = std::sqrt(length);             // about an edge length
    Point q;
    for (int k = 0; k < 3; ++k)
    {
      q[k] = (a[k] + b[k] + d[k]) / 3.0 + offset * n[k] / length;
    }
    probePoints->InsertNextPoint(q.data());
  }
  vtkNew<vtkPolyData> probes;
  probes->SetPoints(probePoints);

  vtkNew<vtkCrossVolStructureTransfer> transfer;
  transfer->SetInputData(inner);
  transfer->SetWarpConnection(pair.warp->GetOutputPort());
  std::vector<std::string> errors = updateCollectingErrors(transfer);
  ASSERT_TRUE(errors.empty()) << errors.front();
  vtkNew<vtkCrossVolStructureTransfer> probeTransfer;
  probeTransfer->SetInputData(probes);
  probeTransfer->SetWarpConnection(pair.warp->GetOutputPort());
  errors = updateCollectingErrors(probeTransfer);
  ASSERT_TRUE(errors.empty()) << errors.front();

  vtkPolyData* output = vtkPolyData::SafeDownCast(transfer->GetOutput());
  ASSERT_NE(output, nullptr);
  ASSERT_EQ(output->GetNumberOfPolys(), inner->GetNumberOfPolys());
  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 0);
  vtkDataArray* located = output->GetPointData()->GetArray("Located");
  ASSERT_NE(located, nullptr);
  EXPECT_EQ(located->GetRange()[0], 1);

  // Inside the target: winding number about 1 around every transferred point.
  const crossvol::SurfaceMesh target = surfaceMeshOf(pair.bent);
  double leastWinding = 2;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    leastWinding =
      std::min(leastWinding, std::abs(crossvol::windingNumber(target, pointOf(output, v))));
  }
  EXPECT_GT(leastWinding, 0.9);

  // Orientation kept, triangle by triangle.
  vtkPointSet* mappedProbes = probeTransfer->GetOutput();
  long long flipped = 0;
  for (vtkIdType c = 0; c < inner->GetNumberOfCells(); ++c)
  {
    inner->GetCellPoints(c, ids);
    const int before = crossvol::orientation(pointOf(inner, ids->GetId(0)),
      pointOf(inner, ids->GetId(1)), pointOf(inner, ids->GetId(2)), pointOf(probes, c));
    const int after = crossvol::orientation(pointOf(output, ids->GetId(0)),
      pointOf(output, ids->GetId(1)), pointOf(output, ids->GetId(2)), pointOf(mappedProbes, c));
    flipped += before == after ? 0 : 1;
  }
  EXPECT_EQ(flipped, 0) << "of " << inner->GetNumberOfCells() << " triangles";

  // A brute-force reference: over all source tets, the one where the point's smallest
  // barycentric coordinate (by signed volumes) is largest, and the warped positions there.
  vtkUnstructuredGrid* warp = pair.warp->GetOutput();
  vtkDataArray* sourcePosition = warp->GetPointData()->GetArray("SourcePosition");
  double largest = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const Point p = pointOf(inner, v);
    double best = -1e300;
    Point expected{ 0, 0, 0 };
    for (vtkIdType c = 0; c < warp->GetNumberOfCells(); ++c)
    {
      if (warp->GetCellType(c) != VTK_TETRA)
      {
        continue;
      }
      warp->GetCellPoints(c, ids);
      std::array<Point, 4> x;
      for (int k = 0; k < 4; ++k)
      {
        sourcePosition->GetTuple(ids->GetId(k), x[k].data());
      }
      const double volume = crossvol::signedVolume(x[0], x[1], x[2], x[3]);
      std::array<double, 4> w;
      for (int k = 0; k < 4; ++k)
      {
        std::array<Point, 4> y = x;
        y[k] = p;
        w[k] = crossvol::signedVolume(y[0], y[1], y[2], y[3]) / volume;
      }
      if (*std::min_element(w.begin(), w.end()) > best)
      {
        best = *std::min_element(w.begin(), w.end());
        expected = { 0, 0, 0 };
        for (int k = 0; k < 4; ++k)
        {
          const Point y = pointOf(warp, ids->GetId(k));
          for (int axis = 0; axis < 3; ++axis)
          {
            expected[axis] += w[k] * y[axis];
          }
        }
      }
    }
    largest = std::max(largest, distance(pointOf(output, v), expected));
  }
  std::cout << "shrunken boundary: " << output->GetNumberOfPoints() << " points, "
            << inner->GetNumberOfCells() << " triangles, least |winding| in the target "
            << leastWinding << ", " << flipped << " flipped, largest gap to the brute-force map "
            << largest << "\n";
  EXPECT_LE(largest, 1e-12);

  // A point far outside the source: counted, and an error under the default policy.
  std::vector<Point> withOutside;
  for (vtkIdType v = 0; v < 3; ++v)
  {
    withOutside.push_back(pointOf(inner, v));
  }
  withOutside.push_back({ 3, 3, 3 });
  vtkNew<vtkCrossVolStructureTransfer> strict;
  strict->SetInputData(structureOf(withOutside));
  strict->SetWarpConnection(pair.warp->GetOutputPort());
  expectOneErrorMatching(updateCollectingErrors(strict), "1 of 4 structure points");
  EXPECT_EQ(fieldValue(strict->GetOutput(), "UnlocatedPoints"), 1);
}
