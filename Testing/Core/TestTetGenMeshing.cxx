// SPDX-License-Identifier: AGPL-3.0-or-later
// tetrahedralizeSurface and attachAnchors: bad surfaces are refused with a clear message (never a
// crash), anchors become mesh vertices at exactly their positions, the mesh is positive with a
// closed-manifold boundary of the input's topology, and the tet-count target is met.
#include "TetGenMeshing.h"

#include "ExactPredicates.h"
#include "SurfaceGeometry.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace crossvol
{
namespace
{
using test::boundarySurface;
using test::cubeSurface;
using test::loadSurface;
using test::tetSurface;

// ---- Helpers ----

enum class Expect
{
  Surface,
  Interior
};

struct PlacedAnchor
{
  Anchor anchor;
  Expect where;
};

std::vector<Anchor> anchorsOf(const std::vector<PlacedAnchor>& placed)
{
  std::vector<Anchor> anchors;
  for (const PlacedAnchor& p : placed)
  {
    anchors.push_back(p.anchor);
  }
  return anchors;
}

double signedVolume(const SurfaceMesh& surface)
{
  double sixTimes = 0;
  for (const Triangle& tri : surface.triangles)
  {
    sixTimes += dot(surface.points[tri[0]], cross(surface.points[tri[1]], surface.points[tri[2]]));
  }
  return sixTimes / 6;
}

/// A point on triangle t at barycentric coordinates (0.2, 0.3, 0.5).
Vec3 pointOnTriangle(const SurfaceMesh& surface, Id t)
{
  const Triangle& tri = surface.triangles[t];
  return 0.2 * surface.points[tri[0]] + 0.3 * surface.points[tri[1]] + 0.5 * surface.points[tri[2]];
}

/// A point just inside the solid behind triangle t: its centroid moved inwards by a fifth of its
/// shortest side (small against the local thickness of the test meshes).
Vec3 pointBehindTriangle(const SurfaceMesh& surface, Id t)
{
  const Triangle& tri = surface.triangles[t];
  const Vec3 &a = surface.points[tri[0]], &b = surface.points[tri[1]], &c = surface.points[tri[2]];
  const Vec3 normal = cross(b - a, c - a);
  const double shortest = std::min({ distance(a, b), distance(b, c), distance(c, a) });
  const double inwards = signedVolume(surface) > 0 ? -1.0 : 1.0;
  return (1.0 / 3.0) * (a + b + c) + (inwards * 0.2 * shortest / norm(normal)) * normal;
}

/// Surface vertices, points inside triangles and points just inside, spread over the surface.
std::vector<PlacedAnchor> mixedAnchors(const SurfaceMesh& surface, int perKind)
{
  std::vector<PlacedAnchor> anchors;
  const Id points = static_cast<Id>(surface.points.size());
  const Id triangles = static_cast<Id>(surface.triangles.size());
  for (Id k = 0; k < perKind; ++k)
  {
    const Id id = 10 * k;
    anchors.push_back({ { id, surface.points[(k * points) / perKind] }, Expect::Surface });
    anchors.push_back(
      { { id + 1, pointOnTriangle(surface, (k * triangles) / perKind + 1) }, Expect::Surface });
    anchors.push_back({ { id + 2, pointBehindTriangle(surface, (k * triangles) / perKind + 2) },
      Expect::Interior });
  }
  return anchors;
}

void expectPositiveTets(const TetMesh& mesh)
{
  Id nonPositive = 0;
  for (const Tet& tet : mesh.tets())
  {
    nonPositive +=
      orientation(mesh.point(tet[0]), mesh.point(tet[1]), mesh.point(tet[2]), mesh.point(tet[3])) <=
      0;
  }
  EXPECT_EQ(nonPositive, 0);
}

/// Everything tetrahedralizeSurface promises.
void expectValidMeshing(const SurfaceMesh& surface,
  const std::vector<PlacedAnchor>& anchors,
  const MeshingResult& result)
{
  ASSERT_EQ(result.error, "");
  const TetMesh& mesh = result.mesh;
  ASSERT_GT(mesh.numberOfTets(), 0);
  expectPositiveTets(mesh);
  ASSERT_EQ(result.anchorOfPoint.size(), static_cast<size_t>(mesh.numberOfPoints()));

  // The input's points come first, in order, unchanged except where a surface anchor took a
  // vertex (moving it by at most the surface tolerance).
  ASSERT_GE(mesh.numberOfPoints(), static_cast<Id>(surface.points.size()));
  const double tolerance =
    MeshingOptions{}.surfaceTolerance * boundingBox(surface.points).diagonal();
  for (Id v = 0; v < static_cast<Id>(surface.points.size()); ++v)
  {
    if (result.anchorOfPoint[v] == InvalidId)
    {
      EXPECT_EQ(mesh.point(v), surface.points[v]) << "point " << v;
    }
    else
    {
      EXPECT_LE(distance(mesh.point(v), surface.points[v]), tolerance) << "point " << v;
    }
  }

  for (const PlacedAnchor& placed : anchors)
  {
    const auto at =
      std::find(result.anchorOfPoint.begin(), result.anchorOfPoint.end(), placed.anchor.id);
    ASSERT_NE(at, result.anchorOfPoint.end()) << "anchor " << placed.anchor.id << " not placed";
    EXPECT_EQ(std::count(at, result.anchorOfPoint.end(), placed.anchor.id), 1);
    const Id v = static_cast<Id>(at - result.anchorOfPoint.begin());
    EXPECT_EQ(mesh.point(v), placed.anchor.position) << "anchor " << placed.anchor.id;
    EXPECT_EQ(mesh.isBoundaryVertex(v), placed.where == Expect::Surface)
      << "anchor " << placed.anchor.id;
  }
  EXPECT_EQ(static_cast<size_t>(
              mesh.numberOfPoints() -
              std::count(result.anchorOfPoint.begin(), result.anchorOfPoint.end(), InvalidId)),
    anchors.size());

  const SurfaceMesh boundary = boundarySurface(mesh);
  EXPECT_TRUE(checkClosedManifold(boundary).empty());
  EXPECT_EQ(eulerCharacteristic(boundary), eulerCharacteristic(surface));
}

std::string meshingError(const SurfaceMesh& surface, const std::vector<Anchor>& anchors = {})
{
  return tetrahedralizeSurface(surface, anchors, MeshingOptions{}).error;
}

// ---- Refused input ----

TEST(TetGenMeshingInput, BadSurfacesAreRefusedByName)
{
  SurfaceMesh open = cubeSurface();
  open.triangles.pop_back();
  SurfaceMesh fin = cubeSurface();
  fin.points.push_back({ 2, 2, 0.5 });
  fin.triangles.push_back({ 3, 7, 8 });
  const SurfaceMesh twoTets =
    test::mergedSurface(tetSurface({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }),
      tetSurface({ 0, 0, 0 }, { 0, -1, 0 }, { -1, 0, 0 }, { 0, 0, -1 }));
  SurfaceMesh loose = cubeSurface();
  loose.points.push_back({ 0.5, 0.5, 0.5 });

  EXPECT_EQ(meshingError(SurfaceMesh{}), "empty surface: no triangles");
  EXPECT_TRUE(test::contains(meshingError(open), "open surface: 3 boundary edges"));
  EXPECT_TRUE(test::contains(meshingError(fin), "non-manifold edges"));
  EXPECT_TRUE(test::contains(meshingError(twoTets), "non-manifold vertices"));
  EXPECT_TRUE(test::contains(meshingError(loose), "surface point 8 is not a corner"));
}

TEST(TetGenMeshingInput, CubeWithVertexPushedThroughOppositeFaceIsSelfIntersecting)
{
  SurfaceMesh pushed = cubeSurface();
  pushed.points[0] = { 0.5, 0.4, 1.6 }; // from (0, 0, 0) out through the top face z = 1
  ASSERT_TRUE(checkClosedManifold(pushed).empty()) << "must pass the topological checks";
  EXPECT_TRUE(test::contains(meshingError(pushed), "self-intersecting surface: "));
}

TEST(TetGenMeshingInput, OverlappingTetsAreSelfIntersecting)
{
  SurfaceMesh overlapping = tetSurface({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 });
  const SurfaceMesh shifted =
    tetSurface({ 0.2, 0.2, 0.2 }, { 1.2, 0.2, 0.2 }, { 0.2, 1.2, 0.2 }, { 0.2, 0.2, 1.2 });
  for (const Triangle& tri : shifted.triangles)
  {
    overlapping.triangles.push_back({ tri[0] + 4, tri[1] + 4, tri[2] + 4 });
  }
  overlapping.points.insert(overlapping.points.end(), shifted.points.begin(), shifted.points.end());
  ASSERT_TRUE(checkClosedManifold(overlapping).empty());
  const std::string error = meshingError(overlapping);
  EXPECT_TRUE(test::contains(error, "self-intersecting surface: "));
  EXPECT_TRUE(test::contains(error, "triangles intersect others, e.g. triangle "));
}

TEST(TetGenMeshingInput, CoincidentSurfacePointsAreRefused)
{
  // Two tets whose apexes meet in one position under two point ids.
  SurfaceMesh touching = tetSurface({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 });
  const SurfaceMesh other = tetSurface({ 0, 0, 2 }, { 1, 0, 2 }, { 0, 1, 2 }, { 0, 0, 1 });
  for (const Triangle& tri : other.triangles)
  {
    touching.triangles.push_back({ tri[0] + 4, tri[1] + 4, tri[2] + 4 });
  }
  touching.points.insert(touching.points.end(), other.points.begin(), other.points.end());
  EXPECT_EQ(meshingError(touching), "surface points 3 and 7 coincide at (0, 0, 1)");
}

TEST(TetGenMeshingInput, BadAnchorsAreRefused)
{
  const SurfaceMesh cube = cubeSurface();
  EXPECT_EQ(meshingError(cube, { { 7, { 3, 0.5, 0.5 } } }),
    "anchor 7 at (3, 0.5, 0.5) is outside the solid, 2 from the surface");
  EXPECT_EQ(meshingError(cube, { { 1, { 0.5, 0.5, 0.5 } }, { 1, { 0.2, 0.5, 0.5 } } }),
    "duplicate anchor id 1");
  EXPECT_EQ(meshingError(cube, { { 1, { 0.5, 0.5, 0.5 } }, { 2, { 0.5, 0.5, 0.5 } } }),
    "anchors 1 and 2 are at the same position");
  // Both within the surface tolerance (1e-6 of the diagonal) of corner 7.
  EXPECT_EQ(meshingError(cube, { { 1, { 1, 1, 1 } }, { 2, { 1, 1, 1 - 1e-9 } } }),
    "anchors 1 and 2 are both within the surface tolerance of surface vertex 7");
  MeshingOptions badRatio;
  badRatio.radiusEdgeRatio = 0.5;
  EXPECT_TRUE(test::contains(tetrahedralizeSurface(cube, {}, badRatio).error, "radiusEdgeRatio"));
}

// ---- Meshing with anchors ----

TEST(TetGenMeshing, CubeWithAnchorsOnCornersFacesEdgesAndInside)
{
  const SurfaceMesh cube = loadSurface("cube.off"); // [-1, 1]^3
  ASSERT_EQ(cube.points.size(), 8u);
  const std::vector<PlacedAnchor> anchors = {
    { { 3, cube.points[5] }, Expect::Surface },        // a corner
    { { 4, { 1, 0.3, -0.2 } }, Expect::Surface },      // inside a side's triangle
    { { 5, { -0.25, 1, 0.5 } }, Expect::Surface },     // another side
    { { 6, { 0.5, -1, -1 } }, Expect::Surface },       // on a cube edge
    { { 7, { 1, 1 - 1e-9, 0.25 } }, Expect::Surface }, // within tolerance of a cube edge
    { { 10, cube.points[2] + Vec3{ 0, 1e-9, -2e-9 } }, Expect::Surface }, // near a corner
    { { 8, { 0.1, 0.2, 0.3 } }, Expect::Interior },
    { { 9, { -0.9, 0.95, 0.99 } }, Expect::Interior },
  };
  for (const bool preserve : { false, true })
  {
    MeshingOptions options;
    options.preserveSurface = preserve;
    options.maxVolume = 0.05;
    const MeshingResult result = tetrahedralizeSurface(cube, anchorsOf(anchors), options);
    expectValidMeshing(cube, anchors, result);
    EXPECT_EQ(result.tetgenPasses, 1);
    if (preserve)
    {
      // Y: no Steiner point on the boundary. 12 triangles, +2 per triangle split (anchors 4, 5),
      // +2 per side split (anchors 6, 7); the corner anchors (3, 10) add no triangle.
      EXPECT_EQ(result.mesh.boundaryFaces().size(), 12u + 2 * 2 + 2 * 2);
    }
    EXPECT_TRUE(result.mesh.checkConsistency().empty());
  }
}

TEST(TetGenMeshing, SphereAndEightWithMixedAnchors)
{
  for (const char* name : { "sphere.off", "eight.off" })
  {
    SCOPED_TRACE(name);
    const SurfaceMesh surface = loadSurface(name);
    const std::vector<PlacedAnchor> anchors = mixedAnchors(surface, 6);
    const MeshingResult result =
      tetrahedralizeSurface(surface, anchorsOf(anchors), MeshingOptions{});
    expectValidMeshing(surface, anchors, result);
  }
}

TEST(TetGenMeshing, ManyAnchorsInOneTriangle)
{
  // Thin coplanar triangles from repeated 1->3 splits once crashed libtet (see FacetMarkers).
  const SurfaceMesh sphere = loadSurface("sphere.off");
  const Triangle& tri = sphere.triangles[10];
  const Vec3 &a = sphere.points[tri[0]], &b = sphere.points[tri[1]], &c = sphere.points[tri[2]];
  std::vector<PlacedAnchor> anchors;
  for (int k = 0; k < 20; ++k)
  {
    const double u = 0.05 + 0.04 * k; // along a line: every split triangle is thinner
    anchors.push_back(
      { { k, u * a + (0.55 - 0.5 * u) * b + (0.45 - 0.5 * u) * c }, Expect::Surface });
  }
  for (int k = 0; k < 20; ++k)
  {
    const double u = 0.03 * (k % 7) + 0.01 * k, v = 0.5 - 0.02 * k;
    anchors.push_back({ { 100 + k, u * a + v * b + (1 - u - v) * c }, Expect::Surface });
  }
  for (const bool preserve : { false, true })
  {
    MeshingOptions options;
    options.preserveSurface = preserve;
    expectValidMeshing(sphere, anchors, tetrahedralizeSurface(sphere, anchorsOf(anchors), options));
  }
}

TEST(TetGenMeshing, HandAtTargetTetCount)
{
  const SurfaceMesh hand = loadSurface("hand.off");
  const std::vector<PlacedAnchor> anchors = mixedAnchors(hand, 7); // 21 anchors, as in the paper
  MeshingOptions options;
  options.targetTets = 40000; // TetGen's q2 alone gives ~30k tets: the volume bound must act
  options.radiusEdgeRatio = 2.0;
  const MeshingResult result = tetrahedralizeSurface(hand, anchorsOf(anchors), options);
  expectValidMeshing(hand, anchors, result);
  EXPECT_NEAR(result.mesh.numberOfTets(), options.targetTets, 0.2 * options.targetTets);
  EXPECT_GE(result.tetgenPasses, 1);
  EXPECT_LE(result.tetgenPasses, 4);
}

TEST(TetGenMeshing, ProgressIsMonotoneAndCanCancel)
{
  const SurfaceMesh sphere = loadSurface("sphere.off");
  std::vector<double> fractions;
  const MeshingResult done = tetrahedralizeSurface(sphere,
    {},
    MeshingOptions{},
    [&](double f)
    {
      fractions.push_back(f);
      return true;
    });
  ASSERT_EQ(done.error, "");
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);

  const MeshingResult stopped =
    tetrahedralizeSurface(sphere, {}, MeshingOptions{}, [](double) { return false; });
  EXPECT_EQ(stopped.error, "cancelled");
  EXPECT_EQ(stopped.mesh.numberOfTets(), 0);
}

// ---- attachAnchors ----

class AttachAnchors : public ::testing::Test
{
protected:
  void SetUp() override
  {
    MeshingOptions options;
    options.maxVolume = 0.02;
    MeshingResult result = tetrahedralizeSurface(cubeSurface(), {}, options); // [0, 1]^3
    ASSERT_EQ(result.error, "");
    Mesh = std::move(result.mesh);
  }

  TetMesh Mesh;
};

TEST_F(AttachAnchors, SnapsNearVerticesAndInsertsTheRestExactly)
{
  const Id before = Mesh.numberOfPoints();
  const Vec3 nearCorner = { 1e-9, 1 - 1e-9, 0 }; // within 1e-6 * diagonal of corner 2
  const Vec3 inside = { 0.31, 0.52, 0.43 };
  const Vec3 onSide = { 1, 0.37, 0.61 }; // exactly on the plane x = 1: a boundary face
  const Vec3 onEdge = { 0.377, 0, 1 };   // exactly on the cube edge y = 0, z = 1
  const AttachResult result =
    attachAnchors(Mesh, { { 0, nearCorner }, { 1, inside }, { 2, onSide }, { 3, onEdge } }, 1e-6);
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.snapped, 1);
  EXPECT_EQ(result.inserted, 3);
  EXPECT_EQ(Mesh.numberOfPoints(), before + 3);
  ASSERT_EQ(result.anchorOfPoint.size(), static_cast<size_t>(Mesh.numberOfPoints()));
  EXPECT_EQ(result.anchorOfPoint[2], 0) << "the corner takes the snapped anchor";
  for (Id k = 0; k < 3; ++k)
  {
    const Id v = before + k;
    EXPECT_EQ(result.anchorOfPoint[v], k + 1);
    EXPECT_EQ(Mesh.point(v), (std::array<Vec3, 3>{ inside, onSide, onEdge }[k]));
  }
  EXPECT_FALSE(Mesh.isBoundaryVertex(before));
  EXPECT_TRUE(Mesh.isBoundaryVertex(before + 1)) << "a face split keeps the point on the boundary";
  EXPECT_TRUE(Mesh.isBoundaryVertex(before + 2)) << "an edge split keeps the point on the boundary";
  EXPECT_TRUE(Mesh.checkConsistency().empty());
  expectPositiveTets(Mesh);
  const SurfaceMesh boundary = boundarySurface(Mesh);
  EXPECT_TRUE(checkClosedManifold(boundary).empty());
  EXPECT_EQ(eulerCharacteristic(boundary), 2);
}

TEST_F(AttachAnchors, ZeroSnapToleranceInsertsNextToAVertex)
{
  // With a zero snap tolerance an anchor a hair away from a vertex is inserted, not snapped.
  const Vec3 p = Mesh.point(0) + Vec3{ 1e-7, 1e-7, 1e-7 };
  const AttachResult result = attachAnchors(Mesh, { { 5, p } }, 0.0);
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.inserted, 1);
  EXPECT_EQ(Mesh.point(Mesh.numberOfPoints() - 1), p);
  EXPECT_TRUE(Mesh.checkConsistency().empty());
}

TEST_F(AttachAnchors, RefusesOutsideDuplicateAndSharedVertexAnchors)
{
  EXPECT_EQ(attachAnchors(Mesh, { { 4, { 1.5, 0.5, 0.5 } } }, 1e-6).error,
    "anchor 4 at (1.5, 0.5, 0.5) is outside the mesh");
  EXPECT_EQ(attachAnchors(Mesh, { { 4, { 0.5, 0.5, 0.5 } }, { 4, { 0.2, 0.5, 0.5 } } }, 1e-6).error,
    "duplicate anchor id 4");
  const AttachResult shared =
    attachAnchors(Mesh, { { 1, { 0, 0, 0 } }, { 2, { 1e-9, 0, 0 } } }, 1e-6);
  EXPECT_EQ(shared.error, "anchors 1 and 2 both take vertex 0");
  EXPECT_NE(attachAnchors(Mesh, {}, -1).error, "");
}
} // namespace
} // namespace crossvol
