// SPDX-License-Identifier: AGPL-3.0-or-later
// The template complex and the decomposition oracle. Valid decomposed models are templates
// refined by TetMesh's splits with the labels carried through each SplitResult; each mutation
// test then breaks one thing and asserts that the oracle reports the check it breaks.
#include "DecompositionValidator.h"

#include "CyclicOrder.h"
#include "ExactPredicates.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <type_traits>

using namespace crossvol;
using namespace crossvol::test;

namespace
{
// ---- helpers --------------------------------------------------------------------------------

std::set<ViolationKind> kindsOf(const std::vector<Violation>& violations)
{
  std::set<ViolationKind> kinds;
  for (const Violation& v : violations)
  {
    kinds.insert(v.kind);
  }
  return kinds;
}

/// `kind` is among the reported kinds (a mutation may break other checks as a consequence).
void expectReports(const std::vector<Violation>& violations, ViolationKind kind)
{
  EXPECT_EQ(kindsOf(violations).count(kind), 1u) << "expected check " << int(kind) << ", got:\n"
                                                 << formatViolations(violations);
}

/// Violations were reported, and all of exactly these kinds.
void expectOnly(const std::vector<Violation>& violations, const std::set<ViolationKind>& kinds)
{
  EXPECT_EQ(kindsOf(violations), kinds) << formatViolations(violations);
}

std::vector<std::pair<std::string, TemplateComplex>> allTemplates()
{
  return { { "single tet", singleTetTemplate() },
    { "two tets", twoTetTemplate() },
    { "cube of 5", cubeFiveTetTemplate() },
    { "octahedron", octahedronTemplate() },
    { "split tet", splitTetTemplate() },
    { "Kuhn cube", kuhnGridTemplate(1) },
    { "Kuhn grid", kuhnGridTemplate(2) } };
}

/// The corner of template face f that is not on template edge e.
Id thirdAnchor(const TemplateComplex& psi, Id f, Id e)
{
  for (Id a : psi.faces[f])
  {
    if (a != psi.edges[e][0] && a != psi.edges[e][1])
    {
      return a;
    }
  }
  return InvalidId;
}

Id vertexOfAnchor(const ModelComplex& model, Id anchorId)
{
  const auto it = std::find(model.anchorOfPoint.begin(), model.anchorOfPoint.end(), anchorId);
  return it == model.anchorOfPoint.end() ? InvalidId : Id(it - model.anchorOfPoint.begin());
}

std::vector<char> curveVertexMask(const ModelComplex& model)
{
  std::vector<char> mask(model.mesh.numberOfPoints(), 0);
  for (const LabeledEdge& l : model.curveEdges)
  {
    mask[l.vertices[0]] = mask[l.vertices[1]] = 1;
  }
  return mask;
}

/// A vertex strictly inside C-poly `cell` (InvalidId for any cell), without an anchor.
Id vertexInsideCell(const ModelComplex& model, Id cell = InvalidId)
{
  const TetMesh& mesh = model.mesh;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const std::vector<Id>& tets = mesh.vertexTets(v);
    if (tets.empty())
    {
      continue;
    }
    const Id c = model.tetDomain[tets.front()];
    const bool inside =
      std::all_of(tets.begin(), tets.end(), [&](Id t) { return model.tetDomain[t] == c; });
    if (inside && model.anchorOfPoint[v] == InvalidId && !mesh.isBoundaryVertex(v) &&
        (cell == InvalidId || c == cell))
    {
      return v;
    }
  }
  return InvalidId;
}

/// Index in model.patchFaces of a face on the boundary surface (or off it) with no curve vertex,
/// so that changing it touches no curve.
std::size_t patchFaceAwayFromCurves(const ModelComplex& model, bool onSurface)
{
  const std::vector<char> onCurve = curveVertexMask(model);
  for (std::size_t i = 0; i < model.patchFaces.size(); ++i)
  {
    const Triangle& v = model.patchFaces[i].vertices;
    const Id f = model.mesh.findFace(v[0], v[1], v[2]);
    if (model.mesh.isBoundaryFace(f) == onSurface && !onCurve[v[0]] && !onCurve[v[1]] &&
        !onCurve[v[2]])
    {
      return i;
    }
  }
  return model.patchFaces.size();
}

/// The first face listed in an interior patch (end() when there is none).
std::vector<LabeledFace>::iterator interiorPatchFace(ModelComplex& model,
  const TemplateComplex& psi)
{
  return std::find_if(model.patchFaces.begin(),
    model.patchFaces.end(),
    [&](const LabeledFace& l) { return !psi.isBoundaryFace(l.domain); });
}

/// The model with its anchor ids permuted and every label renamed to match. For a permutation
/// that is a reflection symmetry of the template this is a model of the template's mirror image:
/// right in everything but orientation, i.e. in every cyclic order.
ModelComplex withAnchorsPermuted(const ModelComplex& model,
  const TemplateComplex& psi,
  const std::map<Id, Id>& permutation)
{
  auto mapped = [&](Id a)
  {
    const auto it = permutation.find(a);
    return it == permutation.end() ? a : it->second;
  };
  ModelComplex result = model;
  for (Id& a : result.anchorOfPoint)
  {
    a = a == InvalidId ? a : mapped(a);
  }
  for (LabeledEdge& l : result.curveEdges)
  {
    l.domain = psi.edgeId(mapped(psi.edges[l.domain][0]), mapped(psi.edges[l.domain][1]));
  }
  for (LabeledFace& l : result.patchFaces)
  {
    const Triangle& a = psi.faces[l.domain];
    l.domain = psi.faceId(mapped(a[0]), mapped(a[1]), mapped(a[2]));
  }
  std::map<std::vector<Id>, Id> cellByAnchors;
  for (std::size_t c = 0; c < psi.cellAnchors.size(); ++c)
  {
    cellByAnchors[psi.cellAnchors[c]] = static_cast<Id>(c);
  }
  for (Id& c : result.tetDomain)
  {
    std::vector<Id> anchors;
    for (Id a : psi.cellAnchors[c])
    {
      anchors.push_back(mapped(a));
    }
    std::sort(anchors.begin(), anchors.end());
    c = cellByAnchors.at(anchors);
  }
  return result;
}

// TetMesh has no way to move a point yet (the Stretcher will need one); the inversion test runs
// once it has `setPoint(Id, const Vec3&)`.
template<typename Mesh, typename = void>
struct CanMovePoints : std::false_type
{
};
template<typename Mesh>
struct CanMovePoints<Mesh,
  std::void_t<decltype(std::declval<Mesh&>().setPoint(Id{}, std::declval<const Vec3&>()))>>
  : std::true_type
{
};

template<typename Mesh>
bool movePoint(Mesh& mesh, Id v, const Vec3& p)
{
  if constexpr (CanMovePoints<Mesh>::value)
  {
    mesh.setPoint(v, p);
    return true;
  }
  else
  {
    (void)mesh, (void)v, (void)p;
    return false;
  }
}

// ---- TemplateComplex ------------------------------------------------------------------------

TEST(DecompositionTemplate, IdsAreCanonicalWhateverTheInputOrder)
{
  const TemplateComplex psi = twoTetTemplate();
  EXPECT_EQ(psi.edges.size(), 9u);
  EXPECT_EQ(psi.faces.size(), 7u);
  ASSERT_EQ(psi.cellAnchors.size(), 2u);
  EXPECT_TRUE(std::is_sorted(psi.edges.begin(), psi.edges.end()));
  EXPECT_TRUE(std::is_sorted(psi.faces.begin(), psi.faces.end()));
  EXPECT_TRUE(std::is_sorted(psi.cellAnchors.begin(), psi.cellAnchors.end()));
  for (const EdgeVertices& e : psi.edges)
  {
    EXPECT_LT(e[0], e[1]);
  }
  for (const Triangle& f : psi.faces)
  {
    EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
  }

  // The same complex with its points listed backwards and its tets in the other order.
  const Id n = static_cast<Id>(psi.anchorIds.size());
  std::vector<Id> anchorIds(psi.anchorIds.rbegin(), psi.anchorIds.rend());
  std::vector<Vec3> positions(psi.positions.rbegin(), psi.positions.rend());
  std::vector<Tet> tets;
  for (auto c = psi.cellTets.rbegin(); c != psi.cellTets.rend(); ++c)
  {
    tets.push_back({ n - 1 - (*c)[0], n - 1 - (*c)[1], n - 1 - (*c)[2], n - 1 - (*c)[3] });
  }
  TemplateComplex again;
  ASSERT_EQ(again.buildFromTets(anchorIds, positions, tets), "");
  EXPECT_EQ(again.edges, psi.edges);
  EXPECT_EQ(again.faces, psi.faces);
  EXPECT_EQ(again.cellAnchors, psi.cellAnchors);
  EXPECT_EQ(again.cellFaces, psi.cellFaces);
}

TEST(DecompositionTemplate, RejectsInvalidInput)
{
  const std::vector<Vec3> unit{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const std::vector<Id> ids{ 1, 2, 3, 4 };
  auto build = [](std::vector<Id> anchors, std::vector<Vec3> points, std::vector<Tet> tets)
  {
    TemplateComplex psi;
    return psi.buildFromTets(std::move(anchors), std::move(points), tets);
  };
  EXPECT_NE(build(ids, unit, { { 0, 2, 1, 3 } }).find("positively"), std::string::npos);
  EXPECT_NE(build(ids, { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } }, { { 0, 1, 2, 3 } }),
    "");                                                           // degenerate
  EXPECT_NE(build(ids, unit, { { 0, 1, 1, 3 } }), "");             // repeated point
  EXPECT_NE(build(ids, unit, { { 0, 1, 2, 7 } }), "");             // out of range
  EXPECT_NE(build({ 1, 2, 2, 4 }, unit, { { 0, 1, 2, 3 } }), "");  // repeated anchor id
  EXPECT_NE(build({ 1, 2, 3, -4 }, unit, { { 0, 1, 2, 3 } }), ""); // negative anchor id
  EXPECT_NE(build({ 1, 2, 3 }, unit, { { 0, 1, 2, 3 } }), "");     // ids and points disagree
  std::vector<Vec3> withUnused = unit;
  withUnused.push_back({ 5, 5, 5 });
  EXPECT_NE(
    build({ 1, 2, 3, 4, 5 }, withUnused, { { 0, 1, 2, 3 } }).find("in no tet"), std::string::npos);
  // Three tets on one face: two above it, one below.
  std::vector<Vec3> fan = unit;
  fan.push_back({ 0, 0, -1 });
  fan.push_back({ 0.1, 0.1, 2 });
  const std::string error =
    build({ 1, 2, 3, 4, 5, 6 }, fan, { { 0, 1, 2, 3 }, { 0, 2, 1, 4 }, { 0, 1, 2, 5 } });
  EXPECT_NE(error.find("in 3 cells"), std::string::npos) << error;
}

TEST(DecompositionTemplate, LookupsAndBoundary)
{
  // Octahedron: point i has anchor 10 * (6 - i); the axis is anchors 60 (0,0,-1) and 50 (0,0,1).
  const TemplateComplex psi = octahedronTemplate();
  const Id axis = psi.edgeId(60, 50);
  ASSERT_NE(axis, InvalidId);
  EXPECT_EQ(psi.edgeId(50, 60), axis);
  EXPECT_FALSE(psi.isBoundaryEdge(axis));
  EXPECT_TRUE(psi.isBoundaryEdge(psi.edgeId(60, 40)));
  EXPECT_EQ(psi.edgeId(40, 20), InvalidId); // opposite ring points
  EXPECT_EQ(psi.faces.size(), 12u);
  EXPECT_FALSE(psi.isBoundaryFace(psi.faceId(40, 60, 50)));
  EXPECT_TRUE(psi.isBoundaryFace(psi.faceId(30, 40, 60)));
  EXPECT_EQ(psi.faceId(60, 40, 20), InvalidId);
  EXPECT_EQ(psi.pointOfAnchor(30), 3);
  EXPECT_EQ(psi.pointOfAnchor(35), InvalidId);
  EXPECT_TRUE(psi.isBoundaryAnchor(50));
  const TemplateComplex split = splitTetTemplate();
  EXPECT_FALSE(split.isBoundaryAnchor(10)); // point 4, the interior anchor
  EXPECT_TRUE(split.isBoundaryAnchor(50));
}

TEST(DecompositionTemplate, FacesAroundEdgesTurnByTheRightHandRule)
{
  for (const auto& [name, psi] : allTemplates())
  {
    for (Id e = 0; e < Id(psi.edges.size()); ++e)
    {
      const std::vector<Id> order = psi.facesAroundEdge(e);
      std::vector<Id> sorted = order;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_EQ(sorted, psi.EdgeFaces[e]) << name << " edge " << e;
      const Vec3& from = psi.anchorPosition(psi.edges[e][0]);
      const Vec3& to = psi.anchorPosition(psi.edges[e][1]);
      const bool open = psi.isBoundaryEdge(e);
      // Each step to the next face turns counter-clockwise about from -> to through one cell.
      for (std::size_t i = 0; i + (open ? 1 : 0) < order.size(); ++i)
      {
        const Id f = order[i], g = order[(i + 1) % order.size()];
        EXPECT_GT(orientation(from,
                    to,
                    psi.anchorPosition(thirdAnchor(psi, f, e)),
                    psi.anchorPosition(thirdAnchor(psi, g, e))),
          0)
          << name << " edge " << e << " faces " << f << " -> " << g;
      }
      if (open)
      {
        EXPECT_TRUE(psi.isBoundaryFace(order.front())) << name << " edge " << e;
        EXPECT_TRUE(psi.isBoundaryFace(order.back())) << name << " edge " << e;
      }
    }
  }
  // The octahedron's axis runs from anchor 50 (0,0,1) down to anchor 60 (0,0,-1): about -z the
  // ring turns (1,0,0) -> (0,-1,0) -> (-1,0,0) -> (0,1,0), i.e. anchors 40, 10, 20, 30.
  const TemplateComplex psi = octahedronTemplate();
  const Id axis = psi.edgeId(50, 60);
  EXPECT_TRUE(sameCyclicOrder(psi.facesAroundEdge(axis),
    { psi.faceId(50, 60, 40),
      psi.faceId(50, 60, 10),
      psi.faceId(50, 60, 20),
      psi.faceId(50, 60, 30) }));
}

TEST(DecompositionTemplate, BoundaryEdgesAroundAnchorsTurnCounterClockwiseFromOutside)
{
  const TemplateComplex psi = cubeFiveTetTemplate();
  const Vec3 center{ 0.5, 0.5, 0.5 };
  for (Id a : psi.anchorIds)
  {
    const std::vector<Id> order = psi.boundaryEdgesAroundAnchor(a);
    ASSERT_GE(order.size(), 3u) << "anchor " << a;
    const Vec3& p = psi.anchorPosition(a);
    auto other = [&](Id e)
    { return psi.anchorPosition(psi.edges[e][0] == a ? psi.edges[e][1] : psi.edges[e][0]); };
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      const Vec3 turn = cross(other(order[i]) - p, other(order[(i + 1) % order.size()]) - p);
      EXPECT_GT(dot(turn, p - center), 0) << "anchor " << a << " step " << i;
    }
  }
  EXPECT_TRUE(splitTetTemplate().boundaryEdgesAroundAnchor(10).empty());
}

TEST(DecompositionTemplate, FinalizeRebuildsTheLookups)
{
  const TemplateComplex psi = splitTetTemplate();
  TemplateComplex edited = psi;
  edited.EdgeLookup.clear();
  edited.FaceLookup.clear();
  edited.FaceCells.clear();
  edited.EdgeFaces.clear();
  edited.AnchorLookup.clear();
  edited.cellTets.clear();
  edited.finalize();
  EXPECT_EQ(edited.EdgeLookup, psi.EdgeLookup);
  EXPECT_EQ(edited.FaceLookup, psi.FaceLookup);
  EXPECT_EQ(edited.FaceCells, psi.FaceCells);
  EXPECT_EQ(edited.EdgeFaces, psi.EdgeFaces);
  EXPECT_EQ(edited.AnchorLookup, psi.AnchorLookup);
  ASSERT_EQ(edited.cellTets.size(), psi.cellTets.size());
  for (std::size_t c = 0; c < psi.cellTets.size(); ++c)
  {
    const std::vector<Id>& t = edited.cellTets[c];
    ASSERT_EQ(t.size(), 4u);
    EXPECT_TRUE(std::is_permutation(t.begin(), t.end(), psi.cellTets[c].begin()));
    const auto& x = psi.positions;
    EXPECT_GT(orientation(x[t[0]], x[t[1]], x[t[2]], x[t[3]]), 0);
  }
}

// ---- valid models are accepted ----------------------------------------------------------------

TEST(DecompositionValidator, AcceptsEachTemplateAsItsOwnModel)
{
  for (const auto& [name, psi] : allTemplates())
  {
    const ModelComplex model = modelOfTemplate(psi);
    EXPECT_EQ(formatViolations(validateDecomposition(model, psi)), "") << name;
    EXPECT_EQ(
      formatViolations(validateDecomposition(model, psi, ValidationScope::BoundaryOnly)), "")
      << name;
  }
}

TEST(DecompositionValidator, AcceptsRandomlyRefinedModels)
{
  for (const auto& [name, psi] : allTemplates())
  {
    for (unsigned seed : { 1u, 2u, 3u })
    {
      const ModelComplex model = randomlyRefinedModel(psi, 150, seed);
      ASSERT_GT(model.mesh.numberOfTets(), 150) << name;
      EXPECT_EQ(formatViolations(validateDecomposition(model, psi)), "")
        << name << " seed " << seed;
      EXPECT_EQ(
        formatViolations(validateDecomposition(model, psi, ValidationScope::BoundaryOnly)), "")
        << name << " seed " << seed;
    }
  }
}

TEST(DecompositionValidator, AcceptsLargeUniformlyRefinedModels)
{
  for (int k : { 1, 2 })
  {
    const TemplateComplex psi = kuhnGridTemplate(k);
    const ModelComplex model = uniformlyRefinedModel(psi, 20000);
    ASSERT_GE(model.mesh.numberOfTets(), 20000);
    EXPECT_EQ(formatViolations(validateDecomposition(model, psi)), "") << "k = " << k;
  }
}

TEST(DecompositionValidator, AcceptsTheBoundaryDecompositionAloneInBoundaryScope)
{
  const TemplateComplex psi = octahedronTemplate();
  ModelComplex model = randomlyRefinedModel(psi, 150, 4);
  // What PatchDecomposition hands on: boundary curves and patches, no C-polys yet.
  std::fill(model.tetDomain.begin(), model.tetDomain.end(), InvalidId);
  model.curveEdges.erase(std::remove_if(model.curveEdges.begin(),
                           model.curveEdges.end(),
                           [&](const LabeledEdge& l) { return !psi.isBoundaryEdge(l.domain); }),
    model.curveEdges.end());
  model.patchFaces.erase(std::remove_if(model.patchFaces.begin(),
                           model.patchFaces.end(),
                           [&](const LabeledFace& l) { return !psi.isBoundaryFace(l.domain); }),
    model.patchFaces.end());
  EXPECT_EQ(formatViolations(validateDecomposition(model, psi, ValidationScope::BoundaryOnly)), "");
  const std::vector<Violation> full = validateDecomposition(model, psi);
  expectReports(full, ViolationKind::Curve);
  expectReports(full, ViolationKind::Patch);
  expectReports(full, ViolationKind::CPoly);
}

TEST(DecompositionValidator, RejectsATemplateWithoutLookups)
{
  TemplateComplex psi = singleTetTemplate();
  const ModelComplex model = modelOfTemplate(psi);
  psi.FaceCells.clear();
  EXPECT_EQ(validateDecomposition(model, psi).size(), 1u);
}

TEST(DecompositionValidator, FormatsOneLinePerViolation)
{
  const std::vector<Violation> violations{ { ViolationKind::Patch, "patch 2", "is not a disk" },
    { ViolationKind::Inverted, "tet 7", "is inverted" } };
  EXPECT_EQ(
    formatViolations(violations), "check 3: patch 2: is not a disk\ncheck 7: tet 7: is inverted\n");
}

// ---- each mutation is reported as the check it breaks ----------------------------------------

/// A refined octahedron: it has an interior curve (the axis) with four patches around it.
class DecompositionMutation : public ::testing::Test
{
protected:
  TemplateComplex psi = octahedronTemplate();
  ModelComplex model = randomlyRefinedModel(psi, 250, 11);

  std::vector<Violation> validate(ValidationScope scope = ValidationScope::Full) const
  {
    return validateDecomposition(model, psi, scope);
  }
  void SetUp() override { ASSERT_EQ(formatViolations(validate()), ""); }
};

TEST_F(DecompositionMutation, SwappedTetLabelsAcrossAPatchBreakOnlyCPolys)
{
  const auto interior = interiorPatchFace(model, psi);
  ASSERT_NE(interior, model.patchFaces.end());
  const Triangle& v = interior->vertices;
  const auto& tets = model.mesh.faceTets(model.mesh.findFace(v[0], v[1], v[2]));
  std::swap(model.tetDomain[tets[0]], model.tetDomain[tets[1]]);
  expectOnly(validate(), { ViolationKind::CPoly });
}

TEST_F(DecompositionMutation, UnlabelledTetIsOnlyACPolyViolation)
{
  model.tetDomain[model.mesh.numberOfTets() / 2] = InvalidId;
  expectOnly(validate(), { ViolationKind::CPoly });
}

TEST_F(DecompositionMutation, DroppedAnchorIsOnlyAnAnchorViolation)
{
  model.anchorOfPoint[vertexOfAnchor(model, 40)] = InvalidId;
  expectOnly(validate(), { ViolationKind::Anchor });
}

TEST_F(DecompositionMutation, DuplicatedAnchorIsReported)
{
  const Id other = vertexInsideCell(model);
  ASSERT_NE(other, InvalidId);
  model.anchorOfPoint[other] = 40;
  expectReports(validate(), ViolationKind::Anchor);
}

TEST_F(DecompositionMutation, MovedAnchorBreaksItsCurves)
{
  // Move anchor 40 to a surface vertex that is on no curve: its curves now end nowhere.
  const std::vector<char> onCurve = curveVertexMask(model);
  Id target = InvalidId;
  for (Id v = 0; v < model.mesh.numberOfPoints() && target == InvalidId; ++v)
  {
    target = (!onCurve[v] && model.mesh.isBoundaryVertex(v)) ? v : InvalidId;
  }
  ASSERT_NE(target, InvalidId);
  model.anchorOfPoint[vertexOfAnchor(model, 40)] = InvalidId;
  model.anchorOfPoint[target] = 40;
  expectReports(validate(), ViolationKind::Curve);
}

TEST_F(DecompositionMutation, CutPatchIsReported)
{
  const std::size_t i = patchFaceAwayFromCurves(model, true);
  ASSERT_LT(i, model.patchFaces.size());
  model.patchFaces.erase(model.patchFaces.begin() + i);
  const std::vector<Violation> full = validate();
  expectReports(full, ViolationKind::Patch);
  expectReports(full, ViolationKind::CPoly); // the C-poly now meets the outside off its patches
  expectOnly(validate(ValidationScope::BoundaryOnly), { ViolationKind::Patch });
}

TEST_F(DecompositionMutation, PatchFaceRelabelledToAnotherPatchIsReported)
{
  const std::size_t i = patchFaceAwayFromCurves(model, true);
  ASSERT_LT(i, model.patchFaces.size());
  LabeledFace& face = model.patchFaces[i];
  face.domain =
    face.domain == psi.faceId(30, 40, 60) ? psi.faceId(20, 30, 60) : psi.faceId(30, 40, 60);
  expectReports(validate(), ViolationKind::Patch);
  expectOnly(validate(ValidationScope::BoundaryOnly), { ViolationKind::Patch });
}

TEST_F(DecompositionMutation, CurveEdgeOffThePathIsReported)
{
  // Add an edge at a middle vertex of a curve to that curve: the curve branches there.
  const std::vector<char> onCurve = curveVertexMask(model);
  for (const LabeledEdge& l : model.curveEdges)
  {
    const Id middle =
      model.anchorOfPoint[l.vertices[0]] == InvalidId ? l.vertices[0] : l.vertices[1];
    if (model.anchorOfPoint[middle] != InvalidId)
    {
      continue;
    }
    for (Id e : model.mesh.vertexEdges(middle))
    {
      const Id other = model.mesh.otherVertex(e, middle);
      if (!onCurve[other])
      {
        model.curveEdges.push_back({ model.mesh.edgeVertices(e), l.domain });
        expectReports(validate(), ViolationKind::Curve);
        return;
      }
    }
  }
  FAIL() << "no curve vertex with an edge off the curves";
}

TEST_F(DecompositionMutation, CurveWithADetachedLoopIsReported)
{
  // The three edges of a patch face away from the curves become a closed loop of curve 0.
  const std::size_t i = patchFaceAwayFromCurves(model, true);
  ASSERT_LT(i, model.patchFaces.size());
  const Triangle v = model.patchFaces[i].vertices;
  for (int k = 0; k < 3; ++k)
  {
    model.curveEdges.push_back({ { v[k], v[(k + 1) % 3] }, 0 });
  }
  const std::vector<Violation> violations = validate();
  expectReports(violations, ViolationKind::Curve);
  EXPECT_NE(formatViolations(violations).find("closed loops"), std::string::npos)
    << formatViolations(violations);
}

TEST_F(DecompositionMutation, LabelsOffTheMeshAreReported)
{
  const ModelComplex valid = model;
  const Id a = vertexOfAnchor(model, 10), b = vertexOfAnchor(model, 30); // opposite ring points
  ASSERT_EQ(model.mesh.findEdge(a, b), InvalidId);
  model.curveEdges.push_back({ { a, b }, psi.edgeId(10, 20) });
  expectOnly(validate(), { ViolationKind::Curve });
  model = valid;
  model.curveEdges.front().domain = 999;
  expectReports(validate(), ViolationKind::Curve);
  model = valid;
  model.patchFaces.push_back({ { a, b, vertexOfAnchor(model, 50) }, 0 });
  expectOnly(validate(), { ViolationKind::Patch });
}

TEST_F(DecompositionMutation, PatchTouchingTheInsideOfAnotherIsReported)
{
  // An inner face at a vertex inside a boundary patch joins an interior patch.
  const std::vector<char> onCurve = curveVertexMask(model);
  const TetMesh& mesh = model.mesh;
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const Triangle& v = mesh.faceVertices(f);
    const auto surfaceVertex = std::find_if(
      v.begin(), v.end(), [&](Id x) { return mesh.isBoundaryVertex(x) && !onCurve[x]; });
    if (!mesh.isBoundaryFace(f) && surfaceVertex != v.end())
    {
      model.patchFaces.push_back({ v, psi.faceId(50, 60, 40) });
      const std::vector<Violation> violations = validate();
      expectReports(violations, ViolationKind::Patch);
      EXPECT_NE(formatViolations(violations).find("touches the inside of patch"), std::string::npos)
        << formatViolations(violations);
      return;
    }
  }
  FAIL() << "no inner face at a vertex inside a boundary patch";
}

TEST_F(DecompositionMutation, RemovedCurveEdgeIsReported)
{
  model.curveEdges.erase(model.curveEdges.begin() + model.curveEdges.size() / 2);
  expectReports(validate(), ViolationKind::Curve);
}

TEST_F(DecompositionMutation, CurveThroughAnAnchorIsReported)
{
  const auto middle = std::find_if(model.curveEdges.begin(),
    model.curveEdges.end(),
    [&](const LabeledEdge& l) { return model.anchorOfPoint[l.vertices[0]] == InvalidId; });
  ASSERT_NE(middle, model.curveEdges.end());
  model.anchorOfPoint[middle->vertices[0]] = 999;
  const std::vector<Violation> violations = validate();
  expectReports(violations, ViolationKind::Curve);
  expectReports(violations, ViolationKind::Anchor); // 999 is no template anchor
}

TEST_F(DecompositionMutation, MirrorImageBreaksOnlyCyclicOrders)
{
  // Swapping the ring anchors 30 and 10 reflects the octahedron through the plane of the others.
  model = withAnchorsPermuted(model, psi, { { 30, 10 }, { 10, 30 } });
  const std::vector<Violation> full = validate();
  expectOnly(full, { ViolationKind::CyclicOrder });
  const Id axis = psi.edgeId(50, 60);
  const std::string axisName = "curve " + std::to_string(axis) + " (anchors 50-60)";
  EXPECT_TRUE(
    std::any_of(full.begin(), full.end(), [&](const Violation& v) { return v.entity == axisName; }))
    << formatViolations(full);
  expectOnly(validate(ValidationScope::BoundaryOnly), { ViolationKind::CyclicOrder });
}

TEST_F(DecompositionMutation, SwappedPatchFacesAroundTheInteriorCurveBreakCyclicOrder)
{
  // At one edge of the axis, exchange the patch labels of two of the faces around it.
  const Id axis = psi.edgeId(50, 60);
  const auto edge = std::find_if(model.curveEdges.begin(),
    model.curveEdges.end(),
    [&](const LabeledEdge& l) { return l.domain == axis; });
  ASSERT_NE(edge, model.curveEdges.end());
  std::vector<LabeledFace*> around;
  for (LabeledFace& l : model.patchFaces)
  {
    const Triangle& v = l.vertices;
    const auto contains = [&](Id x) { return std::find(v.begin(), v.end(), x) != v.end(); };
    if (contains(edge->vertices[0]) && contains(edge->vertices[1]))
    {
      around.push_back(&l);
    }
  }
  ASSERT_EQ(around.size(), 4u);
  std::swap(around[0]->domain, around[1]->domain);
  expectReports(validate(), ViolationKind::CyclicOrder);
}

TEST_F(DecompositionMutation, InvertedOrDegenerateTetIsOnlyAnInversion)
{
  TetMesh& mesh = model.mesh;
  const Tet t = mesh.tet(0);
  // Reflect vertex 0 through the plane of the opposite face: tet 0 turns inside out.
  const Vec3 &a = mesh.point(t[1]), &b = mesh.point(t[2]), &c = mesh.point(t[3]);
  const Vec3 n = cross(b - a, c - a);
  const Vec3 p = mesh.point(t[0]);
  const Vec3 mirrored = p - (2 * dot(p - a, n) / dot(n, n)) * n;
  if (!movePoint(mesh, t[0], mirrored))
  {
    GTEST_SKIP() << "TetMesh cannot move points yet (no setPoint)";
  }
  expectOnly(validate(), { ViolationKind::Inverted });
  movePoint(mesh, t[0], a); // coincides with another vertex: degenerate
  expectOnly(validate(), { ViolationKind::Inverted });
}

TEST_F(DecompositionMutation, InteriorMistakesAreIgnoredInBoundaryScope)
{
  const auto interiorFace = interiorPatchFace(model, psi);
  ASSERT_NE(interiorFace, model.patchFaces.end());
  model.patchFaces.erase(interiorFace);
  const auto axisEdge = std::find_if(model.curveEdges.begin(),
    model.curveEdges.end(),
    [&](const LabeledEdge& l) { return !psi.isBoundaryEdge(l.domain); });
  ASSERT_NE(axisEdge, model.curveEdges.end());
  model.curveEdges.erase(axisEdge);
  model.tetDomain[0] = InvalidId;
  EXPECT_EQ(formatViolations(validate(ValidationScope::BoundaryOnly)), "");
  expectReports(validate(), ViolationKind::Patch);
}

/// A refined tet split 1->4 at an interior anchor (anchor 10): C-polys with interior vertices to
/// hide anchors in.
class DecompositionBlocking : public DecompositionMutation
{
protected:
  void SetUp() override
  {
    psi = splitTetTemplate();
    model = randomlyRefinedModel(psi, 300, 5);
    DecompositionMutation::SetUp();
  }
  /// Moves an anchor id from its vertex to `target`.
  void moveAnchor(Id anchorId, Id target)
  {
    model.anchorOfPoint[vertexOfAnchor(model, anchorId)] = InvalidId;
    model.anchorOfPoint[target] = anchorId;
  }
};

TEST_F(DecompositionBlocking, UnknownAnchorInsideACPolyIsBlocking)
{
  const Id inside = vertexInsideCell(model);
  ASSERT_NE(inside, InvalidId);
  model.anchorOfPoint[inside] = 999;
  expectOnly(validate(), { ViolationKind::Anchor, ViolationKind::Blocking });
}

TEST_F(DecompositionBlocking, OwnCornerStrictlyInsideACPolyIsBlocking)
{
  const Id inside = vertexInsideCell(model);
  ASSERT_NE(inside, InvalidId);
  moveAnchor(10, inside); // the interior anchor is a corner of every cell, but not in a cell
  expectReports(validate(), ViolationKind::Blocking);
}

TEST_F(DecompositionBlocking, ForeignCornerInsideACPolyIsBlocking)
{
  // The cell without anchor 50 (the corner at the origin) gets anchor 50 inside it.
  Id cell = InvalidId;
  for (std::size_t c = 0; c < psi.cellAnchors.size(); ++c)
  {
    const std::vector<Id>& corners = psi.cellAnchors[c];
    cell = std::find(corners.begin(), corners.end(), 50) == corners.end() ? Id(c) : cell;
  }
  ASSERT_NE(cell, InvalidId);
  const Id inside = vertexInsideCell(model, cell);
  ASSERT_NE(inside, InvalidId);
  moveAnchor(50, inside);
  const std::vector<Violation> violations = validate();
  expectReports(violations, ViolationKind::Blocking);
  EXPECT_NE(formatViolations(violations).find("does not have it as a corner"), std::string::npos)
    << formatViolations(violations);
}
} // namespace
