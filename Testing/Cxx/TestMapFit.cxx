// SPDX-License-Identifier: AGPL-3.0-or-later
// TargetSolid (CrossVolMapFit.h), the MVC warp's view of the target surface, on the unit cube
// (five tets): distances, the inside test and the projection that the warp's untangling slides
// surface points with: inside a face's triangle its plane's normal, on an edge or a corner a
// normal between the faces that meet there.
#include "CrossVolMapFit.h"

#include <gtest/gtest.h>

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
  const crossvol::vtkbridge::TargetSolid solid(cube);
  EXPECT_DOUBLE_EQ(solid.diagonal(), std::sqrt(3.0));
  EXPECT_NEAR(solid.distanceToBoundary({ 0.5, 0.5, 0.5 }), 0.5, 1e-15);
  EXPECT_TRUE(solid.isOutside({ 1.5, 0.5, 0.5 }, 1e-9));
  EXPECT_FALSE(solid.isOutside({ 0.5, 0.5, 0.5 }, 1e-9));

  // Above the top face, inside one of its triangles: the point below it, the face's normal.
  Vec3 normal;
  Vec3 closest = solid.closestBoundaryPoint({ 0.6, 0.3, 1.2 }, normal);
  EXPECT_NEAR(distance(closest, { 0.6, 0.3, 1.0 }), 0.0, 1e-15);
  EXPECT_NEAR(distance(unit(normal), { 0, 0, 1 }), 0.0, 1e-15);
  // From inside, the same face.
  closest = solid.closestBoundaryPoint({ 0.6, 0.3, 0.9 }, normal);
  EXPECT_NEAR(distance(closest, { 0.6, 0.3, 1.0 }), 0.0, 1e-15);
  EXPECT_NEAR(distance(unit(normal), { 0, 0, 1 }), 0.0, 1e-15);

  // Beyond the edge x = 1, z = 1: the point on the edge, a normal between the two faces' (one
  // face's normal would leave a step towards the other face no way off the edge).
  closest = solid.closestBoundaryPoint({ 1.2, 0.5, 1.2 }, normal);
  EXPECT_NEAR(distance(closest, { 1.0, 0.5, 1.0 }), 0.0, 1e-15);
  const Vec3 n = unit(normal);
  EXPECT_GT(n[0], 0.3);
  EXPECT_GT(n[2], 0.3);
  EXPECT_LT(std::abs(n[1]), 0.5);
  // Beyond the corner (1, 1, 1): the corner, a normal with all three components positive.
  closest = solid.closestBoundaryPoint({ 1.1, 1.2, 1.3 }, normal);
  EXPECT_NEAR(distance(closest, { 1.0, 1.0, 1.0 }), 0.0, 1e-15);
  EXPECT_GT(normal[0], 0.0);
  EXPECT_GT(normal[1], 0.0);
  EXPECT_GT(normal[2], 0.0);
}
