// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol::MeanValueInterpolator (Filters/Core/MeanValueInterpolation.h) against VTK's
// vtkMeanValueCoordinatesInterpolator, which it replaces in the domain images: summing every
// triangle exactly (opening ratio 0) it gives VTK's interpolant to rounding, and with its tree
// (the default ratio) it stays within its bound of it - on the hand, a non-convex surface.
#include "FilterTestSupport.h"

#include "MeanValueInterpolation.h"
#include "SurfaceMesh.h"

#include <vtkIdList.h>
#include <vtkMeanValueCoordinatesInterpolator.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <random>

using namespace crossvol;

TEST(MeanValueAgainstVTK, TheExactSumIsVTKsInterpolantAndTheTreeStaysClose)
{
  SurfaceMesh hand;
  ASSERT_EQ(readOff(test::meshPath("hand.off"), hand), "");
  // Values that are not linear in the position (linear ones any correct MVC reproduces).
  std::vector<Vec3> values;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : hand.points)
  {
    values.push_back({ std::sin(3 * p[0]) + p[1] * p[1], std::cos(2 * p[1]) * p[2], p[0] * p[2] });
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkIdList> triangles;
  for (const Triangle& t : hand.triangles)
  {
    for (Id v : t)
    {
      triangles->InsertNextId(v);
    }
  }
  const MeanValueInterpolator exact(hand.points, hand.triangles, values, 0.0);
  const MeanValueInterpolator tree(hand.points, hand.triangles, values);
  // Query points: midpoints between pairs of surface points; those inside the hand (a positive
  // weight sum; outside it is negative, and the interpolator refuses them) are compared.
  std::mt19937 random(7);
  std::uniform_int_distribution<std::size_t> pick(0, hand.points.size() - 1);
  std::vector<double> weights(hand.points.size());
  double exactError = 0, treeError = 0;
  int inside = 0;
  for (int k = 0; k < 400; ++k)
  {
    const Vec3 x = 0.5 * (hand.points[pick(random)] + hand.points[pick(random)]);
    Vec3 a, b;
    double weightSum = 0;
    if (!exact.interpolate(x, a, &weightSum))
    {
      EXPECT_FALSE(tree.interpolate(x, b));
      continue;
    }
    if (weightSum > 1e6)
    {
      continue; // on the surface, up to rounding (the midpoint of a mesh edge): ill-conditioned for both
    }
    ++inside;
    vtkMeanValueCoordinatesInterpolator::ComputeInterpolationWeights(x.data(), points, triangles, weights.data());
    Vec3 reference{ 0, 0, 0 };
    for (std::size_t i = 0; i < weights.size(); ++i)
    {
      reference = reference + weights[i] * values[i];
    }
    ASSERT_TRUE(tree.interpolate(x, b));
    exactError = std::max(exactError, distance(a, reference));
    treeError = std::max(treeError, distance(b, reference));
  }
  EXPECT_GT(inside, 50);
  EXPECT_LT(exactError, 1e-9);
  EXPECT_LT(treeError, 1e-2); // the values span about 2 (see TestMeanValueInterpolation)
  EXPECT_GT(treeError, 0);    // the tree is used: it is not the exact sum
}
