// SPDX-License-Identifier: AGPL-3.0-or-later
// MeanValueInterpolator on the hand (a non-convex closed surface): the exact sum reproduces
// linear functions (the linear precision of mean value coordinates), the tree stays within its
// bound of the exact sum, its error falls faster with the opening ratio than with the
// first-order term alone, a far cluster's error falls with the cube of its distance, and
// points on the surface get the surface's values.
#include "MeanValueInterpolation.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <random>

using namespace crossvol;

namespace
{
struct HandCase
{
  SurfaceMesh surface;
  std::vector<Vec3> inside; ///< tet centroids of a TetGen mesh of the hand: inside the surface
  double diameter = 0;
};

const HandCase& handCase()
{
  static const HandCase hand = [] {
    HandCase c;
    const TetMesh mesh = test::tetgenMeshFromOff(test::meshPath("hand.off"), "pq1.414Q");
    c.surface = test::boundarySurface(mesh);
    for (Id t = 0; t < mesh.numberOfTets(); t += 40)
    {
      const Tet& v = mesh.tet(t);
      c.inside.push_back(0.25 * (mesh.point(v[0]) + mesh.point(v[1]) + mesh.point(v[2]) + mesh.point(v[3])));
    }
    Vec3 low = c.surface.points[0], high = low;
    for (const Vec3& p : c.surface.points)
    {
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], p[a]);
        high[a] = std::max(high[a], p[a]);
      }
    }
    c.diameter = distance(low, high);
    return c;
  }();
  return hand;
}

/// An affine map with a rotation-like part and a shift.
Vec3 affine(const Vec3& p)
{
  return { 0.8 * p[0] - 0.3 * p[1] + 0.1 * p[2] + 2.0, 0.2 * p[0] + 1.1 * p[1] - 0.4 * p[2] - 1.0,
    -0.5 * p[0] + 0.3 * p[1] + 0.9 * p[2] + 0.5 };
}

/// Values that are not linear: the surface point's direction from the centre, scaled.
std::vector<Vec3> curvedValues(const SurfaceMesh& surface)
{
  std::vector<Vec3> values;
  for (const Vec3& p : surface.points)
  {
    values.push_back({ std::sin(3 * p[0]) + p[1] * p[1], std::cos(2 * p[1]) * p[2], p[0] * p[2] + std::sin(p[2]) });
  }
  return values;
}

/// The largest distance between the tree's and the exact interpolant over the inside points.
double largestTreeError(const HandCase& hand, const std::vector<Vec3>& values, double ratio)
{
  const MeanValueInterpolator exact(hand.surface.points, hand.surface.triangles, values, 0.0);
  const MeanValueInterpolator tree(hand.surface.points, hand.surface.triangles, values, ratio);
  double largest = 0;
  for (const Vec3& x : hand.inside)
  {
    Vec3 a, b;
    EXPECT_TRUE(exact.interpolate(x, a));
    EXPECT_TRUE(tree.interpolate(x, b));
    largest = std::max(largest, distance(a, b));
  }
  return largest;
}
} // namespace

TEST(MeanValueInterpolation, TheExactSumReproducesLinearFunctions)
{
  const HandCase& hand = handCase();
  ASSERT_GT(hand.inside.size(), 100u);
  std::vector<Vec3> values;
  for (const Vec3& p : hand.surface.points)
  {
    values.push_back(affine(p));
  }
  const MeanValueInterpolator exact(hand.surface.points, hand.surface.triangles, values, 0.0);
  double largest = 0;
  for (const Vec3& x : hand.inside)
  {
    Vec3 value;
    double weights = 0;
    ASSERT_TRUE(exact.interpolate(x, value, &weights));
    EXPECT_GT(weights, 0);
    largest = std::max(largest, distance(value, affine(x)));
  }
  EXPECT_LT(largest, 1e-9 * hand.diameter);
}

TEST(MeanValueInterpolation, TheTreeStaysCloseToTheExactSum)
{
  const HandCase& hand = handCase();
  const std::vector<Vec3> values = curvedValues(hand.surface);
  const MeanValueInterpolator tree(hand.surface.points, hand.surface.triangles, values);
  EXPECT_GT(tree.numberOfNodes(), 100u);
  // The values span about 3 units; the default ratio keeps the tree within 1e-3 of the exact
  // sum (measured 5.1e-4; 7.7e-4 with the first-order term alone at its old default, 0.2).
  const double error = largestTreeError(hand, values, MeanValueInterpolator::DefaultOpeningRatio);
  EXPECT_LT(error, 1e-3);
  EXPECT_GT(error, 0); // the tree is used
}

TEST(MeanValueInterpolation, TheTreesErrorFallsFasterWithTheSecondOrderTerm)
{
  // With the third moments (the kernel's second-order term) the tree's error on the hand falls
  // faster with the ratio than with the first-order term alone: a quarter of the ratio must give
  // under 1/150 of the error. Measured 6.0e-3 at 0.6 and 1.2e-5 at 0.15 (1/508); with the
  // first-order term alone 1.95e-2 and 3.5e-4 (1/56). (Over many clusters at once this is a
  // threshold from those figures, not a law; AFarCurvedClustersError... checks the order.)
  const HandCase& hand = handCase();
  const std::vector<Vec3> values = curvedValues(hand.surface);
  const double coarse = largestTreeError(hand, values, 0.6);
  const double fine = largestTreeError(hand, values, 0.15);
  EXPECT_GT(coarse, 0);
  EXPECT_LT(fine, coarse / 150) << "coarse " << coarse << ", fine " << fine;
}

TEST(MeanValueInterpolation, AFarCurvedClustersErrorFallsWithTheCubeOfItsDistance)
{
  // One curved patch (a paraboloid over a 4 x 4 grid, 32 triangles, radius R about 0.8) seen
  // from far away: with a ratio near 1 the whole patch is the root cluster, so the tree's value
  // is the Taylor expansion alone. Its error against the exact sum, relative to the sum, must
  // fall like (R / D)^3: doubling the distance D from 16 R divides it by about 8 (4 with the
  // first-order term alone). On a curved patch every third moment counts; on the hand, where
  // n is nearly normal to y - c, an error in the sum_i T_iik part went unseen (a reviewer's
  // mutation: it divides by 3-4 here).
  std::vector<Vec3> points;
  const int n = 4;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -0.5 + double(i) / n, y = -0.5 + double(j) / n;
      points.push_back({ x, y, 0.6 * (x * x + y * y) + 0.3 * x * y });
    }
  }
  std::vector<Triangle> triangles;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Id a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      triangles.push_back({ a, b, d }); // counter-clockwise seen from +z
      triangles.push_back({ a, d, c });
    }
  }
  std::vector<Vec3> values;
  for (const Vec3& p : points)
  {
    values.push_back({ 1.0 + std::sin(3 * p[0]) + p[1] * p[1],
      2.0 + std::cos(2 * p[1]) * p[2],
      p[0] * p[2] + std::sin(p[1]) });
  }
  const MeanValueInterpolator exact(points, triangles, values, 0.0);
  const MeanValueInterpolator tree(points, triangles, values, 0.99);
  const double radius = std::sqrt(0.5) + 0.4; // a bound of the patch's radius about its centre
  for (const Vec3& direction : { Vec3{ 0, 0, -1 }, Vec3{ 0.3, 0.2, -1 }, Vec3{ -0.6, 0.5, -1 } })
  {
    // Below the patch, where n . (y - x) > 0: the weights are positive.
    std::array<double, 2> weightError{}, numeratorError{};
    for (int k = 0; k < 2; ++k)
    {
      const double d = (k == 0 ? 16.0 : 32.0) * radius;
      const Vec3 x = (d / norm(direction)) * direction;
      Vec3 a, b;
      double weightA = 0, weightB = 0;
      ASSERT_TRUE(exact.interpolate(x, a, &weightA));
      ASSERT_TRUE(tree.interpolate(x, b, &weightB));
      weightError[k] = std::abs(weightB - weightA) / weightA;
      numeratorError[k] = distance(weightB * b, weightA * a) / norm(weightA * a);
    }
    EXPECT_GT(weightError[1], 0); // the expansion is used
    EXPECT_GT(weightError[0], 6.0 * weightError[1]) << weightError[0] << " " << weightError[1];
    EXPECT_GT(numeratorError[0], 6.0 * numeratorError[1])
      << numeratorError[0] << " " << numeratorError[1];
  }
}

TEST(MeanValueInterpolation, PointsOnTheSurfaceGetItsValues)
{
  const HandCase& hand = handCase();
  const std::vector<Vec3> values = curvedValues(hand.surface);
  const MeanValueInterpolator tree(hand.surface.points, hand.surface.triangles, values);
  for (std::size_t t = 0; t < hand.surface.triangles.size(); t += 97)
  {
    const Triangle& v = hand.surface.triangles[t];
    Vec3 value;
    ASSERT_TRUE(tree.interpolate(hand.surface.points[v[0]], value));
    EXPECT_LT(distance(value, values[v[0]]), 1e-12);
    // The centroid: the mean of the corner values (barycentric coordinates 1/3 each).
    const Vec3 centroid = (1.0 / 3.0) *
      (hand.surface.points[v[0]] + hand.surface.points[v[1]] + hand.surface.points[v[2]]);
    const Vec3 mean = (1.0 / 3.0) * (values[v[0]] + values[v[1]] + values[v[2]]);
    ASSERT_TRUE(tree.interpolate(centroid, value));
    EXPECT_LT(distance(value, mean), 1e-9);
  }
}

TEST(MeanValueInterpolation, ATriangleSeenEdgeOnAddsNothing)
{
  // Two cubes; points inside the first lie on the planes of the second's faces, outside those
  // triangles. Ju et al.'s formula divides rounding noise there (on the genus-2 eight it gave a
  // weight sum of -2.8e10); seen edge-on a triangle adds nothing, and linear functions are still
  // reproduced.
  const SurfaceMesh surface =
    test::mergedSurface(test::cubeSurface({ 0, 0, 0 }, 1.0), test::cubeSurface({ 2, 0.25, 0.25 }, 0.5));
  std::vector<Vec3> values;
  for (const Vec3& p : surface.points)
  {
    values.push_back(affine(p));
  }
  const MeanValueInterpolator exact(surface.points, surface.triangles, values, 0.0);
  for (const Vec3& x : { Vec3{ 0.5, 0.25, 0.5 }, Vec3{ 0.3, 0.75, 0.25 }, Vec3{ 0.9, 0.25, 0.75 } })
  {
    Vec3 value;
    double weights = 0;
    ASSERT_TRUE(exact.interpolate(x, value, &weights));
    EXPECT_GT(weights, 0);
    EXPECT_LT(distance(value, affine(x)), 1e-12) << x[0] << " " << x[1] << " " << x[2];
  }
}

TEST(MeanValueInterpolation, ALoneTriangleSeenEdgeOnHasNoWeight)
{
  // The triangle and interior point of the eight's C-poly 46 (48 anchors, source model) where the
  // formula gave a weight sum of -2.8e10 (x lies on the triangle's plane, 3.7e-19 off it, outside).
  const std::vector<Vec3> corners = { { -0.026248320654941752, -0.019712781644117845, 0.0012348407152063196 },
    { -0.02521160957577844, -0.04361006228202775, -0.01411331354418227 },
    { -0.02657367884086439, -0.032520833862954124, -0.004150811579395029 } };
  const Vec3 x{ -0.026736357933825707, -0.038924859972372265, -0.0068436377266957032 };
  const MeanValueInterpolator lone(corners, { Triangle{ 0, 1, 2 } }, corners, 0.0);
  Vec3 value;
  double weights = 1;
  EXPECT_FALSE(lone.interpolate(x, value, &weights)); // no weight at all: nothing to interpolate
  EXPECT_EQ(weights, 0);
}

TEST(MeanValueInterpolation, AnEmptySurfaceHasNoInterpolant)
{
  const MeanValueInterpolator empty({}, {}, {});
  Vec3 value{ 0, 0, 0 };
  double weights = 1;
  EXPECT_FALSE(empty.interpolate({ 0, 0, 0 }, value, &weights));
  EXPECT_EQ(weights, 0);
}
