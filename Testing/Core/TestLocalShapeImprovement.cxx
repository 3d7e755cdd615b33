// SPDX-License-Identifier: AGPL-3.0-or-later
// The local shape improvement (LocalShapeImprovement.h): on the pushed ball after the local
// untangling sweeps it keeps the map foldover-free (exact count), lowers the worst tet's energy
// and the number of poor tets, never moves a fixed point; a sliver made by flattening one star is
// taken out; a valid map with no poor tet, an inverted map and bad input are left as they are.
#include "LocalShapeImprovement.h"
#include "LocalUntangling.h"
#include "UntanglingEnergy.h"

#include "TestMeshes.h"
#include "UntanglingTestCases.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>

using namespace crossvol;
using namespace crossvol::test;

namespace
{
/// Per tet of the map: its reference volume and f (reference shapes at the current volume,
/// eps = 0), computed from the positions alone.
std::vector<std::pair<double, double>> weightedEnergies(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions)
{
  const double scale = referenceScale(tets, reference, positions);
  std::vector<std::pair<double, double>> result;
  for (const Tet& t : tets)
  {
    Eigen::Matrix3d edges, current;
    for (int i = 0; i < 3; ++i)
    {
      const Vec3 e = scale * (reference[t[i + 1]] - reference[t[0]]);
      const Vec3 c = positions[t[i + 1]] - positions[t[0]];
      edges.col(i) = Eigen::Vector3d(e[0], e[1], e[2]);
      current.col(i) = Eigen::Vector3d(c[0], c[1], c[2]);
    }
    Eigen::Matrix3d dj;
    result.emplace_back(
      edges.determinant() / 6.0, tetEnergy(current * edges.inverse(), 0.0, 1.0, dj));
  }
  return result;
}

/// The largest f over the tets of the map.
double worstEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions)
{
  double worst = 0;
  for (const auto& [weight, f] : weightedEnergies(tets, reference, positions))
  {
    worst = std::max(worst, f);
  }
  return worst;
}

/// The energy the pass lowers: the sum over the tets of their reference volume times f.
double totalEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions)
{
  double total = 0;
  for (const auto& [weight, f] : weightedEnergies(tets, reference, positions))
  {
    total += weight * f;
  }
  return total;
}

/// The pushed ball made valid by the local sweeps: valid, with the slivers the sweeps leave.
std::vector<Vec3> sweptBall(const TetMesh& mesh, const std::vector<char>& fixed, int pushes = 20)
{
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, pushes, pushed);
  const LocalUntanglingReport local = untangleLocally(mesh.tets(), points, freedomOfFlags(fixed));
  EXPECT_EQ(local.invertedAfter, 0);
  return points;
}
} // namespace

TEST(LocalShapeImprovement, TheVertexHessianIsTheDerivativeOfTheGradient)
{
  // barrierEnergyOfVertex's closed forms against tetEnergy (value, and its dF/dJ times n for the
  // gradient) and against central differences of that gradient (the Hessian), at a few
  // positive, distorted tets and vertex rows n; lambda 1 and 3.
  const Eigen::Matrix3d base =
    (Eigen::Matrix3d() << 1.3, 0.2, -0.1, 0.05, 0.7, 0.3, -0.2, 0.1, 1.1).finished();
  for (int variant = 0; variant < 3; ++variant)
  {
    const Eigen::Matrix3d j0 =
      variant == 0   ? base
      : variant == 1 ? Eigen::Matrix3d(base * base)
                     : Eigen::Matrix3d(Eigen::Matrix3d::Identity() + 0.3 * base.transpose());
    ASSERT_GT(j0.determinant(), 0);
    const Eigen::Vector3d n = Eigen::Vector3d(0.4, -0.9, 0.25) * (1.0 + variant);
    for (double lambda : { 1.0, 3.0 })
    {
      Eigen::Vector3d gradient;
      Eigen::Matrix3d hessian;
      const double f = barrierEnergyOfVertex(j0, n, lambda, gradient, hessian);
      Eigen::Matrix3d dj;
      EXPECT_NEAR(f, tetEnergy(j0, 0.0, lambda, dj), 1e-12 * std::abs(f));
      EXPECT_LT((gradient - dj * n).norm(), 1e-10 * std::max(1.0, gradient.norm()));
      EXPECT_LT((hessian - hessian.transpose()).norm(), 1e-12 * hessian.norm());
      const double h = 1e-6;
      for (int a = 0; a < 3; ++a)
      {
        // x moves by +-h along axis a: J = J0 + (+-h e_a) n^T.
        Eigen::Vector3d plus, minus;
        Eigen::Matrix3d unused;
        barrierEnergyOfVertex(
          j0 + h * Eigen::Vector3d::Unit(a) * n.transpose(), n, lambda, plus, unused);
        barrierEnergyOfVertex(
          j0 - h * Eigen::Vector3d::Unit(a) * n.transpose(), n, lambda, minus, unused);
        const Eigen::Vector3d column = (plus - minus) / (2 * h);
        EXPECT_LT((column - hessian.col(a)).norm(), 1e-6 * std::max(1.0, hessian.norm()))
          << "variant " << variant << " lambda " << lambda << " column " << a;
      }
    }
  }
}

TEST(LocalShapeImprovement, ImprovesTheSweptBallAndKeepsItValid)
{
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = sweptBall(mesh, fixed);
  ASSERT_EQ(countNonPositive(mesh.tets(), points), 0);
  const std::vector<Vec3> before = points;
  const double worstBefore = worstEnergy(mesh.tets(), mesh.points(), points);
  const LocalShapeReport report = improveShapeLocally(mesh.tets(), mesh.points(), points, fixed);
  ASSERT_TRUE(report.error.empty()) << report.error;
  EXPECT_GT(report.poorBefore, 0);
  EXPECT_LT(report.poorAfter, report.poorBefore);
  EXPECT_GT(report.moves, 0);
  EXPECT_NEAR(report.worstBefore, worstBefore, 1e-9 * worstBefore);
  EXPECT_LT(report.worstAfter, 0.5 * report.worstBefore);
  EXPECT_NEAR(
    worstEnergy(mesh.tets(), mesh.points(), points), report.worstAfter, 1e-9 * report.worstAfter);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      EXPECT_EQ(points[v], before[v]) << "fixed point " << v << " moved";
    }
  }
}

TEST(LocalShapeImprovement, SettledPointsWaitUntilTheirStarChanges)
{
  // With a tolerance that most visits stay under, their points settle after one visit and are
  // skipped in the next sweeps, while the few that move by more go on (and unsettle their
  // stars). The result stays valid and no worse.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = sweptBall(mesh, fixed);
  LocalShapeOptions options;
  options.tolerance = 0.3;
  const LocalShapeReport report =
    improveShapeLocally(mesh.tets(), mesh.points(), points, fixed, options);
  ASSERT_TRUE(report.error.empty()) << report.error;
  std::printf("tolerance %g: %d sweeps, %d moves, %d visits skipped\n",
    options.tolerance,
    report.sweeps,
    report.moves,
    report.skipped);
  EXPECT_GE(report.sweeps, 2);
  EXPECT_GT(report.skipped, 0);
  EXPECT_LE(report.worstAfter, report.worstBefore);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
}

TEST(LocalShapeImprovement, EverySweepLowersTheEnergyComputedFromThePositions)
{
  // Each move lowers its star's energy as the visit evaluates it (from the star's terms, which
  // keep det J and |J|^2 as functions of the point's offset), and the other tets do not change:
  // so the total, computed afresh from the positions, must fall with every sweep. (A move
  // judged by a wrong star energy need not lower this one; TheResultDoesNotDependOnTheThread-
  // Count checks where the pass ends.)
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  const std::vector<Vec3> swept = sweptBall(mesh, fixed);
  double previous = totalEnergy(mesh.tets(), mesh.points(), swept);
  for (int sweeps = 1; sweeps <= 4; ++sweeps)
  {
    std::vector<Vec3> points = swept;
    LocalShapeOptions options;
    options.maxSweeps = sweeps;
    const LocalShapeReport report =
      improveShapeLocally(mesh.tets(), mesh.points(), points, fixed, options);
    ASSERT_TRUE(report.error.empty()) << report.error;
    const double energy = totalEnergy(mesh.tets(), mesh.points(), points);
    if (report.sweeps < sweeps)
    {
      // The pass ended by itself after the sweeps of the previous run: the same positions.
      EXPECT_GE(report.sweeps, 2);
      EXPECT_EQ(energy, previous);
      break;
    }
    EXPECT_LT(energy, previous) << "after " << sweeps << " sweeps";
    previous = energy;
  }
}

TEST(LocalShapeImprovement, TheResultDoesNotDependOnTheThreadCount)
{
  // The points of a sweep move in colour classes whose points share no tet (in parallel within
  // a class): one thread and three must give the same positions bit for bit. The ball has
  // about 58k tets and 400 pushed points, so that classes have the 64 points and more that
  // start a thread (IndependentPoints.h); the 4,000-tet ball's never did (a reviewer's strace).
  const TetMesh mesh = test::meshedModel(test::loadSurface("sphere.off"), {}, 60000).mesh;
  const std::vector<char> fixed = boundaryFlags(mesh);
  const std::vector<Vec3> swept = sweptBall(mesh, fixed, 400);
  std::vector<Vec3> one = swept, three = swept;
  LocalShapeOptions options;
  options.threads = 1;
  const LocalShapeReport first =
    improveShapeLocally(mesh.tets(), mesh.points(), one, fixed, options);
  options.threads = 3;
  const LocalShapeReport second =
    improveShapeLocally(mesh.tets(), mesh.points(), three, fixed, options);
  ASSERT_TRUE(first.error.empty()) << first.error;
  EXPECT_GT(first.moves, 0);
  EXPECT_EQ(first.moves, second.moves);
  EXPECT_EQ(first.skipped, second.skipped);
  EXPECT_EQ(first.sweeps, second.sweeps);
  EXPECT_EQ(first.poorAfter, second.poorAfter);
  // And the pass takes every poor tet out of this ball: with a wrong term in the visit's
  // evaluation it does not (the sign of |J|^2's linear part flipped left 2,599 of 8,616).
  EXPECT_GT(first.poorBefore, 1000);
  EXPECT_EQ(first.poorAfter, 0);
  EXPECT_EQ(one, three);
  EXPECT_EQ(countNonPositive(mesh.tets(), three), 0);
}

TEST(LocalShapeImprovement, TakesOutAFlattenedStar)
{
  // One interior point moved towards the opposite face of one of its tets, as far as its star
  // stays valid (bisection): some tet of its star is then nearly flat.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = mesh.points();
  Id chosen = InvalidId;
  for (Id v = 0; v < mesh.numberOfPoints() && chosen == InvalidId; ++v)
  {
    if (!fixed[v] && !mesh.vertexTets(v).empty())
    {
      chosen = v;
    }
  }
  ASSERT_NE(chosen, InvalidId);
  // Towards the opposite face's centroid of its first tet, as far as the star stays positive.
  const Tet& t = mesh.tets()[mesh.vertexTets(chosen).front()];
  Vec3 centroid{ 0, 0, 0 };
  for (Id u : t)
  {
    centroid = u == chosen ? centroid : centroid + (1.0 / 3.0) * points[u];
  }
  const Vec3 start = points[chosen];
  double valid = 0, flat = 1; // at 1 the first tet is flat
  for (int k = 0; k < 40; ++k)
  {
    const double middle = 0.5 * (valid + flat);
    points[chosen] = start + middle * (centroid - start);
    (countNonPositive(mesh.tets(), points) == 0 ? valid : flat) = middle;
  }
  points[chosen] = start + valid * (centroid - start);
  ASSERT_EQ(countNonPositive(mesh.tets(), points), 0);
  const double worstBefore = worstEnergy(mesh.tets(), mesh.points(), points);
  ASSERT_GT(worstBefore, 100.0);
  const LocalShapeReport report = improveShapeLocally(mesh.tets(), mesh.points(), points, fixed);
  ASSERT_TRUE(report.error.empty()) << report.error;
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  EXPECT_LT(report.worstAfter, 10.0);
  EXPECT_EQ(report.poorAfter, 0);
}

TEST(LocalShapeImprovement, LeavesGoodAndInvertedMapsAndBadInputAlone)
{
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  // The identity: every f is 5, nothing is poor, nothing moves.
  std::vector<Vec3> identity = mesh.points();
  const LocalShapeReport good = improveShapeLocally(mesh.tets(), mesh.points(), identity, fixed);
  EXPECT_TRUE(good.error.empty());
  EXPECT_EQ(good.poorBefore, 0);
  EXPECT_EQ(good.sweeps, 0);
  EXPECT_EQ(identity, mesh.points());
  // Inverted: refused, unchanged.
  std::vector<Id> pushed;
  std::vector<Vec3> tangledPoints = tangled(mesh, 5, pushed);
  const std::vector<Vec3> copy = tangledPoints;
  const LocalShapeReport inverted =
    improveShapeLocally(mesh.tets(), mesh.points(), tangledPoints, fixed);
  EXPECT_NE(inverted.error.find("inverted"), std::string::npos) << inverted.error;
  EXPECT_EQ(tangledPoints, copy);
  // Sizes that differ.
  std::vector<Vec3> shorter(mesh.points().begin(), mesh.points().end() - 1);
  EXPECT_FALSE(improveShapeLocally(mesh.tets(), mesh.points(), shorter, fixed).error.empty());
}

TEST(LocalShapeImprovement, AStopRequestEndsAfterOneSweep)
{
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = sweptBall(mesh, fixed);
  const LocalShapeReport report = improveShapeLocally(
    mesh.tets(), mesh.points(), points, fixed, {}, [](double) { return false; });
  EXPECT_TRUE(report.aborted);
  EXPECT_EQ(report.sweeps, 1);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
}
