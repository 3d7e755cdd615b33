// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ClosestTriangleGrid.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace crossvol;

namespace
{
/// The closest distance over every triangle (what the grid must match).
double bruteForceDistance2(const SurfaceMesh& s, const Vec3& p)
{
  double best = std::numeric_limits<double>::max();
  for (const Triangle& t : s.triangles)
  {
    const Vec3 d =
      closestPointOnTriangle(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]).point - p;
    best = std::min(best, dot(d, d));
  }
  return best;
}

/// The lowest triangle id at the closest distance (the grid's tie rule).
Id bruteForceTriangle(const SurfaceMesh& s, const Vec3& p)
{
  double best = std::numeric_limits<double>::max();
  Id found = InvalidId;
  for (Id i = 0; i < static_cast<Id>(s.triangles.size()); ++i)
  {
    const Triangle& t = s.triangles[i];
    const Vec3 d =
      closestPointOnTriangle(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]).point - p;
    if (dot(d, d) < best)
    {
      best = dot(d, d);
      found = i;
    }
  }
  return found;
}
} // namespace

// On real surfaces (CGAL's hand and the genus-2 eight), at points near the surface (as the
// untangling's projections query), inside and far outside the box, and with buckets far too
// small and far too large: the grid's distance is the brute force's, and its point lies on its
// triangle at that distance.
TEST(ClosestTriangleGrid, FindsTheClosestTriangleLikeBruteForce)
{
  for (const char* name : { "hand.off", "eight.off" })
  {
    SCOPED_TRACE(name);
    const SurfaceMesh surface = test::loadSurface(name);
    ASSERT_FALSE(surface.triangles.empty());
    const BoundingBox box = boundingBox(surface.points);
    const double diagonal = box.diagonal();
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Vec3> queries;
    for (int q = 0; q < 300; ++q)
    {
      // Near the surface: a surface point shifted by up to 1 % of the diagonal.
      const Triangle& t = surface.triangles[random() % surface.triangles.size()];
      Vec3 p = (1.0 / 3.0) * (surface.points[t[0]] + surface.points[t[1]] + surface.points[t[2]]);
      for (int d = 0; d < 3; ++d)
      {
        p[d] += (unit(random) - 0.5) * 0.02 * diagonal;
      }
      queries.push_back(p);
      // Anywhere in a box twice the surface's.
      Vec3 x;
      for (int d = 0; d < 3; ++d)
      {
        x[d] = box.min[d] + (2 * unit(random) - 0.5) * (box.max[d] - box.min[d]);
      }
      queries.push_back(x);
    }
    queries.push_back(box.max + Vec3{ diagonal, 2 * diagonal, -diagonal }); // far away
    for (double bucket : { 0.0, 1e-4 * diagonal, 0.5 * diagonal })
    {
      SCOPED_TRACE("bucket " + std::to_string(bucket));
      const ClosestTriangleGrid grid(surface.points, surface.triangles, bucket);
      for (const Vec3& p : queries)
      {
        const ClosestTriangleGrid::Closest c = grid.closest(p);
        ASSERT_NE(c.triangle, InvalidId);
        const double expected = bruteForceDistance2(surface, p);
        ASSERT_NEAR(c.distance2, expected, 1e-12 * diagonal * diagonal);
        // The same triangle, ties included: skipping far buckets and triangles must not
        // change which one is returned.
        EXPECT_EQ(c.triangle, bruteForceTriangle(surface, p));
        const Triangle& t = surface.triangles[c.triangle];
        const TrianglePoint on = closestPointOnTriangle(
          p, surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]);
        EXPECT_EQ(on.point, c.onTriangle.point);
      }
    }
  }
}

// A flat square of two large triangles (no extent along z) and a tetrahedron's four faces, with
// buckets much smaller than the triangles (each triangle in many buckets), queried on a lattice
// that hits bucket planes, the box's faces and points far out: brute force's distance and
// triangle (the lower id where several are equally close).
TEST(ClosestTriangleGrid, LargeTrianglesFlatSurfacesAndBucketPlanes)
{
  const SurfaceMesh square{ { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } },
    { { 0, 1, 2 }, { 0, 2, 3 } } };
  const SurfaceMesh tetrahedron{ { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } } };
  for (const SurfaceMesh* surface : { &square, &tetrahedron })
  {
    const ClosestTriangleGrid grid(surface->points, surface->triangles, 0.125);
    for (int x = -4; x <= 12; ++x)
    {
      for (int y = -4; y <= 12; ++y)
      {
        for (int z = -4; z <= 12; z += 2)
        {
          const Vec3 p{ x * 0.125, y * 0.125, z * 0.125 };
          const ClosestTriangleGrid::Closest c = grid.closest(p);
          ASSERT_NE(c.triangle, InvalidId);
          ASSERT_NEAR(c.distance2, bruteForceDistance2(*surface, p), 1e-14)
            << p[0] << " " << p[1] << " " << p[2];
          // Lattice points on the square's diagonal or a tetrahedron's edge tie: the lower id.
          EXPECT_EQ(c.triangle, bruteForceTriangle(*surface, p));
        }
      }
    }
  }
  const ClosestTriangleGrid grid(square.points, square.triangles);
  EXPECT_EQ(grid.closest({ 0.9, 0.1, 0.5 }).triangle, 0);
  EXPECT_EQ(grid.closest({ 0.1, 0.9, -0.5 }).triangle, 1);
  EXPECT_EQ(grid.closest({ std::nan(""), 0, 0 }).triangle, InvalidId);
}

// Two parallel squares about equally far from the query, with bucket sizes that are no powers
// of two. The first triple is an exact tie whose lower ids lie on the square the grid rounds
// into a bucket whose box starts an ulp beyond it (z = 1.7, the origin at 0, buckets 0.1 wide:
// floor puts it into layer 17, whose box starts at 1.7000000000000002; found by a review): the
// tie still goes to the lower id, as brute force's does. The other triples are near ties in
// floating point (brute force's triangle either way).
TEST(ClosestTriangleGrid, TiesAcrossBucketsSurviveRounding)
{
  for (double size : { 0.1, 0.07, 0.3 })
  {
    for (const std::array<double, 3>& z : { std::array<double, 3>{ 1.7, 1.575, 1.6375 },
           std::array<double, 3>{ 0.3, 0.1, 0.2 },
           std::array<double, 3>{ 0.7, 0.9, 0.8 } })
    {
      // A far triangle from z = 0 to 2 puts the grid's origin at 0 and the squares inside.
      const SurfaceMesh squares{ { { 0, 0, z[0] },
                                   { 1, 0, z[0] },
                                   { 1, 1, z[0] },
                                   { 0, 1, z[0] },
                                   { 0, 0, z[1] },
                                   { 1, 0, z[1] },
                                   { 1, 1, z[1] },
                                   { 0, 1, z[1] },
                                   { 5, 5, 0 },
                                   { 5.1, 5, 0 },
                                   { 5, 5.1, 2 } },
        { { 0, 1, 2 }, { 0, 2, 3 }, { 4, 6, 5 }, { 4, 7, 6 }, { 8, 9, 10 } } };
      const ClosestTriangleGrid grid(squares.points, squares.triangles, size);
      for (double x : { 0.25, 0.5, 0.7 })
      {
        const Vec3 p{ x, 0.6, z[2] };
        SCOPED_TRACE("size " + std::to_string(size) + " z " + std::to_string(z[0]));
        const ClosestTriangleGrid::Closest c = grid.closest(p);
        EXPECT_DOUBLE_EQ(c.distance2, bruteForceDistance2(squares, p));
        EXPECT_EQ(c.triangle, bruteForceTriangle(squares, p));
      }
    }
  }
}

TEST(ClosestTriangleGrid, AnEmptySurfaceHasNoClosestTriangle)
{
  const std::vector<Vec3> points;
  const std::vector<Triangle> triangles;
  const ClosestTriangleGrid grid(points, triangles);
  EXPECT_EQ(grid.closest({ 1, 2, 3 }).triangle, InvalidId);
}
