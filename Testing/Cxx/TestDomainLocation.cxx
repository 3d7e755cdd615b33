// SPDX-License-Identifier: AGPL-3.0-or-later
// The location of template positions in a domain image (CrossVolDomainLocation.h, a private
// helper of vtkCrossVolMVCWarp, compiled into this test): a position inside a tet is mapped with
// its barycentric coordinates and no miss; one just outside every tet (by less than ClampLimit)
// is mapped clamped onto the nearest tet with its miss reported; one farther out, or in a C-poly
// the point does not belong to, is not located.
#include "CrossVolDomainLocation.h"

#include <gtest/gtest.h>

using namespace crossvol;

namespace
{
/// One tet of C-poly 0 whose domain image is the tet itself, and target positions twice it.
struct OneTet
{
  ModelComplex target;
  std::vector<Vec3> domain{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

  OneTet()
  {
    std::vector<Vec3> doubled;
    for (const Vec3& p : domain)
    {
      doubled.push_back(2.0 * p);
    }
    EXPECT_EQ(target.mesh.build(doubled, { Tet{ 0, 1, 2, 3 } }), "");
    target.tetDomain = { 0 };
  }
};

void expectNear(const Vec3& a, const Vec3& b, double tolerance)
{
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(a[k], b[k], tolerance) << "coordinate " << k;
  }
}
} // namespace

TEST(DomainLocation, InsideIsExactJustOutsideIsClampedFarOutsideIsNotLocated)
{
  OneTet one;
  vtkbridge::DomainImageLocator locator(one.target, one.domain, 1e-9);
  Vec3 mapped{ 0, 0, 0 };
  double miss = -1;
  ASSERT_TRUE(locator.map({ 0.1, 0.2, 0.3 }, { 0 }, mapped, miss));
  EXPECT_EQ(miss, 0.0);
  expectNear(mapped, { 0.2, 0.4, 0.6 }, 1e-12);

  // 1e-4 outside the face x = 0: no tet takes it within 1e-9, the nearest misses by 1e-4.
  ASSERT_TRUE(locator.map({ -1e-4, 0.2, 0.3 }, { 0 }, mapped, miss));
  EXPECT_NEAR(miss, 1e-4, 1e-12);
  EXPECT_GT(miss, 1e-9);
  EXPECT_GE(mapped[0], 0.0); // clamped onto the tet
  EXPECT_NEAR(mapped[1] / mapped[2], 0.2 / 0.3, 1e-3);

  // Beyond ClampLimit, and in a C-poly without that tet: not located.
  EXPECT_FALSE(locator.map({ -0.5, 0.2, 0.3 }, { 0 }, mapped, miss));
  EXPECT_FALSE(locator.map({ 0.1, 0.2, 0.3 }, { 1 }, mapped, miss));
}
