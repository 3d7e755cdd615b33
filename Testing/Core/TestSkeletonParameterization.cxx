// SPDX-License-Identifier: AGPL-3.0-or-later
// parameterizeSkeleton on decomposed real models: anchors land exactly on the template's
// corners, every skeleton point lies in its template triangle, and each patch covers its triangle
// once (unsigned mapped areas add up to the triangle's area, which fails for any fold; boundary
// patches also keep their orientation).
#include "SkeletonParameterization.h"
#include "TestMeshes.h"

#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "VolumeDecomposition.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossvol;

namespace
{
double area(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return 0.5 * norm(cross(b - a, c - a));
}

/// Checks every patch of `model` against its template triangle; returns the number of patches.
int expectPatchesCoverTheirTriangles(const ModelComplex& model, const TemplateComplex& psi)
{
  const SkeletonParameterization map = parameterizeSkeleton(model, psi);
  EXPECT_EQ(map.error, "");
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    const Id anchor = model.anchorOfPoint[v];
    if (anchor != InvalidId)
    {
      EXPECT_TRUE(map.mapped[v]);
      EXPECT_EQ(map.domain[v], psi.anchorPosition(anchor)) << "anchor " << anchor; // exactly
    }
  }
  std::vector<double> mappedArea(psi.faces.size(), 0.0);
  int inverted = 0, outside = 0;
  for (const LabeledFace& f : model.patchFaces)
  {
    const Triangle& corners = psi.faces[f.domain];
    const Vec3 &a = psi.anchorPosition(corners[0]), &b = psi.anchorPosition(corners[1]), &c = psi.anchorPosition(corners[2]);
    const double whole = area(a, b, c);
    for (Id v : f.vertices)
    {
      EXPECT_TRUE(map.mapped[v]);
      // Barycentric coordinates by areas: inside the triangle, they add up to one.
      const Vec3& p = map.domain[v];
      const double sum = area(p, b, c) + area(a, p, c) + area(a, b, p);
      outside += sum > whole * (1 + 1e-9) ? 1 : 0;
    }
    const Vec3 &p = map.domain[f.vertices[0]], &q = map.domain[f.vertices[1]], &r = map.domain[f.vertices[2]];
    mappedArea[f.domain] += area(p, q, r);
    if (psi.isBoundaryFace(f.domain))
    {
      // Boundary patches: outward in the model and on the template alike.
      const Id meshFace = model.mesh.findFace(f.vertices[0], f.vertices[1], f.vertices[2]);
      const Triangle o = model.mesh.orientedBoundaryFace(meshFace);
      const Triangle t = psi.orientedBoundaryFace(f.domain);
      const Vec3 outward = cross(psi.anchorPosition(t[1]) - psi.anchorPosition(t[0]), psi.anchorPosition(t[2]) - psi.anchorPosition(t[0]));
      const Vec3 image = cross(map.domain[o[1]] - map.domain[o[0]], map.domain[o[2]] - map.domain[o[0]]);
      inverted += dot(image, outward) > 0 ? 0 : 1;
    }
  }
  EXPECT_EQ(inverted, 0);
  EXPECT_EQ(outside, 0);
  int patches = 0;
  for (Id g = 0; g < static_cast<Id>(psi.faces.size()); ++g)
  {
    const Triangle& corners = psi.faces[g];
    const double whole = area(psi.anchorPosition(corners[0]), psi.anchorPosition(corners[1]), psi.anchorPosition(corners[2]));
    EXPECT_NEAR(mappedArea[g], whole, 1e-9 * whole) << "template face " << g;
    patches += mappedArea[g] > 0 ? 1 : 0;
  }
  return patches;
}
} // namespace

TEST(SkeletonParameterization, BoundaryPatchesOfFourAnchorsCoverTheTetFaces)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  ModelComplex model = test::meshedModel(sphere, farthestPointAnchors(sphere, 4), 0);
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  ASSERT_EQ(decomposeBoundary(model, built.psi).error, "");
  EXPECT_EQ(expectPatchesCoverTheirTriangles(model, built.psi), 4);
}

TEST(SkeletonParameterization, InteriorPatchesOfTheCentredSphereCoverTheirTriangles)
{
  TemplateBuildResult built;
  ModelComplex model = test::decomposedCentredSphere(built.psi);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(expectPatchesCoverTheirTriangles(model, built.psi), 10); // 4 boundary + 6 interior
}

TEST(SkeletonParameterization, AModelWithoutCurvesIsAnError)
{
  const SurfaceMesh sphere = test::loadSurface("sphere.off");
  const ModelComplex model = test::meshedModel(sphere, farthestPointAnchors(sphere, 4), 0);
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  const SkeletonParameterization map = parameterizeSkeleton(model, built.psi);
  EXPECT_TRUE(test::contains(map.error, "is not a simple path")) << map.error;
}
