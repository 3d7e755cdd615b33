// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkCrossVolThinPlateSplineWarp, the baseline of the map: on an affine copy of a model it must
// reproduce the affine map exactly (the spline's affine part takes all of it: nothing inverted,
// the boundary fitted, nothing outside); on a bent copy it must still interpolate the anchors but
// miss the bent boundary (the figures the CLI compares with the MVC warp); and anchors that do
// not correspond are refused.
#include "FilterTestSupport.h"

#include "vtkCrossVolThinPlateSplineWarp.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>

using namespace crossvol::test;

namespace
{
std::vector<long long> idsUpTo(int count)
{
  std::vector<long long> ids(static_cast<size_t>(count));
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

/// sphere.off meshed with its `count` farthest-point anchors.
vtkSmartPointer<vtkUnstructuredGrid> sphereModel(int count, vtkIdType tets = 2000)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  return meshModel(sphere, farthestPoints(sphere, count), idsUpTo(count), tets);
}

/// A copy of the model with every point moved by x -> A x + b.
vtkSmartPointer<vtkUnstructuredGrid> affineCopy(vtkUnstructuredGrid* model, const double a[3][3], const double b[3])
{
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->DeepCopy(model);
  for (vtkIdType p = 0; p < copy->GetNumberOfPoints(); ++p)
  {
    double x[3];
    model->GetPoint(p, x);
    double y[3];
    for (int i = 0; i < 3; ++i)
    {
      y[i] = a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] + b[i];
    }
    copy->GetPoints()->SetPoint(p, y);
  }
  return copy;
}

/// The grid with every tet's first two corners swapped: a mirrored copy made valid again.
void reorientTets(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) == VTK_TETRA)
    {
      grid->GetCellPoints(c, ids);
      const vtkIdType swapped[4] = { ids->GetId(1), ids->GetId(0), ids->GetId(2), ids->GetId(3) };
      grid->ReplaceCell(c, 4, swapped);
    }
  }
}

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* array = grid->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetTuple1(0) : -1.0;
}

/// Runs the warp, expecting no error and progress up to 1.
void runWarp(vtkCrossVolThinPlateSplineWarp* warp, vtkUnstructuredGrid* source, vtkUnstructuredGrid* target)
{
  warp->SetSourceData(source);
  warp->SetTargetData(target);
  std::vector<double> progress;
  recordProgress(warp, progress);
  const std::vector<std::string> errors = updateCollectingErrors(warp);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  ASSERT_EQ(warp->GetOutput()->GetNumberOfPoints(), source->GetNumberOfPoints());
  ASSERT_EQ(warp->GetOutput()->GetNumberOfCells(), source->GetNumberOfCells());
}
} // namespace

TEST(ThinPlateSplineWarp, AScaledCopyIsReproducedExactly)
{
  // Eight anchors, so that the spline has a non-affine part that must come out zero.
  vtkSmartPointer<vtkUnstructuredGrid> source = sphereModel(8);
  const double scale[3][3] = { { 1.7, 0, 0 }, { 0, 1.7, 0 }, { 0, 0, 1.7 } };
  const double shift[3] = { 0.3, -0.2, 0.5 };
  vtkSmartPointer<vtkUnstructuredGrid> target = affineCopy(source, scale, shift);
  vtkNew<vtkCrossVolThinPlateSplineWarp> warp;
  runWarp(warp, source, target);
  vtkUnstructuredGrid* output = warp->GetOutput();
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    double warped[3];
    double expected[3];
    output->GetPoint(p, warped);
    target->GetPoint(p, expected);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_NEAR(warped[k], expected[k], 1e-12) << "point " << p;
    }
  }
  EXPECT_EQ(warp->GetLandmarks(), 8);
  EXPECT_EQ(fieldValue(output, "InvertedTets"), 0);
  EXPECT_LE(fieldValue(output, "AnchorError"), 1e-14);
  EXPECT_LE(fieldValue(output, "BoundaryFit"), 1e-14);
  EXPECT_EQ(fieldValue(output, "OutsideShare"), 0);
  // A uniform scaling has no stretch at equal volume.
  EXPECT_NEAR(fieldValue(output, "L2StretchMean"), 1.0, 1e-9);
  EXPECT_NEAR(fieldValue(output, "L2StretchMax"), 1.0, 1e-9);
  // The contract of the MVC warp's output: the source positions and a score per cell.
  vtkDataArray* sourcePosition = output->GetPointData()->GetArray("SourcePosition");
  ASSERT_NE(sourcePosition, nullptr);
  double expected[3];
  source->GetPoint(7, expected);
  EXPECT_EQ(sourcePosition->GetComponent(7, 1), expected[1]);
  ASSERT_NE(output->GetCellData()->GetArray("Inverted"), nullptr);
  ASSERT_NE(output->GetCellData()->GetArray("L2Stretch"), nullptr);
  ASSERT_NE(output->GetPointData()->GetArray("AnchorId"), nullptr);
}

TEST(ThinPlateSplineWarp, AShearIsReproducedAndAMirrorInvertsEveryTet)
{
  vtkSmartPointer<vtkUnstructuredGrid> source = sphereModel(6);
  const double shear[3][3] = { { 1, 0.4, 0 }, { 0, 1, -0.3 }, { 0.2, 0, 1 } };
  const double shift[3] = { 0, 0, 0 };
  vtkNew<vtkCrossVolThinPlateSplineWarp> warp;
  runWarp(warp, source, affineCopy(source, shear, shift));
  EXPECT_EQ(warp->GetInvertedTets(), 0);
  EXPECT_LE(warp->GetBoundaryFit(), 1e-14);
  EXPECT_EQ(warp->GetOutsideShare(), 0);
  EXPECT_GT(warp->GetL2StretchMax(), 1.01); // a shear does stretch

  // A mirror is affine too, and turns every tet inside out: the score must see all of them.
  const double mirror[3][3] = { { -1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  vtkSmartPointer<vtkUnstructuredGrid> mirrorImage = affineCopy(source, mirror, shift);
  reorientTets(mirrorImage); // a valid target: its own tets positive
  vtkNew<vtkCrossVolThinPlateSplineWarp> mirrored;
  runWarp(mirrored, source, mirrorImage);
  EXPECT_EQ(mirrored->GetInvertedTets(), countTets(source));
  EXPECT_LE(mirrored->GetBoundaryFit(), 1e-14);
}

TEST(ThinPlateSplineWarp, SphereIntoItsBentCopy)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  for (int count : { 4, 8 })
  {
    const std::vector<std::array<double, 3>> anchors = farthestPoints(sphere, count);
    const BentCopy bent = bentCopy(sphere, anchors, 0.6);
    vtkSmartPointer<vtkUnstructuredGrid> source = meshModel(sphere, anchors, idsUpTo(count));
    vtkSmartPointer<vtkUnstructuredGrid> target = meshModel(bent.surface, bent.anchors, idsUpTo(count), 6000);
    vtkNew<vtkCrossVolThinPlateSplineWarp> warp;
    runWarp(warp, source, target);
    vtkUnstructuredGrid* output = warp->GetOutput();
    std::cout << "ThinPlateSplineWarp sphere -> bent sphere, " << count << " anchors: " << countTets(output)
              << " tets, " << warp->GetInvertedTets() << " inverted, anchor error " << warp->GetAnchorError()
              << ", boundary fit " << warp->GetBoundaryFit() << ", outside share " << warp->GetOutsideShare()
              << ", L2 stretch mean " << warp->GetL2StretchMean() << ", max " << warp->GetL2StretchMax() << ", "
              << warp->GetMapSeconds() << " s\n";
    // The spline interpolates the anchors ...
    for (long long id = 0; id < count; ++id)
    {
      const std::array<double, 3> warped = anchorPosition(output, id);
      const std::array<double, 3> expected = anchorPosition(target, id);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(warped[k], expected[k], 1e-12) << "anchor " << id << " of " << count;
      }
    }
    EXPECT_LE(warp->GetAnchorError(), 1e-12);
    // ... but not the bent boundary: it is off the target's surface, partly outside it.
    EXPECT_GT(warp->GetBoundaryFit(), 1e-3);
    EXPECT_GT(warp->GetOutsideShare(), 0.0);
    EXPECT_LT(warp->GetOutsideShare(), 1.0);
    EXPECT_EQ(warp->GetInvertedTets(), countNonPositiveTets(output));
  }
}

TEST(ThinPlateSplineWarp, AnchorsThatDoNotCorrespondAreAnError)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  const std::vector<std::array<double, 3>> anchors = farthestPoints(sphere, 4);
  vtkSmartPointer<vtkUnstructuredGrid> source = meshModel(sphere, anchors, { 0, 1, 2, 3 });
  vtkSmartPointer<vtkUnstructuredGrid> renumbered = meshModel(sphere, anchors, { 0, 1, 2, 5 });
  vtkSmartPointer<vtkUnstructuredGrid> fewer = meshModel(
    sphere, { anchors[0], anchors[1], anchors[2] }, { 0, 1, 2 });
  const struct
  {
    vtkUnstructuredGrid* source;
    vtkUnstructuredGrid* target;
    const char* message;
  } cases[] = {
    { source, renumbered, "the anchors do not correspond (the source has 4 anchors, the target 4): source anchor 3 "
                          "has no target anchor" },
    { fewer, source, "target anchor 3 has no source anchor" },
    { fewer, fewer, "needs at least 4 anchor pairs" },
    { source, nullptr, "the target model (port 1) is missing or empty" },
  };
  for (const auto& c : cases)
  {
    vtkNew<vtkCrossVolThinPlateSplineWarp> warp;
    warp->SetSourceData(c.source);
    warp->SetTargetData(c.target);
    const std::vector<std::string> errors = updateCollectingErrors(warp);
    ASSERT_EQ(errors.size(), 1u) << c.message;
    EXPECT_NE(errors.front().find("Cannot warp by the thin-plate spline: "), std::string::npos) << errors.front();
    EXPECT_NE(errors.front().find(c.message), std::string::npos) << errors.front();
    EXPECT_EQ(warp->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(warp->GetOutput()->GetNumberOfCells(), 0);
  }
}
