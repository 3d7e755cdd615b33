// SPDX-License-Identifier: AGPL-3.0-or-later
// orientation() must give the exact sign on inputs where plain floating point gets it wrong, and
// stay exact after TetGen has re-initialized its predicates for another bounding box.
#include "ExactPredicates.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

// Shewchuk's exact (non-adaptive) predicate and TetGen's filtered one, exported by libtet.
double orient3dexact(double* pa, double* pb, double* pc, double* pd);
double orient3d(double* pa, double* pb, double* pc, double* pd);

namespace
{
using namespace crossvol;

int sign(double x)
{
  return (x > 0.0) - (x < 0.0);
}

/// The reference: Shewchuk's exact arithmetic, converted to VTK's sign convention.
int exactOrientation(Vec3 a, Vec3 b, Vec3 c, Vec3 d)
{
  return -sign(orient3dexact(a.data(), b.data(), c.data(), d.data()));
}

/// What TetGen's own orient3d says (its static filter depends on the last tetrahedralize()).
int tetgenOrientation(Vec3 a, Vec3 b, Vec3 c, Vec3 d)
{
  return -sign(orient3d(a.data(), b.data(), c.data(), d.data()));
}

/// Plain floating-point evaluation, to show which inputs are hard.
int naiveOrientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return sign(dot(cross(b - a, c - a), d - a));
}

/// Points with full 53-bit significands on the plane z = x + y, exactly: x and y in [1, 2) are
/// multiples of 2^-51, so their sum in [2, 4) is representable.
Vec3 pointOnSumPlane(std::mt19937_64& rng)
{
  std::uniform_int_distribution<std::int64_t> mantissa(0, (std::int64_t(1) << 51) - 1);
  const double x = 1.0 + std::ldexp(double(mantissa(rng)), -51);
  const double y = 1.0 + std::ldexp(double(mantissa(rng)), -51);
  return { x, y, x + y };
}

/// Four nearly coplanar points at a given scale and offset: three random points and a fourth
/// at an affine combination of them, then nudged by a few ulps in random coordinates.
std::array<Vec3, 4> nearlyCoplanar(std::mt19937_64& rng, double scale, double offset)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> ulps(-3, 3);
  std::array<Vec3, 4> p;
  for (int i = 0; i < 3; ++i)
  {
    p[i] = { offset + scale * unit(rng), offset + scale * unit(rng), offset + scale * unit(rng) };
  }
  const double s = unit(rng), t = unit(rng);
  p[3] = p[0] + s * (p[1] - p[0]) + t * (p[2] - p[0]);
  for (double& x : p[3])
  {
    for (int n = ulps(rng); n != 0; n += (n > 0 ? -1 : 1))
    {
      x = std::nextafter(x, n > 0 ? INFINITY : -INFINITY);
    }
  }
  return p;
}

/// Counts disagreements of orientation() with the exact reference on many near-degenerate
/// inputs at several scales; also counts how often `other` disagrees.
template<class Other>
std::pair<int, int> disagreementsOnNearlyCoplanar(std::uint64_t seed, Other other)
{
  std::mt19937_64 rng(seed);
  int ours = 0, theirs = 0;
  for (double scale : { 1e-9, 1e-3, 1.0, 1e3, 1e8 })
  {
    for (double offset : { 0.0, 0.3, 1e3 })
    {
      for (int n = 0; n < 4000; ++n)
      {
        const auto p = nearlyCoplanar(rng, scale, offset * scale);
        const int exact = exactOrientation(p[0], p[1], p[2], p[3]);
        ours += orientation(p[0], p[1], p[2], p[3]) != exact;
        theirs += other(p[0], p[1], p[2], p[3]) != exact;
      }
    }
  }
  return { ours, theirs };
}

TEST(ExactPredicates, SignConventionIsVtks)
{
  const Vec3 o{ 0, 0, 0 }, x{ 1, 0, 0 }, y{ 0, 1, 0 }, z{ 0, 0, 1 };
  EXPECT_EQ(orientation(o, x, y, z), 1);
  EXPECT_EQ(orientation(o, y, x, z), -1);
  EXPECT_EQ(orientation(x, y, z, o), -1); // odd permutation
  EXPECT_EQ(orientation(y, z, o, x), 1);  // even permutation
  EXPECT_EQ(orientation(o, x, y, Vec3{ 0.5, 0.5, 0 }), 0);
  EXPECT_EQ(orientation(o, o, y, z), 0);
  EXPECT_EQ(orientation(o, x, Vec3{ 2, 0, 0 }, z), 0); // three collinear points
}

TEST(ExactPredicates, SignedVolume)
{
  const Vec3 o{ 0, 0, 0 }, x{ 2, 0, 0 }, y{ 0, 3, 0 }, z{ 0, 0, 1 };
  EXPECT_DOUBLE_EQ(signedVolume(o, x, y, z), 1.0);
  EXPECT_DOUBLE_EQ(signedVolume(o, y, x, z), -1.0);
  EXPECT_DOUBLE_EQ(signedVolume(o, x, y, Vec3{ 5, 7, 0 }), 0.0);
}

TEST(ExactPredicates, ExactlyCoplanarPointsWithFullPrecisionCoordinates)
{
  std::mt19937_64 rng(7);
  int naiveWrong = 0;
  for (int n = 0; n < 20000; ++n)
  {
    const Vec3 a = pointOnSumPlane(rng), b = pointOnSumPlane(rng), c = pointOnSumPlane(rng);
    const Vec3 d = pointOnSumPlane(rng);
    ASSERT_EQ(orientation(a, b, c, d), 0) << "case " << n;
    naiveWrong += naiveOrientation(a, b, c, d) != 0;
  }
  // The case is hard: plain floating point misses zero on most of these.
  EXPECT_GT(naiveWrong, 1000);
}

TEST(ExactPredicates, OneUlpOffThePlaneHasTheSideSign)
{
  std::mt19937_64 rng(11);
  for (int n = 0; n < 5000; ++n)
  {
    const Vec3 a = pointOnSumPlane(rng), b = pointOnSumPlane(rng), c = pointOnSumPlane(rng);
    const Vec3 d = pointOnSumPlane(rng);
    // The side above the plane (larger z) has the sign of a far point above it.
    const int above = orientation(a, b, c, d + Vec3{ 0, 0, 1 });
    ASSERT_NE(above, 0);
    Vec3 up = d, down = d;
    up[2] = std::nextafter(d[2], INFINITY);
    down[2] = std::nextafter(d[2], -INFINITY);
    ASSERT_EQ(orientation(a, b, c, up), above) << "case " << n;
    ASSERT_EQ(orientation(a, b, c, down), -above) << "case " << n;
  }
}

// Kettner et al.'s classroom example lifted to 3D: q, r, s span the plane x = y and p walks a
// 256 x 256 grid of ulps around (0.5, 0.5); the exact sign is sign(i - j).
TEST(ExactPredicates, UlpGridAroundAPlane)
{
  const Vec3 q{ 12, 12, 0 }, r{ 24, 24, 0 }, s{ 0, 0, 1 };
  const double u = std::ldexp(1.0, -53);
  int naiveWrong = 0;
  for (int i = 0; i < 256; ++i)
  {
    for (int j = 0; j < 256; ++j)
    {
      const Vec3 p{ 0.5 + i * u, 0.5 + j * u, 0.0 };
      const int expected = (i > j) - (i < j);
      ASSERT_EQ(orientation(q, r, s, p), expected) << "i " << i << " j " << j;
      ASSERT_EQ(orientation(q, r, p, s), -expected);
      naiveWrong += naiveOrientation(q, r, s, p) != expected;
    }
  }
  EXPECT_GT(naiveWrong, 1000);
}

TEST(ExactPredicates, AgreesWithExactArithmeticOnNearlyCoplanarInputs)
{
  const auto [ours, naive] = disagreementsOnNearlyCoplanar(2024, naiveOrientation);
  EXPECT_EQ(ours, 0);
  EXPECT_GT(naive, 0) << "the inputs are not hard enough to test anything";
}

TEST(ExactPredicates, PermutationsAreConsistent)
{
  std::mt19937_64 rng(5);
  for (int n = 0; n < 5000; ++n)
  {
    const auto p = nearlyCoplanar(rng, 1.0, 0.1);
    const int o = orientation(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(orientation(p[1], p[0], p[2], p[3]), -o);
    ASSERT_EQ(orientation(p[1], p[2], p[0], p[3]), o);
    ASSERT_EQ(orientation(p[3], p[1], p[2], p[0]), -o);
    ASSERT_EQ(orientation(p[1], p[0], p[3], p[2]), o);
  }
}

// tetrahedralize() on a tiny model (coordinates ~1e-3) sets TetGen's static filter so small that
// its orient3d trusts rounded determinants of larger inputs; ours must not care.
TEST(ExactPredicates, StaysExactAfterTetGenRanOnATinyMesh)
{
  test::OffSurface hand = test::readOffForTest(test::meshPath("hand.off"));
  for (Vec3& p : hand.points)
  {
    p = 0.01 * p;
  }
  const TetMesh mesh = test::tetgenMesh(hand, "pQ");
  ASSERT_GT(mesh.numberOfTets(), 0);

  const auto [ours, tetgen] = disagreementsOnNearlyCoplanar(99, tetgenOrientation);
  EXPECT_EQ(ours, 0);
  // Evidence that the scenario is real: TetGen's filtered predicate now errs.
  EXPECT_GT(tetgen, 0);
}
} // namespace
