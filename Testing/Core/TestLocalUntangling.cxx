// SPDX-License-Identifier: AGPL-3.0-or-later
// The local untangling (LocalUntangling.h) and its linear program (MaxMinProgram.h): the program's
// maximizer against hand-solved cases and a brute-force search; the sweeps on the pushed ball
// (untangled, fixed points bit-identical), with sliding points (they stay on their line or
// plane), with surface points (they undo flipped surface triangles and stay on the sphere), on the
// mirrored boundary (stops by its stall rule, never worse), on bad input (refused), on a valid map
// (left as it is) and when asked to stop; kicks (a collapsed interior the sweeps alone cannot
// leave; kicked points stay on their line, plane or surface).
#include "ExactPredicates.h"
#include "LocalUntangling.h"
#include "MaxMinProgram.h"

#include "TestMeshes.h"
#include "UntanglingTestCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace crossvol;
using namespace crossvol::test;

namespace
{
double shortestEdge(const std::vector<Tet>& tets, const std::vector<Vec3>& points)
{
  double shortest = std::numeric_limits<double>::infinity();
  for (const Tet& t : tets)
  {
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        shortest = std::min(shortest, distance(points[t[a]], points[t[b]]));
      }
    }
  }
  return shortest;
}

double valueAt(const std::vector<MaxMinRow>& rows, int k, const std::array<double, 3>& s)
{
  double value = std::numeric_limits<double>::infinity();
  for (const MaxMinRow& row : rows)
  {
    double g = row.b;
    for (int j = 0; j < k; ++j)
    {
      g += row.a[j] * s[j];
    }
    value = std::min(value, g);
  }
  return value;
}
} // namespace

TEST(MaxMinProgram, SolvesSmallCasesByHand)
{
  // min(s, 0.5 - s) is largest at s = 0.25.
  const MaxMinResult line = maximizeMinimum({ { { 1, 0, 0 }, 0 }, { { -1, 0, 0 }, 0.5 } }, 1);
  ASSERT_TRUE(line.ok);
  EXPECT_NEAR(line.s[0], 0.25, 1e-12);
  EXPECT_NEAR(line.value, 0.25, 1e-12);
  // One increasing function: the box corner.
  const MaxMinResult corner = maximizeMinimum({ { { 1, 1, 0 }, 0 } }, 2);
  ASSERT_TRUE(corner.ok);
  EXPECT_NEAR(corner.s[0], 1.0, 1e-12);
  EXPECT_NEAR(corner.s[1], 1.0, 1e-12);
  EXPECT_NEAR(corner.value, 2.0, 1e-12);
  // +-s_j for j = 1..3: the centre, value 0.
  std::vector<MaxMinRow> sides;
  for (int j = 0; j < 3; ++j)
  {
    MaxMinRow plus, minus;
    plus.a[j] = 1;
    minus.a[j] = -1;
    sides.push_back(plus);
    sides.push_back(minus);
  }
  const MaxMinResult centre = maximizeMinimum(sides, 3);
  ASSERT_TRUE(centre.ok);
  EXPECT_NEAR(centre.value, 0.0, 1e-12);
  for (int j = 0; j < 3; ++j)
  {
    EXPECT_NEAR(centre.s[j], 0.0, 1e-12);
  }
  // Negative everywhere, tiny coefficients (the program scales its rows): s_x = 1 is best.
  const MaxMinResult small = maximizeMinimum({ { { 1e-9, 0, 0 }, -5e-9 } }, 3);
  ASSERT_TRUE(small.ok);
  EXPECT_NEAR(small.value, -4e-9, 1e-20);
}

TEST(MaxMinProgram, NoPointOfTheBoxIsBetter)
{
  // Random star-like programs (rows through a common region, as a vertex's tets are): the
  // maximizer's value is what the rows give there, and no point of a 41^3 grid over the box does
  // better.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    const int k = 1 + trial % 3;
    std::vector<MaxMinRow> rows(25);
    for (MaxMinRow& row : rows)
    {
      for (int j = 0; j < k; ++j)
      {
        row.a[j] = uniform(random);
      }
      row.b = 0.3 * uniform(random);
    }
    const MaxMinResult best = maximizeMinimum(rows, k);
    ASSERT_TRUE(best.ok) << "trial " << trial;
    EXPECT_NEAR(best.value, valueAt(rows, k, best.s), 1e-12);
    double grid = -std::numeric_limits<double>::infinity();
    const int n = 40;
    for (int x = 0; x <= n; ++x)
    {
      for (int y = 0; y <= (k > 1 ? n : 0); ++y)
      {
        for (int z = 0; z <= (k > 2 ? n : 0); ++z)
        {
          const std::array<double, 3> s{ -1 + 2.0 * x / n, -1 + 2.0 * y / n, -1 + 2.0 * z / n };
          grid = std::max(grid, valueAt(rows, k, s));
        }
      }
    }
    EXPECT_GE(best.value, grid - 1e-12) << "trial " << trial << ", " << k << " unknowns";
  }
}

TEST(LocalUntangling, UntanglesThePushedBallWithTheBoundaryFixed)
{
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  const std::vector<char> fixed = boundaryFlags(mesh);
  const Id inverted = countNonPositive(mesh.tets(), points);
  ASSERT_GE(inverted, 40);
  const LocalUntanglingReport report = untangleLocally(mesh.tets(), points, freedomOfFlags(fixed));
  std::printf("local untangling of a ball: %d tets, inverted %d -> %d, %d sweeps, %d steps, %.3f s\n",
    mesh.numberOfTets(), report.invertedBefore, report.invertedAfter, report.sweeps, report.steps, report.seconds);
  EXPECT_EQ(report.invertedBefore, inverted);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  EXPECT_GE(report.sweeps, 1);
  EXPECT_GT(report.steps, 0);
  EXPECT_FALSE(report.aborted);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
    }
  }
}

TEST(LocalUntangling, SlidingPointsStayOnTheirLineOrPlane)
{
  // Only the pushed vertices may move, half of them along x and half in their plane z = const:
  // the sweeps untangle what they can that way, and no sliding point leaves its line or plane.
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  std::vector<Vec3> points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  std::vector<PointFreedom> freedom(static_cast<std::size_t>(mesh.numberOfPoints()), PointFreedom{ PointFreedom::Fixed, {} });
  for (std::size_t i = 0; i < pushed.size(); ++i)
  {
    freedom[pushed[i]] = i % 2 ? PointFreedom{ PointFreedom::Plane, { 0, 0, 3 } } : PointFreedom{ PointFreedom::Line, { 2, 0, 0 } };
  }
  const LocalUntanglingReport report = untangleLocally(mesh.tets(), points, freedom);
  std::printf("sliding: inverted %d -> %d, %d sweeps\n", report.invertedBefore, report.invertedAfter, report.sweeps);
  EXPECT_LT(report.invertedAfter, report.invertedBefore);
  EXPECT_EQ(report.invertedAfter, countNonPositive(mesh.tets(), points));
  Id movedLines = 0, movedPlanes = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    switch (freedom[v].kind)
    {
      case PointFreedom::Fixed:
        ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
        break;
      case PointFreedom::Line:
        EXPECT_EQ(points[v][1], before[v][1]) << "point " << v;
        EXPECT_EQ(points[v][2], before[v][2]) << "point " << v;
        movedLines += points[v][0] != before[v][0] ? 1 : 0;
        break;
      case PointFreedom::Plane:
        EXPECT_EQ(points[v][2], before[v][2]) << "point " << v;
        movedPlanes += points[v] != before[v] ? 1 : 0;
        break;
      default:
        break;
    }
  }
  EXPECT_GT(movedLines, 0);
  EXPECT_GT(movedPlanes, 0);
}

namespace
{
/// The closest point of the unit sphere and its normal there (a SurfaceProjection).
Vec3 ontoUnitSphere(const Vec3& x, std::vector<Vec3>& normals)
{
  normals = { x };
  return (1.0 / std::sqrt(dot(x, x))) * x;
}

/// The ball with its boundary points on the unit sphere, and `count` of them (no two sharing a
/// tet) pushed along the sphere past a neighbour by half their edge: their surface triangles
/// flip, so tets under them invert whatever the interior does.
std::vector<Vec3> boundaryPushedAlongTheSphere(const TetMesh& mesh,
  int count,
  std::vector<Id>& pushed)
{
  std::vector<Vec3> points = mesh.points();
  std::vector<Vec3> normals;
  for (Id v : mesh.boundaryVertices())
  {
    points[v] = ontoUnitSphere(points[v], normals);
  }
  std::vector<char> near(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v : mesh.boundaryVertices())
  {
    if (static_cast<int>(pushed.size()) == count || near[v])
    {
      continue;
    }
    Id neighbour = InvalidId;
    for (Id t : mesh.vertexTets(v))
    {
      for (Id u : mesh.tets()[t])
      {
        neighbour = u != v && mesh.isBoundaryVertex(u) ? u : neighbour;
        near[u] = 1;
      }
    }
    // Also keep the next pushed point off this one's neighbours' stars.
    for (Id t : mesh.vertexTets(neighbour))
    {
      for (Id u : mesh.tets()[t])
      {
        near[u] = 1;
      }
    }
    points[v] = ontoUnitSphere(points[neighbour] + 0.5 * (points[neighbour] - points[v]), normals);
    pushed.push_back(v);
  }
  return points;
}
} // namespace

TEST(LocalUntangling, ALargeSweepRunsInColourClassesAndTheResultDoesNotDependOnTheThreadCount)
{
  // Enough interior points pushed through their stars that the first sweeps have over
  // ParallelSweepPoints points (colour classes, each on several threads), and the boundary
  // pushed along the sphere so that Surface points (stepped on the calling thread) are among
  // them: one thread and three must give the same positions bit for bit, and untangle. (A finer
  // ball than ball()'s: its stars hold too few pushed points for a parallel sweep.)
  const TetMesh mesh = test::meshedModel(test::loadSurface("sphere.off"), {}, 12000).mesh;
  std::vector<Id> pushedInside, pushedOnSurface;
  std::vector<Vec3> start = tangled(mesh, 400, pushedInside);
  const std::vector<Vec3> surfacePushed = boundaryPushedAlongTheSphere(mesh, 5, pushedOnSurface);
  std::vector<PointFreedom> freedom = freedomOfFlags(std::vector<char>(start.size(), 0));
  for (Id v : mesh.boundaryVertices())
  {
    start[v] = surfacePushed[v];
    freedom[v] = { PointFreedom::Surface, start[v] };
  }
  std::set<Id> sweepPoints;
  for (const Tet& t : mesh.tets())
  {
    if (orientation(start[t[0]], start[t[1]], start[t[2]], start[t[3]]) <= 0)
    {
      sweepPoints.insert(t.begin(), t.end());
    }
  }
  ASSERT_GE(static_cast<Id>(sweepPoints.size()), ParallelSweepPoints)
    << "the first sweep must be a parallel one";
  LocalUntanglingOptions options;
  options.surface = ontoUnitSphere;
  options.threads = 1;
  std::vector<Vec3> one = start, three = start;
  const LocalUntanglingReport first = untangleLocally(mesh.tets(), one, freedom, options);
  options.threads = 3;
  const LocalUntanglingReport second = untangleLocally(mesh.tets(), three, freedom, options);
  ASSERT_EQ(first.error, "");
  std::printf("parallel sweeps: %zu points in the first sweep, %d sweeps\n",
    sweepPoints.size(),
    first.sweeps);
  EXPECT_EQ(first.invertedAfter, 0) << "of " << first.invertedBefore;
  EXPECT_EQ(countNonPositive(mesh.tets(), one), 0);
  EXPECT_EQ(first.steps, second.steps);
  EXPECT_EQ(first.sweeps, second.sweeps);
  EXPECT_EQ(one, three);
  for (Id v : mesh.boundaryVertices())
  {
    ASSERT_NEAR(norm(one[v]), 1.0, 1e-15) << "surface point " << v << " left the sphere";
  }
}

TEST(LocalUntangling, SurfacePointsSlideOnTheirSurfaceAndStayOnIt)
{
  // The boundary held, the flipped surface triangles keep tets inverted; sliding on the sphere
  // (each step in the tangent plane, then onto the sphere), the sweeps take them out, and every
  // surface point stays on the sphere.
  const TetMesh mesh = ball();
  std::vector<Id> pushed;
  const std::vector<Vec3> start = boundaryPushedAlongTheSphere(mesh, 5, pushed);
  ASSERT_EQ(pushed.size(), 5u);
  const Id inverted = countNonPositive(mesh.tets(), start);
  ASSERT_GE(inverted, 5);

  std::vector<Vec3> held = start;
  const LocalUntanglingReport fixedReport =
    untangleLocally(mesh.tets(), held, freedomOfFlags(boundaryFlags(mesh)));
  EXPECT_GT(fixedReport.invertedAfter, 0) << "the test needs folds that only the surface can undo";

  std::vector<PointFreedom> freedom = freedomOfFlags(std::vector<char>(start.size(), 0));
  for (Id v : mesh.boundaryVertices())
  {
    freedom[v] = { PointFreedom::Surface, start[v] };
  }
  LocalUntanglingOptions options;
  options.surface = ontoUnitSphere;
  std::vector<Vec3> points = start;
  const LocalUntanglingReport report = untangleLocally(mesh.tets(), points, freedom, options);
  std::printf("surface sliding: inverted %d -> %d (boundary held: %d), %d sweeps, %d steps\n",
    report.invertedBefore,
    report.invertedAfter,
    fixedReport.invertedAfter,
    report.sweeps,
    report.steps);
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), points), 0);
  Id movedOnSurface = 0;
  for (Id v : mesh.boundaryVertices())
  {
    ASSERT_NEAR(norm(points[v]), 1.0, 1e-15) << "surface point " << v << " left the sphere";
    movedOnSurface += points[v] != start[v] ? 1 : 0;
  }
  EXPECT_GE(movedOnSurface, static_cast<Id>(pushed.size()));

  // Without a projection the surface points cannot move: refused, nothing moved.
  std::vector<Vec3> unmoved = start;
  EXPECT_TRUE(
    test::contains(untangleLocally(mesh.tets(), unmoved, freedom).error, "no projection"));
  EXPECT_EQ(unmoved, start);
}

TEST(LocalUntangling, AStepNeverPutsAPointOntoAnother)
{
  // Point 1 (v) near the fixed point 0 (u): six tets around their edge have volumes +-(v - u)_x,
  // +-(v - u)_y, +-(v - u)_z, so that v alone makes at most three of them positive, and five
  // more tets are inverted on v's side of the plane x + y + z = 0.06 and positive on u's. The
  // program's optimum is v = u: all six flat (a better minimum than negative) and the five
  // positive, 6 inverted instead of 8. The rule keeps v off u, which ends with the five
  // positive and three of the six: 3.
  const Vec3 v0{ 0.05, 0.04, 0.03 };
  std::vector<Vec3> points{ { 0, 0, 0 },
    v0,
    { 1, 0, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { 1.06, -1, 0 },
    { 0, 1.06, -1 },
    { -1, 0, 1.06 } };
  std::vector<Tet> tets{
    { 0, 1, 3, 4 }, { 0, 1, 4, 3 }, { 0, 1, 4, 2 }, { 0, 1, 2, 4 }, { 0, 1, 2, 3 }, { 0, 1, 3, 2 }
  };
  Tet beyond{ 1, 5, 6, 7 };
  if (orientation(Vec3{ 0, 0, 0 }, points[5], points[6], points[7]) < 0)
  {
    std::swap(beyond[2], beyond[3]);
  }
  for (int copy = 0; copy < 5; ++copy)
  {
    tets.push_back(beyond);
  }
  ASSERT_EQ(countNonPositive(tets, points), 8);
  std::vector<PointFreedom> freedom(points.size(), PointFreedom{ PointFreedom::Fixed, {} });
  freedom[1].kind = PointFreedom::Free;
  const LocalUntanglingReport report = untangleLocally(tets, points, freedom);
  std::printf("no collapse: inverted %d -> %d, %d sweeps, v at %g from u\n",
    report.invertedBefore,
    report.invertedAfter,
    report.sweeps,
    norm(points[1]));
  EXPECT_EQ(report.invertedAfter, 3);
  EXPECT_EQ(countNonPositive(tets, points), 3);
  EXPECT_GT(norm(points[1]), 1e-4) << "v was put onto u";
  EXPECT_LT(norm(points[1]), norm(v0));
}

TEST(LocalUntangling, AMirroredBoundaryStopsByTheStallRuleAndIsNeverWorse)
{
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  std::vector<Vec3> points = mirroredBoundary(mesh, fixed);
  const std::vector<Vec3> before = points;
  LocalUntanglingOptions options;
  options.maxSweeps = 100000;
  options.stallSweeps = 20;
  const LocalUntanglingReport report = untangleLocally(mesh.tets(), points, freedomOfFlags(fixed), options);
  std::printf("mirrored: inverted %d -> %d, %d sweeps\n", report.invertedBefore, report.invertedAfter, report.sweeps);
  EXPECT_GT(report.invertedAfter, 0);
  EXPECT_LE(report.invertedAfter, report.invertedBefore);
  EXPECT_EQ(report.invertedAfter, countNonPositive(mesh.tets(), points));
  EXPECT_LT(report.sweeps, 1000) << "the stall rule, not the bound, must stop it";
  // The folds it cannot undo stay folds: no point is put onto another one (which would make the
  // tets around their edge flat, a better minimum than negative but a dead end).
  EXPECT_GT(shortestEdge(mesh.tets(), points), 1e-4 * shortestEdge(mesh.tets(), before));
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(points[v], before[v]) << "fixed vertex " << v << " moved";
    }
  }
}

TEST(LocalUntangling, BadInputIsRefusedAndNothingMoves)
{
  const TetMesh tet = test::singleTetMesh();
  std::vector<Vec3> points = tet.points();
  points[3][2] = -1;
  const std::vector<Vec3> before = points;
  EXPECT_TRUE(test::contains(untangleLocally(tet.tets(), points, std::vector<PointFreedom>(2)).error, "differ in size"));
  EXPECT_TRUE(test::contains(untangleLocally({ { 0, 1, 2, 7 } }, points, std::vector<PointFreedom>(4)).error, "out of range"));
  std::vector<Vec3> infinite = points;
  infinite[1][0] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(test::contains(
    untangleLocally(tet.tets(), infinite, std::vector<PointFreedom>(4)).error, "non-finite"));
  LocalUntanglingOptions negative;
  negative.kickNearestShare = -0.5;
  EXPECT_TRUE(test::contains(
    untangleLocally(tet.tets(), points, std::vector<PointFreedom>(4), negative).error, "negative"));
  EXPECT_EQ(points, before);
}

TEST(LocalUntangling, AValidMapIsLeftAsItIsAndAStopRequestMovesNothing)
{
  const TetMesh mesh = ball();
  std::vector<Vec3> points = deformed(mesh);
  const std::vector<Vec3> valid = points;
  const std::vector<PointFreedom> freedom = freedomOfFlags(boundaryFlags(mesh));
  const LocalUntanglingReport untouched = untangleLocally(mesh.tets(), points, freedom);
  EXPECT_EQ(untouched.sweeps, 0);
  EXPECT_EQ(points, valid);

  std::vector<Id> pushed;
  points = tangled(mesh, 40, pushed);
  const std::vector<Vec3> before = points;
  const LocalUntanglingReport stopped = untangleLocally(mesh.tets(), points, freedom, {}, [](double) { return false; });
  EXPECT_TRUE(stopped.aborted);
  EXPECT_EQ(stopped.sweeps, 0);
  EXPECT_EQ(points, before);
}

TEST(LocalUntangling, KicksLeaveTheDeadEndOfACollapsedInterior)
{
  // Every interior point of the deformed ball at the centre: every tet with two interior points
  // is flat, and single-point steps stall (measured: 1,504 -> 297 in 229 sweeps). A kick shifts
  // the points of the inverted tets at random and the sweeps go on; the kicked run must end
  // untangled, with its kicks counted, reproducibly, and with the fixed points where they were.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  const std::vector<Vec3> collapsed = collapsedInterior(mesh, fixed);
  std::vector<Vec3> plain = collapsed;
  LocalUntanglingOptions options;
  const LocalUntanglingReport stalled =
    untangleLocally(mesh.tets(), plain, freedomOfFlags(fixed), options);
  std::printf("collapsed interior without kicks: inverted %d -> %d, %d sweeps\n",
    stalled.invertedBefore,
    stalled.invertedAfter,
    stalled.sweeps);
  ASSERT_GT(stalled.invertedAfter, 0) << "the case must be a dead end for the sweeps alone";
  EXPECT_EQ(stalled.kicks, 0);
  options.kicks = 30;
  std::vector<Vec3> kicked = collapsed;
  const LocalUntanglingReport report =
    untangleLocally(mesh.tets(), kicked, freedomOfFlags(fixed), options);
  std::printf("with kicks: inverted %d -> %d, %d sweeps, %d kicks (%d kept), %.3f s\n",
    report.invertedBefore,
    report.invertedAfter,
    report.sweeps,
    report.kicks,
    report.kicksKept,
    report.seconds);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(mesh.tets(), kicked), 0);
  EXPECT_GE(report.kicks, 1);
  EXPECT_LE(report.kicks, options.kicks);
  EXPECT_GE(report.kicksKept, 1);
  EXPECT_LE(report.kicksKept, report.kicks);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(kicked[v], collapsed[v]) << "fixed vertex " << v << " moved";
    }
  }
  std::vector<Vec3> again = collapsed;
  untangleLocally(mesh.tets(), again, freedomOfFlags(fixed), options);
  EXPECT_EQ(again, kicked) << "the same seed must give the same result";

  // Gentle and plain kicks by turns: with a nearest share of 0 the first, third, ... kicks
  // shift nothing, so one kick gives the sweeps' own result bit for bit, and the plain kicks
  // between them still untangle the dead end.
  options.kickNearestShare = 0;
  const auto kickedUpTo = [&](int kicks, std::vector<Vec3>& positions)
  {
    options.kicks = kicks;
    positions = collapsed;
    return untangleLocally(mesh.tets(), positions, freedomOfFlags(fixed), options);
  };
  std::vector<Vec3> oneGentle, plainOnly;
  const LocalUntanglingReport gentle = kickedUpTo(1, oneGentle);
  EXPECT_EQ(gentle.kicks, 1);
  EXPECT_EQ(gentle.kicksKept, 0);
  EXPECT_EQ(oneGentle, plain);
  const LocalUntanglingReport plainKicks = kickedUpTo(60, plainOnly);
  EXPECT_EQ(plainKicks.invertedAfter, 0);
  EXPECT_GE(plainKicks.kicksKept, 1);
}

// One inverted tet with two free points 1e-3 apart and two fixed points far away, no sweeps
// (maxSweeps 0) and one kick of a huge plain size: the kick is the first, so each coordinate's
// shift is capped by half the distance to the point's nearest other point at its kick, not by
// the plain size times the mean distance (about 6.7). The tet stays inverted, so the kicked
// positions are returned.
TEST(LocalUntangling, TheFirstKickStaysWithinHalfTheNearestDistance)
{
  const Vec3 a{ 0.3, 0.3, -0.5 };
  std::vector<Vec3> points{ a, a + Vec3{ 1e-3, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  std::vector<Tet> tets{ { 0, 1, 2, 3 } };
  if (orientation(points[0], points[1], points[2], points[3]) > 0)
  {
    tets = { { 0, 1, 3, 2 } };
  }
  std::vector<PointFreedom> freedom(4);
  freedom[2].kind = freedom[3].kind = PointFreedom::Fixed;
  LocalUntanglingOptions options;
  options.maxSweeps = 0;
  options.kicks = 1;
  options.kickSize = 10;
  const std::vector<Vec3> before = points;
  for (unsigned seed : { 1u, 2u, 3u })
  {
    points = before;
    options.kickSeed = seed;
    const LocalUntanglingReport report = untangleLocally(tets, points, freedom, options);
    ASSERT_EQ(report.error, "");
    EXPECT_EQ(report.kicks, 1);
    ASSERT_EQ(report.invertedAfter, 1);
    // The points are kicked in id order: point 1's nearest is point 0 where the kick put it.
    const double nearest[2] = { norm(before[1] - before[0]), norm(points[0] - before[1]) };
    for (int v : { 0, 1 })
    {
      double largest = 0;
      for (int d = 0; d < 3; ++d)
      {
        largest = std::max(largest, std::abs(points[v][d] - before[v][d]));
      }
      EXPECT_GT(largest, 0) << "the kick must move free point " << v;
      EXPECT_LE(largest, 0.5 * nearest[v] * (1 + 1e-9)) << "seed " << seed << " point " << v;
      EXPECT_LT(largest, 2e-3) << "far below the plain reach (about 6.7)";
    }
    EXPECT_EQ(points[2], before[2]);
    EXPECT_EQ(points[3], before[3]);
  }
}

TEST(LocalUntangling, KicksKeepSlidingPointsOnTheirLinePlaneOrSurface)
{
  // The ball with its boundary on the unit sphere and sliding on it, its interior collapsed to
  // the centre, half of the interior sliding too: a kick moves each point within its line
  // (along x), plane (z = const) or the sphere, never off it.
  const TetMesh mesh = ball();
  const std::vector<char> boundary = boundaryFlags(mesh);
  std::vector<Vec3> points = mesh.points();
  std::vector<PointFreedom> freedom(points.size());
  std::vector<Vec3> normals;
  Id sliding = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (boundary[v])
    {
      points[v] = ontoUnitSphere(points[v], normals);
      freedom[v] = { PointFreedom::Surface, points[v] };
      continue;
    }
    points[v] = Vec3{ 0, 0, 0 };
    if (v % 2 == 0)
    {
      freedom[v] = ++sliding % 2 ? PointFreedom{ PointFreedom::Line, { 1, 0, 0 } }
                                 : PointFreedom{ PointFreedom::Plane, { 0, 0, 1 } };
    }
  }
  const std::vector<Vec3> before = points;
  LocalUntanglingOptions options;
  options.surface = ontoUnitSphere;
  options.kicks = 5;
  const LocalUntanglingReport report = untangleLocally(mesh.tets(), points, freedom, options);
  std::printf("collapsed, %d interior points sliding, the boundary on the sphere: inverted %d -> "
              "%d, %d kicks\n",
    sliding,
    report.invertedBefore,
    report.invertedAfter,
    report.kicks);
  EXPECT_EQ(report.error, "");
  EXPECT_GE(report.kicks, 1);
  EXPECT_LT(report.invertedAfter, report.invertedBefore);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    switch (freedom[v].kind)
    {
      case PointFreedom::Line:
        ASSERT_EQ(points[v][1], before[v][1]) << "line point " << v << " left its line";
        ASSERT_EQ(points[v][2], before[v][2]) << "line point " << v << " left its line";
        break;
      case PointFreedom::Plane:
        ASSERT_EQ(points[v][2], before[v][2]) << "plane point " << v << " left its plane";
        break;
      case PointFreedom::Surface:
        ASSERT_NEAR(norm(points[v]), 1.0, 1e-15) << "surface point " << v << " left the sphere";
        break;
      default:
        break;
    }
  }
}

TEST(LocalUntangling, AKickedRoundThatStopsImprovingItselfEndsEarly)
{
  // The boundary mirrored (UntanglingTestCases.h): no interior untangles it, so every kick's
  // round fails. With the stall rule of the warp's untangling (200 sweeps without a new best)
  // each round would sweep 200 times; a round that has not lowered its own count for
  // roundStallSweeps (50) sweeps ends then (the composed warp's failed rounds never came back
  // near the best: LocalUntangling.h). The first round keeps the stall rule alone.
  const TetMesh mesh = ball();
  const std::vector<char> fixed = boundaryFlags(mesh);
  const std::vector<Vec3> mirrored = mirroredBoundary(mesh, fixed);
  // One run with `kicks` kicks and the round rule at `roundStall` sweeps (0: off), the warp's
  // stall rule; its positions into `positions`.
  const auto run = [&](int kicks, int roundStall, std::vector<Vec3>& positions)
  {
    LocalUntanglingOptions options;
    options.stallSweeps = 200;
    options.kicks = kicks;
    options.roundStallSweeps = roundStall;
    positions = mirrored;
    return untangleLocally(mesh.tets(), positions, freedomOfFlags(fixed), options);
  };
  std::vector<Vec3> plain, cut;
  const LocalUntanglingReport full = run(4, 0, plain);
  const LocalUntanglingReport early = run(4, 50, cut);
  std::printf(
    "mirrored boundary, 4 kicks: %d sweeps with rounds to the stall rule, %d with the round rule "
    "(%d rounds cut short)\n",
    full.sweeps,
    early.sweeps,
    early.roundsCutShort);
  EXPECT_GT(full.invertedAfter, 0);
  EXPECT_EQ(full.kicks, 4);
  EXPECT_EQ(early.kicks, 4);
  EXPECT_EQ(full.roundsCutShort, 0);
  EXPECT_EQ(early.roundsCutShort, 4);
  // The first round is the same in both; each kick's round then takes 50 sweeps instead of 200.
  EXPECT_EQ(full.sweeps - early.sweeps, 4 * (200 - 50));
  EXPECT_EQ(early.invertedAfter, full.invertedAfter); // the best of both is the first round's
  // Without kicks there is only the first round, which the rule leaves alone.
  std::vector<Vec3> firstOnly, firstOnlyWithRule;
  const LocalUntanglingReport withoutRule = run(0, 0, firstOnly);
  const LocalUntanglingReport withRule = run(0, 1, firstOnlyWithRule);
  EXPECT_EQ(withRule.sweeps, withoutRule.sweeps);
  EXPECT_EQ(withRule.roundsCutShort, 0);
  EXPECT_EQ(firstOnlyWithRule, firstOnly);
}
