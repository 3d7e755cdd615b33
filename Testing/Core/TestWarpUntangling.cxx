// SPDX-License-Identifier: AGPL-3.0-or-later
// untangleWarp (WarpUntangling.h), the MVC warp's last step, on a small known tangled warp: the
// Kuhn grid [0,2]^3 (48 C-polys, an interior anchor at its centre) refined to a few thousand
// tets, mapped by an affine map with some interior vertices pushed through their stars. With the
// boundary and the anchors fixed the warp comes out with no inverted tet (exact orientation),
// those points bit-identical; with the skeleton fixed too, every curve and patch point stays as
// well; a valid warp is returned unchanged (all three with both methods; the local one's shape
// sweeps run after an untangling only); the fixed flags are exactly boundary + anchors
// (+ skeleton), and the skeleton's largest move is measured on exactly the skeleton points.
#include "WarpUntangling.h"

#include "ExactPredicates.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

using namespace crossvol;

namespace
{
Id countNonPositive(const TetMesh& mesh, const std::vector<Vec3>& points)
{
  Id count = 0;
  for (const Tet& t : mesh.tets())
  {
    count += orientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) <= 0 ? 1 : 0;
  }
  return count;
}

/// The decomposed Kuhn grid: 27 anchors (the centre (1, 1, 1) interior), every template edge a
/// curve and every face a patch.
const ModelComplex& grid()
{
  static const ModelComplex model = test::uniformlyRefinedModel(test::kuhnGridTemplate(2), 6000);
  return model;
}

/// A shear, scale and shift with positive determinant: a valid warp of any positive mesh.
Vec3 affine(const Vec3& p)
{
  return { 1.2 * p[0] + 0.3 * p[1] + 0.5, 0.9 * p[1] - 0.2 * p[2], 0.1 * p[0] + 1.1 * p[2] - 1.0 };
}

std::vector<Vec3> affineWarp(const TetMesh& mesh)
{
  std::vector<Vec3> warped = mesh.points();
  for (Vec3& p : warped)
  {
    p = affine(p);
  }
  return warped;
}

std::vector<char> curveAndPatchPoints(const ModelComplex& model)
{
  std::vector<char> on(static_cast<std::size_t>(model.mesh.numberOfPoints()), 0);
  for (const LabeledEdge& edge : model.curveEdges)
  {
    on[edge.vertices[0]] = on[edge.vertices[1]] = 1;
  }
  for (const LabeledFace& face : model.patchFaces)
  {
    on[face.vertices[0]] = on[face.vertices[1]] = on[face.vertices[2]] = 1;
  }
  return on;
}

/// The affine warp with up to `count` of the `movable` points pushed through their stars.
std::vector<Vec3> tangledWarp(const std::vector<char>& movable, int count, std::vector<Id>& pushed)
{
  std::vector<Vec3> warped = affineWarp(grid().mesh);
  pushed = test::pushThroughStars(grid().mesh, movable, count, warped);
  return warped;
}

void expectUntangled(const UntanglingReport& report, const std::vector<Vec3>& warped, Id invertedBefore)
{
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedBefore, invertedBefore);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(grid().mesh, warped), 0);
}

void expectPulledBack(const std::vector<Id>& pushed, const std::vector<Vec3>& before, const std::vector<Vec3>& after)
{
  // Back into their stars, near their affine places, not merely somewhere valid.
  for (Id v : pushed)
  {
    const Vec3 target = affine(grid().mesh.point(v));
    EXPECT_LT(distance(after[v], target), 0.5 * distance(before[v], target)) << "vertex " << v;
  }
}
} // namespace

TEST(WarpUntangling, FixedPointsAreTheBoundaryTheAnchorsAndOnRequestTheSkeleton)
{
  const ModelComplex& model = grid();
  const TetMesh& mesh = model.mesh;
  const std::vector<char> skeleton = curveAndPatchPoints(model);
  const std::vector<char> loose = fixedWarpPoints(model, false);
  const std::vector<char> tight = fixedWarpPoints(model, true);
  ASSERT_EQ(loose.size(), static_cast<std::size_t>(mesh.numberOfPoints()));
  ASSERT_EQ(tight.size(), loose.size());
  Id interiorAnchors = 0, freeSkeleton = 0, freeInterior = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const bool anchor = model.anchorOfPoint[v] != InvalidId;
    const bool boundary = mesh.isBoundaryVertex(v);
    EXPECT_EQ(loose[v] != 0, boundary || anchor) << "point " << v;
    EXPECT_EQ(tight[v] != 0, boundary || anchor || skeleton[v]) << "point " << v;
    interiorAnchors += anchor && !boundary ? 1 : 0;
    freeSkeleton += skeleton[v] && !loose[v] ? 1 : 0;
    freeInterior += !skeleton[v] && !loose[v] ? 1 : 0;
  }
  EXPECT_EQ(crossvol::skeletonPoints(model), skeleton);
  EXPECT_EQ(interiorAnchors, 1); // the centre
  EXPECT_GT(freeSkeleton, 0);
  EXPECT_GT(freeInterior, 0);
}

/// Each test runs with both methods (WarpUntangling.h).
class WarpUntanglingMethods : public ::testing::TestWithParam<WarpUntanglingMethod>
{
};

INSTANTIATE_TEST_SUITE_P(WarpUntangling,
  WarpUntanglingMethods,
  ::testing::Values(WarpUntanglingMethod::Local, WarpUntanglingMethod::Global),
  [](const ::testing::TestParamInfo<WarpUntanglingMethod>& info)
  {
    return info.param == WarpUntanglingMethod::Local ? std::string("Local") : std::string("Global");
  });

namespace
{
/// The grid's warp with 30 of the points untangleWarp may move (with the skeleton fixed or not)
/// pushed into folds, listed in `pushed`.
std::vector<Vec3> pushedWarp(bool fixSkeleton, std::vector<Id>& pushed)
{
  const std::vector<char> fixed = fixedWarpPoints(grid(), fixSkeleton);
  std::vector<char> movable(fixed.size());
  for (std::size_t v = 0; v < fixed.size(); ++v)
  {
    movable[v] = !fixed[v]; // without fixSkeleton skeleton points too: they are free then
  }
  return tangledWarp(movable, 30, pushed);
}
} // namespace

TEST_P(WarpUntanglingMethods, PushedPointsComeBackWithTheBoundaryAndAnchorsFixed)
{
  const ModelComplex& model = grid();
  const std::vector<char> fixed = fixedWarpPoints(model, false);
  std::vector<Id> pushed;
  std::vector<Vec3> warped = pushedWarp(false, pushed);
  const std::vector<Vec3> before = warped;
  const Id invertedBefore = countNonPositive(model.mesh, warped);
  ASSERT_GE(invertedBefore, 30) << pushed.size() << " pushed points";
  const std::vector<char> skeleton = curveAndPatchPoints(model);
  ASSERT_TRUE(std::any_of(pushed.begin(), pushed.end(), [&](Id v) { return skeleton[v] != 0; }))
    << "the test needs pushed skeleton points";

  const WarpUntanglingReport both = untangleWarp(model, { false, GetParam() }, warped);
  const UntanglingReport& report = both.untangling;
  std::printf(
    "warp untangling, Kuhn grid: %d tets, %zu pushed points, inverted %d -> %d, %d regions, "
    "%d shape sweeps, %.3f s\n",
    model.mesh.numberOfTets(),
    pushed.size(),
    report.invertedBefore,
    report.invertedAfter,
    report.regions,
    both.shape.sweeps,
    both.seconds);
  EXPECT_EQ(both.shape.sweeps > 0, GetParam() == WarpUntanglingMethod::Local);
  expectUntangled(report, warped, invertedBefore);
  double skeletonMove = 0;
  for (std::size_t v = 0; v < fixed.size(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(warped[v], before[v]) << "fixed point " << v << " moved";
    }
    skeletonMove = skeleton[v] ? std::max(skeletonMove, distance(warped[v], before[v])) : skeletonMove;
  }
  expectPulledBack(pushed, before, warped);
  EXPECT_GT(skeletonMove, 0.0);
  EXPECT_DOUBLE_EQ(largestSkeletonMove(model, before, warped), skeletonMove);
}

TEST_P(WarpUntanglingMethods, WithTheSkeletonFixedOnlyPointsOffItMove)
{
  const ModelComplex& model = grid();
  const std::vector<char> fixed = fixedWarpPoints(model, true);
  std::vector<Id> pushed;
  std::vector<Vec3> warped = pushedWarp(true, pushed);
  const std::vector<Vec3> before = warped;
  const Id invertedBefore = countNonPositive(model.mesh, warped);
  ASSERT_GE(invertedBefore, 10) << pushed.size() << " pushed points";

  const UntanglingReport report = untangleWarp(model, { true, GetParam() }, warped).untangling;
  expectUntangled(report, warped, invertedBefore);
  const std::vector<char> skeleton = curveAndPatchPoints(model);
  Id moved = 0;
  for (std::size_t v = 0; v < fixed.size(); ++v)
  {
    if (fixed[v] || skeleton[v])
    {
      ASSERT_EQ(warped[v], before[v]) << "point " << v << " on the skeleton or the boundary moved";
    }
    moved += warped[v] == before[v] ? 0 : 1;
  }
  EXPECT_GE(moved, static_cast<Id>(pushed.size()));
  expectPulledBack(pushed, before, warped);
  EXPECT_EQ(largestSkeletonMove(model, before, warped), 0.0);
}

TEST_P(WarpUntanglingMethods, AValidWarpIsKeptBitForBit)
{
  const ModelComplex& model = grid();
  std::vector<Vec3> warped = affineWarp(model.mesh);
  const std::vector<Vec3> before = warped;
  const WarpUntanglingReport both = untangleWarp(model, { false, GetParam() }, warped);
  const UntanglingReport& report = both.untangling;
  EXPECT_EQ(both.shape.sweeps, 0);
  EXPECT_EQ(report.error, "");
  EXPECT_EQ(report.invertedBefore, 0);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.regions, 0);
  EXPECT_EQ(warped, before);
}

// maxRegions = 0: no Garanzha region runs. Local keeps its sweeps (which may leave folds: then no
// shape pass either), Global has nothing else and leaves the warp as it is. On this grid the
// sweeps take every fold, so only the Global half tells 0 regions from the default (Local's
// half checks that the sweeps still run and the shape pass follows them).
TEST_P(WarpUntanglingMethods, NoRegionsMeansTheSweepsAtMost)
{
  const ModelComplex& model = grid();
  std::vector<Id> pushed;
  std::vector<Vec3> warped = pushedWarp(false, pushed);
  const std::vector<Vec3> before = warped;
  const Id invertedBefore = countNonPositive(model.mesh, warped);
  ASSERT_GE(invertedBefore, 30);

  WarpUntanglingOptions settings;
  settings.method = GetParam();
  settings.maxRegions = 0;
  const WarpUntanglingReport both = untangleWarp(model, settings, warped);
  EXPECT_EQ(both.untangling.error, "");
  EXPECT_EQ(both.untangling.regions, 0);
  EXPECT_EQ(both.untangling.invertedAfter, countNonPositive(model.mesh, warped));
  if (GetParam() == WarpUntanglingMethod::Global)
  {
    EXPECT_EQ(warped, before);
    EXPECT_EQ(both.untangling.invertedAfter, invertedBefore);
  }
  else
  {
    EXPECT_GT(both.untangling.localSweeps, 0);
    EXPECT_LT(both.untangling.invertedAfter, invertedBefore);
    EXPECT_EQ(both.shape.sweeps > 0, both.untangling.invertedAfter == 0);
  }
}

// The shape pass's sweep bound: none at 0 (the untangled warp as the sweeps left it), at most
// the bound otherwise, and more sweeps never leave a worse worst tet than fewer.
TEST(WarpUntangling, ShapeSweepsBoundTheShapePass)
{
  const ModelComplex& model = grid();
  std::vector<Id> pushed;
  const std::vector<Vec3> composed = pushedWarp(false, pushed);
  WarpUntanglingOptions settings;
  settings.shapeSweeps = 0;
  std::vector<Vec3> none = composed;
  const WarpUntanglingReport withoutShape = untangleWarp(model, settings, none);
  ASSERT_EQ(withoutShape.untangling.invertedAfter, 0);
  EXPECT_EQ(withoutShape.shape.sweeps, 0);
  EXPECT_EQ(withoutShape.shape.moves, 0);
  double worstBefore = 0;
  for (int sweeps : { 1, 30 })
  {
    settings.shapeSweeps = sweeps;
    std::vector<Vec3> warped = composed;
    const WarpUntanglingReport report = untangleWarp(model, settings, warped);
    ASSERT_EQ(report.untangling.invertedAfter, 0);
    EXPECT_GE(report.shape.sweeps, 1);
    EXPECT_LE(report.shape.sweeps, sweeps);
    EXPECT_GT(report.shape.moves, 0);
    EXPECT_EQ(countNonPositive(model.mesh, warped), 0);
    // The untangling before the shape pass is the same run: what differs is the shape pass.
    EXPECT_EQ(report.untangling.localSweeps, withoutShape.untangling.localSweeps);
    EXPECT_LT(report.shape.worstAfter, report.shape.worstBefore);
    if (sweeps == 30)
    {
      EXPECT_LE(report.shape.worstAfter, worstBefore);
    }
    worstBefore = report.shape.worstAfter;
  }
}

TEST(WarpUntangling, TheLocalSweepsKickWhenTheyStall)
{
  // Every movable point of the grid's warp at the cube's centre: single-point steps stall there
  // (LocalUntangling.h), and with no region allowed only the kicks can take the rest.
  const ModelComplex& model = grid();
  const std::vector<char> fixed = fixedWarpPoints(model, false);
  std::vector<Vec3> warped = model.mesh.points();
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    warped[v] = fixed[v] ? warped[v] : Vec3{ 1, 1, 1 };
  }
  const std::vector<Vec3> before = warped;
  WarpUntanglingOptions settings;
  settings.maxRegions = 0;
  const WarpUntanglingReport report = untangleWarp(model, settings, warped);
  std::printf("collapsed warp: inverted %d -> %d, %d sweeps, %d kicks (%d kept)\n",
    report.untangling.invertedBefore,
    report.untangling.invertedAfter,
    report.untangling.localSweeps,
    report.untangling.localKicks,
    report.untangling.localKicksKept);
  EXPECT_EQ(report.untangling.error, "");
  EXPECT_GT(report.untangling.invertedBefore, 0);
  EXPECT_EQ(report.untangling.invertedAfter, 0);
  EXPECT_EQ(countNonPositive(model.mesh, warped), 0);
  EXPECT_GE(report.untangling.localKicks, 1) << "the sweeps alone must stall on this case";
  EXPECT_LE(report.untangling.localKicks, WarpLocalKicks);
  EXPECT_GE(report.untangling.localKicksKept, 1);
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      ASSERT_EQ(warped[v], before[v]) << "fixed point " << v << " moved";
    }
  }
}

namespace
{
/// The closest point of the surface of the cube [0, 2]^3 to x, and the normals of the faces
/// there (a SurfaceProjection for the grid's identity warp).
Vec3 ontoCubeSurface(const Vec3& x, std::vector<Vec3>& normals)
{
  Vec3 closest = x;
  bool inside = true;
  for (int k = 0; k < 3; ++k)
  {
    closest[k] = std::clamp(x[k], 0.0, 2.0);
    inside = inside && closest[k] == x[k];
  }
  int axis = 0;
  double gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const double toFace = std::min(closest[k], 2.0 - closest[k]);
    if (toFace < gap)
    {
      gap = toFace;
      axis = k;
    }
  }
  if (inside)
  {
    closest[axis] = closest[axis] < 1.0 ? 0.0 : 2.0;
  }
  normals.clear();
  for (int k = 0; k < 3; ++k)
  {
    if (closest[k] == 0.0 || closest[k] == 2.0)
    {
      Vec3 normal{ 0, 0, 0 };
      normal[k] = closest[k] == 0.0 ? -1.0 : 1.0;
      normals.push_back(normal);
    }
  }
  return closest;
}

/// The grid's identity warp with `count` points of its top face (z = 2, off its edges, no
/// anchor, no two near each other) pushed along the face past a neighbour by half their edge.
std::vector<Vec3> topFacePushedAlongIt(int count, std::vector<Id>& pushed)
{
  const ModelComplex& model = grid();
  const TetMesh& mesh = model.mesh;
  std::vector<Vec3> warped = mesh.points();
  const auto onTopFace = [&](Id u)
  {
    const Vec3& p = mesh.point(u);
    return mesh.isBoundaryVertex(u) && p[2] == 2.0 && p[0] > 0 && p[0] < 2 && p[1] > 0 && p[1] < 2;
  };
  std::vector<char> near(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v : mesh.boundaryVertices())
  {
    if (static_cast<int>(pushed.size()) == count || near[v] || !onTopFace(v) ||
        model.anchorOfPoint[v] != InvalidId)
    {
      continue;
    }
    Id neighbour = InvalidId;
    for (Id t : mesh.vertexTets(v))
    {
      for (Id u : mesh.tets()[t])
      {
        neighbour = u != v && onTopFace(u) ? u : neighbour;
      }
    }
    const Vec3 place = mesh.point(neighbour) + 0.5 * (mesh.point(neighbour) - mesh.point(v));
    if (neighbour == InvalidId || !(place[0] > 0 && place[0] < 2 && place[1] > 0 && place[1] < 2))
    {
      continue;
    }
    for (Id w : { v, neighbour })
    {
      for (Id t : mesh.vertexTets(w))
      {
        for (Id u : mesh.tets()[t])
        {
          near[u] = 1;
        }
      }
    }
    warped[v] = place;
    pushed.push_back(v);
  }
  return warped;
}
} // namespace

// The boundary's freedom: held without a target surface or with the skeleton fixed; with a
// target surface every boundary point but the anchors slides on it (the local sweeps only).
TEST(WarpUntangling, WithATargetSurfaceTheBoundaryButTheAnchorsSlidesOnIt)
{
  const ModelComplex& model = grid();
  const TetMesh& mesh = model.mesh;
  const std::vector<Vec3> warped = mesh.points();
  WarpUntanglingOptions settings;
  EXPECT_EQ(warpPointFreedom(model, settings, warped).size(),
    static_cast<std::size_t>(mesh.numberOfPoints()));
  for (const PointFreedom& f : warpPointFreedom(model, settings, warped))
  {
    ASSERT_NE(f.kind, PointFreedom::Surface);
  }
  settings.targetSurface = ontoCubeSurface;
  const std::vector<PointFreedom> sliding = warpPointFreedom(model, settings, warped);
  const std::vector<char> fixed = fixedWarpPoints(model, false);
  Id onSurface = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const bool anchor = model.anchorOfPoint[v] != InvalidId;
    const PointFreedom::Kind expected = mesh.isBoundaryVertex(v) && !anchor ? PointFreedom::Surface
                                        : fixed[v]                          ? PointFreedom::Fixed
                                                                            : PointFreedom::Free;
    ASSERT_EQ(sliding[v].kind, expected) << "point " << v;
    onSurface += expected == PointFreedom::Surface ? 1 : 0;
  }
  EXPECT_GT(onSurface, 0);
  settings.fixSkeleton = true;
  for (const PointFreedom& f : warpPointFreedom(model, settings, warped))
  {
    ASSERT_NE(f.kind, PointFreedom::Surface);
  }
}

// Surface points pushed along the top face flip its triangles: with the boundary held the tets
// under them stay inverted; sliding on the cube's surface they come out, every boundary point
// still on it and the anchors bit-identical.
TEST(WarpUntangling, SlidingOnTheTargetSurfaceUndoesFlippedSurfaceTriangles)
{
  const ModelComplex& model = grid();
  const TetMesh& mesh = model.mesh;
  std::vector<Id> pushed;
  const std::vector<Vec3> start = topFacePushedAlongIt(4, pushed);
  ASSERT_EQ(pushed.size(), 4u);
  const Id invertedBefore = countNonPositive(mesh, start);
  ASSERT_GE(invertedBefore, 4);

  // The sweeps only (no Garanzha region, which holds the boundary anyway): a second here.
  WarpUntanglingOptions settings;
  settings.maxRegions = 0;
  std::vector<Vec3> held = start;
  const WarpUntanglingReport heldReport = untangleWarp(model, settings, held);
  EXPECT_GT(heldReport.untangling.invertedAfter, 0)
    << "the test needs folds only the surface can undo";

  settings.targetSurface = ontoCubeSurface;
  std::vector<Vec3> warped = start;
  const WarpUntanglingReport report = untangleWarp(model, settings, warped);
  std::printf("warp untangling with the surface sliding: inverted %d -> %d (boundary held: %d)\n",
    report.untangling.invertedBefore,
    report.untangling.invertedAfter,
    heldReport.untangling.invertedAfter);
  expectUntangled(report.untangling, warped, invertedBefore);
  for (Id v : mesh.boundaryVertices())
  {
    std::vector<Vec3> normals;
    ASSERT_EQ(ontoCubeSurface(warped[v], normals), warped[v])
      << "boundary point " << v << " left the surface";
  }
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (model.anchorOfPoint[v] != InvalidId)
    {
      ASSERT_EQ(warped[v], start[v]) << "anchor point " << v << " moved";
    }
  }
  for (Id v : pushed)
  {
    EXPECT_NE(warped[v], start[v]) << "pushed point " << v;
  }
}
