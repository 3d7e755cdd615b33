// SPDX-License-Identifier: AGPL-3.0-or-later
// The MVC warp on the one pair that decomposes fully today: sphere.off with its 4 farthest-point
// anchors (a one-cell template) warped into its bent, independently meshed copy (the anchors
// moved by the same bend, as in Examples/Benchmark/DecompositionBenchmark.cxx). Every source
// point must be located, anchors must land on the target anchors and boundary points on the
// target surface; the MVC domain image of the target has inverted tets that untangling (on by
// default) repairs, and with untangling off they are reported by a warning. A missing template
// must be refused. The centred sphere (4 anchors and its centre, four C-polys) into a coarser
// mesh of itself is the multi-C-poly case: its composed warp folds, and untangling the warp
// itself (UntangleWarp, on by default) must leave no inverted tet.
#include "FilterTestSupport.h"

#include "AnchorSampling.h"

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
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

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

/// The points on the boundary of the grid's tets (on a face of one tet only).
std::vector<vtkIdType> boundaryPointIds(vtkUnstructuredGrid* grid)
{
  std::map<std::array<vtkIdType, 3>, int> faces;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    grid->GetCellPoints(c, count, ids);
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<vtkIdType, 3> face{};
      for (int k = 0, j = 0; k < 4; ++k)
      {
        if (k != skip)
        {
          face[j++] = ids[k];
        }
      }
      std::sort(face.begin(), face.end());
      ++faces[face];
    }
  }
  std::set<vtkIdType> points;
  for (const auto& [face, count] : faces)
  {
    if (count == 1)
    {
      points.insert(face.begin(), face.end());
    }
  }
  return { points.begin(), points.end() };
}

/// How many of `ids` are at different positions in the two grids.
int movedPoints(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b, const std::vector<vtkIdType>& ids)
{
  int moved = 0;
  for (vtkIdType v : ids)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    moved += p[0] != q[0] || p[1] != q[1] || p[2] != q[2] ? 1 : 0;
  }
  return moved;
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
            << countTets(pair.targetPeeler->GetOutput()) << " target tets, "
            << fieldValue(output, "InvertedTetsBefore") << " -> " << invertedTets << " inverted ("
            << fieldValue(output, "WarpUntangleSeconds") << " s; domain images: source " << fieldValue(output, "SourceDomainInvertedBefore")
            << " -> " << fieldValue(output, "SourceDomainInverted") << ", target "
            << fieldValue(output, "TargetDomainInvertedBefore") << " -> "
            << fieldValue(output, "TargetDomainInverted") << " by untangling in "
            << fieldValue(output, "UntangleSeconds") << " s), anchor error "
            << fieldValue(output, "AnchorError") << ", boundary fit "
            << fieldValue(output, "BoundaryFit") << ", " << fieldValue(output, "MapSeconds")
            << " s\n";
  EXPECT_EQ(invertedTets, 0);
  EXPECT_EQ(warp->GetInvertedTets(), 0);
  // The composed warp's count (0 on this pair when this test was written: nothing to untangle).
  const double invertedBefore = fieldValue(output, "InvertedTetsBefore");
  EXPECT_GE(invertedBefore, invertedTets);
  EXPECT_EQ(warp->GetInvertedTetsBefore(), invertedBefore);
  EXPECT_GE(fieldValue(output, "WarpUntangleSeconds"), 0.0);
  if (invertedBefore == 0)
  {
    EXPECT_EQ(fieldValue(output, "SkeletonDrift"), 0.0); // nothing untangled, nothing moved
  }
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
            << " unlocated points, " << warp->GetInvertedTetsBefore() << " -> " << warp->GetInvertedTets()
            << " inverted warped tets (" << warp->GetWarpUntangleSeconds() << " s, skeleton drift "
            << warp->GetSkeletonDrift() << "), L2 stretch mean "
            << warp->GetL2StretchMean() << " max " << warp->GetL2StretchMax() << ", anchor error "
            << warp->GetAnchorError() << ", boundary fit " << warp->GetBoundaryFit() << ", "
            << warp->GetMapSeconds() << " s\n";
}
} // namespace

namespace
{
/// The centred sphere (Examples/Data/sphere-4+centre.anchors.csv: four surface anchors and an
/// interior one, four C-polys around the centre), the source at 20000 target tets, the target,
/// the same shape, at 7000: the multi-C-poly case.
struct CentredSpherePair
{
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  DecompositionPipeline sourceDecomposition;
  DecompositionPipeline targetDecomposition;

  CentredSpherePair()
  {
    vtkNew<vtkCrossVolAnchorReader> reader;
    reader->SetFileName(examplePath("sphere-4+centre.anchors.csv").c_str());
    reader->Update();
    vtkPolyData* anchorData = reader->GetOutput();
    std::vector<std::array<double, 3>> anchors;
    std::vector<long long> ids;
    vtkDataArray* anchorIds = anchorData->GetPointData()->GetArray("AnchorId");
    for (vtkIdType p = 0; anchorIds && p < anchorData->GetNumberOfPoints(); ++p)
    {
      std::array<double, 3> x;
      anchorData->GetPoint(p, x.data());
      anchors.push_back(x);
      ids.push_back(static_cast<long long>(anchorIds->GetTuple1(p)));
    }
    vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
    vtkSmartPointer<vtkUnstructuredGrid> source = meshModel(sphere, anchors, ids, 20000);
    vtkSmartPointer<vtkUnstructuredGrid> target = meshModel(sphere, anchors, ids, 7000);
    builder->SetInputData(source);
    sourceDecomposition.connect(source, builder->GetOutputPort());
    targetDecomposition.connect(target, builder->GetOutputPort());
  }

  /// Decomposes both models (false, with a test failure, when one fails).
  bool decompose()
  {
    const bool done = updateCollectingErrors(sourceDecomposition.peeler).empty() &&
      updateCollectingErrors(targetDecomposition.peeler).empty();
    EXPECT_TRUE(done);
    std::cout << "centred sphere: " << countTets(sourceDecomposition.peeler->GetOutput()) << " source tets into "
              << countTets(targetDecomposition.peeler->GetOutput()) << " target tets, "
              << domainsOf(sourceDecomposition.peeler->GetOutput(), VTK_TETRA).size() << " C-polys\n";
    return done;
  }

  void connect(vtkCrossVolMVCWarp* warp)
  {
    warp->SetSourceConnection(sourceDecomposition.peeler->GetOutputPort());
    warp->SetTargetConnection(targetDecomposition.peeler->GetOutputPort());
    warp->SetTemplateConnection(builder->GetOutputPort());
  }
};
} // namespace

// The multi-C-poly case: the composed warp folds (hundreds of tets, most touching the skeleton),
// untangling the warp itself repairs every one with anchors and boundary where they were.
TEST(MVCWarp, CentredSphereIntoACoarserCopy)
{
  CentredSpherePair pair;
  ASSERT_TRUE(pair.decompose());
  vtkNew<vtkCrossVolMVCWarp> warp;
  EXPECT_TRUE(warp->GetUntangleWarp());
  EXPECT_FALSE(warp->GetFixSkeleton());
  pair.connect(warp);
  std::vector<double> progress;
  recordProgress(warp, progress);
  ASSERT_TRUE(updateCollectingErrors(warp).empty());
  printWarp("centred sphere", warp);
  vtkUnstructuredGrid* output = warp->GetOutput();
  EXPECT_EQ(warp->GetSourceDomainInverted(), 0);
  EXPECT_EQ(warp->GetTargetDomainInverted(), 0);
  EXPECT_EQ(warp->GetUnlocatedPoints(), 0);
  EXPECT_GT(fieldValue(output, "InvertedTetsBefore"), 0); // 251 when this test was written
  EXPECT_EQ(fieldValue(output, "InvertedTets"), 0);
  EXPECT_EQ(countNonPositiveTets(output), 0);
  EXPECT_GT(fieldValue(output, "WarpUntangleSeconds"), 0.0);
  EXPECT_LE(fieldValue(output, "AnchorError"), 1e-12);
  EXPECT_LE(fieldValue(output, "BoundaryFit"), 1e-9);
  // The free skeleton moves (8% of the diagonal at most when this test was written).
  EXPECT_GT(fieldValue(output, "SkeletonDrift"), 0.0);
  EXPECT_LT(fieldValue(output, "SkeletonDrift"), 0.25);
  EXPECT_TRUE(std::isfinite(fieldValue(output, "L2StretchMax")));
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  // The same pair with GlobalUntangling: as valid, and no more stretched than the local method
  // (Garanzha's optimization reshapes the whole interior; WarpUntangling.h).
  EXPECT_FALSE(warp->GetGlobalUntangling());
  vtkNew<vtkCrossVolMVCWarp> global;
  global->GlobalUntanglingOn();
  pair.connect(global);
  ASSERT_TRUE(updateCollectingErrors(global).empty());
  printWarp("centred sphere, global untangling", global);
  EXPECT_EQ(global->GetInvertedTetsBefore(), warp->GetInvertedTetsBefore());
  EXPECT_EQ(global->GetInvertedTets(), 0);
  EXPECT_EQ(countNonPositiveTets(global->GetOutput()), 0);
  EXPECT_LE(global->GetAnchorError(), 1e-12);
  EXPECT_LE(global->GetBoundaryFit(), 1e-9);
  EXPECT_LE(global->GetL2StretchMean(), warp->GetL2StretchMean());
  EXPECT_LE(global->GetL2StretchMax(), warp->GetL2StretchMax());

  // MaximumUntanglingRegions reaches the warp's untangling: Global with no region has nothing
  // left to run, so the composed warp stays as it was (and says so).
  EXPECT_EQ(warp->GetMaximumUntanglingRegions(), 3);
  vtkNew<vtkCrossVolMVCWarp> none;
  none->GlobalUntanglingOn();
  none->SetMaximumUntanglingRegions(0);
  pair.connect(none);
  ASSERT_TRUE(updateCollectingErrors(none).empty());
  EXPECT_EQ(none->GetInvertedTetsBefore(), global->GetInvertedTetsBefore());
  EXPECT_EQ(none->GetInvertedTets(), none->GetInvertedTetsBefore());
  EXPECT_EQ(countNonPositiveTets(none->GetOutput()), none->GetInvertedTets());

  // SlideSurface (on by default) lets the sweeps move boundary points, on the target surface
  // only (the boundary fit above); off, every boundary point stays where the composed warp put
  // it, bit for bit.
  EXPECT_TRUE(warp->GetSlideSurface());
  vtkNew<vtkCrossVolMVCWarp> composedOnly;
  composedOnly->UntangleWarpOff();
  vtkNew<vtkCrossVolMVCWarp> heldSurface;
  heldSurface->SlideSurfaceOff();
  for (vtkCrossVolMVCWarp* variant : { composedOnly.Get(), heldSurface.Get() })
  {
    pair.connect(variant);
    ASSERT_TRUE(updateCollectingErrors(variant).empty());
  }
  const std::vector<vtkIdType> boundary = boundaryPointIds(output);
  ASSERT_FALSE(boundary.empty());
  std::printf("centred sphere: %d of %zu boundary points slid, SlideSurface off: %lld inverted\n",
    movedPoints(output, composedOnly->GetOutput(), boundary),
    boundary.size(),
    static_cast<long long>(heldSurface->GetInvertedTets()));
  EXPECT_EQ(movedPoints(heldSurface->GetOutput(), composedOnly->GetOutput(), boundary), 0);
  EXPECT_LE(heldSurface->GetBoundaryFit(), 1e-9);
}

// A measurement, not part of the suite (about 40 s): every untangling switched off and on, and
// how far freeing the skeleton moves it. Run it with
// TestCrossVolFilters --gtest_also_run_disabled_tests --gtest_filter='*CentredSphereVariants*'.
TEST(MVCWarp, DISABLED_CentredSphereVariants)
{
  CentredSpherePair pair;
  ASSERT_TRUE(pair.decompose());
  vtkNew<vtkCrossVolMVCWarp> plain;
  plain->UntangleOff();
  plain->UntangleWarpOff();
  vtkNew<vtkCrossVolMVCWarp> composed; // domain images untangled, the warp not
  composed->UntangleWarpOff();
  vtkNew<vtkCrossVolMVCWarp> skeletonFixed;
  skeletonFixed->FixSkeletonOn();
  vtkNew<vtkCrossVolMVCWarp> untangled;
  for (vtkCrossVolMVCWarp* warp : { plain.Get(), composed.Get(), skeletonFixed.Get(), untangled.Get() })
  {
    pair.connect(warp);
    updateCollectingErrors(warp);
  }
  printWarp("without untangling", plain);
  printWarp("domain images untangled", composed);
  printWarp("warp untangled, skeleton fixed", skeletonFixed);
  printWarp("warp untangled", untangled);
  // How far untangling with the skeleton free moves skeleton points (of non-tet cells), over the
  // target's diagonal: what the free skeleton costs the C-poly correspondence.
  vtkUnstructuredGrid* before = composed->GetOutput();
  vtkUnstructuredGrid* after = untangled->GetOutput();
  std::vector<char> onSkeleton(static_cast<size_t>(after->GetNumberOfPoints()), 0);
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < after->GetNumberOfCells(); ++c)
  {
    if (after->GetCellType(c) != VTK_TETRA)
    {
      after->GetCellPoints(c, cellPoints);
      for (vtkIdType k = 0; k < cellPoints->GetNumberOfIds(); ++k)
      {
        onSkeleton[cellPoints->GetId(k)] = 1;
      }
    }
  }
  double drift = 0;
  vtkIdType moved = 0;
  for (vtkIdType p = 0; p < after->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    before->GetPoint(p, x);
    after->GetPoint(p, y);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    drift = onSkeleton[p] ? std::max(drift, d) : drift;
    moved += onSkeleton[p] && d > 0 ? 1 : 0;
  }
  std::cout << "freeing the skeleton moved " << moved << " skeleton points, at most "
            << drift / pair.targetDecomposition.peeler->GetOutput()->GetLength() << " of the target's diagonal\n";
  EXPECT_NEAR(untangled->GetSkeletonDrift(),
    drift / pair.targetDecomposition.peeler->GetOutput()->GetLength(), 1e-12);
  EXPECT_EQ(skeletonFixed->GetSkeletonDrift(), 0.0);
  EXPECT_EQ(untangled->GetInvertedTetsBefore(), composed->GetInvertedTets());
  EXPECT_EQ(skeletonFixed->GetInvertedTets(), 0);
  EXPECT_EQ(untangled->GetInvertedTets(), 0);
}
