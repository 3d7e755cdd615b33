// SPDX-License-Identifier: AGPL-3.0-or-later
// The filters in VTK pipelines on real data: readers -> mesher, anchor attaching, the oracle.
#include "FilterTestSupport.h"

#include "vtkCrossVolAnchorAttacher.h"
#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolDecompositionValidator.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolTetGenMesher.h"

#include <TetMesh.h>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <fstream>
#include <set>

using namespace crossvol::test;

namespace
{
/// Reads the anchors CSV as plain numbers, independently of the reader under test.
std::vector<std::array<double, 4>> anchorsOf(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::array<double, 4>> anchors;
  while (std::getline(in, line))
  {
    std::array<double, 4> a{};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &a[0], &a[1], &a[2], &a[3]) == 4)
    {
      anchors.push_back(a);
    }
  }
  return anchors;
}

/// Boundary vertices of the grid's tets (vertices of faces that belong to one tet only).
std::set<vtkIdType> boundaryVertices(vtkUnstructuredGrid* grid)
{
  std::vector<crossvol::Vec3> points(static_cast<size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    grid->GetPoint(p, points[static_cast<size_t>(p)].data());
  }
  crossvol::TetMesh mesh;
  EXPECT_EQ(mesh.build(points, tetsOf(grid)), "");
  const std::vector<crossvol::Id> boundary = mesh.boundaryVertices();
  return { boundary.begin(), boundary.end() };
}
} // namespace

TEST(OFFReader, ReadsHand)
{
  vtkSmartPointer<vtkPolyData> hand = readOff(meshPath("hand.off"));
  EXPECT_EQ(hand->GetNumberOfPoints(), 1197);
  EXPECT_EQ(hand->GetNumberOfPolys(), 2390);
}

TEST(AnchorReader, ReadsIdsAndExactPositions)
{
  vtkNew<vtkCrossVolAnchorReader> reader;
  const std::string path = examplePath("hand-21.anchors.csv");
  reader->SetFileName(path.c_str());
  ASSERT_TRUE(updateCollectingErrors(reader).empty());
  vtkPolyData* anchors = reader->GetOutput();
  const auto expected = anchorsOf(path);
  ASSERT_EQ(anchors->GetNumberOfPoints(), 21);
  ASSERT_EQ(anchors->GetNumberOfVerts(), 21);
  auto* ids = vtkIdTypeArray::SafeDownCast(anchors->GetPointData()->GetArray("AnchorId"));
  ASSERT_NE(ids, nullptr);
  for (vtkIdType i = 0; i < 21; ++i)
  {
    EXPECT_EQ(ids->GetValue(i), static_cast<vtkIdType>(expected[i][0]));
    double p[3];
    anchors->GetPoint(i, p);
    EXPECT_EQ(p[0], expected[i][1]);
    EXPECT_EQ(p[1], expected[i][2]);
    EXPECT_EQ(p[2], expected[i][3]);
  }
}

TEST(TetGenMesher, HandWithAnchorsHitsTargetAndKeepsAnchorsExact)
{
  vtkNew<vtkCrossVolOFFReader> reader;
  const std::string surfacePath = meshPath("hand.off");
  reader->SetFileName(surfacePath.c_str());
  vtkNew<vtkCrossVolAnchorReader> anchorReader;
  const std::string anchorPath = examplePath("hand-21.anchors.csv");
  anchorReader->SetFileName(anchorPath.c_str());
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetAnchorsConnection(anchorReader->GetOutputPort());
  // With the default ratio 1.5 TetGen alone makes ~50k tets on the hand; at ratio 2 a 40k target
  // is reachable and exercises the volume calibration.
  mesher->SetRadiusEdgeRatio(2.0);
  mesher->SetTargetNumberOfTets(40000);

  std::vector<double> progress;
  recordProgress(mesher, progress);

  ASSERT_TRUE(updateCollectingErrors(mesher).empty());
  vtkUnstructuredGrid* model = mesher->GetOutput();
  const long long tets = countTets(model);
  EXPECT_GT(tets, 32000);
  EXPECT_LT(tets, 48000);
  EXPECT_EQ(countNonPositiveTets(model), 0);
  EXPECT_EQ(countAnchors(model), 21);

  // Every anchor is a boundary vertex at exactly its given coordinates.
  const std::set<vtkIdType> boundary = boundaryVertices(model);
  auto* anchorIds = vtkIdTypeArray::SafeDownCast(model->GetPointData()->GetArray("AnchorId"));
  ASSERT_NE(anchorIds, nullptr);
  for (const auto& a : anchorsOf(anchorPath))
  {
    const auto p = anchorPosition(model, static_cast<long long>(a[0]));
    EXPECT_EQ(p[0], a[1]);
    EXPECT_EQ(p[1], a[2]);
    EXPECT_EQ(p[2], a[3]);
  }
  for (vtkIdType p = 0; p < model->GetNumberOfPoints(); ++p)
  {
    if (anchorIds->GetValue(p) >= 0)
    {
      EXPECT_EQ(boundary.count(p), 1u) << "anchor " << anchorIds->GetValue(p) << " not on the boundary";
    }
  }
  // The input surface's points are the first output points, in order.
  vtkPolyData* hand = reader->GetOutput();
  for (vtkIdType p = 0; p < hand->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    hand->GetPoint(p, a);
    model->GetPoint(p, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
  // Nothing is decomposed yet.
  auto* domain = vtkIdTypeArray::SafeDownCast(model->GetCellData()->GetArray("DomainId"));
  ASSERT_NE(domain, nullptr);
  for (vtkIdType c = 0; c < domain->GetNumberOfTuples(); ++c)
  {
    ASSERT_EQ(domain->GetValue(c), -1);
  }
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

TEST(TetGenMesher, CubeWithInteriorAndFaceAnchors)
{
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(unitCube());
  // A corner, a point inside a face (not a surface vertex), and two interior points.
  const std::vector<std::array<double, 3>> positions = { { 0, 0, 0 }, { 0.3, 0.6, 1.0 },
    { 0.5, 0.5, 0.5 }, { 0.25, 0.7, 0.31 } };
  mesher->SetAnchorsData(makeAnchors(positions, { 10, 11, 12, 13 }));
  mesher->SetMaximumVolume(0.001);
  ASSERT_TRUE(updateCollectingErrors(mesher).empty());
  vtkUnstructuredGrid* model = mesher->GetOutput();
  EXPECT_EQ(countNonPositiveTets(model), 0);
  EXPECT_GT(countTets(model), 500);
  const std::set<vtkIdType> boundary = boundaryVertices(model);
  auto* ids = vtkIdTypeArray::SafeDownCast(model->GetPointData()->GetArray("AnchorId"));
  for (size_t i = 0; i < positions.size(); ++i)
  {
    EXPECT_EQ(anchorPosition(model, 10 + static_cast<long long>(i)), positions[i]);
  }
  for (vtkIdType p = 0; p < model->GetNumberOfPoints(); ++p)
  {
    const vtkIdType id = ids->GetValue(p);
    if (id >= 0)
    {
      EXPECT_EQ(boundary.count(p), id <= 11 ? 1u : 0u) << "anchor " << id;
    }
  }
}

TEST(AnchorAttacher, SnapsAndInserts)
{
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(unitCube());
  mesher->SetMaximumVolume(0.01);
  ASSERT_TRUE(updateCollectingErrors(mesher).empty());
  vtkNew<vtkUnstructuredGrid> bare;
  bare->DeepCopy(mesher->GetOutput());
  bare->GetPointData()->RemoveArray("AnchorId");
  const vtkIdType pointsBefore = bare->GetNumberOfPoints();

  vtkNew<vtkCrossVolAnchorAttacher> attacher;
  attacher->SetInputData(bare);
  const std::vector<std::array<double, 3>> positions = { { 1, 1, 1 }, { 0.4123, 0.3771, 0.5913 } };
  attacher->SetAnchorsData(makeAnchors(positions, { 0, 1 }));
  ASSERT_TRUE(updateCollectingErrors(attacher).empty());
  vtkUnstructuredGrid* model = attacher->GetOutput();
  EXPECT_EQ(attacher->GetNumberOfSnappedAnchors(), 1);
  EXPECT_EQ(attacher->GetNumberOfInsertedAnchors(), 1);
  EXPECT_EQ(model->GetNumberOfPoints(), pointsBefore + 1);
  EXPECT_EQ(anchorPosition(model, 0), positions[0]);
  EXPECT_EQ(anchorPosition(model, 1), positions[1]);
  EXPECT_EQ(countNonPositiveTets(model), 0);
  // Original point ids keep their coordinates.
  for (vtkIdType p = 0; p < pointsBefore; ++p)
  {
    double a[3], b[3];
    bare->GetPoint(p, a);
    model->GetPoint(p, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
  }
}

namespace
{
/// The one-tet template on anchors 0..3, written as a grid with its canonical skeleton: edges
/// (0,1)=0 (0,2)=1 (0,3)=2 (1,2)=3 (1,3)=4 (2,3)=5, faces (0,1,2)=0 (0,1,3)=1 (0,2,3)=2 (1,2,3)=3.
/// A template grid is also a decomposed model of itself.
vtkSmartPointer<vtkUnstructuredGrid> oneTetComplex()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } })
  {
    points->InsertNextPoint(p.data());
  }
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> domain;
  domain->SetName("DomainId");
  auto add = [&](int type, std::initializer_list<vtkIdType> ids, vtkIdType label) {
    grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.begin());
    domain->InsertNextValue(label);
  };
  add(VTK_TETRA, { 0, 1, 2, 3 }, 0);
  add(VTK_TRIANGLE, { 0, 1, 2 }, 0);
  add(VTK_TRIANGLE, { 0, 1, 3 }, 1);
  add(VTK_TRIANGLE, { 0, 2, 3 }, 2);
  add(VTK_TRIANGLE, { 1, 2, 3 }, 3);
  const vtkIdType edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  for (vtkIdType e = 0; e < 6; ++e)
  {
    add(VTK_LINE, { edges[e][0], edges[e][1] }, e);
  }
  vtkNew<vtkIdTypeArray> anchors;
  anchors->SetName("AnchorId");
  for (vtkIdType p = 0; p < 4; ++p)
  {
    anchors->InsertNextValue(p);
  }
  grid->GetPointData()->AddArray(anchors);
  grid->GetCellData()->AddArray(domain);
  return grid;
}
} // namespace

TEST(DecompositionValidator, TemplateIsAValidModelOfItself)
{
  auto psi = oneTetComplex();
  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(oneTetComplex());
  validator->SetTemplateData(psi);
  ASSERT_TRUE(updateCollectingErrors(validator).empty());
  EXPECT_EQ(validator->GetNumberOfViolations(), 0) << validator->GetViolation(0);
}

TEST(DecompositionValidator, ReportsAWrongPatchLabel)
{
  auto model = oneTetComplex();
  // Triangle (0,1,2) claims to be patch 3 (1,2,3): two patches are now wrong.
  vtkIdTypeArray::SafeDownCast(model->GetCellData()->GetArray("DomainId"))->SetValue(1, 3);
  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(model);
  validator->SetTemplateData(oneTetComplex());
  ASSERT_TRUE(updateCollectingErrors(validator).empty());
  ASSERT_GT(validator->GetNumberOfViolations(), 0);
  EXPECT_EQ(std::string(validator->GetViolation(0)).rfind("check 3", 0), 0u) << validator->GetViolation(0);
}
