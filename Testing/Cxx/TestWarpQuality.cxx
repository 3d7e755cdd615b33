// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkCrossVolWarpQuality on warps with known scores: a unit cube of six tets stretched by 2 along
// x (every tet: L2 stretch 2^(-1/3) sqrt(2) at equal volume, none inverted), the same with one
// corner pushed through the cube (exactly the flipped tets inverted), and input without source
// positions (an error, empty output).
#include "FilterTestSupport.h"

#include "ExactPredicates.h"
#include "vtkCrossVolWarpQuality.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace crossvol::test;

namespace
{
const double Corners[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 } };
const vtkIdType Tets[6][4] = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 }, { 0, 4, 5, 7 }, { 0, 5, 1, 7 } };

/// The unit cube's six tets with points warped by `warp` and SourcePosition = the corners.
template <typename Warp>
vtkSmartPointer<vtkUnstructuredGrid> warpedCube(Warp warp, bool withSource = true)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> source;
  source->SetName("SourcePosition");
  source->SetNumberOfComponents(3);
  for (int v = 0; v < 8; ++v)
  {
    std::array<double, 3> p{ Corners[v][0], Corners[v][1], Corners[v][2] };
    warp(v, p);
    points->InsertNextPoint(p.data());
    source->InsertNextTuple(Corners[v]);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  for (const auto& tet : Tets)
  {
    grid->InsertNextCell(VTK_TETRA, 4, tet);
  }
  if (withSource)
  {
    grid->GetPointData()->AddArray(source);
  }
  return grid;
}
} // namespace

TEST(WarpQuality, AnAxisStretchHasTheKnownScore)
{
  vtkNew<vtkCrossVolWarpQuality> quality;
  quality->SetInputData(warpedCube([](int, std::array<double, 3>& p) { p[0] *= 2; }));
  ASSERT_TRUE(updateCollectingErrors(quality).empty());
  const double expected = std::cbrt(0.5) * std::sqrt(2.0);
  EXPECT_EQ(quality->GetInvertedTets(), 0);
  EXPECT_NEAR(quality->GetL2StretchMean(), expected, 1e-12);
  EXPECT_NEAR(quality->GetL2StretchMax(), expected, 1e-12);
  vtkDataArray* stretch = quality->GetOutput()->GetCellData()->GetArray("L2Stretch");
  ASSERT_NE(stretch, nullptr);
  for (vtkIdType c = 0; c < 6; ++c)
  {
    EXPECT_NEAR(stretch->GetTuple1(c), expected, 1e-12);
  }
}

TEST(WarpQuality, ExactlyTheFlippedTetsAreInverted)
{
  vtkNew<vtkCrossVolWarpQuality> quality;
  quality->SetInputData(warpedCube([](int v, std::array<double, 3>& p) {
    if (v == 1)
    {
      p = { 0.2, 0.9, 0.1 };
    }
  }));
  ASSERT_TRUE(updateCollectingErrors(quality).empty());
  vtkUnstructuredGrid* output = quality->GetOutput();
  vtkDataArray* inverted = output->GetCellData()->GetArray("Inverted");
  ASSERT_NE(inverted, nullptr);
  vtkIdType flipped = 0;
  for (vtkIdType c = 0; c < 6; ++c)
  {
    std::array<crossvol::Vec3, 4> p;
    for (int k = 0; k < 4; ++k)
    {
      output->GetPoint(Tets[c][k], p[k].data());
    }
    const bool positive = crossvol::orientation(p[0], p[1], p[2], p[3]) > 0;
    flipped += positive ? 0 : 1;
    EXPECT_EQ(inverted->GetTuple1(c) != 0, !positive) << "tet " << c;
  }
  EXPECT_GT(flipped, 0);
  EXPECT_EQ(quality->GetInvertedTets(), flipped);
}

TEST(WarpQuality, InputWithoutSourcePositionsIsAnError)
{
  vtkNew<vtkCrossVolWarpQuality> quality;
  quality->SetInputData(warpedCube([](int, std::array<double, 3>&) {}, false));
  const std::vector<std::string> errors = updateCollectingErrors(quality);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("SourcePosition"), std::string::npos) << errors.front();
  EXPECT_EQ(quality->GetOutput()->GetNumberOfCells(), 0);
}
