// SPDX-License-Identifier: AGPL-3.0-or-later
// Surface points through the target's boundary patches and curves (BoundarySkeletonLocation.h):
// on a refined template model whose domain image is its own geometry, with the target an affine
// image of it, every surface point must land on its affine image (the patches' barycentric
// coordinates are affine-invariant), and the places must say face, edge or nothing correctly.
#include "TestMeshes.h"

#include "BoundarySkeletonLocation.h"

#include <gtest/gtest.h>

using namespace crossvol;

namespace
{
Vec3 affine(const Vec3& p)
{
  return {
    2 * p[0] + 0.3 * p[1] + 1, -0.2 * p[0] + 1.5 * p[1] + 0.1 * p[2], 0.5 * p[2] - 0.4 * p[0] + 2
  };
}
} // namespace

TEST(BoundarySkeletonLocation, SurfacePointsLandOnTheirAffineImage)
{
  const TemplateComplex psi = test::kuhnGridTemplate(2);
  const ModelComplex model = test::randomlyRefinedModel(psi, 2000, 11);
  ModelComplex target = model;
  for (Id v = 0; v < target.mesh.numberOfPoints(); ++v)
  {
    target.mesh.setPoint(v, affine(model.mesh.point(v)));
  }
  const std::vector<Vec3>& domain = model.mesh.points(); // the template's own geometry
  const BoundarySkeletonLocator locator(target, domain, psi);
  const std::vector<BoundaryPlace> places = boundaryPlaces(model, psi);
  Id onFaces = 0, onEdges = 0;
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    const BoundaryPlace& place = places[v];
    const bool boundary = model.mesh.isBoundaryVertex(v);
    const bool anchor = model.anchorOfPoint[v] != InvalidId;
    if (!boundary || anchor)
    {
      EXPECT_EQ(place.face, InvalidId) << v;
      EXPECT_EQ(place.edge, InvalidId) << v;
      continue;
    }
    ASSERT_TRUE((place.face != InvalidId) != (place.edge != InvalidId)) << "surface point " << v;
    Vec3 out{};
    double miss = 1;
    if (place.face != InvalidId)
    {
      ++onFaces;
      EXPECT_TRUE(psi.isBoundaryFace(place.face));
      ASSERT_TRUE(locator.mapOnFace(place.face, domain[v], out, miss));
    }
    else
    {
      ++onEdges;
      EXPECT_TRUE(psi.isBoundaryEdge(place.edge));
      ASSERT_TRUE(locator.mapOnEdge(place.edge, domain[v], out, miss));
    }
    EXPECT_LT(miss, 1e-12) << v;
    EXPECT_LT(distance(out, target.mesh.point(v)), 1e-12) << "surface point " << v;
  }
  EXPECT_GT(onFaces, 20);
  EXPECT_GT(onEdges, 10);
}

TEST(BoundarySkeletonLocation, APointOffTheFaceIsClampedAndReportsItsMiss)
{
  const TemplateComplex psi = test::kuhnGridTemplate(1);
  const ModelComplex model = test::modelOfTemplate(psi);
  const BoundarySkeletonLocator locator(model, model.mesh.points(), psi);
  // Face 0 is a boundary face of the Kuhn cube; a point beyond its corners maps onto it.
  Id f = 0;
  while (!psi.isBoundaryFace(f))
  {
    ++f;
  }
  const Triangle& corners = psi.faces[f];
  Vec3 centroid{ 0, 0, 0 };
  for (Id a : corners)
  {
    centroid = centroid + (1.0 / 3.0) * psi.anchorPosition(a);
  }
  const Vec3 outside = centroid + 3.0 * (psi.anchorPosition(corners[0]) - centroid);
  Vec3 out{};
  double miss = 0;
  ASSERT_TRUE(locator.mapOnFace(f, outside, out, miss));
  EXPECT_GT(miss, 0.5);
  EXPECT_LT(distance(out, psi.anchorPosition(corners[0])), 1e-12); // clamped to the corner
}
