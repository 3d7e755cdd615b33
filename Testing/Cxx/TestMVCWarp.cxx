// SPDX-License-Identifier: AGPL-3.0-or-later
// The MVC warp on the one pair that decomposes fully today: sphere.off with its 4 farthest-point
// anchors (a one-cell template) warped into its bent, independently meshed copy (the anchors
// moved by the same bend, as in Examples/Benchmark/DecompositionBenchmark.cxx). Every source
// point must be located, anchors must land on the target anchors and boundary points on the
// target surface; the MVC domain image of the target has inverted tets that untangling (on by
// default) repairs, and with untangling off they are reported by a warning. A missing template
// must be refused. The centred sphere (4 anchors and its centre, four C-polys) into a coarser
// mesh of itself measures the multi-C-poly case.
#include "FilterTestSupport.h"

#include "AnchorSampling.h"
#include "Untangling.h"

#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolMVCWarp.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTemplateBuilder.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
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
  DecompositionPipeline sourceDecomposition;
  DecompositionPipeline targetDecomposition;
  vtkCrossVolPatchDecomposition* sourcePatches = sourceDecomposition.patches;
  vtkCrossVolPeeler* sourcePeeler = sourceDecomposition.peeler;
  vtkCrossVolPeeler* targetPeeler = targetDecomposition.peeler;

  BentSpherePair()
  {
    vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
    const std::vector<std::array<double, 3>> anchors = farthestPoints(sphere, 4);
    const BentCopy bent = bentCopy(sphere, anchors, 0.6);

    source = meshModel(sphere, anchors, { 0, 1, 2, 3 });
    target = meshModel(bent.surface, bent.anchors, { 0, 1, 2, 3 }, 6000); // independently, more densely
    builder->SetInputData(source);
    sourceDecomposition.connect(source, builder->GetOutputPort());
    targetDecomposition.connect(target, builder->GetOutputPort());
  }

  /// The warp from the decomposed source into the decomposed target.
  void connect(vtkCrossVolMVCWarp* warp)
  {
    warp->SetSourceConnection(sourcePeeler->GetOutputPort());
    warp->SetTargetConnection(targetPeeler->GetOutputPort());
    warp->SetTemplateConnection(builder->GetOutputPort());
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
  pair.connect(warp);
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
  // The target's MVC domain image has inverted tets (3 of its ~5000 when this test was written:
  // MVC maps of a bent solid onto a tet are not bijective); untangling with the skeleton fixed
  // repairs all of them.
  EXPECT_GT(fieldValue(output, "TargetDomainInvertedBefore"), 0);
  EXPECT_EQ(fieldValue(output, "TargetDomainInverted"), 0);
  EXPECT_EQ(warp->GetTargetDomainInverted(), 0);
  EXPECT_EQ(warp->GetTargetDomainInvertedBefore(), fieldValue(output, "TargetDomainInvertedBefore"));
  EXPECT_LE(fieldValue(output, "SourceDomainInverted"), fieldValue(output, "SourceDomainInvertedBefore"));
  EXPECT_GE(fieldValue(output, "UntangleSeconds"), 0.0);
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
            << " inverted (domain images: source " << fieldValue(output, "SourceDomainInvertedBefore")
            << " -> " << fieldValue(output, "SourceDomainInverted") << ", target "
            << fieldValue(output, "TargetDomainInvertedBefore") << " -> "
            << fieldValue(output, "TargetDomainInverted") << " by untangling in "
            << fieldValue(output, "UntangleSeconds") << " s), anchor error "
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

TEST(MVCWarp, WithoutUntanglingTheFoldedTargetImageIsAWarning)
{
  BentSpherePair pair;
  vtkNew<vtkCrossVolMVCWarp> warp;
  pair.connect(warp);
  EXPECT_TRUE(warp->GetUntangle());
  warp->UntangleOff();
  const std::vector<std::string> warnings = updateCollecting(warp, vtkCommand::WarningEvent);
  vtkUnstructuredGrid* output = warp->GetOutput();
  ASSERT_GT(warp->GetTargetDomainInvertedBefore(), 0);
  EXPECT_EQ(warp->GetTargetDomainInverted(), warp->GetTargetDomainInvertedBefore());
  EXPECT_EQ(fieldValue(output, "TargetDomainInverted"), fieldValue(output, "TargetDomainInvertedBefore"));
  EXPECT_EQ(fieldValue(output, "UntangleSeconds"), 0.0);
  std::cout << "without untangling: target domain image " << warp->GetTargetDomainInverted()
            << " inverted, " << warp->GetInvertedTets() << " inverted warped tets, "
            << warp->GetUnlocatedPoints() << " unlocated, L2 stretch mean " << warp->GetL2StretchMean()
            << " max " << warp->GetL2StretchMax() << "\n";
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings.front().find("untangling off"), std::string::npos) << warnings.front();
  EXPECT_NE(warnings.front().find("ambiguous"), std::string::npos) << warnings.front();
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

namespace
{
/// The figures of one warp, for the report line.
void printWarp(const char* label, vtkCrossVolMVCWarp* warp)
{
  std::cout << label << ": domain images source " << warp->GetSourceDomainInvertedBefore() << " -> "
            << warp->GetSourceDomainInverted() << ", target " << warp->GetTargetDomainInvertedBefore()
            << " -> " << warp->GetTargetDomainInverted() << " inverted (untangling "
            << warp->GetUntangleSeconds() << " s); " << warp->GetUnlocatedPoints()
            << " unlocated points, " << warp->GetInvertedTets() << " inverted warped tets, L2 stretch mean "
            << warp->GetL2StretchMean() << " max " << warp->GetL2StretchMax() << ", anchor error "
            << warp->GetAnchorError() << ", boundary fit " << warp->GetBoundaryFit() << ", "
            << warp->GetMapSeconds() << " s\n";
}
} // namespace

// A measurement, not part of the suite (about 75 s, most of it untangling): run it with
// TestCrossVolFilters --gtest_also_run_disabled_tests --gtest_filter='*CentredSphere*'.
TEST(MVCWarp, DISABLED_CentredSphereIntoACoarserCopy)
{
  // Examples/Data/sphere-4+centre.anchors.csv: four surface anchors and an interior one, four
  // C-polys around the centre; the source at 20000 target tets, the target at 7000.
  vtkNew<vtkCrossVolAnchorReader> reader;
  reader->SetFileName(examplePath("sphere-4+centre.anchors.csv").c_str());
  reader->Update();
  vtkPolyData* anchorData = reader->GetOutput();
  std::vector<std::array<double, 3>> anchors;
  std::vector<long long> ids;
  vtkDataArray* anchorIds = anchorData->GetPointData()->GetArray("AnchorId");
  ASSERT_NE(anchorIds, nullptr);
  for (vtkIdType p = 0; p < anchorData->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    anchorData->GetPoint(p, x.data());
    anchors.push_back(x);
    ids.push_back(static_cast<long long>(anchorIds->GetTuple1(p)));
  }
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  vtkSmartPointer<vtkUnstructuredGrid> source = meshModel(sphere, anchors, ids, 20000);
  vtkSmartPointer<vtkUnstructuredGrid> target = meshModel(sphere, anchors, ids, 7000);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputData(source);
  DecompositionPipeline sourceDecomposition;
  sourceDecomposition.connect(source, builder->GetOutputPort());
  DecompositionPipeline targetDecomposition;
  targetDecomposition.connect(target, builder->GetOutputPort());
  vtkCrossVolPeeler* sourcePeeler = sourceDecomposition.peeler;
  vtkCrossVolPeeler* targetPeeler = targetDecomposition.peeler;
  ASSERT_TRUE(updateCollectingErrors(sourcePeeler).empty());
  ASSERT_TRUE(updateCollectingErrors(targetPeeler).empty());
  std::cout << "centred sphere: " << countTets(sourcePeeler->GetOutput()) << " source tets into "
            << countTets(targetPeeler->GetOutput()) << " target tets, "
            << domainsOf(sourcePeeler->GetOutput(), VTK_TETRA).size() << " C-polys\n";

  vtkNew<vtkCrossVolMVCWarp> plain;
  plain->UntangleOff();
  vtkNew<vtkCrossVolMVCWarp> untangled;
  for (vtkCrossVolMVCWarp* warp : { plain.Get(), untangled.Get() })
  {
    warp->SetSourceConnection(sourcePeeler->GetOutputPort());
    warp->SetTargetConnection(targetPeeler->GetOutputPort());
    warp->SetTemplateConnection(builder->GetOutputPort());
    updateCollectingErrors(warp);
  }
  printWarp("without untangling", plain);
  printWarp("with untangling", untangled);
  // Where the inverted warped tets are: by their number of skeleton points (points of patch
  // faces, curve edges and anchors).
  vtkUnstructuredGrid* warped = untangled->GetOutput();
  std::vector<char> onSkeleton(static_cast<size_t>(warped->GetNumberOfPoints()), 0);
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < warped->GetNumberOfCells(); ++c)
  {
    if (warped->GetCellType(c) != VTK_TETRA)
    {
      warped->GetCellPoints(c, cellPoints);
      for (vtkIdType k = 0; k < cellPoints->GetNumberOfIds(); ++k)
      {
        onSkeleton[cellPoints->GetId(k)] = 1;
      }
    }
  }
  std::array<int, 5> bySkeletonPoints{};
  vtkDataArray* inverted = warped->GetCellData()->GetArray("Inverted");
  ASSERT_NE(inverted, nullptr);
  for (vtkIdType c = 0; c < warped->GetNumberOfCells(); ++c)
  {
    if (warped->GetCellType(c) == VTK_TETRA && inverted->GetTuple1(c) > 0)
    {
      warped->GetCellPoints(c, cellPoints);
      int count = 0;
      for (vtkIdType k = 0; k < 4; ++k)
      {
        count += onSkeleton[cellPoints->GetId(k)];
      }
      ++bySkeletonPoints[count];
    }
  }
  // What untangling the warp itself would do (a figure for the next step, not the filter's job
  // yet): source positions as reference, the warped boundary (on the target surface) and the
  // anchors fixed.
  std::vector<crossvol::Vec3> reference(static_cast<size_t>(warped->GetNumberOfPoints()));
  std::vector<crossvol::Vec3> positions(reference.size());
  vtkDataArray* sourcePosition = warped->GetPointData()->GetArray("SourcePosition");
  for (vtkIdType p = 0; p < warped->GetNumberOfPoints(); ++p)
  {
    sourcePosition->GetTuple(p, reference[p].data());
    warped->GetPoint(p, positions[p].data());
  }
  crossvol::TetMesh sourceMesh;
  ASSERT_EQ(sourceMesh.build(reference, tetsOf(warped)), "");
  std::vector<char> boundary(reference.size(), 0);
  for (crossvol::Id v : sourceMesh.boundaryVertices())
  {
    boundary[v] = 1;
  }
  vtkDataArray* warpedAnchors = warped->GetPointData()->GetArray("AnchorId");
  for (vtkIdType p = 0; p < warped->GetNumberOfPoints(); ++p)
  {
    boundary[p] = boundary[p] || warpedAnchors->GetTuple1(p) >= 0; // the centre stays too
  }
  const crossvol::UntanglingReport warpUntangling = crossvol::untangle(sourceMesh, positions, boundary);
  std::cout << "untangling the warp with its boundary and anchors fixed: " << warpUntangling.invertedBefore << " -> "
            << warpUntangling.invertedAfter << " inverted, " << warpUntangling.seconds << " s\n";
  std::cout << "inverted warped tets by skeleton points 0..4: " << bySkeletonPoints[0] << " "
            << bySkeletonPoints[1] << " " << bySkeletonPoints[2] << " " << bySkeletonPoints[3]
            << " " << bySkeletonPoints[4] << "\n";
  // Measured: domain images 148 -> 0 (source) and 76 -> 0 (target), 13 -> 0 unlocated points,
  // 562 -> 555 inverted warped tets (most of them touch the skeleton: untangled domain images
  // are not enough for a foldover-free warp; untangling the warp itself, below, takes them to 0).
  EXPECT_GT(plain->GetTargetDomainInvertedBefore(), 0);
  EXPECT_EQ(untangled->GetTargetDomainInvertedBefore(), plain->GetTargetDomainInvertedBefore());
  EXPECT_EQ(untangled->GetSourceDomainInverted(), 0);
  EXPECT_EQ(untangled->GetTargetDomainInverted(), 0);
  EXPECT_EQ(untangled->GetUnlocatedPoints(), 0);
  EXPECT_LT(untangled->GetInvertedTets(), plain->GetInvertedTets());
}
