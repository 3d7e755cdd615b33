// SPDX-License-Identifier: AGPL-3.0-or-later
// makeSkeletonFull on real meshes: after it, no mesh edge or face joins skeleton vertices
// without being skeleton itself, the mesh stays consistent, and the skeleton's vertex lists stay
// valid (the boundary oracle still accepts the decomposition).
#include "SkeletonRefinement.h"
#include "TestMeshes.h"

#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "MeshQuality.h"
#include "TetGenMeshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

using namespace crossvol;

namespace
{
ModelComplex decomposedCube(TemplateComplex& psi)
{
  const SurfaceMesh cube = test::loadSurface("cube.off");
  std::vector<Anchor> anchors;
  for (std::size_t i = 0; i < cube.points.size(); ++i)
  {
    anchors.push_back({ static_cast<Id>(i), cube.points[i] });
  }
  MeshingOptions options;
  options.targetTets = 5000;
  MeshingResult meshed = tetrahedralizeSurface(cube, anchors, options);
  EXPECT_EQ(meshed.error, "");
  ModelComplex model = toModel(std::move(meshed));
  const TemplateBuildResult built = buildTemplate(model);
  EXPECT_EQ(built.error, "");
  psi = built.psi;
  EXPECT_EQ(decomposeBoundary(model, psi).error, "");
  return model;
}

/// The model's skeleton: its vertices (anchors, curve and patch points), edges and faces.
struct Skeleton
{
  std::set<std::pair<Id, Id>> edges;
  std::set<Triangle> faces; ///< sorted vertex ids
  std::vector<char> vertex;

  explicit Skeleton(const ModelComplex& model)
    : vertex(model.mesh.numberOfPoints(), 0)
  {
    for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
    {
      vertex[v] = model.anchorOfPoint[v] != InvalidId ? 1 : 0;
    }
    for (const LabeledEdge& c : model.curveEdges)
    {
      vertex[c.vertices[0]] = vertex[c.vertices[1]] = 1;
      edges.insert(std::minmax(c.vertices[0], c.vertices[1]));
    }
    for (const LabeledFace& f : model.patchFaces)
    {
      Triangle t = f.vertices;
      std::sort(t.begin(), t.end());
      faces.insert(t);
      for (int i = 0; i < 3; ++i)
      {
        vertex[t[i]] = 1;
        edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
      }
    }
  }
};

/// Edges and faces joining skeleton vertices that are not skeleton: the invariant's violations
/// (with `near`: only those with a flagged vertex).
std::pair<Id, Id> nonFullCount(const ModelComplex& model, const std::vector<char>& near = {})
{
  const auto counted = [&](Id v) { return near.empty() || (v < static_cast<Id>(near.size()) && near[v]); };
  const Skeleton skeleton(model);
  const std::set<std::pair<Id, Id>>& skeletonEdges = skeleton.edges;
  const std::set<Triangle>& skeletonFaces = skeleton.faces;
  const std::vector<char>& onSkeleton = skeleton.vertex;
  Id edges = 0, faces = 0;
  for (Id e = 0; e < model.mesh.numberOfEdges(); ++e)
  {
    const EdgeVertices& v = model.mesh.edgeVertices(e);
    edges += (onSkeleton[v[0]] && onSkeleton[v[1]] && (counted(v[0]) || counted(v[1])) &&
               !skeletonEdges.count(std::minmax(v[0], v[1])))
      ? 1
      : 0;
  }
  for (Id f = 0; f < model.mesh.numberOfFaces(); ++f)
  {
    const Triangle& v = model.mesh.faceVertices(f);
    faces += (onSkeleton[v[0]] && onSkeleton[v[1]] && onSkeleton[v[2]] && (counted(v[0]) || counted(v[1]) || counted(v[2])) &&
               !skeletonFaces.count(v))
      ? 1
      : 0;
  }
  return { edges, faces };
}
} // namespace

TEST(SkeletonRefinement, MakesTheBoundarySkeletonFullAndKeepsItValid)
{
  TemplateComplex psi;
  ModelComplex model = decomposedCube(psi);
  const auto before = nonFullCount(model);
  // A TetGen cube joins boundary vertices through the inside: the test needs something to fix.
  ASSERT_GT(before.first, 0);
  const Id points = model.mesh.numberOfPoints();
  const SkeletonRefinementResult refined = makeSkeletonFull(model);
  EXPECT_EQ(refined.refused, 0);
  EXPECT_GE(refined.edgeSplits, before.first);
  EXPECT_EQ(model.mesh.numberOfPoints(), points + refined.edgeSplits + refined.faceSplits);
  EXPECT_EQ(nonFullCount(model), std::make_pair(Id(0), Id(0)));
  EXPECT_TRUE(model.mesh.checkConsistency().empty());
  EXPECT_EQ(model.anchorOfPoint.size(), std::size_t(model.mesh.numberOfPoints()));
  EXPECT_EQ(model.tetDomain.size(), std::size_t(model.mesh.numberOfTets()));
  const auto violations = validateDecomposition(model, psi, ValidationScope::BoundaryOnly);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  // Once full, it stays full: a second pass splits nothing.
  const SkeletonRefinementResult again = makeSkeletonFull(model);
  EXPECT_EQ(again.edgeSplits + again.faceSplits, 0);
}

TEST(SkeletonRefinement, NearSomePointsOnlyTheirEdgesAndFacesAreSplit)
{
  // The volume decomposition makes the skeleton full only near the next patch's loop: the
  // points of the half x < 0.5 of the unit cube here.
  TemplateComplex psi;
  ModelComplex model = decomposedCube(psi);
  double lowest = 1e300, highest = -1e300;
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    lowest = std::min(lowest, model.mesh.point(v)[0]);
    highest = std::max(highest, model.mesh.point(v)[0]);
  }
  std::vector<char> near(model.mesh.numberOfPoints(), 0);
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    near[v] = model.mesh.point(v)[0] < 0.5 * (lowest + highest) ? 1 : 0;
  }
  const auto everywhere = nonFullCount(model);
  const auto nearBefore = nonFullCount(model, near);
  ASSERT_GT(nearBefore.first, 0);
  ASSERT_GT(everywhere.first, nearBefore.first); // some violations lie away from the flagged half
  const SkeletonRefinementResult refined = makeSkeletonFull(model, near);
  EXPECT_EQ(refined.refused, 0);
  EXPECT_EQ(nonFullCount(model, near), std::make_pair(Id(0), Id(0)));
  // Those away from it are left: every one of them joins two unflagged points.
  EXPECT_GT(nonFullCount(model).first, 0);
  EXPECT_TRUE(model.mesh.checkConsistency().empty());
  const auto violations = validateDecomposition(model, psi, ValidationScope::BoundaryOnly);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
}

namespace
{
/// The 10th percentile of the shape quality of the tets with a point from `firstNew` on.
double lowQualityOfNewTets(const TetMesh& mesh, Id firstNew)
{
  std::vector<double> values;
  for (const Tet& t : mesh.tets())
  {
    if (*std::max_element(t.begin(), t.end()) >= firstNew)
    {
      values.push_back(shapeQuality(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])));
    }
  }
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 10];
}
} // namespace

TEST(SkeletonRefinement, SplitPointsMakeFatterTetsThanMidpoints)
{
  // The same splits (every offending edge, then every offending face) at the plain midpoints and
  // centroids, done here with the mesh's own splits, against makeSkeletonFull's choice of split
  // point (SkeletonRefinement.h): its new tets are fatter.
  TemplateComplex psi;
  const ModelComplex decomposed = decomposedCube(psi);
  const Id firstNew = decomposed.mesh.numberOfPoints();
  ModelComplex chosen = decomposed;
  ASSERT_EQ(makeSkeletonFull(chosen).refused, 0);

  ModelComplex plain = decomposed;
  const Skeleton old(plain);
  const std::vector<char>& skeleton = old.vertex;
  const std::set<std::pair<Id, Id>>& skeletonEdges = old.edges;
  const std::set<Triangle>& skeletonFaces = old.faces;
  TetMesh& mesh = plain.mesh;
  const Id edges = mesh.numberOfEdges();
  for (Id e = 0; e < edges; ++e)
  {
    const EdgeVertices v = mesh.edgeVertices(e);
    if (v[0] < firstNew && v[1] < firstNew && skeleton[v[0]] && skeleton[v[1]] &&
        !skeletonEdges.count(std::minmax(v[0], v[1])))
    {
      ASSERT_TRUE(mesh.splitEdge(e, 0.5 * (mesh.point(v[0]) + mesh.point(v[1]))).ok);
    }
  }
  const Id faces = mesh.numberOfFaces();
  for (Id f = 0; f < faces; ++f)
  {
    const Triangle v = mesh.faceVertices(f);
    if (v[0] < firstNew && v[1] < firstNew && v[2] < firstNew && skeleton[v[0]] && skeleton[v[1]] &&
        skeleton[v[2]] && !skeletonFaces.count(v))
    {
      ASSERT_TRUE(
        mesh.splitFace(f, (1.0 / 3.0) * (mesh.point(v[0]) + mesh.point(v[1]) + mesh.point(v[2])))
          .ok);
    }
  }
  ASSERT_EQ(mesh.numberOfPoints(), chosen.mesh.numberOfPoints()) << "the same number of splits";
  const double plainLow = lowQualityOfNewTets(mesh, firstNew);
  const double chosenLow = lowQualityOfNewTets(chosen.mesh, firstNew);
  std::printf("10th percentile quality of the new tets: midpoints %.4f, chosen points %.4f\n",
    plainLow,
    chosenLow);
  EXPECT_GT(chosenLow, plainLow);
}
