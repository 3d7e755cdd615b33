// SPDX-License-Identifier: AGPL-3.0-or-later
// untangle (the local sweeps of LocalUntangling.h, then Garanzha et al. 2021) on a TetGen ball of
// sphere.off with its boundary fixed: interior vertices pushed through their stars are pulled
// back until no tet is inverted (exact orientation) and the boundary stays bit-identical; a valid map is returned unchanged; a
// mirrored fixed boundary cannot be untangled and says so within the bounds; bad input is
// refused. The L-BFGS minimizer alone on Rosenbrock's function.
#include "LocalUntangling.h"
#include "Untangling.h"
#include "UntanglingEnergy.h"

#include "ExactPredicates.h"
#include "Lbfgs.h"
#include "TestMeshes.h"
#include "UntanglingTestCases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

using namespace crossvol;
using namespace crossvol::test;


TEST(Untangling, PullsPushedInteriorVerticesBackWithTheBoundaryFixed)
{
  const TetMesh mesh = ball();
  ASSERT_GT(mesh.numberOfTets(), 1000);
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  const std::vector<char> fixed = boundaryFlags(mesh);
  const Id invertedBefore = countNonPositive(mesh.tets(), points);
  ASSERT_GE(invertedBefore, 40) << "the test needs tens of inverted tets (" << pushed.size() << " pushed vertices)";

  UntanglingOptions options;
  options.localSweeps = 0; // the global untangling alone (the local sweeps have their own tests)
  const UntanglingReport report = untangle(mesh, points, fixed, options);
  std::printf("untangling a ball: %d tets, %zu pushed vertices, inverted %d -> %d, %d regions (last %d vertices, "
              "%d rings), %d outer / %d L-BFGS iterations, eps %.2e, min det %.3f, %.3f s\n",
    mesh.numberOfTets(), pushed.size(), report.invertedBefore, report.invertedAfter, report.regions,
    report.movedVertices, report.rings, report.iterations, report.innerIterations, report.finalEps,
    report.minDeterminant, report.seconds);
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedBefore, invertedBefore);
  EXPECT_EQ(report.invertedFixed, 0);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  EXPECT_GT(report.minDeterminant, 0.0);
  EXPECT_GE(report.regions, 1);
  EXPECT_GE(report.groups, 1);
  EXPECT_GE(report.iterations, report.groups);
  EXPECT_GT(report.movedVertices, 0);
  EXPECT_GE(report.seconds, 0.0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
    }
  }
  // The pushed vertices came back into their stars: nearer their deformed places, not merely
  // somewhere that happens to be valid.
  const std::vector<Vec3> smooth = deformed(mesh);
  for (Id v : pushed)
  {
    EXPECT_LT(distance(points[v], smooth[v]), 0.5 * distance(before[v], smooth[v])) << "vertex " << v;
  }
}

TEST(Untangling, FoldsFarApartAreUntangledAsSeparateGroups)
{
  // One pushed vertex at each end of the ball's interior vertices: two folds whose 1-ring regions
  // share no tet (the coarse ball's interior is a few rings across, so the default 2 rings meet).
  const TetMesh mesh = ball();
  std::vector<Vec3> points = deformed(mesh);
  Id low = InvalidId, high = InvalidId;
  for (Id v = 0; v < mesh.numberOfPoints(); v += 3) // the vertices pushThroughStars tries
  {
    if (mesh.isBoundaryVertex(v) || mesh.vertexTets(v).empty())
    {
      continue;
    }
    low = low == InvalidId || mesh.point(v)[0] < mesh.point(low)[0] ? v : low;
    high = high == InvalidId || mesh.point(v)[0] > mesh.point(high)[0] ? v : high;
  }
  ASSERT_NE(low, InvalidId);
  std::vector<char> movable(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  movable[low] = movable[high] = 1;
  const std::vector<Id> pushed = test::pushThroughStars(mesh, movable, 2, points);
  ASSERT_EQ(pushed.size(), 2u);
  const std::vector<char> fixed = boundaryFlags(mesh);
  const Id invertedBefore = countNonPositive(mesh.tets(), points);
  ASSERT_GE(invertedBefore, 2);

  UntanglingOptions options;
  options.rings = 1;
  options.localSweeps = 0; // they would untangle both folds before the groups are formed
  const UntanglingReport report = untangle(mesh, points, fixed, options);
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  EXPECT_EQ(report.regions, 1);
  EXPECT_EQ(report.groups, 2) << "two separate folds, each with its own schedule";
  EXPECT_GE(report.iterations, 2) << "at least one eps update per group";
}

TEST(Untangling, ReportsMonotoneProgressAndStopsWhenAsked)
{
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  std::vector<double> fractions;
  const UntanglingReport done = untangle(mesh, points, boundaryFlags(mesh), {}, [&](double f) {
    fractions.push_back(f);
    return true;
  });
  EXPECT_EQ(done.invertedAfter, 0);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);

  // Asked to stop at once: in the local sweeps (the default), or after the first eps update of
  // the global untangling without them. Nothing moves either way.
  points = before;
  const UntanglingReport abortedLocally = untangle(mesh, points, boundaryFlags(mesh), {}, [](double) { return false; });
  EXPECT_EQ(abortedLocally.error, "aborted");
  EXPECT_EQ(abortedLocally.localSweeps, 0);
  EXPECT_EQ(abortedLocally.iterations, 0);
  EXPECT_EQ(points, before);
  UntanglingOptions globalOnly;
  globalOnly.localSweeps = 0;
  const UntanglingReport aborted = untangle(mesh, points, boundaryFlags(mesh), globalOnly, [](double) { return false; });
  EXPECT_EQ(aborted.error, "aborted");
  EXPECT_EQ(aborted.iterations, 1);
  EXPECT_EQ(points, before);
}

TEST(Untangling, TheLocalSweepsComeFirstAndTheGlobalUntanglingGetsWhatIsLeft)
{
  // The pushed ball of the first test with the default options: the local sweeps
  // (LocalUntangling.h) untangle it alone, so the global stage never starts.
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  const std::vector<char> fixed = boundaryFlags(mesh);
  const UntanglingReport report = untangle(mesh, points, fixed);
  EXPECT_EQ(report.error, "");
  EXPECT_GT(report.invertedBefore, 0);
  EXPECT_GE(report.localSweeps, 1);
  EXPECT_GT(report.localSteps, 0);
  EXPECT_EQ(report.invertedAfterLocal, 0);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  EXPECT_EQ(report.regions, 0);
  EXPECT_EQ(report.iterations, 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
    }
  }
  // The mirrored boundary: the local sweeps leave inverted tets, the global stage runs on them.
  std::vector<Vec3> mirrored = mirroredBoundary(mesh, fixed);
  UntanglingOptions options;
  options.maxOuterIterations = 4;
  const UntanglingReport hopeless = untangle(mesh, mirrored, fixed, options);
  EXPECT_GT(hopeless.invertedAfterLocal, 0);
  EXPECT_LE(hopeless.invertedAfterLocal, hopeless.invertedBefore);
  EXPECT_GE(hopeless.regions, 1);
  EXPECT_LE(hopeless.invertedAfter, hopeless.invertedAfterLocal);
  // With maxRegions < 0 the sweeps alone run: what they leave stays.
  std::vector<Vec3> sweptOnly = mirroredBoundary(mesh, fixed);
  options.maxRegions = -1;
  const UntanglingReport local = untangle(mesh, sweptOnly, fixed, options);
  EXPECT_EQ(local.error, "");
  EXPECT_EQ(local.regions, 0);
  EXPECT_EQ(local.iterations, 0);
  EXPECT_EQ(local.invertedAfter, local.invertedAfterLocal);
  EXPECT_EQ(local.invertedAfterLocal, hopeless.invertedAfterLocal);
  EXPECT_EQ(countNonPositive(mesh.tets(), sweptOnly), local.invertedAfter);
}

TEST(Untangling, AValidMapIsReturnedUnchanged)
{
  const TetMesh mesh = ball();
  std::vector<Vec3> points = deformed(mesh);
  ASSERT_EQ(countNonPositive(mesh.tets(), points), 0);
  const std::vector<Vec3> before = points;
  const UntanglingReport report = untangle(mesh, points, boundaryFlags(mesh));
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedBefore, 0);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.iterations, 0);
  EXPECT_EQ(points, before);
}

TEST(Untangling, TheKickSeedMakesTheKicksAndTheSameSeedRepeatsThem)
{
  // Every interior point of the deformed ball at the centre: single-point steps stall there and
  // the kicks take the rest (TestLocalUntangling.cxx). The same seed gives the same positions
  // bit for bit, another seed other ones. (Each local run adds its index to the seed, so that a
  // run after a region whose result was not kept does not repeat the run before it.)
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  const std::vector<Vec3> collapsed = collapsedInterior(mesh, fixed);
  UntanglingOptions options;
  options.maxRegions = -1;
  options.localKicks = 30;
  std::vector<std::vector<Vec3>> results;
  for (unsigned seed : { 1u, 1u, 2u })
  {
    std::vector<Vec3> points = collapsed;
    options.localKickSeed = seed;
    const UntanglingReport report = untangle(mesh, points, fixed, options);
    EXPECT_EQ(report.error, "");
    EXPECT_GE(report.localKicksKept, 1);
    EXPECT_EQ(report.invertedAfter, countNonPositive(mesh.tets(), points));
    results.push_back(points);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_NE(results[0], results[2]);

  // Rounds of at most 3 sweeps and two kicks per run leave folds after the first run, and
  // regions of no eps update change nothing (their result is not kept), so the second run starts
  // where the first stopped: it must be the local untangling with the next seed from there, not
  // the same kicks again.
  options.localSweeps = 3;
  options.localKicks = 2;
  options.localKickSeed = 1;
  options.maxRegions = 2;
  options.maxOuterIterations = 0;
  std::vector<Vec3> twoRuns = collapsed;
  const UntanglingReport report = untangle(mesh, twoRuns, fixed, options);
  ASSERT_GT(report.localKicks, 2) << "the second run must kick too";
  LocalUntanglingOptions local;
  local.maxSweeps = options.localSweeps;
  local.stallSweeps = options.localStallSweeps;
  local.kicks = 2;
  std::vector<Vec3> byHand = collapsed;
  for (unsigned seed : { 1u, 2u })
  {
    local.kickSeed = seed;
    untangleLocally(mesh.tets(), byHand, freedomOfFlags(fixed), local);
  }
  EXPECT_EQ(twoRuns, byHand);
}

TEST(Untangling, AMirroredFixedBoundaryCannotBeUntangled)
{
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = mirroredBoundary(mesh, fixed);
  const std::vector<Vec3> before = points;
  UntanglingOptions options;
  options.maxOuterIterations = 8;
  options.maxInnerIterations = 50;
  const UntanglingReport report = untangle(mesh, points, fixed, options);
  std::printf("mirrored boundary: inverted %d -> %d (%d with four fixed vertices), %d regions, %d outer / %d L-BFGS "
              "iterations, min det %.3g, %.3f s\n",
    report.invertedBefore, report.invertedAfter, report.invertedFixed, report.regions, report.iterations,
    report.innerIterations, report.minDeterminant, report.seconds);
  EXPECT_EQ(report.error, "");
  EXPECT_GT(report.invertedBefore, 0);
  EXPECT_GT(report.invertedAfter, 0);
  EXPECT_LE(report.invertedAfter, report.invertedBefore);
  EXPECT_EQ(report.invertedAfter, countNonPositive(mesh.tets(), points));
  // Regions of 2, 4, 8, ... rings up to the whole ball: a few, each bounded.
  EXPECT_LE(report.regions, 12);
  EXPECT_GE(report.groups, 1);
  EXPECT_GE(report.iterations, report.groups);
  EXPECT_LE(report.innerIterations, report.iterations * options.maxInnerIterations);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
    }
  }
}

TEST(Untangling, MaxRegionsBoundsTheRegions)
{
  // The mirrored boundary never untangles, so without a bound the regions double up to the whole
  // ball (the test above: several); with maxRegions = 1 there is one.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = mirroredBoundary(mesh, fixed);
  UntanglingOptions options;
  options.maxOuterIterations = 4;
  options.maxRegions = 1;
  const UntanglingReport report = untangle(mesh, points, fixed, options);
  EXPECT_EQ(report.regions, 1);
  EXPECT_GT(report.invertedAfter, 0);
  options.maxRegions = 0;
  points = mirroredBoundary(mesh, fixed);
  EXPECT_GT(untangle(mesh, points, fixed, options).regions, 1);
}

TEST(Untangling, BadInputIsRefusedAndNothingMoves)
{
  const TetMesh tet = test::singleTetMesh();
  std::vector<Vec3> points = tet.points();
  points[3][2] = -1; // inverted
  const std::vector<Vec3> before = points;
  const UntanglingReport shortFlags = untangle(tet, points, std::vector<char>(2, 0));
  EXPECT_TRUE(test::contains(shortFlags.error, "differ in size"));
  EXPECT_EQ(points, before);

  std::vector<Vec3> reference = tet.points();
  std::swap(reference[1], reference[2]); // a negative reference tet has no shape
  const UntanglingReport badReference = untangle(tet.tets(), reference, points, std::vector<char>(4, 0));
  EXPECT_TRUE(test::contains(badReference.error, "reference tet 0 is not positive"));
  EXPECT_EQ(points, before);
}

TEST(Untangling, OneFreeVertexOfAnInvertedTetGoesBackToItsSide)
{
  // The unit tet with its apex pushed below the base: the only free vertex must cross back.
  const TetMesh tet = test::singleTetMesh();
  std::vector<Vec3> points = tet.points();
  points[3] = { 0.2, 0.2, -0.5 };
  const UntanglingReport report = untangle(tet, points, { 1, 1, 1, 0 });
  EXPECT_EQ(report.invertedBefore, 1);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_GT(points[3][2], 0.0);
  EXPECT_EQ(points[0], tet.point(0));
}

TEST(Untangling, TheEnergyIsTheSameOnAnyNumberOfThreads)
{
  // Several blocks of tets (UntanglingEnergy.h): the sums are taken in block and tet order, so
  // one thread and three give the same bits.
  const TetMesh mesh = test::meshedModel(test::loadSurface("sphere.off"), {}, 20000).mesh;
  ASSERT_GT(mesh.numberOfTets(), 3 * 4096) << "the test needs several blocks";
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 30, pushed);
  UntanglingEnergy energy(mesh.tets(), mesh.points(), points, boundaryFlags(mesh), 1.0);
  energy.Eps = 0.05;
  const Eigen::VectorXd x = energy.coordinates();
  Eigen::VectorXd one(x.size()), three(x.size());
  energy.Threads = 1;
  const double e1 = energy(x, one);
  energy.Threads = 3;
  const double e3 = energy(x, three);
  EXPECT_EQ(e1, e3);
  EXPECT_TRUE(one == three) << "largest difference " << (one - three).cwiseAbs().maxCoeff();
  EXPECT_GT(one.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Untangling, TheGradientIsTheEnergysDerivative)
{
  // Central differences on a tangled ball, at a large and a small eps (smaller ones make the
  // energy too stiff for a finite-difference check).
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 10, pushed);
  const std::vector<char> fixed = boundaryFlags(mesh);
  for (double eps : { 0.5, 0.02 })
  {
    std::vector<Vec3> gradient;
    untanglingEnergy(mesh.tets(), mesh.points(), points, fixed, eps, 1.0, &gradient);
    int checked = 0;
    for (Id v = 0; v < mesh.numberOfPoints(); v += 17)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double h = 1e-6;
        std::vector<Vec3> plus = points, minus = points;
        plus[v][k] += h;
        minus[v][k] -= h;
        const double difference = (untanglingEnergy(mesh.tets(), mesh.points(), plus, fixed, eps, 1.0) -
                                    untanglingEnergy(mesh.tets(), mesh.points(), minus, fixed, eps, 1.0)) /
                                  (2 * h);
        if (fixed[v])
        {
          ASSERT_EQ(gradient[v][k], 0.0) << "fixed vertex " << v;
          continue;
        }
        // Relative, with an absolute floor for the rounding of energies of up to ~1e4 (folded
        // tets at small eps) over 2h.
        ASSERT_NEAR(gradient[v][k], difference, 1e-5 * std::abs(difference) + 1e-3) << "vertex " << v << ", eps " << eps;
        ++checked;
      }
    }
    EXPECT_GT(checked, 30);
  }
}

TEST(Untangling, SlidingPointsMoveOnlyAlongTheirLineOrInTheirPlane)
{
  // The tangled ball with its boundary points sliding, half in the plane z = const through them
  // and half on the line along x: the energy's gradient at them lies in that plane or on that
  // line, and scatter puts any coordinates back onto it.
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 10, pushed);
  std::vector<PointFreedom> freedom(static_cast<std::size_t>(mesh.numberOfPoints()));
  int planes = 0, lines = 0;
  for (Id v : mesh.boundaryVertices())
  {
    freedom[v] = v % 2 ? PointFreedom{ PointFreedom::Plane, { 0, 0, 2 } } : PointFreedom{ PointFreedom::Line, { 3, 0, 0 } };
    (v % 2 ? planes : lines) += 1;
  }
  ASSERT_GT(planes, 10);
  ASSERT_GT(lines, 10);
  UntanglingEnergy energy(mesh.tets(), mesh.points(), points, freedom, 1.0);
  energy.Eps = 0.05;
  Eigen::VectorXd x = energy.coordinates();
  Eigen::VectorXd gradient(x.size());
  energy(x, gradient);
  // The free vertices in id order (UntanglingEnergy.h): 3 coordinates each.
  Id index = 0;
  double largest = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (freedom[v].kind == PointFreedom::Plane)
    {
      EXPECT_EQ(gradient[3 * index + 2], 0.0) << "point " << v;
    }
    if (freedom[v].kind == PointFreedom::Line)
    {
      EXPECT_EQ(gradient[3 * index + 1], 0.0) << "point " << v;
      EXPECT_EQ(gradient[3 * index + 2], 0.0) << "point " << v;
      largest = std::max(largest, std::abs(gradient[3 * index]));
    }
    index += freedom[v].kind == PointFreedom::Fixed ? 0 : 1;
  }
  EXPECT_GT(largest, 0.0) << "the line points must still move along their line";
  x.array() += 0.01; // off every line and plane
  std::vector<Vec3> moved = points;
  energy.scatter(x, moved);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (freedom[v].kind == PointFreedom::Plane)
    {
      EXPECT_NEAR(moved[v][2], points[v][2], 1e-15) << "point " << v;
      EXPECT_NE(moved[v][0], points[v][0]);
    }
    if (freedom[v].kind == PointFreedom::Line)
    {
      EXPECT_NEAR(moved[v][1], points[v][1], 1e-15) << "point " << v;
      EXPECT_NEAR(moved[v][2], points[v][2], 1e-15) << "point " << v;
    }
  }
}

TEST(Untangling, RegularReferenceShapesIgnoreTheReferenceSlivers)
{
  // A sliver reference tet (apex 1e-3 above its base) mapped onto a regular tet. det J is the
  // volume ratio r with either shape (a single tet: the regular shape has the sliver's volume),
  // but only with the model's shape is the map far from conformal: the regular shape's J is a
  // scaled rotation, so its shape term is exactly 3 (UntanglingEnergy.h).
  const std::vector<Vec3> reference = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 0.8, 0 }, { 0.5, 0.3, 1e-3 } };
  const std::vector<Vec3> regular = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, std::sqrt(3.0) / 2, 0 },
    { 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0) } };
  const std::vector<Tet> tets = { { 0, 1, 2, 3 } };
  const std::vector<char> fixed = { 1, 1, 1, 0 };
  // Scale 1: the reference as it is.
  UntanglingEnergy model(tets, reference, regular, fixed, 1.0, 1.0, ReferenceShapes::Model);
  UntanglingEnergy shapes(tets, reference, regular, fixed, 1.0, 1.0, ReferenceShapes::Regular);
  const double r = signedVolume(regular[0], regular[1], regular[2], regular[3]) /
                   signedVolume(reference[0], reference[1], reference[2], reference[3]);
  ASSERT_GT(r, 100.0);
  EXPECT_NEAR(model.minDeterminant(model.coordinates()), r, 1e-9 * r);
  EXPECT_NEAR(shapes.minDeterminant(shapes.coordinates()), r, 1e-9 * r);
  shapes.Eps = model.Eps = 1e-10;
  Eigen::VectorXd g(3);
  const double volumeTerm = (r * r + 1) / r;
  EXPECT_NEAR(shapes(shapes.coordinates(), g), 3 + volumeTerm, 1e-9 * volumeTerm);
  EXPECT_GT(model(model.coordinates(), g) - volumeTerm, 30.0);
}

TEST(Untangling, AGroupThatCannotUntangleStopsWhenItStalls)
{
  // The mirrored boundary of the test above with a generous bound: each eps schedule stops after
  // stallIterations updates without progress instead of running to the bound.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = mirroredBoundary(mesh, fixed);
  UntanglingOptions options;
  options.maxOuterIterations = 1000;
  options.maxInnerIterations = 20;
  options.stallIterations = 10;
  options.rings = 0; // one region: the whole ball
  const UntanglingReport report = untangle(mesh, points, fixed, options);
  std::printf("mirrored boundary, stall rule: %d outer iterations, %d stalled, %d retries (%d kept), %.2f s\n",
    report.iterations, static_cast<int>(report.stalled), static_cast<int>(report.retries),
    static_cast<int>(report.retriesKept), report.seconds);
  EXPECT_GT(report.invertedAfter, 0);
  EXPECT_EQ(report.regions, 1);
  EXPECT_EQ(report.retries, 1); // the group, once more with regular shapes
  EXPECT_EQ(report.stalled, 2);
  EXPECT_LT(report.iterations, 2 * options.maxOuterIterations);
}

TEST(Lbfgs, MinimizesRosenbrock)
{
  const EnergyAndGradient rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    g[0] = -2 * a - 400 * x[0] * b;
    g[1] = 200 * b;
    return a * a + 100 * b * b;
  };
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  LbfgsOptions options;
  options.energyTolerance = 0; // stop on the gradient only
  options.gradientTolerance = 1e-12;
  const LbfgsResult result = minimizeLbfgs(rosenbrock, x, options);
  EXPECT_TRUE(result.converged);
  EXPECT_LE(result.iterations, options.maxIterations);
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
  EXPECT_LT(result.energy, 1e-12);
}
