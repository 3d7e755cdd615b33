// SPDX-License-Identifier: AGPL-3.0-or-later
// The Stretcher in a pipeline: the sphere with 4 anchors and its centre, decomposed by the
// Peeler, then stretched. Same points in the same order and same cells; anchors do not move,
// interior points do; no tet becomes non-positive; the full oracle still accepts the model; the
// ShapeFloor property reaches the shape guard. A model that is not decomposed into C-polys is
// refused.
#include "FilterTestSupport.h"

#include "vtkCrossVolDecompositionValidator.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolStretcher.h"
#include "vtkCrossVolTemplateBuilder.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <array>

using namespace crossvol::test;
using Point = std::array<double, 3>;

TEST(Stretcher, MovesOnlyInteriorPointsOfTheCentredSphere)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  std::vector<Point> anchors = farthestPoints(sphere, 4);
  Point centre{ 0, 0, 0 };
  for (const Point& a : anchors)
  {
    vtkMath::Add(centre.data(), a.data(), centre.data());
  }
  vtkMath::MultiplyScalar(centre.data(), 0.25);
  anchors.push_back(centre);
  vtkSmartPointer<vtkUnstructuredGrid> model = meshModel(sphere, anchors, { 0, 1, 2, 3, 4 }, 20000);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputData(model);
  DecompositionPipeline decomposition;
  decomposition.connect(model, builder->GetOutputPort());
  vtkCrossVolPeeler* peeler = decomposition.peeler;
  vtkNew<vtkCrossVolStretcher> stretcher;
  stretcher->SetInputConnection(peeler->GetOutputPort());
  stretcher->SetTemplateConnection(builder->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(stretcher);
  ASSERT_TRUE(errors.empty()) << errors.front();

  vtkUnstructuredGrid* before = peeler->GetOutput();
  vtkUnstructuredGrid* after = stretcher->GetOutput();
  ASSERT_EQ(after->GetNumberOfPoints(), before->GetNumberOfPoints());
  ASSERT_EQ(after->GetNumberOfCells(), before->GetNumberOfCells());
  EXPECT_GT(stretcher->GetMoves(), 0);
  EXPECT_LE(stretcher->GetSweeps(), stretcher->GetMaximumSweeps());
  // Anchors never move (surface points neither: checked in the core test, Testing/Core/TestStretching).
  vtkDataArray* anchorIds = after->GetPointData()->GetArray("AnchorId");
  ASSERT_NE(anchorIds, nullptr);
  vtkIdType moved = 0, anchorsMoved = 0;
  for (vtkIdType p = 0; p < after->GetNumberOfPoints(); ++p)
  {
    const bool same = vtkMath::Distance2BetweenPoints(after->GetPoint(p), before->GetPoint(p)) == 0.0;
    moved += same ? 0 : 1;
    anchorsMoved += (!same && anchorIds->GetTuple1(p) >= 0) ? 1 : 0;
  }
  EXPECT_GT(moved, 0);
  EXPECT_EQ(anchorsMoved, 0);
  EXPECT_EQ(countNonPositiveTets(after), 0);
  for (const char* name : { "StretchSweeps", "StretchMoves", "StretchRefused" })
  {
    EXPECT_NE(after->GetFieldData()->GetArray(name), nullptr) << name;
  }
  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputConnection(stretcher->GetOutputPort());
  validator->SetTemplateConnection(builder->GetOutputPort());
  validator->Update();
  EXPECT_EQ(validator->GetNumberOfViolations(), 0);

  // ShapeFloor reaches the core's shape guard: without it (0) fewer moves are refused; with the
  // strictest floor (1) fewer are taken (the sweeps then stop early, having nothing to move);
  // each run stays positive.
  const vtkIdType refusedByDefault = stretcher->GetRefused();
  const vtkIdType movesByDefault = stretcher->GetMoves();
  EXPECT_DOUBLE_EQ(stretcher->GetShapeFloor(), 0.05);
  stretcher->SetShapeFloor(0.0);
  ASSERT_TRUE(updateCollectingErrors(stretcher).empty());
  EXPECT_LT(stretcher->GetRefused(), refusedByDefault);
  EXPECT_EQ(countNonPositiveTets(stretcher->GetOutput()), 0);
  stretcher->SetShapeFloor(1.0);
  ASSERT_TRUE(updateCollectingErrors(stretcher).empty());
  EXPECT_LT(stretcher->GetMoves(), movesByDefault);
  EXPECT_EQ(countNonPositiveTets(stretcher->GetOutput()), 0);

  // Tolerance reaches the core's stopping rule: a tenth of the default (1e-4) sweeps longer.
  stretcher->SetShapeFloor(0.05);
  ASSERT_TRUE(updateCollectingErrors(stretcher).empty());
  const int sweepsByDefault = stretcher->GetSweeps();
  EXPECT_DOUBLE_EQ(stretcher->GetTolerance(), 1e-4);
  stretcher->SetTolerance(1e-5);
  ASSERT_TRUE(updateCollectingErrors(stretcher).empty());
  EXPECT_GT(stretcher->GetSweeps(), sweepsByDefault);
  EXPECT_EQ(countNonPositiveTets(stretcher->GetOutput()), 0);
}

TEST(Stretcher, AModelWithoutCPolysIsAnError)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  vtkSmartPointer<vtkUnstructuredGrid> model = meshModel(sphere, farthestPoints(sphere, 4), { 0, 1, 2, 3 });
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputData(model);
  vtkNew<vtkCrossVolPatchDecomposition> patches;
  patches->SetInputData(model);
  patches->SetTemplateConnection(builder->GetOutputPort());
  vtkNew<vtkCrossVolStretcher> stretcher;
  stretcher->SetInputConnection(patches->GetOutputPort());
  stretcher->SetTemplateConnection(builder->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(stretcher);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("not decomposed into C-polys"), std::string::npos) << errors.front();
  EXPECT_EQ(stretcher->GetOutput()->GetNumberOfCells(), 0);
}
