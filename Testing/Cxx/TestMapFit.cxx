// SPDX-License-Identifier: AGPL-3.0-or-later
// TargetSolid (CrossVolMapFit.h), the MVC warp's view of the target surface, on the unit cube
// (five tets): distances, the inside test and the projection that the warp's untangling slides
// surface points with: inside a face's triangle its plane's normal, on an edge or a corner a
// normal between the faces that meet there.
#include "CrossVolMapFit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace crossvol;

namespace
{
/// The unit cube as five positive tets.
TetMesh unitCube()
{
  std::vector<Vec3> points;
  for (Id v = 0; v < 8; ++v)
  {
    points.push_back({ double(v & 1), double((v >> 1) & 1), double((v >> 2) & 1) });
  }
  std::vector<Tet> tets{
    { 1, 0, 5, 3 }, { 2, 0, 3, 6 }, { 4, 0, 6, 5 }, { 7, 3, 5, 6 }, { 0, 3, 6, 5 }
  };
  for (Tet& t : tets)
  {
    const Vec3 a = points[t[1]] - points[t[0]], b = points[t[2]] - points[t[0]],
               c = points[t[3]] - points[t[0]];
    if (dot(cross(a, b), c) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  TetMesh mesh;
  EXPECT_EQ(mesh.build(std::move(points), std::move(tets)), "");
  return mesh;
}

Vec3 unit(const Vec3& a)
{
  return (1.0 / norm(a)) * a;
}
} // namespace

TEST(MapFit, TheTargetSurfacesProjectionAndItsNormals)
{
  const TetMesh cube = unitCube();
  const crossvol::vtkbridge::TargetSolid solid(cube, true);
  EXPECT_DOUBLE_EQ(solid.diagonal(), std::sqrt(3.0));
  EXPECT_NEAR(solid.distanceToBoundary({ 0.5, 0.5, 0.5 }), 0.5, 1e-15);
  EXPECT_TRUE(solid.isOutside({ 1.5, 0.5, 0.5 }, 1e-9));
  EXPECT_FALSE(solid.isOutside({ 0.5, 0.5, 0.5 }, 1e-9));
  EXPECT_FALSE(solid.isOutside({ 1.0 + 1e-12, 0.5, 0.5 }, 1e-9))
    << "within the tolerance of the surface";
  // Built without the inside test (the MVC warp's use): no tets' locator, so nothing is outside.
  const crossvol::vtkbridge::TargetSolid surfaceOnly(cube);
  EXPECT_FALSE(surfaceOnly.isOutside({ 1.5, 0.5, 0.5 }, 1e-9));

  // Above the top face, inside one of its triangles: the point below it, the face's normal
  // only (its plane, in which a step needs no projection).
  std::vector<Vec3> normals;
  Vec3 closest = solid.closestBoundaryPoint({ 0.6, 0.3, 1.2 }, normals);
  EXPECT_NEAR(distance(closest, { 0.6, 0.3, 1.0 }), 0.0, 1e-15);
  ASSERT_EQ(normals.size(), 1u);
  EXPECT_NEAR(distance(unit(normals[0]), { 0, 0, 1 }), 0.0, 1e-15);
  // From inside, the same face.
  closest = solid.closestBoundaryPoint({ 0.6, 0.3, 0.9 }, normals);
  EXPECT_NEAR(distance(closest, { 0.6, 0.3, 1.0 }), 0.0, 1e-15);
  ASSERT_EQ(normals.size(), 1u);

  // Beyond the edge x = 1, z = 1: the point on the edge; both faces' normals (one face's plane
  // alone would leave a step towards the other face no way off the edge), and last a mean
  // between them.
  const auto has = [&](const Vec3& direction)
  {
    return std::any_of(normals.begin(),
      normals.end(),
      [&](const Vec3& normal) { return distance(unit(normal), direction) < 1e-12; });
  };
  closest = solid.closestBoundaryPoint({ 1.2, 0.5, 1.2 }, normals);
  EXPECT_NEAR(distance(closest, { 1.0, 0.5, 1.0 }), 0.0, 1e-15);
  ASSERT_EQ(normals.size(), 3u);
  EXPECT_TRUE(has({ 1, 0, 0 }));
  EXPECT_TRUE(has({ 0, 0, 1 }));
  const Vec3 mean = unit(normals.back());
  EXPECT_GT(mean[0], 0.3);
  EXPECT_GT(mean[2], 0.3);
  EXPECT_LT(std::abs(mean[1]), 0.5);
  // Beyond the corner (1, 1, 1): the corner, its triangles' normals, among them the three
  // faces', and last a mean with all three components positive.
  closest = solid.closestBoundaryPoint({ 1.1, 1.2, 1.3 }, normals);
  EXPECT_NEAR(distance(closest, { 1.0, 1.0, 1.0 }), 0.0, 1e-15);
  EXPECT_GE(normals.size(), 4u);
  EXPECT_TRUE(has({ 1, 0, 0 }));
  EXPECT_TRUE(has({ 0, 1, 0 }));
  EXPECT_TRUE(has({ 0, 0, 1 }));
  EXPECT_GT(normals.back()[0], 0.0);
  EXPECT_GT(normals.back()[1], 0.0);
  EXPECT_GT(normals.back()[2], 0.0);
}
