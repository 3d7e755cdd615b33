// SPDX-License-Identifier: AGPL-3.0-or-later
// Surface layout and consistent boundary decomposition on real meshes, judged by the oracle's
// boundary mode.
#include "TestMeshes.h"

#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "DisjointSets.h"
#include "ExactPredicates.h"
#include "MeshQuality.h"
#include "SurfaceMesh.h"
#include "TetGenMeshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

using namespace crossvol;

namespace
{
std::vector<Anchor> farthestAnchors(const SurfaceMesh& surface, size_t count)
{
  return farthestPointAnchors(surface, count);
}

ModelComplex meshModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, double maxVolume)
{
  MeshingOptions options;
  options.maxVolume = maxVolume;
  return test::meshedModel(surface, anchors, options);
}

/// A template from a layout by coning every layout triangle to one interior anchor (valid when
/// the layout is star-shaped around it), independent of TetGen.
TemplateComplex starTemplate(const AnchorLayout& layout, const Anchor& centre)
{
  std::vector<Id> ids;
  std::vector<Vec3> positions;
  for (const Anchor& a : layout.surfaceAnchors)
  {
    ids.push_back(a.id);
    positions.push_back(a.position);
  }
  ids.push_back(centre.id);
  positions.push_back(centre.position);
  auto point = [&](Id anchor) { return static_cast<Id>(std::find(ids.begin(), ids.end(), anchor) - ids.begin()); };
  std::vector<Tet> tets;
  for (const Triangle& t : layout.triangles)
  {
    // Outward triangle (a, b, c) seen from outside: (a, c, b, centre)... choose the positive order.
    Tet tet{ point(t[0]), point(t[1]), point(t[2]), static_cast<Id>(ids.size() - 1) };
    if (orientation(positions[tet[0]], positions[tet[1]], positions[tet[2]], positions[tet[3]]) < 0)
    {
      std::swap(tet[1], tet[2]);
    }
    tets.push_back(tet);
  }
  TemplateComplex psi;
  EXPECT_EQ(psi.buildFromTets(ids, positions, tets), "");
  return psi;
}

struct ModelPair
{
  ModelComplex base;
  ModelComplex deformed;
};

/// The surface with anchors, and a bent copy meshed independently at another density.
ModelPair bentPair(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, double maxVolumeFactor)
{
  const Bend bend = bendAcross(surface, 0.6);
  SurfaceMesh bent = surface;
  for (Vec3& p : bent.points)
  {
    p = bend(p);
  }
  std::vector<Anchor> bentAnchors = anchors;
  for (Anchor& a : bentAnchors)
  {
    a.position = bend(a.position);
  }
  ModelPair pair{ meshModel(surface, anchors, 0.0), {} };
  // A volume bound below TetGen's own quality-driven sizes: a denser, unrelated mesh.
  const double volume = [&] {
    MeshQualityReport q = measureQuality(pair.base.mesh);
    return q.volume;
  }();
  pair.deformed = meshModel(bent, bentAnchors, maxVolumeFactor * volume / pair.base.mesh.numberOfTets());
  return pair;
}

/// Template from the base model's layout (TetGen, no Steiner points).
TemplateComplex templateOf(const ModelComplex& base)
{
  ModelComplex copy = base;
  const SurfaceLayoutResult layout = buildSurfaceLayout(copy);
  EXPECT_EQ(layout.error, "");
  LayoutTetrahedralization tets = tetrahedralizeLayout(layout.layout);
  EXPECT_EQ(tets.error, "");
  return tets.psi;
}

void expectBoundaryDecomposed(ModelComplex model, const TemplateComplex& psi)
{
  const BoundaryDecompositionResult result = decomposeBoundary(model, psi);
  ASSERT_EQ(result.error, "");
  const auto violations = validateDecomposition(model, psi, ValidationScope::BoundaryOnly);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  size_t boundaryFaces = model.mesh.boundaryFaces().size();
  EXPECT_EQ(model.patchFaces.size(), boundaryFaces);
}
} // namespace

TEST(BoundaryLayout, SphereWithFourAnchorsIsATetrahedron)
{
  SurfaceMesh sphere;
  ASSERT_EQ(readOff(test::meshPath("sphere.off"), sphere), "");
  const auto anchors = farthestAnchors(sphere, 4);
  ModelComplex model = meshModel(sphere, anchors, 0.0);
  ModelComplex base = model;
  const SurfaceLayoutResult layout = buildSurfaceLayout(base);
  ASSERT_EQ(layout.error, "");
  EXPECT_EQ(layout.layout.triangles.size(), 4u);
  // The layout's own decomposition of the base model is valid against its template.
  Vec3 centre{ 0, 0, 0 };
  for (const Anchor& a : anchors)
  {
    centre = centre + 0.25 * a.position;
  }
  // Cone to the centroid of the four anchors: a tet split into four, itself a fine template for
  // the check; the one-tet template needs TetGen (TestTemplateBuilder).
  const TemplateComplex psi = starTemplate(layout.layout, { 99, centre });
  expectBoundaryDecomposed(model, psi);
}

TEST(BoundaryLayout, CubeAndSphereWithEightCornerAnchors)
{
  SurfaceMesh cube;
  SurfaceMesh sphere;
  ASSERT_EQ(readOff(test::meshPath("cube.off"), cube), "");
  ASSERT_EQ(readOff(test::meshPath("larger_sphere.off"), sphere), "");
  std::vector<Anchor> cubeAnchors;
  std::vector<Anchor> sphereAnchors;
  // Cube corners and their radial images on the sphere (both centred at the origin).
  double radius = 0;
  for (const Vec3& p : sphere.points)
  {
    radius = std::max(radius, norm(p));
  }
  for (size_t i = 0; i < cube.points.size(); ++i)
  {
    const Vec3& c = cube.points[i];
    cubeAnchors.push_back({ static_cast<Id>(i), c });
    sphereAnchors.push_back({ static_cast<Id>(i), (radius * 0.999 / norm(c)) * c });
  }
  ModelComplex cubeModel = meshModel(cube, cubeAnchors, 0.01);
  ModelComplex base = cubeModel;
  const SurfaceLayoutResult layout = buildSurfaceLayout(base);
  ASSERT_EQ(layout.error, "");
  EXPECT_EQ(layout.layout.triangles.size(), 12u);
  const TemplateComplex psi = starTemplate(layout.layout, { 8, { 0, 0, 0 } });
  expectBoundaryDecomposed(cubeModel, psi);
  // Sphere anchors slightly inside the surface would be interior: put them on the surface by
  // using the surface tolerance generously, as a user with approximate picks would.
  MeshingOptions options;
  options.surfaceTolerance = 0.01;
  options.maxVolume = 0.01;
  MeshingResult meshed = tetrahedralizeSurface(sphere, sphereAnchors, options);
  ASSERT_EQ(meshed.error, "");
  expectBoundaryDecomposed(toModel(std::move(meshed)), psi);
}

TEST(BoundaryLayout, HandWithTwentyOneAnchorsIsAClosedTriangulation)
{
  SurfaceMesh hand;
  ASSERT_EQ(readOff(test::meshPath("hand.off"), hand), "");
  const auto anchors = farthestAnchors(hand, 21);
  ModelComplex model = meshModel(hand, anchors, 0.0);
  const SurfaceLayoutResult layout = buildSurfaceLayout(model);
  ASSERT_EQ(layout.error, "");
  // Genus 0: F = 2V - 4 triangles, and the triangles form a closed manifold on the anchors.
  EXPECT_EQ(layout.layout.triangles.size(), 2 * 21 - 4u);
  SurfaceMesh straight;
  for (const Anchor& a : layout.layout.surfaceAnchors)
  {
    straight.points.push_back(a.position);
  }
  auto index = [&](Id anchor) {
    return static_cast<Id>(std::find_if(layout.layout.surfaceAnchors.begin(), layout.layout.surfaceAnchors.end(),
      [&](const Anchor& a) { return a.id == anchor; }) - layout.layout.surfaceAnchors.begin());
  };
  for (const Triangle& t : layout.layout.triangles)
  {
    straight.triangles.push_back({ index(t[0]), index(t[1]), index(t[2]) });
  }
  const auto problems = checkClosedManifold(straight);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(eulerCharacteristic(straight), 2);
}

TEST(BoundaryLayout, GenusTwoWithTwelveAnchors)
{
  SurfaceMesh eight;
  ASSERT_EQ(readOff(test::meshPath("eight.off"), eight), "");
  ModelComplex model = meshModel(eight, farthestAnchors(eight, 12), 0.0);
  const SurfaceLayoutResult layout = buildSurfaceLayout(model);
  ASSERT_EQ(layout.error, "");
  // Genus 2: V - E + F = -2 with 3F = 2E gives F = 2V + 4.
  EXPECT_EQ(layout.layout.triangles.size(), 2 * 12 + 4u);
  EXPECT_GT(layout.splits, 0);
}

TEST(BoundaryLayout, TooFewAnchorsForTheGenusIsExplained)
{
  SurfaceMesh eight;
  ASSERT_EQ(readOff(test::meshPath("eight.off"), eight), "");
  ModelComplex model = meshModel(eight, farthestAnchors(eight, 8), 0.0);
  const SurfaceLayoutResult layout = buildSurfaceLayout(model);
  EXPECT_NE(layout.error.find("genus 2"), std::string::npos) << layout.error;
  EXPECT_NE(layout.error.find("at least 10"), std::string::npos) << layout.error;
  EXPECT_TRUE(layout.layout.triangles.empty());
}

namespace
{
/// The template from the mesh with `anchorCount` farthest-point anchors; that model and its bent
/// copy (meshed independently, denser) both decompose against it. Returns the template.
TemplateComplex expectPairDecomposesConsistently(const std::string& mesh, size_t anchorCount)
{
  SurfaceMesh surface;
  EXPECT_EQ(readOff(test::meshPath(mesh), surface), "");
  const ModelPair pair = bentPair(surface, farthestAnchors(surface, anchorCount), 0.5);
  EXPECT_NE(pair.base.mesh.numberOfTets(), pair.deformed.mesh.numberOfTets());
  const TemplateComplex psi = templateOf(pair.base);
  EXPECT_EQ(psi.anchorIds.size(), anchorCount);
  expectBoundaryDecomposed(pair.base, psi);
  expectBoundaryDecomposed(pair.deformed, psi);
  return psi;
}
} // namespace

namespace
{
/// boundaryTracingOrder's contract: every boundary edge once, a spanning tree of the surface
/// anchors first (each of its edges joins two trees, the rest each close a cycle), each group
/// sorted by the template's anchor distances.
void expectTracingOrderContract(const TemplateComplex& psi)
{
  const std::vector<Id> order = boundaryTracingOrder(psi);
  std::vector<Id> boundary;
  std::vector<char> surfaceAnchor(psi.anchorIds.size(), 0);
  for (Id e = 0; e < static_cast<Id>(psi.edges.size()); ++e)
  {
    if (psi.isBoundaryEdge(e))
    {
      boundary.push_back(e);
      surfaceAnchor[psi.pointOfAnchor(psi.edges[e][0])] = 1;
      surfaceAnchor[psi.pointOfAnchor(psi.edges[e][1])] = 1;
    }
  }
  std::vector<Id> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted, boundary);
  const size_t treeSize =
    static_cast<size_t>(std::count(surfaceAnchor.begin(), surfaceAnchor.end(), 1)) - 1;
  DisjointSets forest(psi.anchorIds.size());
  auto length = [&](Id e)
  { return distance(psi.anchorPosition(psi.edges[e][0]), psi.anchorPosition(psi.edges[e][1])); };
  for (size_t i = 0; i < order.size(); ++i)
  {
    const size_t a = forest.find(static_cast<size_t>(psi.pointOfAnchor(psi.edges[order[i]][0])));
    const size_t b = forest.find(static_cast<size_t>(psi.pointOfAnchor(psi.edges[order[i]][1])));
    EXPECT_EQ(a != b, i < treeSize) << "edge " << i << " of the order";
    forest.unite(a, b);
    if (i > 0 && i != treeSize)
    {
      EXPECT_LE(length(order[i - 1]), length(order[i])) << "edge " << i << " of the order";
    }
  }
}
} // namespace

TEST(BoundaryDecomposition, TracingOrderIsTheTemplatesOwn)
{
  expectTracingOrderContract(test::kuhnGridTemplate(3));
  expectTracingOrderContract(test::octahedronTemplate());
}

TEST(BoundaryDecomposition, HandAndItsBentCopyShareTheTemplate)
{
  // Both models are traced in this order (the bent copy's own anchor distances sort differently).
  expectTracingOrderContract(expectPairDecomposesConsistently("hand.off", 21));
}

TEST(BoundaryDecomposition, GenusTwoPairShareTheTemplate)
{
  // 12 anchors make a valid layout (GenusTwoWithTwelveAnchors), but its straight embedding
  // self-intersects through the thin handles up to 32 anchors on eight.off; 36 is the first count
  // whose straight template TetGen accepts.
  expectPairDecomposesConsistently("eight.off", 36);
}

TEST(BoundaryDecomposition, FourAnchorsGiveOneTet)
{
  EXPECT_EQ(expectPairDecomposesConsistently("sphere.off", 4).cellTets.size(), 1u);
}

namespace
{
/// Every layout face, counter-clockwise from outside, must see all other anchors behind it: the
/// positions form a convex polyhedron with the layout's orientation.
void expectConvexWithOutwardFaces(const AnchorLayout& layout)
{
  std::map<Id, Vec3> position;
  for (const Anchor& a : layout.surfaceAnchors)
  {
    position[a.id] = a.position;
  }
  for (const Triangle& t : layout.triangles)
  {
    for (const auto& [id, p] : position)
    {
      if (id != t[0] && id != t[1] && id != t[2])
      {
        EXPECT_LT(orientation(position[t[0]], position[t[1]], position[t[2]], p), 0)
          << "anchor " << id << " is in front of face (" << t[0] << "," << t[1] << "," << t[2] << ")";
      }
    }
  }
}
} // namespace

TEST(ConvexRealization, OctahedronKeepsItsOrientation)
{
  AnchorLayout layout;
  const std::vector<Vec3> p = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  for (Id i = 0; i < 6; ++i)
  {
    // Scrambled positions: the realization must not depend on them.
    layout.surfaceAnchors.push_back({ i, { p[i][1], p[i][2] * 3, -p[i][0] } });
  }
  layout.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
    { 0, 3, 5 } };
  ASSERT_TRUE(realizeConvexly(layout));
  expectConvexWithOutwardFaces(layout);
  const LayoutTetrahedralization tets = tetrahedralizeLayout(layout);
  EXPECT_EQ(tets.error, "");
}

TEST(ConvexRealization, RescuesACurledHomerLayout)
{
  // homer.off with 26 farthest-point anchors from vertex 3888 (the boundary benchmark's
  // "homer.off seed 8"): its straight layout self-intersects around the arms.
  SurfaceMesh homer;
  ASSERT_EQ(readOff(test::meshPath("homer.off"), homer), "");
  ModelComplex model = meshModel(homer, farthestPointAnchors(homer, 26, 3888), 0.0);
  ModelComplex copy = model;
  const SurfaceLayoutResult layout = buildSurfaceLayout(copy);
  ASSERT_EQ(layout.error, "");
  EXPECT_NE(tetrahedralizeLayout(layout.layout).error.find("self-intersects"), std::string::npos);
  const TemplateBuildResult built = buildTemplate(model);
  ASSERT_EQ(built.error, "");
  EXPECT_TRUE(built.convexRealization);
  AnchorLayout convex = layout.layout;
  ASSERT_TRUE(realizeConvexly(convex));
  expectConvexWithOutwardFaces(convex);
  expectBoundaryDecomposed(model, built.psi);
  // The template is TetGen's tetrahedralization of the convex realization reduced by 3-2 flips:
  // the same boundary (the layout's triangles), far fewer cells, and no anchor at as many faces
  // as TetGen's left at anchor 2 (where the construction's refinements crowded).
  const LayoutTetrahedralization asTetGenMadeIt = tetrahedralizeLayout(convex);
  const LayoutTetrahedralization flipped = tetrahedralizeLayout(convex, true);
  ASSERT_EQ(asTetGenMadeIt.error, "");
  ASSERT_EQ(flipped.error, "");
  EXPECT_EQ(asTetGenMadeIt.flips, 0);
  EXPECT_GT(flipped.flips, 0);
  EXPECT_EQ(flipped.psi.cellFaces.size() + static_cast<std::size_t>(flipped.flips),
    asTetGenMadeIt.psi.cellFaces.size()); // each flip: two tets for three
  EXPECT_EQ(built.psi.cellFaces.size(), flipped.psi.cellFaces.size());
  const auto mostFacesAtAnAnchor = [](const TemplateComplex& psi)
  {
    std::map<Id, int> count;
    int most = 0;
    for (const Triangle& face : psi.faces)
    {
      for (Id anchor : face)
      {
        most = std::max(most, ++count[anchor]);
      }
    }
    return most;
  };
  EXPECT_LT(mostFacesAtAnAnchor(flipped.psi), mostFacesAtAnAnchor(asTetGenMadeIt.psi) - 10);
  std::size_t boundaryFaces = 0;
  for (Id f = 0; f < static_cast<Id>(flipped.psi.faces.size()); ++f)
  {
    boundaryFaces += flipped.psi.isBoundaryFace(f) ? 1 : 0;
  }
  EXPECT_EQ(boundaryFaces, convex.triangles.size());
}
