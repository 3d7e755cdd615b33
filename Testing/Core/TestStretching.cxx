// SPDX-License-Identifier: AGPL-3.0-or-later
// stretchSkeleton on the decomposed sphere with four anchors and its centre: the interior curves
// get shorter (straighter) and the interior patches smaller (smoother), the surface and the
// anchors do not move, no tet becomes non-positive, and the decomposition still passes the full
// oracle.
#include "Stretching.h"
#include "TestMeshes.h"

#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "MeshQuality.h"
#include "VolumeDecomposition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace crossvol;

namespace
{
double interiorCurveLength(const ModelComplex& model, const TemplateComplex& psi)
{
  double length = 0;
  for (const LabeledEdge& c : model.curveEdges)
  {
    length += psi.isBoundaryEdge(c.domain) ? 0 : distance(model.mesh.point(c.vertices[0]), model.mesh.point(c.vertices[1]));
  }
  return length;
}

double interiorPatchArea(const ModelComplex& model, const TemplateComplex& psi)
{
  double area = 0;
  for (const LabeledFace& f : model.patchFaces)
  {
    const Vec3 &a = model.mesh.point(f.vertices[0]), &b = model.mesh.point(f.vertices[1]), &c = model.mesh.point(f.vertices[2]);
    area += psi.isBoundaryFace(f.domain) ? 0 : 0.5 * norm(cross(b - a, c - a));
  }
  return area;
}
} // namespace

TEST(Stretching, StraightensCurvesAndSmoothsPatchesOfTheCentredSphere)
{
  TemplateBuildResult built;
  ModelComplex model = test::decomposedCentredSphere(built.psi);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const double lengthBefore = interiorCurveLength(model, built.psi);
  const double areaBefore = interiorPatchArea(model, built.psi);
  const std::vector<Vec3> before = model.mesh.points();

  const StretchingResult result = stretchSkeleton(model);
  std::printf("stretching: %d sweeps, %d moves, %d refused, last move %.2e; curves %.4f -> %.4f, patches %.4f -> %.4f\n",
    result.sweeps, result.moves, result.refused, result.lastMove, lengthBefore, interiorCurveLength(model, built.psi),
    areaBefore, interiorPatchArea(model, built.psi));
  EXPECT_GT(result.moves, 0);
  EXPECT_LT(interiorCurveLength(model, built.psi), lengthBefore); // traced as shortest paths: nearly straight already
  EXPECT_LT(interiorPatchArea(model, built.psi), 0.98 * areaBefore);
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    if (model.mesh.isBoundaryVertex(v) || model.anchorOfPoint[v] != InvalidId)
    {
      ASSERT_EQ(model.mesh.point(v), before[v]) << "vertex " << v << " moved";
    }
  }
  EXPECT_EQ(measureQuality(model.mesh).nonPositiveTets, 0);
  const auto violations = validateDecomposition(model, built.psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
}

// Quiet points (Stretching.h) are skipped until a point of their star moves by more than the
// tolerance. The result must still be converged: one more sweep over every point (a fresh call,
// in which no point is quiet yet) moves none by more than a tolerance beyond what that sweep
// moves after a run that skips nothing (the shape guard's refusals leave some moves to any
// converged run, Stretching.h).
TEST(Stretching, SkippingQuietPointsStillConverges)
{
  TemplateBuildResult built;
  ModelComplex model = test::decomposedCentredSphere(built.psi);
  ASSERT_FALSE(::testing::Test::HasFailure());
  ModelComplex unskipped = model;
  const StretchingResult result = stretchSkeleton(model);
  ASSERT_LT(result.lastMove, StretchingOptions{}.tolerance) << "the test needs a converged run";
  EXPECT_GT(result.skipped, 0);
  StretchingOptions once;
  once.maxSweeps = 1;
  const StretchingResult check = stretchSkeleton(model, once);
  std::printf("stretching: %d sweeps, %d visits skipped; one full sweep after it: largest move "
              "%.2e of the diagonal\n",
    result.sweeps,
    result.skipped,
    check.lastMove);
  EXPECT_EQ(check.skipped, 0);
  // Without skipping, the same check after the converged run: the skipping may leave no more
  // than that (a refused point can pass after a neighbour's tiny move either way, Stretching.h).
  StretchingOptions everyVisit;
  everyVisit.skipQuietPoints = false;
  const StretchingResult full = stretchSkeleton(unskipped, everyVisit);
  ASSERT_LT(full.lastMove, everyVisit.tolerance);
  EXPECT_EQ(full.skipped, 0);
  const StretchingResult fullCheck = stretchSkeleton(unskipped, once);
  std::printf("without skipping: %d sweeps; one full sweep after it: %.2e of the diagonal\n",
    full.sweeps,
    fullCheck.lastMove);
  EXPECT_LT(check.lastMove, fullCheck.lastMove + once.tolerance);
}

namespace
{
std::vector<double> shapes(const TetMesh& mesh)
{
  std::vector<double> q;
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Tet& v = mesh.tet(t);
    q.push_back(shapeQuality(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])));
  }
  return q;
}

/// Tets whose shape ends below min(its shape before stretching, floor).
Id flattenedTets(const std::vector<double>& before, const std::vector<double>& after, double floor)
{
  Id count = 0;
  for (std::size_t t = 0; t < before.size(); ++t)
  {
    count += after[t] < std::min(before[t], floor) ? 1 : 0;
  }
  return count;
}
} // namespace

// The shape guard (Stretching.h): each accepted move keeps every tet around the vertex at
// min(its shape before, floor) or better, so after all sweeps every tet is at min(its shape
// before stretching, floor) or better. Without the guard (floor 0) the same stretching leaves
// tets below that: the slivers behind the L2 stretch spikes of the cube -> sphere map.
TEST(Stretching, NoTetIsFlattenedBelowTheShapeFloor)
{
  TemplateBuildResult built;
  const ModelComplex decomposed = test::decomposedCentredSphere(built.psi);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const std::vector<double> before = shapes(decomposed.mesh);
  const double floor = StretchingOptions{}.shapeFloor;

  ModelComplex guarded = decomposed;
  stretchSkeleton(guarded);
  EXPECT_EQ(flattenedTets(before, shapes(guarded.mesh), floor), 0);

  ModelComplex unguarded = decomposed;
  StretchingOptions options;
  options.shapeFloor = 0;
  stretchSkeleton(unguarded, options);
  const Id flattened = flattenedTets(before, shapes(unguarded.mesh), floor);
  std::printf("tets below min(shape before, %.2f): %d without the guard (floor 0)\n", floor, flattened);
  EXPECT_GT(flattened, 0);
}

TEST(Stretching, AModelWithoutSkeletonStaysPut)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  ModelComplex model = test::meshedModel(sphere, {}, 0);
  const std::vector<Vec3> before = model.mesh.points();
  const StretchingResult result = stretchSkeleton(model);
  EXPECT_EQ(result.moves, 0);
  EXPECT_EQ(model.mesh.points(), before);
}

TEST(Stretching, ProgressComesAfterEachSweepAndCanStopTheSweeps)
{
  TemplateBuildResult built;
  ModelComplex model = test::decomposedCentredSphere(built.psi);
  ASSERT_FALSE(::testing::Test::HasFailure());
  ModelComplex stopped = model;
  // Not stopped: one call per sweep but the last (the one that converges), rising, in (0, 1].
  std::vector<double> fractions;
  const StretchingResult result = stretchSkeleton(model,
    {},
    [&](double x)
    {
      fractions.push_back(x);
      return true;
    });
  EXPECT_FALSE(result.aborted);
  ASSERT_GT(result.sweeps, 2);
  EXPECT_EQ(static_cast<int>(fractions.size()), result.sweeps - 1);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GT(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);
  // Stopped after the first sweep: its moves are kept, no more sweeps run.
  const std::vector<Vec3> before = stopped.mesh.points();
  int calls = 0;
  const StretchingResult aborted = stretchSkeleton(stopped,
    {},
    [&](double)
    {
      ++calls;
      return false;
    });
  EXPECT_TRUE(aborted.aborted);
  EXPECT_EQ(aborted.sweeps, 1);
  EXPECT_EQ(calls, 1);
  EXPECT_GT(aborted.moves, 0);
  EXPECT_LT(aborted.moves, result.moves);
  EXPECT_NE(stopped.mesh.points(), before);
}
