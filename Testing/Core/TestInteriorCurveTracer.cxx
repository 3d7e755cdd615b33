// SPDX-License-Identifier: AGPL-3.0-or-later
// Interior curve tracing (paper section 3.1) on real models: mesh -> template -> boundary
// decomposition -> every missing interior curve, checked edge by edge and by the oracle's
// boundary mode (which must stay clean: tracing may refine the mesh, never the skeleton).
#include "TestMeshes.h"

#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "ExactPredicates.h"
#include "InteriorCurveTracer.h"
#include "TetGenMeshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace crossvol;

namespace
{
struct Decomposed
{
  ModelComplex model;
  TemplateComplex psi;
};

/// Meshes the surface with the anchors, builds the template from that model and decomposes the
/// model's boundary: the input the curve tracer gets in the pipeline.
Decomposed decomposedModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, const MeshingOptions& options)
{
  MeshingResult meshed = tetrahedralizeSurface(surface, anchors, options);
  EXPECT_EQ(meshed.error, "");
  Decomposed d;
  d.model.mesh = std::move(meshed.mesh);
  d.model.anchorOfPoint = std::move(meshed.anchorOfPoint);
  d.model.tetDomain.assign(static_cast<size_t>(d.model.mesh.numberOfTets()), InvalidId);
  TemplateBuildResult built = buildTemplate(d.model);
  EXPECT_EQ(built.error, "");
  d.psi = std::move(built.psi);
  const BoundaryDecompositionResult boundary = decomposeBoundary(d.model, d.psi);
  EXPECT_EQ(boundary.error, "");
  return d;
}

/// Each triangle split into four at its edge midpoints (shared midpoints merged).
SurfaceMesh subdivided(const SurfaceMesh& surface)
{
  SurfaceMesh fine{ surface.points, {} };
  std::map<EdgeVertices, Id> midpoints;
  const auto midpoint = [&](Id a, Id b) {
    const EdgeVertices key{ std::min(a, b), std::max(a, b) };
    const auto [it, inserted] = midpoints.insert({ key, static_cast<Id>(fine.points.size()) });
    if (inserted)
    {
      fine.points.push_back(0.5 * (surface.points[a] + surface.points[b]));
    }
    return it->second;
  };
  for (const Triangle& t : surface.triangles)
  {
    const Id ab = midpoint(t[0], t[1]);
    const Id bc = midpoint(t[1], t[2]);
    const Id ca = midpoint(t[2], t[0]);
    fine.triangles.insert(fine.triangles.end(), { { t[0], ab, ca }, { ab, t[1], bc }, { ca, bc, t[2] }, { ab, bc, ca } });
  }
  return fine;
}

/// cube.off ([-1,1]^3), optionally subdivided, with its 8 corners as anchors 0..7 and anchor 8 at
/// the centre.
Decomposed decomposedCube(const MeshingOptions& options, int subdivisions = 0)
{
  SurfaceMesh cube = test::loadSurface("cube.off");
  const size_t corners = cube.points.size();
  for (int k = 0; k < subdivisions; ++k)
  {
    cube = subdivided(cube);
  }
  std::vector<Anchor> anchors;
  for (size_t i = 0; i < corners; ++i)
  {
    anchors.push_back({ static_cast<Id>(i), cube.points[i] });
  }
  anchors.push_back({ 8, { 0, 0, 0 } });
  return decomposedModel(cube, anchors, options);
}

std::vector<Id> interiorEdges(const TemplateComplex& psi)
{
  std::vector<Id> edges;
  for (Id e = 0; e < static_cast<Id>(psi.edges.size()); ++e)
  {
    if (!psi.isBoundaryEdge(e))
    {
      edges.push_back(e);
    }
  }
  return edges;
}

Id vertexOfAnchor(const ModelComplex& model, Id anchor)
{
  const auto it = std::find(model.anchorOfPoint.begin(), model.anchorOfPoint.end(), anchor);
  return it == model.anchorOfPoint.end() ? InvalidId : static_cast<Id>(it - model.anchorOfPoint.begin());
}

/// The curve of template edge e as a vertex sequence from its first anchor, walked over its curve
/// edges; empty (with a failure recorded) when they are not one simple path between the anchors.
std::vector<Id> walkCurve(const ModelComplex& model, const TemplateComplex& psi, Id e)
{
  std::multimap<Id, Id> next;
  size_t edgeCount = 0;
  for (const LabeledEdge& c : model.curveEdges)
  {
    if (c.domain == e)
    {
      next.insert({ c.vertices[0], c.vertices[1] });
      next.insert({ c.vertices[1], c.vertices[0] });
      ++edgeCount;
    }
  }
  const Id start = vertexOfAnchor(model, psi.edges[e][0]);
  const Id end = vertexOfAnchor(model, psi.edges[e][1]);
  std::vector<Id> path{ start };
  std::set<Id> seen{ start };
  for (size_t step = 0; step < edgeCount && path.back() != end; ++step)
  {
    Id following = InvalidId;
    const auto [first, last] = next.equal_range(path.back());
    for (auto it = first; it != last; ++it)
    {
      following = seen.count(it->second) ? following : it->second;
    }
    if (following == InvalidId)
    {
      break;
    }
    path.push_back(following);
    seen.insert(following);
  }
  const bool simple = path.back() == end && path.size() == edgeCount + 1;
  EXPECT_TRUE(simple) << describeTemplateEdge(psi, e) << ": " << edgeCount << " edges, walked " << path.size();
  return simple ? path : std::vector<Id>{};
}

/// Everything the tracer promises, checked independently of it.
void expectInteriorCurvesValid(const ModelComplex& model, const TemplateComplex& psi, const std::vector<Vec3>& originalPoints)
{
  const TetMesh& mesh = model.mesh;
  std::set<Id> patchVertices;
  for (const LabeledFace& f : model.patchFaces)
  {
    patchVertices.insert(f.vertices.begin(), f.vertices.end());
  }
  std::map<Id, Id> curveOfVertex; // non-anchor vertex -> the one template edge whose curve has it
  for (Id e : interiorEdges(psi))
  {
    const std::vector<Id> path = walkCurve(model, psi, e);
    for (size_t k = 0; k + 1 < path.size(); ++k)
    {
      EXPECT_NE(mesh.findEdge(path[k], path[k + 1]), InvalidId) << describeTemplateEdge(psi, e) << " uses a non-edge";
      EXPECT_FALSE(mesh.isBoundaryEdge(mesh.findEdge(path[k], path[k + 1]))) << describeTemplateEdge(psi, e);
    }
    for (size_t k = 1; k + 1 < path.size(); ++k)
    {
      const Id v = path[k];
      EXPECT_FALSE(mesh.isBoundaryVertex(v)) << describeTemplateEdge(psi, e) << " touches the surface at " << v;
      EXPECT_EQ(model.anchorOfPoint[v], InvalidId) << describeTemplateEdge(psi, e) << " passes an anchor";
      EXPECT_EQ(patchVertices.count(v), 0u) << describeTemplateEdge(psi, e) << " touches a patch at " << v;
      EXPECT_TRUE(curveOfVertex.insert({ v, e }).second) << "curves meet at non-anchor vertex " << v;
    }
  }
  // Boundary curves' vertices must not be taken by interior curves either.
  for (const LabeledEdge& c : model.curveEdges)
  {
    for (Id v : c.vertices)
    {
      const auto it = curveOfVertex.find(v);
      EXPECT_TRUE(it == curveOfVertex.end() || it->second == c.domain) << "curves " << c.domain << " and "
                                                                         << it->second << " share vertex " << v;
    }
  }
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Tet& tet = mesh.tet(t);
    ASSERT_EQ(orientation(mesh.point(tet[0]), mesh.point(tet[1]), mesh.point(tet[2]), mesh.point(tet[3])), 1) << "tet " << t;
  }
  for (size_t v = 0; v < originalPoints.size(); ++v)
  {
    ASSERT_EQ(mesh.point(static_cast<Id>(v)), originalPoints[v]) << "point " << v << " moved";
  }
  EXPECT_EQ(model.tetDomain.size(), static_cast<size_t>(mesh.numberOfTets()));
  EXPECT_EQ(model.anchorOfPoint.size(), static_cast<size_t>(mesh.numberOfPoints()));
  const auto violations = validateDecomposition(model, psi, ValidationScope::BoundaryOnly);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
}

/// Traces every missing interior curve and checks the result; returns the tracing result.
CurveTracingResult traceAndCheck(Decomposed& d)
{
  const std::vector<Vec3> original = d.model.mesh.points();
  const CurveTracingResult result = traceMissingInteriorCurves(d.model, d.psi);
  EXPECT_EQ(result.error, "");
  EXPECT_EQ(result.curvesTraced, static_cast<Id>(interiorEdges(d.psi).size()));
  expectInteriorCurvesValid(d.model, d.psi, original);
  EXPECT_TRUE(d.model.mesh.checkConsistency().empty());
  return result;
}
} // namespace

TEST(InteriorCurveTracer, CubeWithCentreAnchor)
{
  MeshingOptions options;
  options.maxVolume = 0.01;
  Decomposed d = decomposedCube(options);
  ASSERT_FALSE(interiorEdges(d.psi).empty());
  traceAndCheck(d);
  // Every corner is joined to the centre by an interior curve of the star-shaped template.
  std::set<Id> centreNeighbours;
  for (Id e : interiorEdges(d.psi))
  {
    if (d.psi.edges[e][1] == 8)
    {
      centreNeighbours.insert(d.psi.edges[e][0]);
    }
  }
  EXPECT_EQ(centreNeighbours.size(), 8u);
}

TEST(InteriorCurveTracer, CoarseCubeNeedsVirtualEdges)
{
  // No quality or volume refinement and no Steiner points on the subdivided surface: the centre
  // anchor is the only interior vertex, so a curve from the centre to a corner has no free vertex
  // to run through unless the centre happens to be joined to that corner by an edge.
  MeshingOptions options;
  options.radiusEdgeRatio = 0;
  options.preserveSurface = true;
  Decomposed d = decomposedCube(options, 2);
  Id interiorVertices = 0;
  for (Id v = 0; v < d.model.mesh.numberOfPoints(); ++v)
  {
    interiorVertices += d.model.mesh.isBoundaryVertex(v) ? 0 : 1;
  }
  ASSERT_EQ(interiorVertices, 1);
  const Id pointsBefore = d.model.mesh.numberOfPoints();
  const CurveTracingResult result = traceAndCheck(d);
  std::cout << "coarse cube: " << result.newPoints.size() << " virtual-edge splits\n";
  EXPECT_FALSE(result.newPoints.empty());
  EXPECT_EQ(d.model.mesh.numberOfPoints(), pointsBefore + static_cast<Id>(result.newPoints.size()));
  for (Id p : result.newPoints)
  {
    EXPECT_FALSE(d.model.mesh.isBoundaryVertex(p));
    EXPECT_EQ(d.model.anchorOfPoint[p], InvalidId);
  }
}

TEST(InteriorCurveTracer, EnclosedAnchorIsReportedByTemplateEdge)
{
  MeshingOptions options;
  options.maxVolume = 0.01;
  Decomposed d = decomposedCube(options);
  // Wall the centre anchor in: the faces of its link become (foreign) patch faces, so every
  // vertex, face centroid and tet centroid next to it is taken.
  const Id centre = vertexOfAnchor(d.model, 8);
  for (Id t : d.model.mesh.vertexTets(centre))
  {
    const int i = d.model.mesh.localIndex(t, centre);
    d.model.patchFaces.push_back({ d.model.mesh.faceVertices(d.model.mesh.tetFace(t, i)), 999 });
  }
  const Id e = d.psi.edgeId(0, 8);
  ASSERT_NE(e, InvalidId);
  const size_t curveEdges = d.model.curveEdges.size();
  const TraceResult result = traceInteriorCurve(d.model, d.psi, e);
  EXPECT_TRUE(test::contains(result.error, describeTemplateEdge(d.psi, e) +
    ": no interior path avoids the existing curves and patches"));
  EXPECT_TRUE(test::contains(result.error, "(anchors 0-8)"));
  EXPECT_EQ(d.model.curveEdges.size(), curveEdges);
  EXPECT_TRUE(result.path.empty());
}

TEST(InteriorCurveTracer, RefusesBoundaryAndTracedEdges)
{
  MeshingOptions options;
  options.maxVolume = 0.05;
  Decomposed d = decomposedCube(options);
  Id boundaryEdge = 0;
  while (!d.psi.isBoundaryEdge(boundaryEdge))
  {
    ++boundaryEdge;
  }
  EXPECT_TRUE(test::contains(traceInteriorCurve(d.model, d.psi, boundaryEdge).error, "a boundary edge"));
  const Id e = interiorEdges(d.psi).front();
  ASSERT_EQ(traceInteriorCurve(d.model, d.psi, e).error, "");
  EXPECT_TRUE(test::contains(traceInteriorCurve(d.model, d.psi, e).error, "already has a curve"));
  EXPECT_TRUE(test::contains(traceInteriorCurve(d.model, d.psi, -1).error, "no such edge"));
}

TEST(InteriorCurveTracer, HandWithTwentyOneSurfaceAnchors)
{
  // A genus-0 layout without interior anchors: the template's CDT of the non-convex straight
  // layout still has interior edges between surface anchors.
  const SurfaceMesh hand = test::loadSurface("hand.off");
  Decomposed d = decomposedModel(hand, farthestPointAnchors(hand, 21), MeshingOptions{});
  const size_t interior = interiorEdges(d.psi).size();
  std::cout << "hand: " << d.model.mesh.numberOfTets() << " tets, " << interior << " interior template edges\n";
  ASSERT_GT(interior, 0u);
  const CurveTracingResult result = traceAndCheck(d);
  std::cout << "hand: " << result.newPoints.size() << " virtual-edge splits\n";
}
