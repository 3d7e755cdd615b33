// SPDX-License-Identifier: AGPL-3.0-or-later
// The Peeler on real meshes: mesh -> template -> boundary decomposition -> decomposeVolume, judged
// by the full oracle (all seven checks of DESIGN.md section 5).
#include "TestMeshes.h"
#include "Stopwatch.h"

#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "ExactPredicates.h"
#include "InteriorCurveTracer.h"
#include "NonBlocking.h"
#include "TetGenMeshing.h"
#include "VolumeDecomposition.h"

#include <gtest/gtest.h>

#include <map>

#include <cstdio>
#include <set>

using namespace crossvol;

namespace
{
MeshingOptions aroundTets(Id targetTets)
{
  MeshingOptions options;
  options.targetTets = targetTets;
  return options;
}

/// Boundary, then volume; the full oracle must accept the result. Prints the stage times.
void expectFullyDecomposed(ModelComplex model, const TemplateComplex& psi, const char* name,
  VolumeDecompositionResult* out = nullptr)
{
  const Stopwatch stopwatch;
  const BoundaryDecompositionResult boundary = decomposeBoundary(model, psi);
  ASSERT_EQ(boundary.error, "");
  const double boundarySeconds = stopwatch.seconds();
  int progressCalls = 0;
  const VolumeDecompositionResult result = decomposeVolume(model, psi, [&](double) { return ++progressCalls > 0; });
  ASSERT_EQ(result.error, "");
  if (out)
  {
    *out = result;
  }
  std::printf("[%s] %d tets, %zu cells: boundary %.3f s, curves %.3f s (%d traced, %d new points), "
              "patches %.3f s (%d built, %d of them cut, %d spanned), labels %.3f s\n",
    name, model.mesh.numberOfTets(), psi.cellFaces.size(), boundarySeconds, result.curveSeconds,
    result.curvesTraced, result.newPoints, result.patchSeconds, result.patchesBuilt, result.patchesCut, result.patchesSpanned, result.labelSeconds);
  EXPECT_GT(progressCalls, 0);
  const auto violations = validateDecomposition(model, psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  const std::set<Id> domains(model.tetDomain.begin(), model.tetDomain.end());
  EXPECT_EQ(domains.size(), psi.cellFaces.size());
}

Id interiorCount(const TemplateComplex& psi, bool faces)
{
  Id count = 0;
  const Id n = static_cast<Id>(faces ? psi.faces.size() : psi.edges.size());
  for (Id i = 0; i < n; ++i)
  {
    count += (faces ? psi.isBoundaryFace(i) : psi.isBoundaryEdge(i)) ? 0 : 1;
  }
  return count;
}

/// cube.off ([-1,1]^3) with its corners as anchors 0..7 and anchor 8 at the centre.
std::vector<Anchor> cubeAnchors(const SurfaceMesh& cube)
{
  std::vector<Anchor> anchors;
  for (size_t i = 0; i < cube.points.size(); ++i)
  {
    anchors.push_back({ static_cast<Id>(i), cube.points[i] });
  }
  anchors.push_back({ 8, { 0, 0, 0 } });
  return anchors;
}
} // namespace

TEST(VolumeDecomposition, FourAnchorsOnASphereGiveOneCPoly)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  const ModelComplex model = test::meshedModel(sphere, farthestPointAnchors(sphere, 4), MeshingOptions{});
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  ASSERT_EQ(built.psi.cellFaces.size(), 1u);
  expectFullyDecomposed(model, built.psi, "sphere, 4 anchors");
}

/// The cube with its 8 corners and the centre as anchors (12 cells, 8 interior curves, 18 interior
/// faces) and the template built from it.
struct CubeWithCentre
{
  ModelComplex model;
  TemplateComplex psi;
  std::vector<Anchor> anchors;
};

CubeWithCentre cubeWithCentre()
{
  const SurfaceMesh cube = test::loadSurface("cube.off");
  CubeWithCentre c;
  c.anchors = cubeAnchors(cube);
  c.model = test::meshedModel(cube, c.anchors, aroundTets(20000));
  c.psi = buildTemplate(c.model).psi;
  return c;
}

// Paper Fig. 17's cube: 12 cells around the centre. The first patches at the interior curves are
// least-area spans (growing them failed at the cube's 8th patch), the later ones cuts.
TEST(VolumeDecomposition, CubeWithEightCornersAndACentre)
{
  const CubeWithCentre cube = cubeWithCentre();
  ASSERT_EQ(cube.psi.cellFaces.size(), 12u);
  EXPECT_EQ(interiorCount(cube.psi, false), 8);
  EXPECT_EQ(interiorCount(cube.psi, true), 18);
  VolumeDecompositionResult result;
  expectFullyDecomposed(cube.model, cube.psi, "cube, 8+1 anchors", &result);
  EXPECT_EQ(result.patchesBuilt, 18);
  EXPECT_GT(result.patchesSpanned, 0);
  EXPECT_EQ(result.patchesCut + result.patchesSpanned, 18); // none grown
}

// The cube's template on the larger sphere (the corners' radial images, put on its surface by a
// generous surface tolerance as approximate picks would be; paper Fig. 17's cube -> sphere pair).
// Face 21 fails (cut, span and growth) until more of its neighbours are built; then it is cut.
TEST(VolumeDecomposition, EightCornersAndACentreOnTheLargerSphere)
{
  const CubeWithCentre cube = cubeWithCentre();
  ASSERT_EQ(cube.psi.cellFaces.size(), 12u);
  const SurfaceMesh sphere = test::loadSurface("larger_sphere.off");
  double radius = 0;
  for (const Vec3& p : sphere.points)
  {
    radius = std::max(radius, norm(p));
  }
  std::vector<Anchor> sphereAnchors = cube.anchors;
  for (size_t i = 0; i + 1 < sphereAnchors.size(); ++i)
  {
    sphereAnchors[i].position = (radius * 0.999 / norm(cube.anchors[i].position)) * cube.anchors[i].position;
  }
  MeshingOptions options = aroundTets(20000);
  options.surfaceTolerance = 0.01;
  VolumeDecompositionResult result;
  expectFullyDecomposed(test::meshedModel(sphere, sphereAnchors, options), cube.psi, "sphere, 8+1 anchors", &result);
  EXPECT_EQ(result.patchesBuilt, 18);
  EXPECT_GT(result.patchesCut, 0);
  EXPECT_GT(result.patchesSpanned, 0);
}

TEST(VolumeDecomposition, FourAnchorsAndTheCentreOnASphere)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  const ModelComplex model = test::meshedModel(sphere, test::fourAnchorsAndCentre(sphere), 20000);
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  ASSERT_EQ(built.psi.cellFaces.size(), 4u);
  VolumeDecompositionResult result;
  expectFullyDecomposed(model, built.psi, "sphere, 4+1 anchors", &result);
  EXPECT_EQ(result.patchesBuilt, 6);
  // The three interior patches whose curves all have patches around them by then (the last
  // cells' faces) are least-area cuts; the first ones at the curves through the centre, whose
  // sides are not known yet, are least-area spans.
  EXPECT_EQ(result.patchesCut, 3);
  EXPECT_EQ(result.patchesSpanned, 3);
}

// Issue 4's genus-2 case: 48 farthest-point anchors on eight.off (36, 40 and 44 give no straight
// template or no decomposition; the paper notes that higher genus needs more anchors). Its curves
// are traced cell by cell after the patches around them: traced all first, this model failed at
// a span with a handle (VolumeDecomposition.h).
TEST(VolumeDecomposition, GenusTwoEightWithFortyEightAnchors)
{
  const SurfaceMesh eight = test::loadSurface("eight.off");
  const ModelComplex model = test::meshedModel(eight, farthestPointAnchors(eight, 48), MeshingOptions{});
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  VolumeDecompositionResult result;
  expectFullyDecomposed(model, built.psi, "eight, 48 anchors", &result);
  EXPECT_EQ(result.curvesTraced, interiorCount(built.psi, false));
  EXPECT_EQ(result.patchesBuilt, interiorCount(built.psi, true));
}

// Which construction gave the result, and the fallback attempts when one fails: the cube passes
// at once with either growth; with a tet bound it cannot meet every attempt fails on it, and the
// error names all three (VolumeDecomposition.h: both curve orders, then the other schedule).
TEST(VolumeDecomposition, FailedConstructionsAreRetriedInTheOtherOrderAndSchedule)
{
  const CubeWithCentre cube = cubeWithCentre();
  ModelComplex model = cube.model;
  ASSERT_EQ(decomposeBoundary(model, cube.psi).error, "");
  for (double growth : { 1.25, 2.0 })
  {
    ModelComplex decomposed = model;
    VolumeDecompositionOptions options;
    options.coarsenGrowth = growth;
    const VolumeDecompositionResult result = decomposeVolume(decomposed, cube.psi, {}, options);
    ASSERT_EQ(result.error, "");
    EXPECT_EQ(result.coarsenGrowthUsed, growth);
    EXPECT_EQ(result.curveOrder, CurveOrder::WithTheirCells);
    EXPECT_EQ(result.failedOrderError, "");
    EXPECT_EQ(result.failedOrderSeconds, 0.0);
  }
  // Every attempt runs into the caller's tet bound. The other schedule coarsens more often here
  // (1.25 after 2), so it is tried too.
  VolumeDecompositionOptions capped;
  capped.maxTets = model.mesh.numberOfTets() + 1; // the first patches' refinements pass it
  capped.coarsenGrowth = 2.0;
  capped.retryGrowth = 1.25;
  ModelComplex decomposed = model;
  const VolumeDecompositionResult failed = decomposeVolume(decomposed, cube.psi, {}, capped);
  EXPECT_TRUE(failed.stoppedAtTetBound);
  EXPECT_GT(failed.failedOrderSeconds, 0.0); // the two attempts before the last
  EXPECT_TRUE(test::contains(failed.error, "with the curves traced cell by cell: "))
    << failed.error;
  EXPECT_TRUE(test::contains(failed.error, "; with all curves traced first: ")) << failed.error;
  EXPECT_TRUE(test::contains(failed.error, "; cell by cell with the other coarsening schedule: "))
    << failed.error;
  EXPECT_TRUE(test::contains(
    failed.error, "over the bound of " + std::to_string(capped.maxTets) + " asked for"))
    << failed.error;
  // The default schedules: the other one coarsens less often (2 after 1.25), so after a first
  // attempt that hit the bound it is not tried, and the error says so.
  capped.coarsenGrowth = 1.25;
  capped.retryGrowth = 2.0;
  decomposed = model;
  const VolumeDecompositionResult skipped = decomposeVolume(decomposed, cube.psi, {}, capped);
  EXPECT_TRUE(test::contains(skipped.error, "; with all curves traced first: ")) << skipped.error;
  EXPECT_FALSE(test::contains(skipped.error, "; cell by cell with the other coarsening schedule: "))
    << skipped.error;
  EXPECT_TRUE(test::contains(skipped.error,
    "the other coarsening schedule was not tried: the first attempt ran into the tet bound"))
    << skipped.error;
  // Without the fallback schedule: two attempts.
  capped.retryGrowth = 0;
  decomposed = model;
  const VolumeDecompositionResult twice = decomposeVolume(decomposed, cube.psi, {}, capped);
  EXPECT_TRUE(test::contains(twice.error, "with all curves traced first: ")) << twice.error;
  EXPECT_FALSE(test::contains(twice.error, "other coarsening schedule")) << twice.error;
}

TEST(VolumeDecomposition, AnUndecomposedBoundaryIsReported)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  ModelComplex model = test::meshedModel(sphere, farthestPointAnchors(sphere, 4), MeshingOptions{});
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  const VolumeDecompositionResult result = decomposeVolume(model, built.psi);
  EXPECT_TRUE(test::contains(result.error, "the boundary is not decomposed"));
  EXPECT_TRUE(test::contains(result.error, "decompose the boundary first"));
  EXPECT_TRUE(model.patchFaces.empty());
}

TEST(VolumeDecomposition, AbortingStopsWithAMessage)
{
  const SurfaceMesh cube = test::loadSurface("cube.off");
  ModelComplex model = test::meshedModel(cube, cubeAnchors(cube), aroundTets(5000));
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  ASSERT_EQ(decomposeBoundary(model, built.psi).error, "");
  int calls = 0;
  const VolumeDecompositionResult result = decomposeVolume(model, built.psi, [&](double) { return ++calls < 2; });
  EXPECT_TRUE(test::contains(result.error, "aborted"));
  EXPECT_EQ(calls, 2); // stopped at once
}

namespace
{
/// The unit cube's five-tet template (corner tets at the odd corners 1, 2, 4, 7 around the
/// central tet 0, 3, 5, 6) with the central tet split 1 -> 4 at anchor 8, placed at the centre.
/// Anchor id = point index (corner x + 2 y + 4 z).
TemplateComplex cubeWithSplitCentreTemplate()
{
  std::vector<Vec3> points;
  for (Id v = 0; v < 8; ++v)
  {
    points.push_back({ double(v & 1), double((v >> 1) & 1), double((v >> 2) & 1) });
  }
  points.push_back({ 0.5, 0.5, 0.5 });
  std::vector<Tet> tets{ { 1, 0, 5, 3 },
    { 2, 0, 3, 6 },
    { 4, 0, 6, 5 },
    { 7, 3, 5, 6 },
    { 8, 3, 6, 5 },
    { 0, 8, 6, 5 },
    { 0, 3, 8, 5 },
    { 0, 3, 6, 8 } };
  for (Tet& t : tets)
  {
    if (orientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  TemplateComplex psi;
  const std::string error = psi.buildFromTets({ 0, 1, 2, 3, 4, 5, 6, 7, 8 }, points, tets);
  EXPECT_EQ(error, "");
  return psi;
}
} // namespace

// Paper section 3.3 (NonBlocking.h): the template puts anchor 8 in the central tet, the model
// inside the corner tet of corner 1. That corner cell is closed first (three boundary faces), and
// its least-area inner face, flat, encloses the anchor; it is rebuilt around a ball grown from the
// anchor, so the construction passes in the paper's order. Without the rebuilding it failed three
// cells later (anchor 8's curves could not leave the corner cell) and passed only with every
// curve traced first.
TEST(VolumeDecomposition, AnAnchorInsideAnotherCellIsNotEnclosed)
{
  const TemplateComplex psi = cubeWithSplitCentreTemplate();
  ASSERT_EQ(psi.cellFaces.size(), 8u);
  const SurfaceMesh cube = test::cubeSurface();
  std::vector<Anchor> anchors;
  for (Id v = 0; v < 8; ++v)
  {
    anchors.push_back({ v, cube.points[v] });
  }
  // Inside the corner tet of corner 1 (y + z < x), 0.2 from its inner face x = y + z.
  const Vec3 inner{ 0.75, 0.2, 0.2 };
  anchors.push_back({ 8, inner });
  ModelComplex model = test::meshedModel(cube, anchors, aroundTets(20000));
  ASSERT_EQ(decomposeBoundary(model, psi).error, "");
  const VolumeDecompositionResult result = decomposeVolume(model, psi);
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.curveOrder, CurveOrder::WithTheirCells);
  EXPECT_EQ(result.failedOrderError, "");
  EXPECT_EQ(result.patchesRebuiltForAnchors, 1);
  const auto violations = validateDecomposition(model, psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  // Anchor 8 is where the model has it, in the four cells of the central tet's split only.
  Id point = InvalidId;
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    point = model.anchorOfPoint[v] == 8 ? v : point;
  }
  ASSERT_NE(point, InvalidId);
  EXPECT_LT(distance(model.mesh.point(point), inner), 1e-12);
  std::set<Id> cells;
  for (Id t : model.mesh.vertexTets(point))
  {
    cells.insert(model.tetDomain[t]);
  }
  for (Id c : cells)
  {
    EXPECT_TRUE(std::binary_search(psi.cellAnchors[c].begin(), psi.cellAnchors[c].end(), 8))
      << "cell " << c;
  }
  EXPECT_EQ(cells.size(), 4u);
  // The check's pieces on the result: every cell's flood from a face of one of its patches is its
  // C-poly, which encloses no foreign anchor; the four central cells together enclose anchor 8,
  // no corner of cell 0.
  Skeleton skeleton;
  skeleton.patchOfFace.assign(model.mesh.numberOfFaces(), InvalidId);
  for (const LabeledFace& face : model.patchFaces)
  {
    skeleton
      .patchOfFace[model.mesh.findFace(face.vertices[0], face.vertices[1], face.vertices[2])] =
      face.domain;
  }
  std::vector<char> central(model.mesh.numberOfTets(), 0);
  for (Id c = 0; c < static_cast<Id>(psi.cellFaces.size()); ++c)
  {
    const Id g = psi.cellFaces[c].front();
    Id meshFace = InvalidId;
    for (const LabeledFace& face : model.patchFaces)
    {
      meshFace = face.domain == g
                   ? model.mesh.findFace(face.vertices[0], face.vertices[1], face.vertices[2])
                   : meshFace;
    }
    const std::vector<char> flooded = closedCellTets(model.mesh, psi, skeleton, c, meshFace);
    ASSERT_EQ(flooded.size(), static_cast<std::size_t>(model.mesh.numberOfTets())) << "cell " << c;
    for (Id t = 0; t < model.mesh.numberOfTets(); ++t)
    {
      ASSERT_EQ(flooded[t] != 0, model.tetDomain[t] == c) << "cell " << c << ", tet " << t;
      central[t] = central[t] || (flooded[t] && cells.count(c));
    }
    EXPECT_TRUE(enclosedForeignAnchors(model, psi, c, flooded).empty()) << "cell " << c;
  }
  EXPECT_FALSE(cells.count(0));
  EXPECT_EQ(enclosedForeignAnchors(model, psi, 0, central), std::vector<Id>{ point });
}

// The same with anchor 8 in the corner cell 0.0005 from the cube's face y = 0 (edges there are
// about 0.05): the ball around it keeps clear of the boundary patches, and the rebuilt patch
// passes between them and the anchor.
TEST(VolumeDecomposition, AnAnchorNextToTheBoundaryOfAnotherCellIsNotEnclosed)
{
  const TemplateComplex psi = cubeWithSplitCentreTemplate();
  const SurfaceMesh cube = test::cubeSurface();
  std::vector<Anchor> anchors;
  for (Id v = 0; v < 8; ++v)
  {
    anchors.push_back({ v, cube.points[v] });
  }
  anchors.push_back({ 8, { 0.9, 0.0005, 0.3 } });
  ModelComplex model = test::meshedModel(cube, anchors, aroundTets(20000));
  ASSERT_EQ(decomposeBoundary(model, psi).error, "");
  const VolumeDecompositionResult result = decomposeVolume(model, psi);
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.curveOrder, CurveOrder::WithTheirCells) << result.failedOrderError;
  EXPECT_EQ(result.patchesRebuiltForAnchors, 1);
  const auto violations = validateDecomposition(model, psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
}

// The CurveTracer filter's output: every curve traced before any interior patch. On the sphere
// with 16 anchors such curves run where later patches must be: without moving them, face 24's
// loop bounded no surface avoiding them ("no surface spanning the loop in the region avoids the
// faces it may not use") in both coarsening schedules; with curves moved it decomposes.
/// The sphere with 16 farthest-point anchors, its boundary decomposed and every interior curve
/// traced (the CurveTracer filter's output), with its template.
void sphereWithEveryCurveTraced(ModelComplex& model, TemplateBuildResult& built)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  model = test::meshedModel(sphere, farthestPointAnchors(sphere, 16), MeshingOptions{});
  built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  ASSERT_EQ(decomposeBoundary(model, built.psi).error, "");
  ASSERT_EQ(traceMissingInteriorCurves(model, built.psi).error, "");
}

TEST(VolumeDecomposition, CurvesTracedFirstAreMovedOutOfThePatchesWay)
{
  ModelComplex model;
  TemplateBuildResult built;
  sphereWithEveryCurveTraced(model, built);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const VolumeDecompositionResult result = decomposeVolume(model, built.psi);
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.failedOrderError, "");
  EXPECT_GT(result.profile.curvesMoved, 0);
  EXPECT_GE(result.curvesTraced, result.profile.curvesMoved); // each traced again at least once
  EXPECT_EQ(result.patchesBuilt, interiorCount(built.psi, true));
  // The moved curves were traced again: each template edge has its curve.
  const auto violations = validateDecomposition(model, built.psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
}

// Patches in a later patch's way (spanWithoutAPatch): on the same sphere with every curve traced
// first, face 58's span has a handle next to the patch of face 16 (one of 58's cells' faces).
// Taken out in the first attempt (PatchTakeOut::EveryAttempt), 58 is spanned at once and 16
// built again after it, and the model passes the oracle; by default the first attempt passes
// without taking anything out (58 is built after other faces), so the last attempt, the one that
// takes patches out, is not needed, and the result is the one of Never. (Without the smoothing
// rounds of the coarsenings between patches: with them the sphere's construction meets no such
// handle, 2026-12-24, and the mechanism is what is tested here.)
TEST(VolumeDecomposition, PatchesInALaterSpansWayAreTakenOutAndBuiltAgain)
{
  ModelComplex traced;
  TemplateBuildResult built;
  sphereWithEveryCurveTraced(traced, built);
  ASSERT_FALSE(::testing::Test::HasFailure());
  using TakeOut = VolumeDecompositionOptions::PatchTakeOut;
  std::map<TakeOut, Id> tets;
  for (TakeOut mode : { TakeOut::EveryAttempt, TakeOut::LastAttempt, TakeOut::Never })
  {
    ModelComplex model = traced;
    VolumeDecompositionOptions options;
    options.patchTakeOut = mode;
    options.betweenPatchSmoothingRounds = 0; // see above
    const VolumeDecompositionResult result = decomposeVolume(model, built.psi, {}, options);
    ASSERT_EQ(result.error, "");
    EXPECT_EQ(result.failedOrderError, "");
    if (mode == TakeOut::EveryAttempt)
    {
      EXPECT_GE(result.profile.patchesTakenOut, 1);
    }
    else
    {
      EXPECT_EQ(result.profile.patchesTakenOut, 0);
    }
    // Each taken out patch was built again: the model has every interior patch, once.
    EXPECT_EQ(result.patchesBuilt, interiorCount(built.psi, true));
    const auto violations = validateDecomposition(model, built.psi, ValidationScope::Full);
    EXPECT_TRUE(violations.empty()) << formatViolations(violations);
    tets[mode] = model.mesh.numberOfTets();
  }
  EXPECT_EQ(tets[TakeOut::LastAttempt], tets[TakeOut::Never]);
  EXPECT_NE(tets[TakeOut::EveryAttempt], tets[TakeOut::Never]);
}
