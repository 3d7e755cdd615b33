// SPDX-License-Identifier: AGPL-3.0-or-later
// tetrahedralizeLayout and verifyTemplateAgainstModel on layouts built by hand: valid layouts give
// templates whose boundary is the layout, on the anchors only, positive and of the right Euler
// characteristic; bad ones (open, self-intersecting, Schönhardt's prism, ...) give a message that
// names the faces or anchors at fault, never a crash.
#include "TemplateBuilder.h"

#include "ExactPredicates.h"
#include "SurfaceGeometry.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace crossvol
{
namespace
{
using test::contains;

const double Pi = std::acos(-1.0);

// ---- Layouts ----

/// Surface anchors with ids `ids` (default 0..n-1) at `points`, and triangles given by indices
/// into `points` (mapped to the ids).
AnchorLayout layoutOf(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  std::vector<Id> ids = {})
{
  if (ids.empty())
  {
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      ids.push_back(static_cast<Id>(i));
    }
  }
  AnchorLayout layout;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    layout.surfaceAnchors.push_back({ ids[i], points[i] });
  }
  for (const Triangle& t : triangles)
  {
    layout.triangles.push_back({ ids[t[0]], ids[t[1]], ids[t[2]] });
  }
  return layout;
}

/// The unit tet's corners with ids that do not sort like the points, outward faces.
AnchorLayout tetrahedronLayout()
{
  return layoutOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } }, { 30, 10, 40, 20 });
}

/// Points (0,0,-1) (0,0,1) and the ring (1,0,0) (0,1,0) (-1,0,0) (0,-1,0).
AnchorLayout octahedronLayout()
{
  std::vector<Triangle> faces;
  for (Id k = 0; k < 4; ++k)
  {
    const Id a = 2 + k, b = 2 + (k + 1) % 4;
    faces.push_back({ 1, a, b });
    faces.push_back({ 0, b, a });
  }
  return layoutOf(
    { { 0, 0, -1 }, { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 } }, faces);
}

/// cube.off of libcgal-demo: the corners of [-1, 1]^3 and its 12 outward triangles.
AnchorLayout cubeLayout()
{
  return layoutOf({ { -1, -1, -1 }, { -1, 1, -1 }, { 1, 1, -1 }, { 1, -1, -1 }, { -1, -1, 1 },
                    { -1, 1, 1 }, { 1, 1, 1 }, { 1, -1, 1 } },
    { { 0, 1, 3 }, { 3, 1, 2 }, { 0, 4, 1 }, { 1, 4, 5 }, { 3, 2, 7 }, { 7, 2, 6 }, { 4, 0, 3 },
      { 7, 4, 3 }, { 6, 4, 7 }, { 6, 5, 4 }, { 1, 5, 6 }, { 2, 1, 6 } });
}

/// The icosahedron (0, +-1, +-phi) and its cyclic permutations; its faces are the triples of
/// mutually adjacent vertices (edge length 2), oriented outwards.
AnchorLayout icosahedronLayout()
{
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> points;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const double a : { -1.0, 1.0 })
    {
      for (const double b : { -phi, phi })
      {
        Vec3 p{ 0, 0, 0 };
        p[(axis + 1) % 3] = a;
        p[(axis + 2) % 3] = b;
        points.push_back(p);
      }
    }
  }
  const auto adjacent = [&](Id i, Id j) { return std::fabs(distance(points[i], points[j]) - 2) < 1e-9; };
  std::vector<Triangle> faces;
  for (Id i = 0; i < 12; ++i)
  {
    for (Id j = i + 1; j < 12; ++j)
    {
      for (Id k = j + 1; k < 12; ++k)
      {
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k))
        {
          const Vec3 normal = cross(points[j] - points[i], points[k] - points[i]);
          faces.push_back(dot(normal, points[i]) > 0 ? Triangle{ i, j, k } : Triangle{ i, k, j });
        }
      }
    }
  }
  return layoutOf(points, faces);
}

/// A torus of ringSteps x tubeSteps anchors (major radius 3, minor radius 1), each quad split
/// along the diagonal (i, j)-(i+1, j+1). The tube turns by one vertex against the diagonals over
/// the ring, i.e. (ringSteps, j) is (0, j - 1): that twist makes every diagonal a convex edge.
/// Without it (twisted = false) every quad is planar and every ring segment a triangular prism
/// with cyclic diagonals, which no tetrahedralization on its vertices can fill.
AnchorLayout torusLayout(int ringSteps, int tubeSteps, bool twisted)
{
  const int shift = twisted ? -1 : 0;
  const auto id = [&](int i, int j)
  {
    const int turn = i / ringSteps * shift;
    return static_cast<Id>((i % ringSteps) * tubeSteps + ((j + turn) % tubeSteps + tubeSteps) % tubeSteps);
  };
  std::vector<Vec3> points;
  for (int i = 0; i < ringSteps; ++i)
  {
    for (int j = 0; j < tubeSteps; ++j)
    {
      const double ring = 2 * Pi * i / ringSteps;
      const double tube = 2 * Pi * (j + double(shift) * i / ringSteps) / tubeSteps;
      const double r = 3 + std::cos(tube);
      points.push_back({ r * std::cos(ring), r * std::sin(ring), std::sin(tube) });
    }
  }
  std::vector<Triangle> faces;
  for (int i = 0; i < ringSteps; ++i)
  {
    for (int j = 0; j < tubeSteps; ++j)
    {
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return layoutOf(points, faces);
}

/// Schönhardt's polyhedron: a triangular prism whose top is turned by 30 degrees, each side
/// split along the diagonal that the twist makes reflex.
AnchorLayout schoenhardtLayout()
{
  std::vector<Vec3> points;
  for (int i = 0; i < 3; ++i)
  {
    const double bottom = 2 * Pi * i / 3, top = bottom + Pi / 6;
    points.push_back({ std::cos(bottom), std::sin(bottom), 0 });
    points.push_back({ std::cos(top), std::sin(top), 1 });
  }
  // Point 2i is bottom corner i, point 2i + 1 top corner i.
  std::vector<Triangle> faces = { { 0, 4, 2 }, { 1, 3, 5 } };
  for (Id i = 0; i < 3; ++i)
  {
    const Id b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * ((i + 1) % 3), t1 = b1 + 1;
    faces.push_back({ b0, b1, t1 });
    faces.push_back({ b0, t1, t0 });
  }
  return layoutOf(points, faces);
}

/// A bipyramid on the given anchor ids (the first two are the apexes): a genus-0 layout.
AnchorLayout bipyramidLayout(const std::vector<Id>& ids)
{
  const Id ring = static_cast<Id>(ids.size()) - 2;
  std::vector<Vec3> points = { { 0, 0, -1 }, { 0, 0, 1 } };
  std::vector<Triangle> faces;
  for (Id k = 0; k < ring; ++k)
  {
    points.push_back({ std::cos(2 * Pi * k / ring), std::sin(2 * Pi * k / ring), 0 });
    faces.push_back({ 1, 2 + k, 2 + (k + 1) % ring });
    faces.push_back({ 0, 2 + (k + 1) % ring, 2 + k });
  }
  return layoutOf(points, faces, ids);
}

AnchorLayout reversed(AnchorLayout layout)
{
  for (Triangle& t : layout.triangles)
  {
    std::swap(t[1], t[2]);
  }
  return layout;
}

// ---- Checks ----

std::set<Triangle> sortedFaces(const std::vector<Triangle>& faces)
{
  std::set<Triangle> result;
  for (Triangle t : faces)
  {
    std::sort(t.begin(), t.end());
    result.insert(t);
  }
  return result;
}

/// Every property the builder promises, checked independently of its own checks: points are
/// exactly the anchors (sorted by id, exact positions), tets positive, boundary = layout, the
/// tets fill the layout's volume once (no overlap), V - E + F - T = chi(layout) / 2.
void expectTemplateOf(const AnchorLayout& layout, const LayoutTetrahedralization& result)
{
  ASSERT_EQ(result.error, "");
  const TemplateComplex& psi = result.psi;
  std::vector<Anchor> anchors = layout.surfaceAnchors;
  anchors.insert(anchors.end(), layout.interiorAnchors.begin(), layout.interiorAnchors.end());
  std::sort(anchors.begin(), anchors.end(), [](const Anchor& a, const Anchor& b) { return a.id < b.id; });
  ASSERT_EQ(psi.anchorIds.size(), anchors.size());
  for (std::size_t p = 0; p < anchors.size(); ++p)
  {
    EXPECT_EQ(psi.anchorIds[p], anchors[p].id);
    EXPECT_EQ(psi.positions[p], anchors[p].position);
  }
  double volume = 0;
  for (const std::vector<Id>& tet : psi.cellTets)
  {
    ASSERT_EQ(tet.size(), 4u);
    const auto& x = psi.positions;
    EXPECT_EQ(orientation(x[tet[0]], x[tet[1]], x[tet[2]], x[tet[3]]), 1);
    volume += signedVolume(x[tet[0]], x[tet[1]], x[tet[2]], x[tet[3]]);
  }
  std::vector<Triangle> boundary;
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    if (psi.isBoundaryFace(static_cast<Id>(f)))
    {
      boundary.push_back(psi.faces[f]);
    }
  }
  EXPECT_EQ(sortedFaces(boundary), sortedFaces(layout.triangles));
  for (const Anchor& a : layout.interiorAnchors)
  {
    EXPECT_FALSE(psi.isBoundaryAnchor(a.id)) << "anchor " << a.id;
  }
  SurfaceMesh surface;
  for (const Triangle& t : layout.triangles)
  {
    surface.triangles.push_back({ psi.pointOfAnchor(t[0]), psi.pointOfAnchor(t[1]), psi.pointOfAnchor(t[2]) });
  }
  surface.points = psi.positions;
  EXPECT_NEAR(volume, enclosedVolume(surface), 1e-9 * volume);
  const long boundaryEdges = static_cast<long>(3 * layout.triangles.size() / 2);
  const long layoutEuler = static_cast<long>(layout.surfaceAnchors.size()) - boundaryEdges +
                           static_cast<long>(layout.triangles.size());
  const long solidEuler = static_cast<long>(psi.anchorIds.size()) - static_cast<long>(psi.edges.size()) +
                          static_cast<long>(psi.faces.size()) - static_cast<long>(psi.cellFaces.size());
  EXPECT_EQ(solidEuler, layoutEuler / 2);
}

void expectRefused(const AnchorLayout& layout, std::initializer_list<const char*> parts)
{
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  ASSERT_NE(result.error, "");
  for (const char* part : parts)
  {
    EXPECT_TRUE(contains(result.error, part));
  }
  EXPECT_TRUE(result.psi.cellFaces.empty());
}

/// The position that follows "near " in a message.
Vec3 suggestedPosition(const std::string& message)
{
  Vec3 p{ 0, 0, 0 };
  const std::size_t at = message.find("near (");
  EXPECT_NE(at, std::string::npos) << message;
  if (at != std::string::npos)
  {
    EXPECT_EQ(std::sscanf(message.c_str() + at, "near (%lf, %lf, %lf)", &p[0], &p[1], &p[2]), 3);
  }
  return p;
}

TemplateComplex templateOf(const AnchorLayout& layout)
{
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  EXPECT_EQ(result.error, "");
  return result.psi;
}

// ---- Valid layouts ----

TEST(TetrahedralizeLayout, TetrahedronIsOneCell)
{
  const AnchorLayout layout = tetrahedronLayout();
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result);
  EXPECT_EQ(result.psi.cellFaces.size(), 1u);
  EXPECT_EQ(result.psi.edges.size(), 6u);
  EXPECT_EQ(result.psi.faces.size(), 4u);
}

TEST(TetrahedralizeLayout, OctahedronIsFourCellsAroundOneDiagonal)
{
  const AnchorLayout layout = octahedronLayout();
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result);
  EXPECT_EQ(result.psi.cellFaces.size(), 4u);
  EXPECT_EQ(result.psi.edges.size(), 13u); // 12 boundary edges and one diagonal inside
}

TEST(TetrahedralizeLayout, CubeCorners)
{
  const AnchorLayout layout = cubeLayout();
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result);
  // Five tets (a corner-cut cube) or six (around a space diagonal), depending on the diagonals.
  EXPECT_GE(result.psi.cellFaces.size(), 5u);
  EXPECT_LE(result.psi.cellFaces.size(), 6u);
}

/// A double pyramid over a triangle at z = 0 with apexes at z = `bottom` (index 0) and z = `top`
/// (index 1), outward faces; ids 0..4 (the ring is 2, 3, 4).
AnchorLayout triangularBipyramid(double bottom, double top)
{
  std::vector<Vec3> points = { { 0, 0, bottom }, { 0, 0, top } };
  std::vector<Triangle> faces;
  for (Id k = 0; k < 3; ++k)
  {
    points.push_back({ std::cos(2 * Pi * k / 3), std::sin(2 * Pi * k / 3), 0 });
    faces.push_back({ 1, 2 + k, 2 + (k + 1) % 3 });
    faces.push_back({ 0, 2 + (k + 1) % 3, 2 + k });
  }
  return layoutOf(points, faces);
}

// fewestCells' 3-2 flips (TemplateBuilder.h): the flat double pyramid is three tets around its
// axis as TetGen makes it (the apexes are close); one flip leaves the two pyramids, and the
// result is still a template of the layout (positive tets, boundary = layout, cells on both sides
// of every interior face).
TEST(TetrahedralizeLayout, FewestCellsFlipsTheFlatBipyramidsAxisAway)
{
  const AnchorLayout layout = triangularBipyramid(-0.5, 0.5);
  const LayoutTetrahedralization asMade = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, asMade);
  ASSERT_EQ(asMade.psi.cellFaces.size(), 3u);
  EXPECT_NE(asMade.psi.edgeId(0, 1), InvalidId); // the axis
  const LayoutTetrahedralization flipped = tetrahedralizeLayout(layout, true);
  expectTemplateOf(layout, flipped);
  EXPECT_EQ(flipped.flips, 1);
  EXPECT_EQ(flipped.psi.cellFaces.size(), 2u);
  EXPECT_EQ(flipped.psi.edgeId(0, 1), InvalidId);
  EXPECT_NE(flipped.psi.faceId(2, 3, 4), InvalidId); // the ring triangle, now inside
}

// An edge with three tets around it is not flipped when its ends lie on the same side of the
// triangle of the other corners: here the top apex (0, 0, 2) and an interior anchor (0, 0, 1)
// above the ring, the bottom apex below. Flipped anyway, the two new tets would overlap the
// others (the check of cells on both sides of every face refuses that).
TEST(TetrahedralizeLayout, FewestCellsKeepsAnEdgeWhoseEndsAreOnOneSide)
{
  AnchorLayout layout = triangularBipyramid(-1.0, 2.0);
  layout.interiorAnchors.push_back({ 5, { 0, 0, 1 } });
  const LayoutTetrahedralization asMade = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, asMade);
  ASSERT_NE(asMade.psi.edgeId(1, 5), InvalidId);
  EXPECT_EQ(asMade.psi.facesAroundEdge(asMade.psi.edgeId(1, 5)).size(), 3u);
  const LayoutTetrahedralization flipped = tetrahedralizeLayout(layout, true);
  expectTemplateOf(layout, flipped);
  EXPECT_EQ(flipped.flips, 0);
  EXPECT_EQ(flipped.psi.cellFaces.size(), asMade.psi.cellFaces.size());
}

TEST(TetrahedralizeLayout, CubeCornersWithCentreAnchor)
{
  AnchorLayout layout = cubeLayout();
  layout.interiorAnchors.push_back({ 100, { 0, 0, 0 } });
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result);
  // The corners are cospherical around the centre, so every Delaunay tet contains it: one cone
  // per boundary triangle.
  ASSERT_EQ(result.psi.cellFaces.size(), 12u);
  for (const std::vector<Id>& corners : result.psi.cellAnchors)
  {
    EXPECT_TRUE(std::count(corners.begin(), corners.end(), 100) == 1);
  }
}

TEST(TetrahedralizeLayout, IcosahedronWithCentreAnchor)
{
  AnchorLayout layout = icosahedronLayout();
  ASSERT_EQ(layout.triangles.size(), 20u);
  layout.interiorAnchors.push_back({ 12, { 0, 0, 0 } });
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result);
  EXPECT_EQ(result.psi.cellFaces.size(), 20u);
}

TEST(TetrahedralizeLayout, TwistedTorusIsASolidTorus)
{
  const AnchorLayout layout = torusLayout(3, 3, true);
  ASSERT_EQ(layout.triangles.size(), 18u); // V - E + F = 9 - 27 + 18 = 0
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  expectTemplateOf(layout, result); // includes V - E + F - T = 0
  const TemplateComplex& psi = result.psi;
  EXPECT_EQ(verifyTemplateAgainstModel(psi, test::modelOfTemplate(psi)), "");
}

TEST(TetrahedralizeLayout, LayoutOrderDoesNotChangeTheTemplate)
{
  AnchorLayout layout = cubeLayout();
  layout.interiorAnchors.push_back({ 100, { 0.1, 0.2, -0.3 } });
  AnchorLayout shuffled = layout;
  std::reverse(shuffled.surfaceAnchors.begin(), shuffled.surfaceAnchors.end());
  const TemplateComplex a = templateOf(layout), b = templateOf(shuffled);
  EXPECT_EQ(a.anchorIds, b.anchorIds);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.cellAnchors, b.cellAnchors);
}

// ---- Layouts that cannot be tetrahedralized on their anchors ----

TEST(TetrahedralizeLayout, SchoenhardtPrismAsksForAnInteriorAnchorThatWorks)
{
  AnchorLayout layout = schoenhardtLayout();
  const LayoutTetrahedralization result = tetrahedralizeLayout(layout);
  ASSERT_TRUE(contains(result.error, "Steiner point"));
  EXPECT_TRUE(contains(result.error, "Schönhardt"));
  EXPECT_TRUE(contains(result.error, "among anchors 0, 1, 2, 3, 4, 5"));
  EXPECT_TRUE(result.psi.cellFaces.empty());
  // The advice is right: an interior anchor where TetGen put its Steiner point makes it work.
  layout.interiorAnchors.push_back({ 6, suggestedPosition(result.error) });
  expectTemplateOf(layout, tetrahedralizeLayout(layout));
}

TEST(TetrahedralizeLayout, UntwistedTorusIsRefusedWithoutCrashing)
{
  // Planar quads in a non-convex layout: libtet 1.5 aborts the process on this input.
  expectRefused(torusLayout(6, 3, false), { "coplanar", "non-convex", "move one of their anchors" });
}

TEST(TetrahedralizeLayout, SelfIntersectingStraightLayout)
{
  AnchorLayout layout = octahedronLayout();
  // The top apex pulled down and sideways: its faces pass through the bottom half.
  layout.surfaceAnchors[1].position = { 3, 0.1, -2 };
  expectRefused(layout, { "self-intersects: faces (", "cross other faces", "add surface anchors" });
}

TEST(TetrahedralizeLayout, OpenLayout)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.triangles.pop_back(); // (10,40,20) missing
  expectRefused(layout, { "open", "belongs only to face", "add the missing faces" });
}

TEST(TetrahedralizeLayout, TwoTetrahedraTouchingAtOneAnchor)
{
  AnchorLayout layout = tetrahedronLayout();
  // A second tet, the first moved by (1,0,0): its corner 30 lands on anchor 10 and becomes it.
  for (const Anchor& a : tetrahedronLayout().surfaceAnchors)
  {
    if (a.id != 30)
    {
      layout.surfaceAnchors.push_back({ a.id + 100, a.position + Vec3{ 1, 0, 0 } });
    }
  }
  for (Triangle t : tetrahedronLayout().triangles)
  {
    for (Id& v : t)
    {
      v = v == 30 ? 10 : v + 100;
    }
    layout.triangles.push_back(t);
  }
  expectRefused(layout, { "not a 2-manifold at anchor 10" });
}

TEST(TetrahedralizeLayout, InwardLayout)
{
  expectRefused(reversed(tetrahedronLayout()), { "oriented inwards", "reverse" });
}

TEST(TetrahedralizeLayout, FaceOnAnInteriorAnchor)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.interiorAnchors.push_back({ 99, { 0.1, 0.1, 0.1 } });
  layout.triangles[0][0] = 99;
  expectRefused(layout, { "uses anchor 99, an interior anchor" });
}

TEST(TetrahedralizeLayout, SurfaceAnchorOnNoFace)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.surfaceAnchors.push_back({ 77, { 5, 5, 5 } });
  expectRefused(layout, { "surface anchor 77 is a corner of no layout face" });
}

TEST(TetrahedralizeLayout, InteriorAnchorOutsideTheStraightLayout)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.interiorAnchors.push_back({ 5, { 0.6, 0.6, 0.6 } });
  expectRefused(layout, { "interior anchor 5", "outside the straight layout" });
}

TEST(TetrahedralizeLayout, InteriorAnchorOnALayoutFace)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.interiorAnchors.push_back({ 5, { 0.2, 0.2, 0 } });
  expectRefused(layout, { "interior anchor 5", "lies on layout face (30,40,10)" });
}

TEST(TetrahedralizeLayout, TwoAnchorsAtOnePosition)
{
  AnchorLayout layout = tetrahedronLayout();
  layout.interiorAnchors.push_back({ 5, layout.surfaceAnchors[2].position });
  expectRefused(layout, { "anchors", "are at the same position" });
}

TEST(TetrahedralizeLayout, CollinearFace)
{
  AnchorLayout layout = octahedronLayout();
  layout.surfaceAnchors[2].position = { 0, 0.5, 0.5 }; // between anchors 1 and 3
  expectRefused(layout, { "layout face (1,2,3) is degenerate", "collinear" });
}

// ---- Anchor counts ----

TEST(LayoutAnchors, MinimumPerGenus)
{
  EXPECT_EQ(minimumLayoutAnchors(0), 4);
  EXPECT_EQ(minimumLayoutAnchors(1), 7);
  EXPECT_EQ(minimumLayoutAnchors(2), 10);
  EXPECT_EQ(minimumLayoutAnchors(3), 10);
  EXPECT_EQ(minimumLayoutAnchors(4), 11);
  EXPECT_EQ(minimumLayoutAnchors(6), 12);
}

TEST(LayoutAnchors, TooFewOnASphereNamesTheInteriorOne)
{
  ModelComplex model = test::modelOfTemplate(test::splitTetTemplate()); // anchors 50..20 + 10 inside
  EXPECT_EQ(checkLayoutAnchorCount(model), "");
  model.anchorOfPoint[0] = InvalidId; // anchor 50
  const std::string error = checkLayoutAnchorCount(model);
  EXPECT_TRUE(contains(error, "genus 0 boundary: the model has 3"));
  EXPECT_TRUE(contains(error, "at least 4; add 1 surface anchor;"));
  EXPECT_TRUE(contains(error, "anchor 10 is inside the solid"));
}

TEST(LayoutAnchors, TooFewOnATorus)
{
  ModelComplex model = test::modelOfTemplate(templateOf(torusLayout(3, 3, true)));
  EXPECT_EQ(checkLayoutAnchorCount(model), "");
  model.anchorOfPoint[0] = model.anchorOfPoint[4] = model.anchorOfPoint[8] = InvalidId;
  const std::string error = checkLayoutAnchorCount(model);
  EXPECT_TRUE(contains(error, "genus 1 boundary: the model has 6"));
  EXPECT_TRUE(contains(error, "at least 7"));
  EXPECT_TRUE(contains(error, "every handle"));
}

// ---- Template against model ----

TEST(VerifyTemplate, AcceptsItsOwnModelAndARefinedOne)
{
  AnchorLayout layout = cubeLayout();
  layout.interiorAnchors.push_back({ 100, { 0.1, 0.2, -0.3 } });
  const TemplateComplex psi = templateOf(layout);
  EXPECT_EQ(verifyTemplateAgainstModel(psi, test::modelOfTemplate(psi)), "");
  EXPECT_EQ(verifyTemplateAgainstModel(psi, test::uniformlyRefinedModel(psi, 300)), "");
}

TEST(VerifyTemplate, NamesDifferingAnchorIds)
{
  const TemplateComplex psi = test::singleTetTemplate(); // anchors 40 30 20 10
  ModelComplex model = test::modelOfTemplate(psi);
  model.anchorOfPoint[3] = 11; // was 10
  model.anchorOfPoint[1] = InvalidId; // was 30
  const std::string error = verifyTemplateAgainstModel(psi, model);
  EXPECT_TRUE(contains(error, "anchor ids of the model and the template differ"));
  EXPECT_TRUE(contains(error, "only in the model: 11; only in the template: 10, 30"));
}

TEST(VerifyTemplate, AnchorOnTwoModelVertices)
{
  const TemplateComplex psi = test::singleTetTemplate();
  ModelComplex model = test::modelOfTemplate(psi);
  model.anchorOfPoint[3] = model.anchorOfPoint[2];
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(psi, model), "is on two model vertices (2 and 3)"));
}

TEST(VerifyTemplate, SurfaceAnchorInsideTheTemplate)
{
  // Both on anchors 50..10; anchor 10 is (0,0,-1) on the two-tet model's surface but the
  // split tet's centre point.
  const std::string error =
    verifyTemplateAgainstModel(test::splitTetTemplate(), test::modelOfTemplate(test::twoTetTemplate()));
  EXPECT_TRUE(contains(error, "anchor 10 is on the model's surface but inside the template"));
}

TEST(VerifyTemplate, InteriorAnchorOnTheTemplatesBoundary)
{
  const std::string error =
    verifyTemplateAgainstModel(test::twoTetTemplate(), test::modelOfTemplate(test::splitTetTemplate()));
  EXPECT_TRUE(contains(error, "anchor 10 is inside the model but on the template's boundary"));
}

TEST(VerifyTemplate, GenusMismatch)
{
  const TemplateComplex torus = templateOf(torusLayout(3, 3, true)); // anchors 0..8
  const TemplateComplex ball = templateOf(bipyramidLayout({ 0, 1, 2, 3, 4, 5, 6, 7, 8 }));
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(torus, test::modelOfTemplate(ball)),
    "genus mismatch: the model's boundary has genus 0, the template's boundary genus 1"));
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(ball, test::modelOfTemplate(torus)),
    "genus mismatch: the model's boundary has genus 1, the template's boundary genus 0"));
}

/// The unit tet on anchors 0..3 and a second one moved by `offset`; secondCorners[k] names a
/// point of the first tet to use as the second's corner k instead (InvalidId: a new point).
TemplateComplex twoTets(const Vec3& offset, const std::vector<Id>& secondCorners)
{
  std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const std::vector<Vec3> unit = points;
  std::vector<Id> ids = { 0, 1, 2, 3 };
  Tet second{};
  for (int k = 0; k < 4; ++k)
  {
    if (secondCorners[k] != InvalidId)
    {
      second[k] = secondCorners[k];
      continue;
    }
    second[k] = static_cast<Id>(points.size());
    points.push_back(unit[k] + offset);
    ids.push_back(static_cast<Id>(ids.size()));
  }
  TemplateComplex psi;
  EXPECT_EQ(psi.buildFromTets(ids, points, { { 0, 1, 2, 3 }, second }), "");
  return psi;
}

TEST(VerifyTemplate, TemplateBoundaryPinchedAtAnAnchor)
{
  // The second tet's corner 0 is the first's corner 1, (1,0,0): the boundary is two spheres
  // touching at anchor 1.
  const TemplateComplex psi = twoTets({ 1, 0, 0 }, { 1, InvalidId, InvalidId, InvalidId });
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(psi, test::modelOfTemplate(psi)),
    "the template's boundary is not a 2-manifold at anchor 1"));
}

TEST(VerifyTemplate, TemplateBoundaryPinchedAlongAnEdge)
{
  // Second tet: (0,0,0) (1,0,0) of the first, then (0,-1,0) and (0,0,-1) mirrored: edge 0-1 is in
  // four boundary faces.
  std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, -1, 0 },
    { 0, 0, -1 } };
  TemplateComplex psi;
  ASSERT_EQ(psi.buildFromTets({ 0, 1, 2, 3, 4, 5 }, points, { { 0, 1, 2, 3 }, { 0, 1, 4, 5 } }), "");
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(psi, test::modelOfTemplate(psi)),
    "edge 0-1 is traversed in the same direction"));
}

TEST(VerifyTemplate, SelfIntersectingTemplateBoundary)
{
  // Two separate tets that overlap: every tet positive, boundary a pair of spheres, but not an
  // embedding.
  const TemplateComplex psi =
    twoTets({ 0.2, 0.2, 0.2 }, { InvalidId, InvalidId, InvalidId, InvalidId });
  EXPECT_TRUE(contains(verifyTemplateAgainstModel(psi, test::modelOfTemplate(psi)),
    "the template's boundary self-intersects"));
}
} // namespace
} // namespace crossvol
