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

TEST(Stretching, AModelWithoutSkeletonStaysPut)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  ModelComplex model = test::meshedModel(sphere, {}, 0);
  const std::vector<Vec3> before = model.mesh.points();
  const StretchingResult result = stretchSkeleton(model);
  EXPECT_EQ(result.moves, 0);
  EXPECT_EQ(model.mesh.points(), before);
}
