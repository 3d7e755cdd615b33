// SPDX-License-Identifier: AGPL-3.0-or-later
// measureMap against maps whose scores are known: the identity and a uniform scaling stretch by 1
// (solids are compared at equal volume), a stretch by 2 along one axis scores sqrt((4+1+1)/3) times
// the equal-volume factor, a mirror inverts every tet, and moving one vertex through its
// opposite face inverts exactly the tets around it that flip.
#include "MapQuality.h"
#include "TestMeshes.h"

#include "ExactPredicates.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossvol;

namespace
{
TetMesh unitCubeMesh()
{
  // The unit cube cut into the six Kuhn tets around its main diagonal, all positive.
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 } };
  const std::vector<Tet> tets = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 }, { 0, 4, 5, 7 }, { 0, 5, 1, 7 } };
  TetMesh mesh;
  EXPECT_EQ(mesh.build(points, tets), "");
  return mesh;
}

std::vector<Vec3> transformed(const std::vector<Vec3>& points, const Vec3& scale)
{
  std::vector<Vec3> out;
  for (const Vec3& p : points)
  {
    out.push_back({ scale[0] * p[0], scale[1] * p[1], scale[2] * p[2] });
  }
  return out;
}
} // namespace

TEST(MapQuality, IdentityAndUniformScalingDoNotStretch)
{
  const TetMesh mesh = unitCubeMesh();
  for (double s : { 1.0, 3.0 })
  {
    const MapQuality q = measureMap(mesh.points(), transformed(mesh.points(), { s, s, s }), mesh.tets());
    EXPECT_EQ(q.invertedTets, 0);
    EXPECT_NEAR(q.l2StretchMean, 1.0, 1e-12);
    EXPECT_NEAR(q.l2StretchMax, 1.0, 1e-12);
  }
}

TEST(MapQuality, AnAxisStretchHasTheKnownScore)
{
  const TetMesh mesh = unitCubeMesh();
  const MapQuality q = measureMap(mesh.points(), transformed(mesh.points(), { 2, 1, 1 }), mesh.tets());
  // J = diag(2,1,1) scaled by 2^(-1/3) to equal volume.
  const double expected = std::cbrt(0.5) * std::sqrt((4.0 + 1.0 + 1.0) / 3.0);
  EXPECT_EQ(q.invertedTets, 0);
  for (double s : q.l2Stretch)
  {
    EXPECT_NEAR(s, expected, 1e-12);
  }
  EXPECT_NEAR(q.l2StretchMean, expected, 1e-12);
}

TEST(MapQuality, AMirrorInvertsEveryTet)
{
  const TetMesh mesh = unitCubeMesh();
  const MapQuality q = measureMap(mesh.points(), transformed(mesh.points(), { -1, 1, 1 }), mesh.tets());
  EXPECT_EQ(q.invertedTets, 6);
  EXPECT_EQ(q.l2StretchMax, 0.0); // only non-inverted tets count in the summary
}

TEST(MapQuality, AVertexPushedThroughItsStarInvertsOnlyTheFlippedTets)
{
  const TetMesh mesh = unitCubeMesh();
  std::vector<Vec3> mapped = mesh.points();
  mapped[1] = { 0.2, 0.9, 0.1 }; // corner (1,0,0) moved past the diagonal plane
  const MapQuality q = measureMap(mesh.points(), mapped, mesh.tets());
  int flipped = 0;
  for (std::size_t k = 0; k < mesh.tets().size(); ++k)
  {
    const Tet& t = mesh.tets()[k];
    const bool positive = orientation(mapped[t[0]], mapped[t[1]], mapped[t[2]], mapped[t[3]]) > 0;
    flipped += positive ? 0 : 1;
    EXPECT_EQ(q.inverted[k] != 0, !positive) << "tet " << k;
  }
  EXPECT_GT(flipped, 0);
  EXPECT_EQ(q.invertedTets, flipped);
}
