// SPDX-License-Identifier: AGPL-3.0-or-later
// Bad input to the readers and the mesher: each case must raise a vtkErrorMacro naming the problem
// and leave an empty output, never crash or hang.
#include "FilterTestSupport.h"

#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <regex>

using namespace crossvol::test;

namespace
{
/// The single error message, which must match `pattern` (case-insensitive).
void expectOneErrorMatching(const std::vector<std::string>& errors, const std::string& pattern)
{
  ASSERT_FALSE(errors.empty()) << "expected an error matching '" << pattern << "'";
  EXPECT_TRUE(std::regex_search(errors.front(), std::regex(pattern, std::regex::icase)))
    << "error '" << errors.front() << "' does not match '" << pattern << "'";
}

void expectMesherFails(vtkPolyData* surface, vtkPolyData* anchors, const std::string& pattern)
{
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(surface);
  if (anchors)
  {
    mesher->SetAnchorsData(anchors);
  }
  expectOneErrorMatching(updateCollectingErrors(mesher), pattern);
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfPoints(), 0);
}

void expectAnchorReaderFails(const std::string& csv, const std::string& pattern)
{
  const std::string path = temporaryPath("anchors.csv");
  writeText(path, csv);
  vtkNew<vtkCrossVolAnchorReader> reader;
  reader->SetFileName(path.c_str());
  expectOneErrorMatching(updateCollectingErrors(reader), pattern);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

using Points = std::vector<std::array<double, 3>>;
using Triangles = std::vector<std::array<int, 3>>;

const Points CubePoints = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
  { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
const Triangles CubeTriangles = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 },
  { 0, 5, 4 }, { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };

/// Two copies of the cube, the second shifted by `offset` and merged into one point list.
vtkSmartPointer<vtkPolyData> twoCubes(const std::array<double, 3>& offset)
{
  Points points = CubePoints;
  Triangles triangles = CubeTriangles;
  for (const auto& p : CubePoints)
  {
    points.push_back({ p[0] + offset[0], p[1] + offset[1], p[2] + offset[2] });
  }
  for (const auto& t : CubeTriangles)
  {
    triangles.push_back({ t[0] + 8, t[1] + 8, t[2] + 8 });
  }
  return makeSurface(points, triangles);
}
} // namespace

TEST(BadSurface, Empty)
{
  expectMesherFails(makeSurface({}, {}), nullptr, "empty");
}

TEST(BadSurface, Open)
{
  Triangles triangles = CubeTriangles;
  triangles.pop_back();
  expectMesherFails(makeSurface(CubePoints, triangles), nullptr, "open");
}

TEST(BadSurface, NonManifoldEdge)
{
  // A fin: an extra triangle on the cube's edge (0, 1) makes that edge shared by three triangles.
  Points points = CubePoints;
  points.push_back({ 0.5, -1.0, -1.0 });
  Triangles triangles = CubeTriangles;
  triangles.push_back({ 0, 1, 8 });
  expectMesherFails(makeSurface(points, triangles), nullptr, "non-manifold");
}

TEST(BadSurface, NonManifoldVertex)
{
  // Two cubes touching at one corner: vertex (1,1,1) of the first is vertex (0,0,0) of the second.
  Points points = CubePoints;
  Triangles triangles = CubeTriangles;
  for (size_t i = 1; i < CubePoints.size(); ++i)
  {
    const auto& p = CubePoints[i];
    points.push_back({ p[0] + 1, p[1] + 1, p[2] + 1 });
  }
  auto shifted = [](int v) { return v == 0 ? 6 : v + 7; };
  for (const auto& t : CubeTriangles)
  {
    triangles.push_back({ shifted(t[0]), shifted(t[1]), shifted(t[2]) });
  }
  expectMesherFails(makeSurface(points, triangles), nullptr, "non-manifold");
}

TEST(BadSurface, SelfIntersecting)
{
  // Two closed cubes that overlap: every triangle is fine on its own, the union intersects itself.
  expectMesherFails(twoCubes({ 0.5, 0.4, 0.3 }), nullptr, "intersect");
}

TEST(BadSurface, NonFiniteCoordinates)
{
  Points points = CubePoints;
  points[6] = { 1, std::numeric_limits<double>::quiet_NaN(), 1 };
  expectMesherFails(makeSurface(points, CubeTriangles), nullptr, "finite|nan");
  points[6] = { 1, 1, std::numeric_limits<double>::infinity() };
  expectMesherFails(makeSurface(points, CubeTriangles), nullptr, "finite|inf");
}

TEST(BadAnchors, FarOutsideTheSolid)
{
  expectMesherFails(unitCube(), makeAnchors({ { 0, 0, 0 }, { 3, 3, 3 } }, { 0, 1 }).Get(), "outside");
}

TEST(BadAnchors, DuplicateIdsGivenToTheMesher)
{
  expectMesherFails(unitCube(), makeAnchors({ { 0, 0, 0 }, { 1, 1, 1 } }, { 4, 4 }).Get(), "duplicate");
}

TEST(BadAnchorsCsv, MissingHeader)
{
  expectAnchorReaderFails("0,0,0,0\n1,1,1,1\n", "header");
}

TEST(BadAnchorsCsv, DuplicateIds)
{
  expectAnchorReaderFails("id,x,y,z\n3,0,0,0\n3,1,1,1\n", "duplicate");
}

TEST(BadAnchorsCsv, NonNumericField)
{
  expectAnchorReaderFails("id,x,y,z\n0,0,zero,0\n", "numeric|number");
}

TEST(BadAnchorsCsv, WrongFieldCount)
{
  expectAnchorReaderFails("id,x,y,z\n0,0,0\n", "field");
}

TEST(BadOFF, TruncatedFile)
{
  const std::string path = temporaryPath("truncated.off");
  writeText(path, "OFF\n8 12 0\n0 0 0\n1 0 0\n");
  vtkNew<vtkCrossVolOFFReader> reader;
  reader->SetFileName(path.c_str());
  expectOneErrorMatching(updateCollectingErrors(reader), "line|end|truncat|expected");
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}
