// SPDX-License-Identifier: AGPL-3.0-or-later
// The coarsening after the Peeler (FreeVertexCoarsening.h): what it must keep (the input's
// points, the curves and anchors, the skeleton's fullness, positive tets, the oracle; with free
// points only also every patch and C-poly volume) and that it removes the refinements' points.
#include "TestMeshes.h"

#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "ExactPredicates.h"
#include "FreeVertexCoarsening.h"
#include "MeshQuality.h"
#include "SkeletonRefinement.h"
#include "VolumeDecomposition.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

using namespace crossvol;

namespace
{
/// A refined template grid with its skeleton full, as the coarsening expects its input.
ModelComplex fullRefinedModel(const TemplateComplex& psi, int points, unsigned seed)
{
  ModelComplex model = test::randomlyRefinedModel(psi, points, seed);
  makeSkeletonFull(model);
  return model;
}

/// Every point but the template's removable, every edge a candidate whatever the median.
FreeVertexCoarseningOptions everyRefinementEdge(const TemplateComplex& psi)
{
  FreeVertexCoarseningOptions options;
  options.firstRemovablePoint = static_cast<Id>(psi.positions.size());
  options.edgeLengthFactor = 100;
  return options;
}

std::map<Id, double> volumePerDomain(const ModelComplex& model)
{
  std::map<Id, double> volumes;
  for (Id t = 0; t < model.mesh.numberOfTets(); ++t)
  {
    const Tet& k = model.mesh.tet(t);
    const TetMesh& m = model.mesh;
    volumes[model.tetDomain[t]] +=
      signedVolume(m.point(k[0]), m.point(k[1]), m.point(k[2]), m.point(k[3]));
  }
  return volumes;
}

double worstShape(const TetMesh& mesh)
{
  double worst = 1;
  for (const Tet& k : mesh.tets())
  {
    worst = std::min(
      worst, shapeQuality(mesh.point(k[0]), mesh.point(k[1]), mesh.point(k[2]), mesh.point(k[3])));
  }
  return worst;
}

/// Patch faces and curve edges by their corner positions (ids change in the renumbering).
std::multiset<std::vector<double>> skeletonGeometry(const ModelComplex& model)
{
  std::multiset<std::vector<double>> simplices;
  const auto add = [&](const Id* ids, int n, Id domain)
  {
    std::vector<std::vector<double>> corners;
    for (int i = 0; i < n; ++i)
    {
      const Vec3& p = model.mesh.point(ids[i]);
      corners.push_back({ p[0], p[1], p[2] });
    }
    std::sort(corners.begin(), corners.end());
    std::vector<double> key{ static_cast<double>(n), static_cast<double>(domain) };
    for (const auto& c : corners)
    {
      key.insert(key.end(), c.begin(), c.end());
    }
    simplices.insert(key);
  };
  for (const LabeledEdge& e : model.curveEdges)
  {
    add(e.vertices.data(), 2, e.domain);
  }
  for (const LabeledFace& f : model.patchFaces)
  {
    add(f.vertices.data(), 3, f.domain);
  }
  return simplices;
}

/// Curve edges by their corner positions.
std::multiset<std::vector<double>> curveGeometry(const ModelComplex& model)
{
  ModelComplex curves;
  curves.mesh = model.mesh;
  curves.curveEdges = model.curveEdges;
  return skeletonGeometry(curves);
}

/// Everything the coarsening must keep, comparing `after` with `before`. With `patchesMoved`
/// (patch points collapsed) the C-polys' boundaries move, so only the total volume, the curves
/// and the template faces present are compared; otherwise every C-poly's volume and the whole
/// skeleton.
void expectKept(const ModelComplex& before,
  const ModelComplex& after,
  Id firstRemovable,
  bool patchesMoved)
{
  ASSERT_GE(after.mesh.numberOfPoints(), firstRemovable);
  for (Id v = 0; v < firstRemovable; ++v)
  {
    ASSERT_EQ(after.mesh.point(v), before.mesh.point(v))
      << "input point " << v << " moved or was renumbered";
    EXPECT_EQ(after.anchorOfPoint[v], before.anchorOfPoint[v]);
  }
  EXPECT_TRUE(after.mesh.checkConsistency().empty());
  EXPECT_EQ(measureQuality(after.mesh).nonPositiveTets, 0);
  EXPECT_GE(worstShape(after.mesh), worstShape(before.mesh))
    << "a collapse made the worst tet worse";
  const std::map<Id, double> volumesBefore = volumePerDomain(before),
                             volumesAfter = volumePerDomain(after);
  ASSERT_EQ(volumesAfter.size(), volumesBefore.size());
  double totalBefore = 0, totalAfter = 0;
  for (const auto& [domain, volume] : volumesBefore)
  {
    totalBefore += volume;
    totalAfter += volumesAfter.at(domain);
    if (!patchesMoved)
    {
      EXPECT_NEAR(volumesAfter.at(domain), volume, 1e-9 * std::abs(volume)) << "C-poly " << domain;
    }
  }
  EXPECT_NEAR(totalAfter, totalBefore, 1e-9 * totalBefore);
  if (patchesMoved)
  {
    EXPECT_EQ(curveGeometry(after), curveGeometry(before));
    std::set<Id> facesBefore, facesAfter;
    for (const LabeledFace& f : before.patchFaces)
    {
      facesBefore.insert(f.domain);
    }
    for (const LabeledFace& f : after.patchFaces)
    {
      facesAfter.insert(f.domain);
    }
    EXPECT_EQ(facesAfter, facesBefore);
  }
  else
  {
    EXPECT_EQ(skeletonGeometry(after), skeletonGeometry(before));
  }
  std::set<Id> anchorsBefore(before.anchorOfPoint.begin(), before.anchorOfPoint.end());
  std::set<Id> anchorsAfter(after.anchorOfPoint.begin(), after.anchorOfPoint.end());
  EXPECT_EQ(anchorsAfter, anchorsBefore);
  // Still full: nothing to split (collapsing a chord's midpoint onto one of its ends would
  // bring the chord back).
  ModelComplex copy = after;
  const SkeletonRefinementResult refined = makeSkeletonFull(copy);
  EXPECT_EQ(refined.edgeSplits + refined.faceSplits, 0);
}

/// The three rules compared below: half-edge collapses alone, moving b too, and smoothing
/// rounds as well (FreeVertexCoarseningOptions::relocate, smoothingRounds).
const std::pair<bool, int> CollapseRules[] = { { false, 0 }, { true, 0 }, { true, 2 } };

/// Coarsens `model` with `options` and one of CollapseRules (30 passes at most), printing what
/// it did under `what`.
FreeVertexCoarseningResult coarsenWithRule(ModelComplex& model,
  FreeVertexCoarseningOptions options,
  const std::pair<bool, int>& rule,
  const std::string& what)
{
  options.relocate = rule.first;
  options.smoothingRounds = rule.second;
  options.maxPasses = 30;
  const FreeVertexCoarseningResult result = coarsenFreeVertices(model, options);
  std::printf("%s, relocate %d, %d smoothing rounds: %d -> %d tets, %d collapses (%d moving b), "
              "%d smoothing moves, %d passes\n",
    what.c_str(),
    rule.first ? 1 : 0,
    rule.second,
    result.tetsBefore,
    result.tetsAfter,
    result.collapses,
    result.relocations,
    result.smoothedPoints,
    result.passes);
  return result;
}
} // namespace

// A template's own model refined at random (skeleton points from edge and face splits, free
// points from tet splits), its skeleton made full (free chord midpoints), then coarsened without
// a length bound: every rule is exercised many times. Free points only, then with patch points.
TEST(FreeVertexCoarsening, KeepsSkeletonVolumesAndFullnessOfARefinedTemplate)
{
  const TemplateComplex psi = test::kuhnGridTemplate(2);
  ModelComplex before = test::randomlyRefinedModel(psi, 3000, 7);
  makeSkeletonFull(before);
  const Id firstRemovable = static_cast<Id>(psi.positions.size());
  Id tetsWithFreeOnly = 0;
  for (bool patchPoints : { false, true })
  {
    ModelComplex after = before;
    FreeVertexCoarseningOptions options;
    options.firstRemovablePoint = firstRemovable;
    options.edgeLengthFactor = 100; // every edge is a candidate
    options.patchPoints = patchPoints;
    const FreeVertexCoarseningResult result = coarsenFreeVertices(after, options);
    ASSERT_EQ(result.error, "");
    std::printf(
      "refined Kuhn grid, %s: %d -> %d tets, %d collapses (%d of patch points) in %d passes\n",
      patchPoints ? "free and patch points" : "free points",
      result.tetsBefore,
      result.tetsAfter,
      result.collapses,
      result.patchCollapses,
      result.passes);
    EXPECT_GT(result.collapses, 100);
    EXPECT_EQ(result.tetsAfter, after.mesh.numberOfTets());
    EXPECT_LT(result.tetsAfter, result.tetsBefore);
    EXPECT_LE(result.passes, options.maxPasses);
    expectKept(before, after, firstRemovable, patchPoints);
    const auto violations = validateDecomposition(after, psi, ValidationScope::Full);
    EXPECT_TRUE(violations.empty()) << formatViolations(violations);
    if (patchPoints)
    {
      EXPECT_GT(result.patchCollapses, 50);
      EXPECT_LT(result.tetsAfter, tetsWithFreeOnly);
    }
    else
    {
      EXPECT_EQ(result.patchCollapses, 0);
      tetsWithFreeOnly = result.tetsAfter;
    }
  }
}

// Moving b too where a onto b alone is refused (relocate), and smoothing between rounds of
// passes: on the refined grid every rule still holds. Input points stay, so do the C-polys'
// volumes, and with free points alone the whole skeleton (only free points move then).
TEST(FreeVertexCoarsening, MovingBothEndsAndSmoothingKeepTheModel)
{
  const TemplateComplex psi = test::kuhnGridTemplate(2);
  ModelComplex before = fullRefinedModel(psi, 3000, 7);
  FreeVertexCoarseningOptions options = everyRefinementEdge(psi);
  for (bool patchPoints : { false, true })
  {
    options.patchPoints = patchPoints;
    for (const auto& rule : CollapseRules)
    {
      const std::string what = std::string("refined Kuhn grid, ") +
                               (patchPoints ? "free and patch points" : "free points");
      SCOPED_TRACE(what + ", rule " + std::to_string(rule.first) + std::to_string(rule.second));
      ModelComplex after = before;
      const FreeVertexCoarseningResult result = coarsenWithRule(after, options, rule, what);
      ASSERT_EQ(result.error, "");
      EXPECT_EQ(result.relocations > 0, rule.first);
      EXPECT_EQ(result.smoothedPoints > 0, rule.second > 0);
      // (Here nearly every removable point goes with any rule, so the counts are not compared:
      // the cube's test below measures what each rule adds on a real decomposition.)
      expectKept(before, after, options.firstRemovablePoint, patchPoints);
      const auto violations = validateDecomposition(after, psi, ValidationScope::Full);
      EXPECT_TRUE(violations.empty()) << formatViolations(violations);
    }
  }
}

TEST(FreeVertexCoarsening, InputPointsAndShortBoundsRemoveNothing)
{
  const ModelComplex before = test::randomlyRefinedModel(test::kuhnGridTemplate(1), 500, 3);
  for (const auto& [firstRemovable, factor] :
    { std::pair<Id, double>{ before.mesh.numberOfPoints(), 100.0 },
      std::pair<Id, double>{ 0, 0.0 } })
  {
    ModelComplex after = before;
    FreeVertexCoarseningOptions options;
    options.firstRemovablePoint = firstRemovable;
    options.edgeLengthFactor = factor;
    const FreeVertexCoarseningResult result = coarsenFreeVertices(after, options);
    EXPECT_EQ(result.error, "");
    EXPECT_EQ(result.collapses, 0);
    EXPECT_EQ(after.mesh.tets(), before.mesh.tets());
    EXPECT_EQ(after.mesh.points(), before.mesh.points());
  }
}

TEST(FreeVertexCoarsening, CPolyIdsOfTheWrongCountAreAnError)
{
  ModelComplex model = test::randomlyRefinedModel(test::kuhnGridTemplate(1), 50, 1);
  model.tetDomain.pop_back();
  const ModelComplex before = model;
  const FreeVertexCoarseningResult result = coarsenFreeVertices(model, {});
  EXPECT_NE(result.error.find("one C-poly id per tet"), std::string::npos) << result.error;
  EXPECT_EQ(model.mesh.tets(), before.mesh.tets());
}

// Between the Peeler's patches there are no C-poly ids yet: the same collapses, and the ids stay
// empty.
TEST(FreeVertexCoarsening, AModelWithoutCPolyIdsCollapsesTheSameEdges)
{
  const TemplateComplex psi = test::kuhnGridTemplate(2);
  ModelComplex labelled = fullRefinedModel(psi, 2000, 11);
  ModelComplex unlabelled = labelled;
  unlabelled.tetDomain.clear();
  const FreeVertexCoarseningOptions options = everyRefinementEdge(psi);
  const FreeVertexCoarseningResult withIds = coarsenFreeVertices(labelled, options);
  const FreeVertexCoarseningResult withoutIds = coarsenFreeVertices(unlabelled, options);
  ASSERT_EQ(withIds.error, "");
  ASSERT_EQ(withoutIds.error, "");
  EXPECT_GT(withoutIds.collapses, 100);
  EXPECT_EQ(withoutIds.collapses, withIds.collapses);
  EXPECT_EQ(unlabelled.mesh.tets(), labelled.mesh.tets());
  EXPECT_EQ(unlabelled.mesh.points(), labelled.mesh.points());
  EXPECT_EQ(unlabelled.patchFaces.size(), labelled.patchFaces.size());
  EXPECT_TRUE(unlabelled.tetDomain.empty());
  EXPECT_EQ(static_cast<Id>(labelled.tetDomain.size()), labelled.mesh.numberOfTets());
}

namespace
{
Id refusals(const FreeVertexCoarseningResult& r)
{
  return r.refusedInverted + r.refusedShape + r.refusedSkeleton + r.refusedLink + r.refusedPatch;
}

/// Coarsens a copy of `model` twice, once trying every edge and once after `previous`
/// (FreeVertexCoarseningOptions::previous), and expects the same collapses from fewer attempts.
void expectTheSameCollapses(const ModelComplex& model,
  FreeVertexCoarseningOptions options,
  const CoarseningRecord& previous)
{
  ModelComplex full = model, restricted = model;
  const FreeVertexCoarseningResult everyEdge = coarsenFreeVertices(full, options);
  options.previous = previous;
  const FreeVertexCoarseningResult changedStars = coarsenFreeVertices(restricted, options);
  ASSERT_EQ(everyEdge.error, "");
  ASSERT_EQ(changedStars.error, "");
  EXPECT_GT(changedStars.collapses, 0);
  EXPECT_EQ(changedStars.collapses, everyEdge.collapses);
  EXPECT_EQ(restricted.mesh.tets(), full.mesh.tets());
  EXPECT_EQ(restricted.mesh.points(), full.mesh.points());
  EXPECT_LT(refusals(changedStars), refusals(everyEdge));
}

/// Splits `count` random tets at their centroids and `count` random edges off the skeleton at
/// their midpoints (which also moves the median input edge, hence the length bound).
void refineAtRandom(ModelComplex& model, int count, unsigned seed)
{
  std::set<std::pair<Id, Id>> skeletonEdges;
  const auto addEdge = [&](Id a, Id b) {
    skeletonEdges.insert({ std::min(a, b), std::max(a, b) });
  };
  for (const LabeledFace& f : model.patchFaces)
  {
    for (int i = 0; i < 3; ++i)
    {
      addEdge(f.vertices[i], f.vertices[(i + 1) % 3]);
    }
  }
  for (const LabeledEdge& e : model.curveEdges)
  {
    addEdge(e.vertices[0], e.vertices[1]);
  }
  std::mt19937 random(seed);
  for (int k = 0; k < count; ++k)
  {
    const Id t = static_cast<Id>(random() % static_cast<unsigned>(model.mesh.numberOfTets()));
    Vec3 centroid{ 0, 0, 0 };
    for (Id v : model.mesh.tet(t))
    {
      centroid = centroid + 0.25 * model.mesh.point(v);
    }
    ASSERT_TRUE(model.mesh.splitTet(t, centroid).ok);
    const Id e = static_cast<Id>(random() % static_cast<unsigned>(model.mesh.numberOfEdges()));
    const EdgeVertices ends = model.mesh.edgeVertices(e);
    if (!skeletonEdges.count({ std::min(ends[0], ends[1]), std::max(ends[0], ends[1]) }))
    {
      model.mesh.splitEdge(e, 0.5 * (model.mesh.point(ends[0]) + model.mesh.point(ends[1])));
    }
  }
}
} // namespace

// A later coarsening of the same model tries in its first pass only the edges the one before it
// could not have refused against the same stars (CoarseningRecord): a refused collapse has no side
// effect, so it collapses exactly what trying every edge collapses (bit for bit), from fewer
// attempts. After new points (tet and edge splits, several seeds, with and without a length
// bound) and after a first coarsening that stopped at its pass bound (unsettledPoints).
TEST(FreeVertexCoarsening, ALaterCoarseningTriesOnlyWhatChangedAndCollapsesTheSame)
{
  const TemplateComplex psi = test::kuhnGridTemplate(2);
  ModelComplex refined = fullRefinedModel(psi, 3000, 7);
  refined.tetDomain.clear(); // as between the Peeler's patches (the splits below add tets)
  FreeVertexCoarseningOptions options = everyRefinementEdge(psi);

  // Stopped at the pass bound with collapses still going: the unsettled points carry on. Also
  // with smoothing rounds, which may not run after the last pass (its moves would be unsettled
  // without a pass to see them).
  for (int rounds : { 0, 2 })
  {
    SCOPED_TRACE("smoothing rounds " + std::to_string(rounds));
    ModelComplex stopped = refined;
    FreeVertexCoarseningOptions twoPasses = options;
    twoPasses.maxPasses = 2;
    twoPasses.smoothingRounds = rounds;
    const FreeVertexCoarseningResult first = coarsenFreeVertices(stopped, twoPasses);
    ASSERT_EQ(first.error, "");
    ASSERT_EQ(first.passes, 2);
    EXPECT_FALSE(first.record.unsettledPoints.empty());
    FreeVertexCoarseningOptions later = options;
    later.smoothingRounds = rounds;
    expectTheSameCollapses(stopped, later, first.record);
  }

  // No pass, or an aborted one, leaves no record to go by.
  {
    ModelComplex untouched = refined;
    FreeVertexCoarseningOptions noPass = options;
    noPass.maxPasses = 0;
    EXPECT_EQ(coarsenFreeVertices(untouched, noPass).record.points, 0);
    const FreeVertexCoarseningResult aborted =
      coarsenFreeVertices(untouched, options, [](double) { return false; });
    EXPECT_EQ(aborted.error, "aborted");
    EXPECT_EQ(aborted.record.points, 0);
  }

  // Run to the end, then new points; also with smoothing rounds (their moves mark the stars
  // they change, as collapses do).
  options.maxPasses = 100;
  for (const auto& [factor, rounds] :
    { std::pair<double, int>{ 100.0, 0 }, { 1.0, 0 }, { 1.0, 2 } })
  {
    options.edgeLengthFactor = factor;
    options.smoothingRounds = rounds;
    ModelComplex model = refined;
    const FreeVertexCoarseningResult first = coarsenFreeVertices(model, options);
    ASSERT_EQ(first.error, "");
    ASSERT_LT(first.passes, options.maxPasses);
    EXPECT_TRUE(first.record.unsettledPoints.empty());
    EXPECT_EQ(first.record.points, model.mesh.numberOfPoints());
    for (unsigned seed = 1; seed <= 6; ++seed)
    {
      SCOPED_TRACE("length factor " + std::to_string(factor) + ", smoothing rounds " +
                   std::to_string(rounds) + ", seed " + std::to_string(seed));
      ModelComplex later = model;
      refineAtRandom(later, 12, seed);
      expectTheSameCollapses(later, options, first.record);
    }
  }
}

// On a real decomposition (the cube with its corners and centre, 20k TetGen tets): the Peeler's
// coarsening removes a large share of the tets it made, and the full oracle still passes.
/// The cube with its corners and centre (20k TetGen tets), its boundary decomposed.
ModelComplex cubeWithBoundary(TemplateComplex& psi)
{
  const SurfaceMesh cube = test::loadSurface("cube.off");
  std::vector<Anchor> anchors;
  for (size_t i = 0; i < cube.points.size(); ++i)
  {
    anchors.push_back({ static_cast<Id>(i), cube.points[i] });
  }
  anchors.push_back({ 8, { 0, 0, 0 } });
  MeshingOptions meshing;
  meshing.targetTets = 20000;
  ModelComplex model = test::meshedModel(cube, anchors, meshing);
  psi = buildTemplate(model).psi;
  const std::string error = decomposeBoundary(model, psi).error;
  EXPECT_EQ(error, "");
  return error.empty() ? model : ModelComplex();
}

/// A copy of `model` decomposed by the Peeler without any coarsening (empty where that fails).
ModelComplex decomposedUncoarsened(const ModelComplex& model, const TemplateComplex& psi)
{
  ModelComplex decomposed = model;
  VolumeDecompositionOptions uncoarsened;
  uncoarsened.coarsen = false;
  const std::string error = decomposeVolume(decomposed, psi, {}, uncoarsened).error;
  EXPECT_EQ(error, "");
  return error.empty() ? decomposed : ModelComplex();
}

TEST(FreeVertexCoarsening, TheCubesDecompositionLosesItsRefinementsAndStaysValid)
{
  TemplateComplex psi;
  ModelComplex model = cubeWithBoundary(psi);
  ASSERT_GT(model.mesh.numberOfTets(), 0);
  const Id inputPoints = model.mesh.numberOfPoints();
  const ModelComplex before = decomposedUncoarsened(model, psi);
  ASSERT_GT(before.mesh.numberOfTets(), 0);
  VolumeDecompositionOptions atTheEnd; // not between the patches: the same construction
  atTheEnd.coarsenGrowth = 0;
  const VolumeDecompositionResult result = decomposeVolume(model, psi, {}, atTheEnd);
  ASSERT_EQ(result.error, "");
  std::printf("cube: %d -> %d tets, %d collapses, %.2f s\n",
    result.tetsBeforeCoarsening,
    model.mesh.numberOfTets(),
    result.coarseningCollapses,
    result.coarsenSeconds);
  EXPECT_EQ(
    result.tetsBeforeCoarsening, before.mesh.numberOfTets()); // the construction is deterministic
  EXPECT_LT(model.mesh.numberOfTets(), 0.8 * before.mesh.numberOfTets());
  const auto violations = validateDecomposition(model, psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  expectKept(before, model, inputPoints, true);
}

// On the cube's real decomposition each rule takes out more: half-edge collapses alone, then
// moving b too, then smoothing rounds; the full oracle passes after each.
TEST(FreeVertexCoarsening, OnTheCubesDecompositionMovingBothEndsAndSmoothingCollapseMore)
{
  TemplateComplex psi;
  ModelComplex model = cubeWithBoundary(psi);
  ASSERT_GT(model.mesh.numberOfTets(), 0);
  FreeVertexCoarseningOptions options;
  options.firstRemovablePoint = model.mesh.numberOfPoints();
  const ModelComplex before = decomposedUncoarsened(model, psi);
  ASSERT_GT(before.mesh.numberOfTets(), 0);
  Id tetsBefore = before.mesh.numberOfTets();
  for (const auto& rule : CollapseRules)
  {
    SCOPED_TRACE("rule " + std::to_string(rule.first) + std::to_string(rule.second));
    ModelComplex after = before;
    const FreeVertexCoarseningResult result = coarsenWithRule(after, options, rule, "cube");
    ASSERT_EQ(result.error, "");
    EXPECT_LT(result.tetsAfter, tetsBefore) << "no fewer tets than the rule before";
    tetsBefore = result.tetsAfter;
    const auto violations = validateDecomposition(after, psi, ValidationScope::Full);
    EXPECT_TRUE(violations.empty()) << formatViolations(violations);
    expectKept(before, after, options.firstRemovablePoint, true);
  }
}

// Coarsening between the patches too (the default): the construction goes on on the coarser
// mesh and still gives a valid decomposition, with fewer tets than coarsening at the end alone.
TEST(FreeVertexCoarsening, BetweenThePatchesTheCubesDecompositionStaysValidWithFewerTets)
{
  TemplateComplex psi;
  ModelComplex model = cubeWithBoundary(psi);
  ASSERT_GT(model.mesh.numberOfTets(), 0);
  const Id inputPoints = model.mesh.numberOfPoints();
  ModelComplex atTheEndOnly = model;
  VolumeDecompositionOptions atTheEnd;
  atTheEnd.coarsenGrowth = 0;
  const VolumeDecompositionResult once = decomposeVolume(atTheEndOnly, psi, {}, atTheEnd);
  ASSERT_EQ(once.error, "");
  EXPECT_EQ(once.profile.coarsenings, 0);
  const VolumeDecompositionResult result = decomposeVolume(model, psi);
  ASSERT_EQ(result.error, "");
  std::printf("cube, coarsened between patches: %d times, %d tets removed, %.2f s; %d tets (at the "
              "end only: %d)\n",
    result.profile.coarsenings,
    result.profile.tetsCoarsenedAway,
    result.profile.coarsenSeconds,
    model.mesh.numberOfTets(),
    atTheEndOnly.mesh.numberOfTets());
  EXPECT_GE(result.profile.coarsenings, 1);
  EXPECT_GT(result.profile.tetsCoarsenedAway, 0);
  EXPECT_LT(result.tetsBeforeCoarsening, once.tetsBeforeCoarsening);
  EXPECT_EQ(static_cast<Id>(model.tetDomain.size()), model.mesh.numberOfTets());
  const auto violations = validateDecomposition(model, psi, ValidationScope::Full);
  EXPECT_TRUE(violations.empty()) << formatViolations(violations);
  for (Id v = 0; v < inputPoints; ++v)
  {
    ASSERT_EQ(model.mesh.point(v), atTheEndOnly.mesh.point(v)) << "input point " << v << " moved";
  }
}

TEST(FreeVertexCoarsening, AbortingLeavesAValidModel)
{
  const TemplateComplex psi = test::kuhnGridTemplate(1);
  ModelComplex before = fullRefinedModel(psi, 800, 5);
  FreeVertexCoarseningOptions options = everyRefinementEdge(psi);
  for (int passesAllowed : { 0, 1 })
  {
    ModelComplex after = before;
    int calls = 0;
    const FreeVertexCoarseningResult result =
      coarsenFreeVertices(after, options, [&](double) { return calls++ < passesAllowed; });
    EXPECT_EQ(result.error, "aborted");
    EXPECT_EQ(result.passes, passesAllowed);
    EXPECT_EQ(after.mesh.numberOfTets(), result.tetsAfter);
    expectKept(before, after, options.firstRemovablePoint, true);
    EXPECT_TRUE(validateDecomposition(after, psi, ValidationScope::Full).empty());
    if (passesAllowed == 0)
    {
      EXPECT_EQ(after.mesh.tets(), before.mesh.tets());
    }
    else
    {
      EXPECT_LT(after.mesh.numberOfTets(), before.mesh.numberOfTets());
    }
  }
}

// The same on a real decomposition (the cube with its corners and centre, not coarsened while it
// was built), coarsened to the end and then split at random: there a collapse early in the first
// pass lets later edges collapse whose ends the record does not mark, so skipping them needs the
// check on this pass's changes too (without it the tets differ for seeds 1 and 2).
TEST(FreeVertexCoarsening, OnTheCubesDecompositionALaterCoarseningCollapsesTheSame)
{
  TemplateComplex psi;
  ModelComplex model = cubeWithBoundary(psi);
  ASSERT_GT(model.mesh.numberOfTets(), 0);
  const Id inputPoints = model.mesh.numberOfPoints();
  model = decomposedUncoarsened(model, psi);
  ASSERT_GT(model.mesh.numberOfTets(), 0);
  model.tetDomain.clear(); // as between the patches: the splits below add tets
  FreeVertexCoarseningOptions options;
  options.firstRemovablePoint = inputPoints;
  options.maxPasses = 100;
  options.smoothingRounds = 2; // as between the Peeler's patches: its moves must mark the stars
  const FreeVertexCoarseningResult first = coarsenFreeVertices(model, options);
  ASSERT_EQ(first.error, "");
  ASSERT_LT(first.passes, options.maxPasses);
  EXPECT_GT(first.smoothedPoints, 1000);
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    ModelComplex later = model;
    refineAtRandom(later, 300, seed);
    expectTheSameCollapses(later, options, first.record);
  }
}
