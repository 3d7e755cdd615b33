// SPDX-License-Identifier: AGPL-3.0-or-later
// The MVC warp on the one pair that decomposes fully today: sphere.off with its 4 farthest-point
// anchors (a one-cell template) warped into its bent, independently meshed copy (the anchors
// moved by the same bend, as in Examples/Benchmark/DecompositionBenchmark.cxx). Every source
// point must be located, anchors must land on the target anchors and boundary points on the
// target surface; and a missing template must be refused.
#include "FilterTestSupport.h"

#include "vtkCrossVolMVCWarp.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTemplateBuilder.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <iostream>

using namespace crossvol::test;

namespace
{
/// The sphere with 4 anchors and its bent copy, both decomposed against the sphere's template.
struct BentSpherePair
{
  vtkSmartPointer<vtkUnstructuredGrid> source;
  vtkSmartPointer<vtkUnstructuredGrid> target;
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  vtkNew<vtkCrossVolPatchDecomposition> sourcePatches;
  vtkNew<vtkCrossVolPeeler> sourcePeeler;
  vtkNew<vtkCrossVolPatchDecomposition> targetPatches;
  vtkNew<vtkCrossVolPeeler> targetPeeler;

  BentSpherePair()
  {
    vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
    const std::vector<std::array<double, 3>> anchors = farthestPoints(sphere, 4);
    const BentCopy bent = bentCopy(sphere, anchors, 0.6);

    source = meshModel(sphere, anchors, { 0, 1, 2, 3 });
    target = meshModel(bent.surface, bent.anchors, { 0, 1, 2, 3 }, 6000); // independently, more densely
    builder->SetInputData(source);
    sourcePatches->SetInputData(source);
    sourcePatches->SetTemplateConnection(builder->GetOutputPort());
    sourcePeeler->SetInputConnection(sourcePatches->GetOutputPort());
    sourcePeeler->SetTemplateConnection(builder->GetOutputPort());
    targetPatches->SetInputData(target);
    targetPatches->SetTemplateConnection(builder->GetOutputPort());
    targetPeeler->SetInputConnection(targetPatches->GetOutputPort());
    targetPeeler->SetTemplateConnection(builder->GetOutputPort());
  }
};

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* array = grid->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetTuple1(0) : -1.0;
}
} // namespace

TEST(MVCWarp, SphereIntoItsBentCopy)
{
  BentSpherePair pair;
  vtkNew<vtkCrossVolMVCWarp> warp;
  warp->SetSourceConnection(pair.sourcePeeler->GetOutputPort());
  warp->SetTargetConnection(pair.targetPeeler->GetOutputPort());
  warp->SetTemplateConnection(pair.builder->GetOutputPort());
  std::vector<double> progress;
  recordProgress(warp, progress);
  const std::vector<std::string> errors = updateCollectingErrors(warp);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  vtkUnstructuredGrid* source = pair.sourcePeeler->GetOutput();
  vtkUnstructuredGrid* output = warp->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), source->GetNumberOfPoints());
  ASSERT_EQ(output->GetNumberOfCells(), source->GetNumberOfCells());
  EXPECT_EQ(countTets(output), countTets(source));
  vtkDataArray* sourcePosition = output->GetPointData()->GetArray("SourcePosition");
  ASSERT_NE(sourcePosition, nullptr);
  ASSERT_EQ(sourcePosition->GetNumberOfComponents(), 3);
  for (vtkIdType p = 0; p < source->GetNumberOfPoints(); ++p)
  {
    double expected[3];
    source->GetPoint(p, expected);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(sourcePosition->GetComponent(p, k), expected[k]) << "point " << p;
    }
  }
  // Same connectivity.
  vtkNew<vtkIdList> a;
  vtkNew<vtkIdList> b;
  for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(output->GetCellType(c), source->GetCellType(c));
    source->GetCellPoints(c, a);
    output->GetCellPoints(c, b);
    ASSERT_EQ(a->GetNumberOfIds(), b->GetNumberOfIds());
    for (vtkIdType k = 0; k < a->GetNumberOfIds(); ++k)
    {
      ASSERT_EQ(a->GetId(k), b->GetId(k));
    }
  }

  EXPECT_EQ(fieldValue(output, "UnlocatedPoints"), 0);
  EXPECT_EQ(warp->GetUnlocatedPoints(), 0);
  EXPECT_LE(fieldValue(output, "AnchorError"), 1e-12);
  EXPECT_LE(fieldValue(output, "BoundaryFit"), 1e-9);
  // The target's domain image is not free of inverted tets (3 of its ~5000 when this test was
  // written: MVC maps of a bent solid onto a tet are not bijective, and there is no untangling
  // yet); the figure is printed below, not asserted.
  // The warp must really move the points: the anchors follow the bend.
  for (long long id = 0; id < 4; ++id)
  {
    const std::array<double, 3> warped = anchorPosition(output, id);
    const std::array<double, 3> expected = anchorPosition(pair.targetPeeler->GetOutput(), id);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(warped[k], expected[k], 1e-12) << "anchor " << id;
    }
  }

  vtkDataArray* inverted = output->GetCellData()->GetArray("Inverted");
  ASSERT_NE(inverted, nullptr);
  double invertedSum = 0;
  for (vtkIdType c = 0; c < inverted->GetNumberOfTuples(); ++c)
  {
    invertedSum += inverted->GetTuple1(c);
  }
  const double invertedTets = fieldValue(output, "InvertedTets");
  std::cout << "MVCWarp sphere -> bent sphere: " << countTets(output) << " source tets into "
            << countTets(pair.targetPeeler->GetOutput()) << " target tets, " << invertedTets
            << " inverted (source domain image " << fieldValue(output, "SourceDomainInverted")
            << ", target " << fieldValue(output, "TargetDomainInverted") << "), anchor error "
            << fieldValue(output, "AnchorError") << ", boundary fit "
            << fieldValue(output, "BoundaryFit") << ", " << fieldValue(output, "MapSeconds")
            << " s\n";
  EXPECT_EQ(invertedTets, 0);
  EXPECT_EQ(invertedTets, invertedSum);
  EXPECT_EQ(invertedTets, static_cast<double>(countNonPositiveTets(output)));

  // L2 stretch: present on every tet, positive and finite, and the summary agrees with the cells.
  vtkDataArray* stretch = output->GetCellData()->GetArray("L2Stretch");
  ASSERT_NE(stretch, nullptr);
  double largest = 0;
  for (vtkIdType c = 0; c < stretch->GetNumberOfTuples(); ++c)
  {
    if (output->GetCellType(c) == VTK_TETRA)
    {
      largest = std::max(largest, stretch->GetTuple1(c));
    }
  }
  const double mean = fieldValue(output, "L2StretchMean");
  std::cout << "L2 stretch mean " << mean << ", max " << fieldValue(output, "L2StretchMax") << "\n";
  EXPECT_GT(mean, 0.0);
  EXPECT_LE(mean, fieldValue(output, "L2StretchMax"));
  EXPECT_TRUE(std::isfinite(largest));
  EXPECT_DOUBLE_EQ(fieldValue(output, "L2StretchMax"), largest);
  EXPECT_DOUBLE_EQ(warp->GetL2StretchMax(), largest);
}

TEST(MVCWarp, MissingTemplateIsAnError)
{
  BentSpherePair pair;
  vtkNew<vtkCrossVolMVCWarp> warp;
  warp->SetSourceConnection(pair.sourcePeeler->GetOutputPort());
  warp->SetTargetConnection(pair.targetPeeler->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(warp);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("Cannot warp: the template (port 2) is missing or empty"),
    std::string::npos)
    << errors.front();
  EXPECT_EQ(warp->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(warp->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(MVCWarp, UndecomposedModelIsAnError)
{
  BentSpherePair pair;
  vtkNew<vtkCrossVolMVCWarp> warp;
  warp->SetSourceConnection(pair.sourcePatches->GetOutputPort()); // boundary only: no C-polys
  warp->SetTargetConnection(pair.targetPeeler->GetOutputPort());
  warp->SetTemplateConnection(pair.builder->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(warp);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(
    errors.front().find("Cannot warp: the source model: tet 0 has DomainId -1"), std::string::npos)
    << errors.front();
  EXPECT_EQ(warp->GetOutput()->GetNumberOfPoints(), 0);
}
