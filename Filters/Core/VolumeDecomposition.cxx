// SPDX-License-Identifier: AGPL-3.0-or-later
#include "VolumeDecomposition.h"

#include "FreeVertexCoarsening.h"
#include "Stopwatch.h"

#include "CPolyLabelling.h"
#include "CurvePaths.h"
#include "DecompositionSkeleton.h"
#include "ExactPredicates.h"
#include "FaceSetTopology.h"
#include "InteriorCurveTracer.h"
#include "LoopSectors.h"
#include "NonBlocking.h"
#include "PatchConstruction.h"
#include "PatchCut.h"
#include "PatchCutSetup.h"
#include "PatchRegion.h"
#include "PatchSpan.h"
#include "SkeletonRefinement.h"
#include "TetRing.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <tuple>
#include <memory>

namespace crossvol
{
namespace
{
Vec3 tetCentroid(const TetMesh& mesh, Id t)
{
  Vec3 centroid{ 0, 0, 0 };
  for (Id v : mesh.tet(t))
  {
    centroid = centroid + 0.25 * mesh.point(v);
  }
  return centroid;
}

/// Adds the tets a refinement step created and its time to the profile, when it goes out of scope.
class ProfiledRefinement
{
public:
  ProfiledRefinement(const TetMesh& mesh, Id& tets, double& seconds)
    : Mesh(mesh)
    , Tets(tets)
    , Seconds(seconds)
    , Before(mesh.numberOfTets())
  {
  }
  ~ProfiledRefinement()
  {
    Tets += Mesh.numberOfTets() - Before;
    Seconds += Watch.seconds();
  }
  ProfiledRefinement(const ProfiledRefinement&) = delete;
  ProfiledRefinement& operator=(const ProfiledRefinement&) = delete;

private:
  const TetMesh& Mesh;
  Id& Tets;
  double& Seconds;
  const Id Before;
  Stopwatch Watch;
};

/// Curve paths of every template edge into the skeleton (CurvePaths.h).
std::string collectCurvePaths(const ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton)
{
  return curvePathsOf(model, psi, skeleton.curvePaths, true);
}

void addPatchFace(const TetMesh& mesh, Id meshFace, Id templateFace, Skeleton& skeleton)
{
  skeleton.patchOfFace[meshFace] = templateFace;
  skeleton.faceBuilt[templateFace] = 1;
  for (Id v : mesh.faceVertices(meshFace))
  {
    skeleton.vertexOnSkeleton[v] = 1;
  }
}

/// Appends the mesh faces of f's new patch to the model and the skeleton.
void addPatch(ModelComplex& model, Id f, const std::vector<Id>& meshFaces, Skeleton& skeleton)
{
  for (Id meshFace : meshFaces)
  {
    model.patchFaces.push_back({ model.mesh.faceVertices(meshFace), f });
    if (skeleton.meshFaceOfPatchFace.size() + 1 == model.patchFaces.size())
    {
      skeleton.meshFaceOfPatchFace.push_back(meshFace);
    }
    addPatchFace(model.mesh, meshFace, f, skeleton);
  }
}

std::string buildSkeleton(const ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton)
{
  const TetMesh& mesh = model.mesh;
  skeleton.patchOfFace.assign(mesh.numberOfFaces(), InvalidId);
  skeleton.vertexOnSkeleton.assign(mesh.numberOfPoints(), 0);
  skeleton.curveOfEdge.assign(mesh.numberOfEdges(), InvalidId);
  skeleton.faceBuilt.assign(psi.faces.size(), 0);
  std::vector<Id>& faceGuess = skeleton.meshFaceOfPatchFace;
  faceGuess.resize(model.patchFaces.size(), InvalidId);
  for (std::size_t k = 0; k < model.patchFaces.size(); ++k)
  {
    const LabeledFace& f = model.patchFaces[k];
    const Id meshFace = mesh.findFace(f.vertices, faceGuess[k]);
    if (meshFace == InvalidId || f.domain < 0 || f.domain >= static_cast<Id>(psi.faces.size()))
    {
      return "a patch face is no mesh face or has no template face (DomainId " + std::to_string(f.domain) + ")";
    }
    faceGuess[k] = meshFace;
    addPatchFace(mesh, meshFace, f.domain, skeleton);
  }
  // Anchors are skeleton vertices before their curves exist (an interior anchor's come with its
  // first cell): no patch may pass through one, which would make it a point of a face it is no
  // corner of.
  for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()) && v < mesh.numberOfPoints(); ++v)
  {
    skeleton.vertexOnSkeleton[v] =
      skeleton.vertexOnSkeleton[v] || model.anchorOfPoint[v] != InvalidId;
  }
  std::vector<Id>& edgeGuess = skeleton.meshEdgeOfCurveEdge;
  edgeGuess.resize(model.curveEdges.size(), InvalidId);
  for (std::size_t k = 0; k < model.curveEdges.size(); ++k)
  {
    const LabeledEdge& c = model.curveEdges[k];
    skeleton.vertexOnSkeleton[c.vertices[0]] = skeleton.vertexOnSkeleton[c.vertices[1]] = 1;
    const Id meshEdge = mesh.findEdge(c.vertices, edgeGuess[k]);
    if (meshEdge == InvalidId)
    {
      return "curve edge " + std::to_string(c.vertices[0]) + "-" + std::to_string(c.vertices[1]) + " is no mesh edge";
    }
    edgeGuess[k] = meshEdge;
    skeleton.curveOfEdge[meshEdge] = c.domain;
  }
  return {};
}

/// An error when some boundary face of the template has no patch: the input of this stage is a
/// model after decomposeBoundary.
std::string checkBoundaryDecomposed(const TemplateComplex& psi, const Skeleton& skeleton)
{
  for (Id f = 0; f < static_cast<Id>(psi.faces.size()); ++f)
  {
    if (psi.isBoundaryFace(f) && !skeleton.faceBuilt[f])
    {
      return "the boundary is not decomposed: boundary " + describeTemplateFace(psi, f) +
             " has no patch (decompose the boundary first: decomposeBoundary, or vtkCrossVolPatchDecomposition in a pipeline)";
    }
  }
  return {};
}

/// Sector flags of a tet around the loop's curve edges (a tet may be around several).
constexpr char InSector = 1;    ///< in f's sector around some loop edge
constexpr char WrongSector = 2; ///< in another sector around some loop edge

/// Which tets count as next to another curve or patch.
enum class ObstacleRule
{
  TouchesSkeleton, ///< a vertex off the loop on a curve or patch (the paper's Fig. 9)
  MeetsSkeleton    ///< a face on an interior patch or an edge on another curve away from f's corners
};

/// Tets the patch of face f may not use (see the header's decisions); an error names a curve edge
/// whose ring cannot be split into sectors.
std::string forbiddenTets(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, ObstacleRule rule, std::vector<char>& forbidden)
{
  const TetMesh& mesh = model.mesh;
  std::vector<char> sector(mesh.numberOfTets(), 0);
  const std::string error = visitLoopSectors(mesh, psi, skeleton, f, [&](const CurveSector& around) {
    for (Id t : around.inside)
    {
      sector[t] |= InSector;
    }
    for (Id t : around.outside)
    {
      sector[t] |= WrongSector;
    }
  });
  if (!error.empty())
  {
    return error;
  }
  const std::vector<char> onLoop = loopFlags(mesh, loop);
  const std::array<std::pair<Id, bool>, 3> own = loopEdges(psi, f);
  const Triangle& corners = psi.faces[f];
  const auto isCorner = [&](Id v) {
    const Id anchor = model.anchorOfPoint[v];
    return anchor != InvalidId && std::find(corners.begin(), corners.end(), anchor) != corners.end();
  };
  const auto foreignCurve = [&](Id meshEdge) {
    const Id e = skeleton.curveOfEdge[meshEdge];
    const EdgeVertices& ends = mesh.edgeVertices(meshEdge);
    // Curves meet at anchors: at f's corners the patch must pass between the other curves there.
    const bool atCorner = isCorner(ends[0]) || isCorner(ends[1]);
    return e != InvalidId && e != own[0].first && e != own[1].first && e != own[2].first && !atCorner;
  };
  // Boundary patches need no rule of their own: constructPatch never takes a mesh-boundary face.
  const auto interiorPatch = [&](Id g) { return g != InvalidId && !psi.isBoundaryFace(g); };
  forbidden.assign(mesh.numberOfTets(), 0);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Tet& tet = mesh.tet(t);
    bool obstacle = false;
    if (rule == ObstacleRule::TouchesSkeleton)
    {
      obstacle = std::any_of(tet.begin(), tet.end(), [&](Id v) { return skeleton.vertexOnSkeleton[v] && !onLoop[v]; });
    }
    for (int i = 0; i < 6 && rule == ObstacleRule::MeetsSkeleton; ++i)
    {
      obstacle = obstacle || foreignCurve(mesh.tetEdge(t, i)) ||
                 (i < 4 && interiorPatch(skeleton.patchOfFace[mesh.tetFace(t, i)]));
    }
    forbidden[t] = (sector[t] & WrongSector) ? 1 : (sector[t] == 0 && obstacle) ? 2 : 0;
  }
  return {};
}

/// Patch vertices off the loop that are on another curve or patch: the patches would meet away
/// from their curves. Ascending, without repeats.
std::vector<Id> foreignContacts(const TetMesh& mesh, const Skeleton& skeleton, const std::vector<Id>& loop, const std::vector<Id>& faces)
{
  const std::vector<char> onLoop = loopFlags(mesh, loop);
  std::vector<Id> contacts;
  for (Id meshFace : faces)
  {
    for (Id v : mesh.faceVertices(meshFace))
    {
      if (skeleton.vertexOnSkeleton[v] && !onLoop[v])
      {
        contacts.push_back(v);
      }
    }
  }
  std::sort(contacts.begin(), contacts.end());
  contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
  return contacts;
}

/// How often a patch that touched the skeleton off its loop is rebuilt with those vertices banned.
constexpr int MaxContactRounds = 6;

/// Splits every edge from the given vertices to a vertex off the skeleton at its midpoint, so that
/// banning the tets at those vertices still leaves a connected layer of tets next to them.
/// Returns the number of splits. Never cuts a skeleton edge (the other end is free).
Id splitFreeEdgesAt(ModelComplex& model, const Skeleton& skeleton, const std::vector<Id>& vertices)
{
  Id splits = 0;
  for (Id v : vertices)
  {
    const std::vector<Id> edges = model.mesh.vertexEdges(v); // copied: splits edit the list
    for (Id e : edges)
    {
      const Id u = model.mesh.otherVertex(e, v);
      if (u < static_cast<Id>(skeleton.vertexOnSkeleton.size()) && skeleton.vertexOnSkeleton[u])
      {
        continue;
      }
      const SplitResult split = model.mesh.splitEdge(e, 0.5 * (model.mesh.point(u) + model.mesh.point(v)));
      splits += split.ok ? 1 : 0;
    }
  }
  model.anchorOfPoint.resize(model.mesh.numberOfPoints(), InvalidId);
  model.tetDomain.resize(model.mesh.numberOfTets(), InvalidId);
  return splits;
}

/// Splits the tets at their centroids (each gets a free interior vertex) and lets the model's
/// per-point and per-tet arrays follow the mesh. Returns the number of splits.
Id splitAtCentroids(ModelComplex& model, std::vector<Id> tets)
{
  std::sort(tets.begin(), tets.end());
  tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  Id splits = 0;
  for (Id t : tets)
  {
    splits += model.mesh.splitTet(t, tetCentroid(model.mesh, t)).ok ? 1 : 0;
  }
  model.anchorOfPoint.resize(model.mesh.numberOfPoints(), InvalidId);
  model.tetDomain.resize(model.mesh.numberOfTets(), InvalidId);
  return splits;
}

/// Tets a loop edge's sector should have (see thinSectorTets).
constexpr std::size_t MinSectorTets = 3;

/// The paper's "refine the tetrahedra between the loop and the existing curves or patches", for
/// loop edges: where f's sector around one has no free face (a one-tet fan on a crease, or only
/// faces to skeleton vertices) or fewer than MinSectorTets tets, its tets are to be split.
std::string thinSectorTets(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  std::vector<Id>& tets)
{
  return visitLoopSectors(model.mesh, psi, skeleton, f, [&](const CurveSector& sector) {
    // Fewer than three tets in the sector leave the patch one way through it, and the grown
    // region must then reach that tet from both loop vertices at once (the closing problem of
    // PatchGrowth.h); each split adds one tet to the sector.
    if (!sector.hasFreeFace || sector.inside.size() < MinSectorTets)
    {
      tets.insert(tets.end(), sector.inside.begin(), sector.inside.end());
    }
  });
}

/// Makes the skeleton full (SkeletonRefinement.h) at the points flagged in `near` (everywhere when
/// empty); when that refined the mesh, the skeleton lookups are rebuilt and `region` (mesh-sized)
/// is dropped. Curve paths stay valid: the refinement never cuts a skeleton edge.
std::string keepSkeletonFull(ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region, ConstructionProfile& profile, const std::vector<char>& near = {})
{
  const ProfiledRefinement tally(model.mesh, profile.tetsFullSkeleton, profile.refineSeconds);
  const SkeletonRefinementResult refined = makeSkeletonFull(model, near, skeleton.meshFaceOfPatchFace);
  if (refined.edgeSplits + refined.faceSplits == 0)
  {
    return {};
  }
  region.reset();
  std::string error = buildSkeleton(model, psi, skeleton);
  return error;
}

/// Splits skeleton edges (curve edges or patch edges) at their midpoints and rewrites the model's
/// curve edges and patch faces through them, so that curves and patches stay intact. Returns the
/// number of splits.
Id splitSkeletonEdges(ModelComplex& model, const std::vector<EdgeVertices>& edges)
{
  Id splits = 0;
  for (const EdgeVertices& ab : edges)
  {
    const Id e = model.mesh.findEdge(ab[0], ab[1]);
    if (e == InvalidId)
    {
      continue;
    }
    const SplitResult split = model.mesh.splitEdge(e, 0.5 * (model.mesh.point(ab[0]) + model.mesh.point(ab[1])));
    if (!split.ok)
    {
      continue;
    }
    ++splits;
    model.anchorOfPoint.resize(model.mesh.numberOfPoints(), InvalidId);
    model.tetDomain.resize(model.mesh.numberOfTets(), InvalidId);
    const Id m = split.newPoint;
    const EdgeVertices sorted = { std::min(ab[0], ab[1]), std::max(ab[0], ab[1]) };
    std::vector<LabeledEdge> curveHalves;
    for (LabeledEdge& c : model.curveEdges)
    {
      if (std::min(c.vertices[0], c.vertices[1]) == sorted[0] && std::max(c.vertices[0], c.vertices[1]) == sorted[1])
      {
        curveHalves.push_back({ { c.vertices[1], m }, c.domain });
        c.vertices[1] = m;
      }
    }
    model.curveEdges.insert(model.curveEdges.end(), curveHalves.begin(), curveHalves.end());
    std::vector<LabeledFace> faceHalves;
    for (LabeledFace& f : model.patchFaces)
    {
      Triangle& v = f.vertices;
      const bool hasA = std::find(v.begin(), v.end(), ab[0]) != v.end();
      const bool hasB = std::find(v.begin(), v.end(), ab[1]) != v.end();
      if (hasA && hasB)
      {
        Triangle other = v;
        std::replace(v.begin(), v.end(), ab[0], m);
        std::replace(other.begin(), other.end(), ab[1], m);
        faceHalves.push_back({ other, f.domain });
      }
    }
    model.patchFaces.insert(model.patchFaces.end(), faceHalves.begin(), faceHalves.end());
  }
  return splits;
}

/// How many edge rings around a loop the skeleton is made full in before its patch is built.
constexpr int RoomRings = 3;

/// Points within RoomRings edges of the loop.
std::vector<char> pointsNearLoop(const TetMesh& mesh, const std::vector<Id>& loop)
{
  std::vector<char> near(mesh.numberOfPoints(), 0);
  std::vector<Id> front = loop;
  for (Id v : loop)
  {
    near[v] = 1;
  }
  for (int ring = 0; ring < RoomRings; ++ring)
  {
    std::vector<Id> next;
    for (Id v : front)
    {
      for (Id e : mesh.vertexEdges(v))
      {
        const Id u = mesh.otherVertex(e, v);
        if (!near[u])
        {
          near[u] = 1;
          next.push_back(u);
        }
      }
    }
    front.swap(next);
  }
  return near;
}

/// How often the room around the loop is refined before the patch is tried with what there is.
constexpr int MaxRefinementRounds = 3;

/// Forbidden tets of f under `rule`, after refining thin sectors (bounded rounds). Refinement changes the mesh: the skeleton lookups are rebuilt and `region` dropped.
std::string prepareRoom(ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, ObstacleRule rule, std::unique_ptr<PatchRegion>& region, std::vector<char>& forbidden,
  ConstructionProfile& profile)
{
  const ProfiledRefinement tally(model.mesh, profile.tetsThinSectors, profile.refineSeconds);
  for (int round = 0;; ++round)
  {
    std::vector<Id> tight;
    std::string error = thinSectorTets(model, psi, skeleton, f, tight);
    error = error.empty() ? forbiddenTets(model, psi, skeleton, f, loop, rule, forbidden) : error;
    if (!error.empty())
    {
      return error;
    }
    if (round == 0 && rule != ObstacleRule::TouchesSkeleton)
    {
      // The wedge between two patches at a loop vertex can be one tet thick, every tet of it
      // with a face on a patch: then the allowed part of the vertex's star falls apart. Split
      // those tets once (a centroid child keeps the patch face, the other three are free of it).
      for (Id v : loop)
      {
        for (Id t : model.mesh.vertexTets(v))
        {
          bool onPatch = false;
          for (int i = 0; i < 4 && !onPatch; ++i)
          {
            const Id g = skeleton.patchOfFace[model.mesh.tetFace(t, i)];
            onPatch = g != InvalidId && !psi.isBoundaryFace(g);
          }
          if (forbidden[t] == 2 && onPatch)
          {
            tight.push_back(t);
          }
        }
      }
    }
    if (tight.empty() || round == MaxRefinementRounds || splitAtCentroids(model, tight) == 0)
    {
      return {};
    }
    region.reset(); // mesh-sized buffers
    error = buildSkeleton(model, psi, skeleton);
    if (!error.empty())
    {
      return error;
    }
  }
}

/// Builds the patch of template face f and adds it to the model and the skeleton. The strict
/// rule first; when it leaves no room (along the surface every tet off the curve's fans touches
/// a boundary patch), the relaxed one, whose patch is then refused if it touches another curve or
/// patch off the loop.
/// Edges to split so that the loop's vertex stars form a tube: consecutive stars meet exactly in
/// the ring of their loop edge and other stars do not meet at all. constructPatch sweeps the loop
/// star by star (PatchConstruction.h); a vertex w joined to two loop vertices otherwise (a chord
/// between loop vertices, an "empty triangle" (a, b, w) that is no face, or w next to two loop
/// vertices far apart along the loop) makes the later star touch the region at w, away from the
/// part it is entered by, and the ball rule refuses it. Splitting the spoke (loop vertex, w) at
/// its midpoint removes that contact without creating another: the midpoint is joined only to the
/// spoke's ring. Per vertex w, the longest run of consecutive loop vertices whose loop edges all
/// have w in their ring is kept; the spokes to the other loop vertices are split.
std::vector<EdgeVertices> loopContactsToSplit(const TetMesh& mesh, const std::vector<Id>& loop)
{
  const std::size_t n = loop.size();
  std::map<Id, std::size_t> position;
  for (std::size_t p = 0; p < n; ++p)
  {
    position[loop[p]] = p;
  }
  std::vector<EdgeVertices> split;
  std::map<Id, std::vector<std::size_t>> loopNeighbours; // w off the loop -> positions
  for (std::size_t p = 0; p < n; ++p)
  {
    for (Id e : mesh.vertexEdges(loop[p]))
    {
      const Id w = mesh.otherVertex(e, loop[p]);
      const auto it = position.find(w);
      if (it == position.end())
      {
        loopNeighbours[w].push_back(p);
      }
      else if (p < it->second && it->second != p + 1 && !(p == 0 && it->second == n - 1))
      {
        split.push_back({ loop[p], w }); // a chord
      }
    }
  }
  for (auto& [w, positions] : loopNeighbours)
  {
    if (positions.size() < 2)
    {
      continue;
    }
    std::sort(positions.begin(), positions.end());
    // Runs of consecutive positions joined through faces (loop[q], loop[q + 1], w), cyclically.
    const std::size_t k = positions.size();
    const auto joined = [&](std::size_t a, std::size_t b) {
      return (positions[b] == (positions[a] + 1) % n) && mesh.findFace(loop[positions[a]], loop[positions[b]], w) != InvalidId;
    };
    std::size_t bestStart = 0, bestLength = 0;
    for (std::size_t start = 0; start < k; ++start)
    {
      if (k > 1 && joined((start + k - 1) % k, start) && bestLength > 0)
      {
        continue; // not the start of a run (unless every position is joined)
      }
      std::size_t length = 1;
      while (length < k && joined((start + length - 1) % k, (start + length) % k))
      {
        ++length;
      }
      if (length > bestLength)
      {
        bestStart = start;
        bestLength = length;
      }
    }
    for (std::size_t m = bestLength; m < k; ++m)
    {
      split.push_back({ loop[positions[(bestStart + m) % k]], w });
    }
  }
  return split;
}

/// How often the loop's neighbourhood is refined into a tube before f is tried as it is.
constexpr int MaxTubeRounds = 3;

/// Makes the loop of f a tube (loopContactsToSplit), in bounded rounds; the skeleton lookups are
/// rebuilt after any split. Returns an error or "".
std::string refineAroundLoop(ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region, Id f, ConstructionProfile& profile)
{
  const ProfiledRefinement tally(model.mesh, profile.tetsLoopTubes, profile.refineSeconds);
  for (int round = 0; round < MaxTubeRounds; ++round)
  {
    const std::vector<EdgeVertices> contacts = loopContactsToSplit(model.mesh, faceLoop(psi, skeleton, f));
    if (contacts.empty() || splitSkeletonEdges(model, contacts) == 0)
    {
      return {};
    }
    region.reset();
    std::string rebuilt = buildSkeleton(model, psi, skeleton);
    rebuilt = rebuilt.empty() ? collectCurvePaths(model, psi, skeleton) : rebuilt;
    if (!rebuilt.empty())
    {
      return describeTemplateFace(psi, f) + ": " + rebuilt;
    }
  }
  return {};
}

/// Which ways of building a patch one attempt tries, in this order: the least-area cut, the
/// least-area span, growing and peeling.
enum class PatchMethods
{
  CutOrSpan,
  CutSpanOrGrow,
  GrowOnly ///< the cut and span already failed on this very mesh
};

/// How many built patches the last construction may take out of later spans' way
/// (spanWithoutAPatch): each is built again later, so the bound keeps the front advancing.
constexpr int MaxPatchesTakenOut = 8;

/// The construction's record of the patches taken out (spanWithoutAPatch).
struct PatchesTakenOut
{
  int left = 0; ///< how many more may be taken out (ConstructionSettings::patchesToTakeOut)
  /// Per template face: its patch is not taken out, because it was built by taking out another
  /// (two faces could otherwise take each other out until the bound) or rebuilt so as not to
  /// enclose an anchor (built again, it would likely enclose it again).
  std::vector<char> pinned;
};

std::string attemptPatch(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  PatchMethods methods,
  PatchResult& patch,
  ConstructionProfile& profile,
  PatchesTakenOut& takenOut);

/// How often the stars at loop edges that could not be closed are refined before f is given up.
constexpr int MaxClosingRefinements = 2;

/// Builds the patch of template face f (attemptPatch): cut or span first; where both fail, the
/// skeleton is made full everywhere and f is tried again, now also grown (when allowGrowth). When
/// the grown region could not close some loop edges, the tets of their end vertices' stars are
/// split at their centroids, which subdivides those vertices' links (the room a closing needs
/// there), and f is tried again.
/// Growing comes only after the full skeleton because it is the slow way and, measured, the one
/// that is not needed: on the hand (21 anchors) nine faces failed their first cut and span, each
/// grew in vain for seconds (13 s in all), and each was then spanned or cut on the full skeleton;
/// no benchmark case has a grown patch.
std::string buildPatch(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  bool allowGrowth,
  int closingRefinements,
  Id& patchesCut,
  Id& patchesSpanned,
  ConstructionProfile& profile,
  PatchesTakenOut& takenOut)
{
  bool everywhere = false;
  PatchMethods methods = PatchMethods::CutOrSpan;
  for (int round = 0;; ++round)
  {
    PatchResult patch;
    const std::string error =
      attemptPatch(model, psi, skeleton, region, f, methods, patch, profile, takenOut);
    if (error.empty() && patch.stats.growthStrategy == CutStrategy)
    {
      ++patchesCut;
    }
    if (error.empty() && patch.stats.growthStrategy == SpanStrategy)
    {
      ++patchesSpanned;
    }
    if (!error.empty() && !everywhere)
    {
      // The skeleton is full only near the loops built so far; a patch that found no room may
      // need it elsewhere (between two patches far from its loop): once everywhere, then again.
      everywhere = true;
      const Id before = model.mesh.numberOfTets();
      const std::string fatal = keepSkeletonFull(model, psi, skeleton, region, profile);
      if (!fatal.empty())
      {
        return describeTemplateFace(psi, f) + ": " + fatal;
      }
      // makeSkeletonFull only splits, so an unchanged tet count is an unchanged mesh, where the
      // same cut and span would fail again.
      const bool meshChanged = model.mesh.numberOfTets() != before;
      if (!meshChanged && !allowGrowth)
      {
        return error;
      }
      methods = !allowGrowth ? PatchMethods::CutOrSpan
        : meshChanged        ? PatchMethods::CutSpanOrGrow
                             : PatchMethods::GrowOnly;
      --round;
      continue;
    }
    if (error.empty() || patch.uncoveredLoopEdges.empty() || round >= closingRefinements)
    {
      return error;
    }
    // Whole stars: restricting the split to the ring tets and their neighbours (tried) does
    // not give the closing room; whole stars grow threefold per round, hence the low bound.
    std::vector<Id> stars;
    for (const EdgeVertices& ends : patch.uncoveredEnds)
    {
      for (Id v : ends)
      {
        stars.insert(stars.end(), model.mesh.vertexTets(v).begin(), model.mesh.vertexTets(v).end());
      }
    }
    const ProfiledRefinement tally(model.mesh, profile.tetsClosing, profile.refineSeconds);
    if (splitAtCentroids(model, stars) == 0)
    {
      return error;
    }
    region.reset();
    methods = PatchMethods::CutSpanOrGrow; // a new mesh near the loop
    const std::string rebuilt = buildSkeleton(model, psi, skeleton);
    if (!rebuilt.empty())
    {
      return describeTemplateFace(psi, f) + ": " + rebuilt;
    }
  }
}

/// How often the room around a span that touched itself is refined before the face is grown.
constexpr int MaxPinchRounds = 3;

/// The least-area span of f's loop (PatchSpan.h). Where it touches itself it passes twice through
/// a one-vertex gap between obstacles: the edges from the skeleton vertices next to the pinch to
/// free vertices are split at their midpoints (which narrows the faces the skeleton forbids, so
/// the gap widens) and it is tried again, at most MaxPinchRounds times. `patch` is the last span;
/// a non-empty return is a fatal error (the skeleton could not be rebuilt).
std::string spanWithRoom(ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region, Id f, const std::vector<Id>& loop, PatchResult& patch, bool& meshChanged,
  ConstructionProfile& profile)
{
  for (int round = 0;; ++round)
  {
    std::vector<CutFace> classes;
    const std::string unusable = patchFaceClasses(model, psi, skeleton, f, loop, classes);
    if (!unusable.empty())
    {
      patch = PatchResult{};
      patch.error = unusable;
      return {};
    }
    Stopwatch spanning;
    patch = spanPatch(model.mesh, loop, classes);
    profile.spanSeconds += spanning.seconds();
    if (patch.ok() && !foreignContacts(model.mesh, skeleton, loop, patch.faces).empty())
    {
      patch.error = "the least-area span touches another curve or patch";
      patch.faces.clear();
    }
    if (patch.ok() || patch.pinchVertices.empty() || round == MaxPinchRounds)
    {
      return {};
    }
    std::vector<Id> room;
    for (Id v : patch.pinchVertices)
    {
      for (Id e : model.mesh.vertexEdges(v))
      {
        const Id u = model.mesh.otherVertex(e, v);
        if (skeleton.vertexOnSkeleton[u])
        {
          room.push_back(u);
        }
      }
    }
    std::sort(room.begin(), room.end());
    room.erase(std::unique(room.begin(), room.end()), room.end());
    const ProfiledRefinement tally(model.mesh, profile.tetsSpanRoom, profile.refineSeconds);
    if (splitFreeEdgesAt(model, skeleton, room) == 0)
    {
      return {};
    }
    meshChanged = true;
    region.reset();
    std::string rebuilt = buildSkeleton(model, psi, skeleton);
    rebuilt = rebuilt.empty() ? collectCurvePaths(model, psi, skeleton) : rebuilt;
    if (!rebuilt.empty())
    {
      return rebuilt;
    }
  }
}

/// f's least-area span on the skeleton as it is now (after a curve or patch was taken out): its
/// face classes again, then the span. `error` is set when the classes cannot be told.
PatchResult spanOnSkeleton(const ModelComplex& model,
  const TemplateComplex& psi,
  const Skeleton& skeleton,
  Id f,
  const std::vector<Id>& loop,
  ConstructionProfile& profile,
  std::string& error)
{
  std::vector<CutFace> classes;
  error = patchFaceClasses(model, psi, skeleton, f, loop, classes);
  if (!error.empty())
  {
    return {};
  }
  const Stopwatch spanning;
  PatchResult span = spanPatch(model.mesh, loop, classes);
  profile.spanSeconds += spanning.seconds();
  return span;
}

/// Per point: 1 on one of `faces` or an edge away from one (where a rejected span ran).
std::vector<char> pointsOnOrNextTo(const TetMesh& mesh, const std::vector<Id>& faces)
{
  std::vector<char> near(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id face : faces)
  {
    for (Id v : mesh.faceVertices(face))
    {
      near[v] = 1;
      for (Id e : mesh.vertexEdges(v))
      {
        near[mesh.otherVertex(e, v)] = 1;
      }
    }
  }
  return near;
}

/// How many curves near a failed span are taken out, one at a time, before the span is given up
/// (spanWithoutACurve).
constexpr int MaxCurvesToMove = 3;

/// Where f's least-area span fails (no disk: a handle; or no surface at all avoids the faces it
/// may not use), a curve traced earlier may run through where the patch must be: a curve through
/// the loop leaves no surface, one the span wraps gives a handle. Curves traced before the
/// patches (the CurveTracer filter's order, and the fallback order) are often in the way of later
/// patches: on the sphere with 12, 16 and 24 anchors and the eight with 48, every curve traced
/// first, the construction failed so in both coarsening schedules. A curve with no built patch
/// around it can still be moved: it is taken out and f spanned again. When that is a disk the
/// patch is kept; when it only touches itself, the curve stays out and the span gets room as any
/// span does (spanWithRoom). The curve is traced again before its cell's next patch
/// (traceCurvesOfCell), around the patches built by then. Candidates: the interior curves off f's
/// loop with no built patch, with a point on or next to the rejected span (most such points
/// first), or, where there was no span, in the loop's box (nearest its centroid first: a least-area
/// surface lies in the convex hull of its boundary); at most MaxCurvesToMove tried, each alone.
/// (Keeping out every curve whose removal raised the span's Euler characteristic, so that a span
/// with two handles could lose both, was tried: with every curve traced first the eight with 48
/// anchors ended at 283k tets instead of 261k and the sphere with 16 at 112k instead of 63k, the
/// others the same.) Returns
/// a fatal error (the skeleton could not be rebuilt), else empty; `patch` is f's span when it is
/// ok, and `meshChanged` is set when the room refined the mesh.
std::string spanWithoutACurve(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  const std::vector<Id>& loop,
  PatchResult& patch,
  bool& meshChanged,
  ConstructionProfile& profile)
{
  if (patch.ok() || !patch.pinchVertices.empty())
  {
    return {};
  }
  const TetMesh& mesh = model.mesh;
  // Where the span was found, the points on or next to it; where none was (no chain avoids the
  // obstacles: a curve through the loop leaves none), those in the loop's box, nearest its
  // centroid first (a least-area surface lies in the convex hull of its boundary).
  std::vector<double> weight(static_cast<std::size_t>(mesh.numberOfPoints()), 0.0);
  if (!patch.rejectedFaces.empty())
  {
    const std::vector<char> nearSpan = pointsOnOrNextTo(mesh, patch.rejectedFaces);
    std::copy(nearSpan.begin(), nearSpan.end(), weight.begin());
  }
  else
  {
    Vec3 low, high, centroid{ 0, 0, 0 };
    loopBox(mesh, loop, low, high);
    for (Id v : loop)
    {
      centroid = centroid + (1.0 / static_cast<double>(loop.size())) * mesh.point(v);
    }
    const double size = std::max(distance(low, high), 1e-300);
    for (Id v = 0; v < mesh.numberOfPoints(); ++v)
    {
      const Vec3& p = mesh.point(v);
      const bool inBox = p[0] >= low[0] && p[0] <= high[0] && p[1] >= low[1] && p[1] <= high[1] &&
                         p[2] >= low[2] && p[2] <= high[2];
      weight[v] = inBox ? 1.0 - distance(p, centroid) / size : 0.0; // in (0, 1]: nearer weighs more
    }
  }
  std::map<Id, double> score; // template edge -> the weight of its curve's points
  const std::array<std::pair<Id, bool>, 3> own = loopEdges(psi, f);
  for (const LabeledEdge& edge : model.curveEdges)
  {
    const Id e = edge.domain;
    const bool movable =
      !psi.isBoundaryEdge(e) &&
      std::none_of(
        own.begin(), own.end(), [&](const std::pair<Id, bool>& o) { return o.first == e; }) &&
      std::none_of(psi.EdgeFaces[e].begin(),
        psi.EdgeFaces[e].end(),
        [&](Id g) { return skeleton.faceBuilt[g] != 0; });
    if (movable)
    {
      // Next to a rejected span: how many of the curve's points are; else its point nearest the
      // loop's centroid.
      const double w0 = weight[edge.vertices[0]], w1 = weight[edge.vertices[1]];
      score[e] =
        patch.rejectedFaces.empty() ? std::max(score[e], std::max(w0, w1)) : score[e] + w0 + w1;
    }
  }
  std::vector<std::pair<double, Id>> candidates; // (-score, edge)
  for (const auto& [e, points] : score)
  {
    if (points > 0)
    {
      candidates.push_back({ -points, e });
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.resize(std::min<std::size_t>(candidates.size(), MaxCurvesToMove));
  const std::string firstError = patch.error;
  for (const auto& [negativeScore, e] : candidates)
  {
    (void)negativeScore;
    std::vector<LabeledEdge> kept;
    for (const LabeledEdge& edge : model.curveEdges)
    {
      if (edge.domain != e)
      {
        kept.push_back(edge);
      }
    }
    std::vector<LabeledEdge> all = std::move(model.curveEdges);
    model.curveEdges = std::move(kept);   // the mesh stays, so the PatchRegion's buffers too
    skeleton.meshEdgeOfCurveEdge.clear(); // a guess per entry: the entries moved
    std::string error = buildSkeleton(model, psi, skeleton);
    error = error.empty() ? collectCurvePaths(model, psi, skeleton) : error;
    PatchResult moved =
      error.empty() ? spanOnSkeleton(model, psi, skeleton, f, loop, profile, error) : PatchResult{};
    if (error.empty() && moved.ok() && foreignContacts(mesh, skeleton, loop, moved.faces).empty())
    {
      patch = std::move(moved);
      ++profile.curvesMoved;
      return {};
    }
    const auto putBack = [&]()
    {
      model.curveEdges = std::move(all);
      skeleton.meshEdgeOfCurveEdge.clear();
      std::string rebuilt = buildSkeleton(model, psi, skeleton);
      return rebuilt.empty() ? collectCurvePaths(model, psi, skeleton) : rebuilt;
    };
    if (error.empty() && !moved.pinchVertices.empty())
    {
      // Without the curve the span only touches itself: the curve stays out, and the span gets
      // the room it needs there as any span does (spanWithRoom, which may refine the mesh).
      const std::string fatal =
        spanWithRoom(model, psi, skeleton, region, f, loop, patch, meshChanged, profile);
      if (!fatal.empty() || patch.ok() || meshChanged)
      {
        // Where the mesh was refined the curve's edges may be split: it stays out either way
        // and is traced again with its cell.
        profile.curvesMoved += fatal.empty() ? 1 : 0;
        return fatal;
      }
      patch.error = firstError;
      return putBack(); // nothing changed but the skeleton: as it was
    }
    error = putBack();
    if (!error.empty())
    {
      return error; // cannot happen: the skeleton as it was
    }
  }
  patch.error = firstError;
  return {};
}

/// How many built patches near a span with a handle are taken out, one at a time, before the span
/// is given up (spanWithoutAPatch).
constexpr int MaxPatchesToTryOut = 2;

/// Where f's least-area span has a handle and no curve could be moved (spanWithoutACurve), a
/// patch built earlier may be in the way: the region left between f's loop and the patches of
/// f's cells is no ball, so every surface spanning the loop there wraps around something. On
/// the hand's random seed 6 (30 anchors) face 136's span had a handle (Euler -1) with every
/// curve near it in built patches, and the construction failed in all three attempts; without
/// patch 135, one of the faces of 136's cells, the span is a disk, 135 is built again later
/// around it, and the model passes the oracle (benchmark). Candidates: the built interior patches
/// of f's cells other than f, most faces on or next to the rejected span first, not pinned (built
/// by taking out another, or rebuilt for an anchor: PatchesTakenOut); at most MaxPatchesToTryOut
/// tried, each alone, and ConstructionSettings::patchesToTakeOut taken out per construction (none
/// where that is 0: then only the chance is counted, ConstructionProfile::patchTakeOutChances).
/// The patch taken out becomes a missing face again, and f's new patch is pinned. Returns a fatal
/// error (the skeleton could not be rebuilt), else empty; `patch` is f's span when it is ok.
std::string spanWithoutAPatch(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  Id f,
  const std::vector<Id>& loop,
  PatchResult& patch,
  ConstructionProfile& profile,
  PatchesTakenOut& takenOut)
{
  if (patch.ok() || !patch.pinchVertices.empty() || patch.rejectedFaces.empty())
  {
    return {};
  }
  const TetMesh& mesh = model.mesh;
  const FaceSetTopology rejected = analyzeFaceSet(mesh, patch.rejectedFaces);
  if (rejected.components != 1 || rejected.boundaryLoops != 1 ||
      rejected.eulerCharacteristic() >= 1)
  {
    return {}; // no handle: other pieces, or another boundary
  }
  const std::vector<char> nearSpan = pointsOnOrNextTo(mesh, patch.rejectedFaces);
  std::vector<char> removable(psi.faces.size(), 0);
  for (Id c : psi.FaceCells[f])
  {
    for (Id g : psi.cellFaces[c])
    {
      removable[g] =
        g != f && !psi.isBoundaryFace(g) && skeleton.faceBuilt[g] && !takenOut.pinned[g];
    }
  }
  std::map<Id, Id> facesNear; // template face -> its patch faces on or next to the span
  for (const LabeledFace& face : model.patchFaces)
  {
    const Triangle& v = face.vertices;
    if (removable[face.domain] && (nearSpan[v[0]] || nearSpan[v[1]] || nearSpan[v[2]]))
    {
      ++facesNear[face.domain];
    }
  }
  std::vector<std::pair<Id, Id>> candidates; // (-faces near, template face)
  for (const auto& [g, count] : facesNear)
  {
    candidates.push_back({ -count, g });
  }
  if (takenOut.left <= 0)
  {
    // Counted where none may be taken out: a construction that had no such chance would only be
    // repeated by the attempt that takes patches out (decomposeVolume skips it then).
    profile.patchTakeOutChances += candidates.empty() ? 0 : 1;
    return {};
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.resize(std::min<std::size_t>(candidates.size(), MaxPatchesToTryOut));
  const std::string firstError = patch.error;
  for (const auto& [negativeCount, g] : candidates)
  {
    (void)negativeCount;
    // model.patchFaces and skeleton.meshFaceOfPatchFace are parallel lists (the second a guess
    // per entry): both lose g's entries.
    std::vector<LabeledFace> allFaces = model.patchFaces;
    std::vector<Id> allGuesses = skeleton.meshFaceOfPatchFace;
    allGuesses.resize(allFaces.size(), InvalidId);
    std::vector<LabeledFace> keptFaces;
    std::vector<Id> keptGuesses;
    for (std::size_t k = 0; k < allFaces.size(); ++k)
    {
      if (allFaces[k].domain != g)
      {
        keptFaces.push_back(allFaces[k]);
        keptGuesses.push_back(allGuesses[k]);
      }
    }
    model.patchFaces = std::move(keptFaces);
    skeleton.meshFaceOfPatchFace = std::move(keptGuesses);
    std::string error = buildSkeleton(model, psi, skeleton);
    PatchResult without =
      error.empty() ? spanOnSkeleton(model, psi, skeleton, f, loop, profile, error) : PatchResult{};
    if (error.empty() && without.ok() &&
        foreignContacts(mesh, skeleton, loop, without.faces).empty())
    {
      patch = std::move(without);
      --takenOut.left;
      takenOut.pinned[f] = 1;
      ++profile.patchesTakenOut;
      return {};
    }
    model.patchFaces = std::move(allFaces);
    skeleton.meshFaceOfPatchFace = std::move(allGuesses);
    error = buildSkeleton(model, psi, skeleton);
    if (!error.empty())
    {
      return error; // cannot happen: the skeleton as it was
    }
  }
  patch.error = firstError;
  return {};
}

std::string attemptPatch(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  PatchMethods methods,
  PatchResult& patch,
  ConstructionProfile& profile,
  PatchesTakenOut& takenOut)
{
  {
    const std::string error = keepSkeletonFull(model, psi, skeleton, region, profile, pointsNearLoop(model.mesh, faceLoop(psi, skeleton, f)));
    if (!error.empty())
    {
      return describeTemplateFace(psi, f) + ": " + error;
    }
  }
  {
    const std::string error = refineAroundLoop(model, psi, skeleton, region, f, profile);
    if (!error.empty())
    {
      return error;
    }
  }
  const std::vector<Id> loop = faceLoop(psi, skeleton, f); // splitting tets keeps every vertex
  for (ObstacleRule rule : { ObstacleRule::TouchesSkeleton, ObstacleRule::MeetsSkeleton })
  {
    // Contacts: skeleton vertices off the loop that a patch under this rule touched. They are
    // banned (their tets forbidden) in the next round, after splitting their edges to free
    // vertices so that the room next to them stays connected.
    std::vector<Id> banned;
    for (int round = 0; round <= MaxContactRounds; ++round)
    {
      std::vector<char> forbidden;
      const std::string error = prepareRoom(model, psi, skeleton, f, loop, rule, region, forbidden, profile);
      if (!error.empty())
      {
        return describeTemplateFace(psi, f) + ": " + error;
      }
      for (Id v : banned)
      {
        for (Id t : model.mesh.vertexTets(v))
        {
          forbidden[t] = 1;
        }
      }
      region = region ? std::move(region) : std::make_unique<PatchRegion>(model.mesh);
      PatchOptions options;
      options.leastSurfaceWhenBothSides = true; // its surface vertices are contacts, banned next round
      patch = PatchResult{};
      if (rule == ObstacleRule::TouchesSkeleton && round == 0 && methods != PatchMethods::GrowOnly)
      {
        // Where both sides of every loop edge are known, the least-area cut first (PatchCut.h).
        PatchCutInput input;
        const std::string unusable = patchCutInput(model, psi, skeleton, f, loop, input);
        Stopwatch cutting;
        patch = unusable.empty() ? cutPatch(model.mesh, loop, input) : PatchResult{};
        profile.cutSeconds += cutting.seconds();
        patch.error = unusable.empty() ? patch.error : unusable;
        if (patch.ok() && foreignContacts(model.mesh, skeleton, loop, patch.faces).empty())
        {
          break;
        }
        // Where the sides are not known (or the cut failed): the least-area span (PatchSpan.h).
        bool meshChanged = false;
        const std::string fatal = spanWithRoom(model, psi, skeleton, region, f, loop, patch, meshChanged, profile);
        if (!fatal.empty())
        {
          return describeTemplateFace(psi, f) + ": " + fatal;
        }
        if (!patch.ok())
        {
          const std::string moveFatal =
            spanWithoutACurve(model, psi, skeleton, region, f, loop, patch, meshChanged, profile);
          if (!moveFatal.empty())
          {
            return describeTemplateFace(psi, f) + ": " + moveFatal;
          }
        }
        if (!patch.ok())
        {
          const std::string removeFatal =
            spanWithoutAPatch(model, psi, skeleton, f, loop, patch, profile, takenOut);
          if (!removeFatal.empty())
          {
            return describeTemplateFace(psi, f) + ": " + removeFatal;
          }
        }
        if (patch.ok())
        {
          break;
        }
        if (methods == PatchMethods::CutOrSpan)
        {
          return describeTemplateFace(psi, f) + ": " + patch.error;
        }
        if (meshChanged)
        {
          const std::string error = prepareRoom(model, psi, skeleton, f, loop, rule, region, forbidden, profile);
          if (!error.empty())
          {
            return describeTemplateFace(psi, f) + ": " + error;
          }
          region = region ? std::move(region) : std::make_unique<PatchRegion>(model.mesh);
        }
      }
      Stopwatch growing;
      patch = constructPatch(model, loop, forbidden, options, *region);
      profile.growSeconds += growing.seconds();
      for (Id e : patch.uncoveredLoopEdges)
      {
        patch.uncoveredEnds.push_back(model.mesh.edgeVertices(e));
      }
      const std::vector<Id> contacts = patch.ok() ? foreignContacts(model.mesh, skeleton, loop, patch.faces) : std::vector<Id>{};
      if (!contacts.empty())
      {
        patch.error = "the patch touches another curve or patch at vertex " + std::to_string(contacts.front()) +
                      (contacts.size() > 1 ? " (and " + std::to_string(contacts.size() - 1) + " more)" : "");
      }
      if (!patch.ok() && !contacts.empty() && rule != ObstacleRule::TouchesSkeleton && round < MaxContactRounds)
      {
        banned.insert(banned.end(), contacts.begin(), contacts.end());
        const ProfiledRefinement tally(model.mesh, profile.tetsContactRoom, profile.refineSeconds);
        if (splitFreeEdgesAt(model, skeleton, contacts) > 0)
        {
          region.reset();
          std::string rebuilt = buildSkeleton(model, psi, skeleton);
          rebuilt = rebuilt.empty() ? collectCurvePaths(model, psi, skeleton) : rebuilt;
          if (!rebuilt.empty())
          {
            return describeTemplateFace(psi, f) + ": " + rebuilt;
          }
        }
        continue;
      }
      break;
    }
    if (patch.ok())
    {
      break;
    }
  }
  if (!patch.ok())
  {
    return describeTemplateFace(psi, f) + ": " + patch.error;
  }
  addPatch(model, f, patch.faces, skeleton);
  return {};
}

/// Curves of face f's loop with no built patch around them yet (f would be their first patch, so
/// its sides are not known and it cannot be cut: PatchCutSetup.h).
int openCurves(const TemplateComplex& psi, const Skeleton& skeleton, Id f)
{
  int open = 0;
  for (const auto& [e, backwards] : loopEdges(psi, f))
  {
    (void)backwards;
    const std::vector<Id>& around = psi.EdgeFaces[e];
    open += std::none_of(around.begin(), around.end(), [&](Id g) { return skeleton.faceBuilt[g] != 0; }) ? 1 : 0;
  }
  return open;
}

/// The next face of the advancing front, with its cell: a missing face, not skipped, of a cell
/// that has a built face - the cell with most faces built first (the paper's order), then the face
/// with fewest open curves (a face all of whose curves have patches is cut, not spanned or grown),
/// then the lowest ids. {InvalidId, InvalidId} when there is none.
std::pair<Id, Id> nextFrontFace(const TemplateComplex& psi, const Skeleton& skeleton, const std::vector<char>& skip)
{
  std::pair<Id, Id> best{ InvalidId, InvalidId };
  std::tuple<std::size_t, int> bestKey{ 0, 0 };
  for (Id c = 0; c < static_cast<Id>(psi.cellFaces.size()); ++c)
  {
    const std::vector<Id>& faces = psi.cellFaces[c];
    const auto built = static_cast<std::size_t>(
      std::count_if(faces.begin(), faces.end(), [&](Id g) { return skeleton.faceBuilt[g] != 0; }));
    for (Id g : built > 0 ? faces : std::vector<Id>{})
    {
      const std::tuple<std::size_t, int> key{ built, -openCurves(psi, skeleton, g) };
      if (!skeleton.faceBuilt[g] && !skip[g] && (best.first == InvalidId || key > bestKey))
      {
        best = { c, g };
        bestKey = key;
      }
    }
  }
  return best;
}

std::string describeCell(const TemplateComplex& psi, Id c)
{
  std::string anchors;
  for (Id a : psi.cellAnchors[c])
  {
    anchors += (anchors.empty() ? "" : ",") + std::to_string(a);
  }
  return "cell " + std::to_string(c) + " (anchors " + anchors + ")";
}

/// How many other faces of the front are tried after a face could not be built, before the
/// construction stops with the first failure. Another face built first can give the failed one
/// patches around all its curves (then it is cut) or room (then it is spanned).
constexpr int MaxAlternatives = 3;
/// How many faces may be grown without success in one construction; after that a face is only cut
/// or spanned, which costs well under a second where growing that fails costs seconds to minutes
/// (measured: the larger sphere's face 21, retried with closing refinements after every later
/// success, took the mesh from 28k to 493k tets and one attempt 639 s).
constexpr int MaxFailedGrowths = 3;
/// The patch construction stops when its refinements (room next to curves and patches, closing and
/// pinch refinements, the curves' virtual-edge splits) have taken the mesh over MaxTetGrowth times
/// the tets it started with, and over MinTetBound (after a patch and its coarsening between
/// patches). Measured with the coarsening between patches (benchmark, 2026-12-24, the most tets
/// after a patch and its coarsening, ConstructionProfile::largestKeptTets): the constructions that
/// succeeded ended at most at 1.27M tets (the hand's random seed 7 base, 23.6 times its 54k start),
/// then 0.81M (seed 7 copy) and 0.68M (homer's seed 6 copy); the genus-2 eight with 48 anchors at
/// 183k, 15.5 times its 12k (its curves and patches crowd a coarse mesh: hence a floor, not a
/// factor alone). The one that fails there, homer's seed 8, passes 1.4M tets at its 44th patch
/// and grows on to over 3M (4.2M before a coarsening); with the floor at 3M (until 2026-12-24) its
/// first attempt took minutes. 2M keeps 1.6 times the largest success. Without the coarsening
/// between patches (coarsenGrowth 0) the floor stays 3M: the largest success measured that way
/// ended at 2.08M (the hand's seed 8 bent copy, 2026-12-22).
constexpr Id MaxTetGrowth = 8;
constexpr Id MinTetBound = 2000000;
constexpr Id MinTetBoundUncoarsened = 3000000;

/// Traces the interior curves of cell c's faces that have none yet (traceInteriorCurves:
/// shortest first, so that long ones route around short ones), as the paper does for a C-poly
/// before its patches (section 3.2): after the patches built so far, which a curve cannot pass
/// through (the tracer's free-vertex rule), so it stays on the side of the front where c is.
std::string traceCurvesOfCell(ModelComplex& model, const TemplateComplex& psi, Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region, Id c, VolumeDecompositionResult& result)
{
  std::vector<Id> untraced;
  for (Id f : psi.cellFaces[c])
  {
    for (const auto& [e, backwards] : loopEdges(psi, f))
    {
      (void)backwards;
      if (skeleton.curvePaths[e].empty())
      {
        untraced.push_back(e);
      }
    }
  }
  if (untraced.empty())
  {
    return {};
  }
  Stopwatch tracing;
  const CurveTracingResult traced = traceInteriorCurves(model, psi, untraced);
  result.curvesTraced += traced.curvesTraced;
  result.newPoints += static_cast<Id>(traced.newPoints.size());
  std::string error = traced.error;
  region.reset();
  error = error.empty() ? buildSkeleton(model, psi, skeleton) : error;
  error = error.empty() ? collectCurvePaths(model, psi, skeleton) : error;
  result.curveSeconds += tracing.seconds();
  return error.empty() ? error : describeCell(psi, c) + ": " + error;
}

/// What one construction attempt takes from VolumeDecompositionOptions: when buildInteriorPatches
/// coarsens (coarsenGrowth, or retryGrowth in the third attempt) and the caller's tet bound.
struct ConstructionSettings
{
  double growth = 0;          ///< 0: never
  Id firstRemovablePoint = 0; ///< the input's points stay
  Id maxTets = 0;             ///< VolumeDecompositionOptions::maxTets
  int patchesToTakeOut = 0;   ///< at most this many patches taken out (spanWithoutAPatch)
  int betweenPatchSmoothingRounds = 0; ///< VolumeDecompositionOptions::betweenPatchSmoothingRounds
};

/// One coarsening between patches (FreeVertexCoarsening.h, on a model without C-poly ids), then
/// the skeleton from scratch: the points and faces are renumbered, so the last build's ids are no
/// guess at all.
/// `keepAbortable` is asked between the coarsening's passes (a pass over 3M tets takes seconds).
std::string coarsenBetweenPatches(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  const ConstructionSettings& settings,
  ConstructionProfile& profile,
  CoarseningRecord& coarsened,
  const ProgressCallback& keepAbortable)
{
  Stopwatch stopwatch;
  // Rebuilt from scratch afterwards: freed first, as the coarsening is the stage's memory peak.
  region.reset();
  skeleton = Skeleton();
  FreeVertexCoarseningOptions options;
  options.firstRemovablePoint = settings.firstRemovablePoint;
  options.previous = std::move(coarsened);
  options.smoothingRounds = settings.betweenPatchSmoothingRounds;
  FreeVertexCoarseningResult result = coarsenFreeVertices(model, options, keepAbortable);
  coarsened = std::move(result.record); // what the next coarsening need not try again
  if (!result.error.empty())
  {
    return result.error;
  }
  ++profile.coarsenings;
  profile.tetsCoarsenedAway += result.tetsBefore - result.tetsAfter;
  std::string error = buildSkeleton(model, psi, skeleton);
  error = error.empty() ? collectCurvePaths(model, psi, skeleton) : error;
  profile.coarsenSeconds += stopwatch.seconds();
  return error;
}

/// Layers of the grown solid beyond the ring around the enclosed anchors (NonBlocking.h): the
/// new patch keeps that far from their free neighbours.
constexpr int ExclusionLayers = 2;

/// Where the first of f's patch faces starts in model.patchFaces: f's patch is the list's tail
/// (attemptPatch appends it). InvalidId when some face after it is another's.
Id firstFaceOfLastPatch(const ModelComplex& model, Id f)
{
  std::size_t first = model.patchFaces.size();
  while (first > 0 && model.patchFaces[first - 1].domain == f)
  {
    --first;
  }
  const bool others = std::any_of(model.patchFaces.begin(),
    model.patchFaces.begin() + static_cast<std::ptrdiff_t>(first),
    [&](const LabeledFace& face) { return face.domain == f; });
  return first == model.patchFaces.size() || others ? InvalidId : static_cast<Id>(first);
}

/// A closed cell of face f (its last patch just built) that encloses anchors it has no corner at.
struct Enclosure
{
  Id cell = InvalidId;      ///< InvalidId: none
  std::vector<char> inside; ///< per tet: the cell's (closedCellTets)
  std::vector<Id> anchors;  ///< the enclosed anchors' points (enclosedForeignAnchors)
  Id firstFace = InvalidId; ///< where f's patch starts in model.patchFaces
  std::string error;        ///< the cell's tets could not be told (not an enclosure)
};

/// The first closed cell of f that encloses a foreign anchor; every closed cell of f is checked.
Enclosure findEnclosure(const ModelComplex& model,
  const TemplateComplex& psi,
  const Skeleton& skeleton,
  Id f)
{
  Enclosure found;
  for (Id c : psi.FaceCells[f])
  {
    const std::vector<Id>& faces = psi.cellFaces[c];
    if (!std::all_of(faces.begin(), faces.end(), [&](Id g) { return skeleton.faceBuilt[g] != 0; }))
    {
      continue;
    }
    found.firstFace = firstFaceOfLastPatch(model, f);
    if (found.firstFace == InvalidId)
    {
      found.error = describeTemplateFace(psi, f) + ": its patch is not the last one built";
      return found;
    }
    found.inside =
      closedCellTets(model.mesh, psi, skeleton, c, skeleton.meshFaceOfPatchFace[found.firstFace]);
    if (found.inside.empty())
    {
      found.error = describeCell(psi, c) + ": its patches do not close it";
      return found;
    }
    found.anchors = enclosedForeignAnchors(model, psi, c, found.inside);
    if (!found.anchors.empty())
    {
      found.cell = c;
      return found;
    }
  }
  return Enclosure{};
}

std::string describeEnclosure(const ModelComplex& model,
  const TemplateComplex& psi,
  const Enclosure& found)
{
  return describeCell(psi, found.cell) + " encloses anchor " +
         std::to_string(model.anchorOfPoint[found.anchors.front()]) +
         (found.anchors.size() > 1 ? " (and " + std::to_string(found.anchors.size() - 1) + " more)"
                                   : "") +
         ", which is not its corner";
}

/// Rebuilds f's patch inside the enclosing cell: the least-area cut between the cell's other
/// patches and a ball grown from the anchors to the old patch (growTowardsAnchors), with the old
/// patch's faces and the tets beyond them on the ball's side. An error says why it could not.
std::string rebuildAroundAnchors(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  Enclosure found)
{
  const TetMesh& mesh = model.mesh;
  const Id first = found.firstFace;
  std::vector<char>& inside = found.inside;
  const std::vector<Id>& enclosed = found.anchors;
  // The grown solid starts at the cell's tets on the patch and may touch the patch's own
  // vertices off its loop and the anchors.
  const std::vector<Id> loop = faceLoop(psi, skeleton, f);
  const std::vector<char> onLoop = loopFlags(mesh, loop);
  std::vector<char> passable(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  std::vector<Id> start, beyond; // the tets on the patch inside the cell, and outside it
  for (std::size_t k = static_cast<std::size_t>(first); k < model.patchFaces.size(); ++k)
  {
    const Id meshFace = skeleton.meshFaceOfPatchFace[k];
    for (Id v : mesh.faceVertices(meshFace))
    {
      passable[v] = !onLoop[v];
    }
    for (Id t : mesh.faceTets(meshFace))
    {
      if (t != InvalidId)
      {
        (inside[t] ? start : beyond).push_back(t);
      }
    }
  }
  for (Id a : enclosed)
  {
    passable[a] = 1;
  }
  std::vector<char> grown;
  std::string error =
    growTowardsAnchors(mesh, skeleton, inside, start, passable, enclosed, ExclusionLayers, grown);
  if (!error.empty())
  {
    return error;
  }
  // Without the old patch, the cut sees the cell's other patches as seams and their sides.
  model.patchFaces.resize(static_cast<std::size_t>(first));
  skeleton.meshFaceOfPatchFace.resize(static_cast<std::size_t>(first));
  region.reset();
  error = buildSkeleton(model, psi, skeleton);
  PatchCutInput input;
  error = error.empty() ? patchCutInput(model, psi, skeleton, f, loop, input) : error;
  if (!error.empty())
  {
    return error;
  }
  // The side the cell's own patches seed is the cell's; the grown solid takes the other.
  CutSide cellSide = CutSide::Free;
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    if (inside[t] && input.tets[t] != CutSide::Free)
    {
      if (cellSide != CutSide::Free && input.tets[t] != cellSide)
      {
        return "the cell's patches seed both sides of the loop";
      }
      cellSide = input.tets[t];
    }
  }
  if (cellSide == CutSide::Free)
  {
    return "the cell's patches seed no side of the loop";
  }
  const CutSide otherSide = cellSide == CutSide::Source ? CutSide::Sink : CutSide::Source;
  // The cut may reuse the old patch's faces (near the loop it must end on the loop's edges): the
  // tets beyond them are the other side too, and the graph is the cell with them.
  for (Id t : beyond)
  {
    grown[t] = 1;
    inside[t] = 1;
  }
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    if (grown[t])
    {
      if (input.tets[t] == cellSide)
      {
        return "the grown solid reaches the cell's other patches";
      }
      input.tets[t] = otherSide;
    }
  }
  const PatchResult patch = cutPatchWithin(mesh, loop, input, inside);
  if (!patch.ok())
  {
    return patch.error;
  }
  if (!foreignContacts(mesh, skeleton, loop, patch.faces).empty())
  {
    return "the cut touches another curve or patch";
  }
  addPatch(model, f, patch.faces, skeleton);
  return {};
}

/// Paper section 3.3, Fig. 10: f's patch, just built, must not close a cell around an anchor that
/// is not the cell's corner. Where it does, the patch is rebuilt inside that cell
/// (rebuildAroundAnchors), which joins the anchors to the other side of f, and every closed cell
/// of f is checked again: where the other cell is closed too, the anchors may now be its foreign
/// ones, and rebuilding f cannot help. An error names the cell and the anchor. `rebuilt` counts
/// the rebuilt patches.
std::string keepAnchorsOutside(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  std::unique_ptr<PatchRegion>& region,
  Id f,
  Id& rebuilt)
{
  const Enclosure found = findEnclosure(model, psi, skeleton, f);
  if (!found.error.empty() || found.cell == InvalidId)
  {
    return found.error;
  }
  const std::string blocking = describeEnclosure(model, psi, found);
  const std::string error = rebuildAroundAnchors(model, psi, skeleton, region, f, found);
  if (!error.empty())
  {
    return blocking + "; rebuilding its last patch, " + describeTemplateFace(psi, f) +
           ", without it failed: " + error;
  }
  ++rebuilt;
  const Enclosure after = findEnclosure(model, psi, skeleton, f);
  if (!after.error.empty() || after.cell != InvalidId)
  {
    return blocking + "; after rebuilding its last patch, " + describeTemplateFace(psi, f) + ", " +
           (after.error.empty() ? describeEnclosure(model, psi, after) : after.error);
  }
  return {};
}

/// Builds every missing interior patch, face by face from the front (nextFrontFace). Bounded: a
/// face that fails is skipped until the next success, at most MaxAlternatives + 1 failures in a
/// row, every success builds a face (one that takes a patch out, spanWithoutAPatch, builds one
/// and unbuilds one, at most settings.patchesToTakeOut times), at most MaxFailedGrowths growths
/// fail, and a face gets closing refinements only the first time it is grown.
std::string buildInteriorPatches(ModelComplex& model,
  const TemplateComplex& psi,
  Skeleton& skeleton,
  const ProgressCallback& progress,
  const ConstructionSettings& settings,
  VolumeDecompositionResult& result)
{
  ConstructionProfile& profile = result.profile;
  std::unique_ptr<PatchRegion> region;
  const Id missing = static_cast<Id>(std::count(skeleton.faceBuilt.begin(), skeleton.faceBuilt.end(), 0));
  const Id startTets = model.mesh.numberOfTets();
  std::vector<char> failed(psi.faces.size(), 0), grownBefore(psi.faces.size(), 0);
  std::string firstFailure;
  int failures = 0;
  int failedGrowthsLeft = MaxFailedGrowths;
  Id coarsenAbove = settings.growth > 0 ? static_cast<Id>(settings.growth * startTets) : InvalidId;
  Id movedBefore = profile.curvesMoved + profile.patchesTakenOut;
  PatchesTakenOut takenOut;
  takenOut.left = settings.patchesToTakeOut;
  takenOut.pinned.assign(psi.faces.size(), 0);
  while (true)
  {
    const auto [c, g] = nextFrontFace(psi, skeleton, failed);
    if (c == InvalidId)
    {
      const bool done = std::all_of(skeleton.faceBuilt.begin(), skeleton.faceBuilt.end(), [](char b) { return b != 0; });
      if (done && firstFailure.empty())
      {
        // Full everywhere at the end: the map (MVCWarp) needs no tet with all four points on the
        // skeleton, which no untangling can move.
        return keepSkeletonFull(model, psi, skeleton, region, profile);
      }
      return !firstFailure.empty() ? firstFailure
        : done                     ? std::string()
                                   : "some template cells are not connected to the boundary through faces";
    }
    // Closing refinements triple the end stars per round; repeated for the same face or over
    // several alternatives they made every later growth minutes long (measured on the genus-2
    // model and the larger sphere), so a face gets them once, and alternatives none.
    const bool grow = failedGrowthsLeft > 0;
    {
      const std::string untraced = traceCurvesOfCell(model, psi, skeleton, region, c, result);
      if (!untraced.empty())
      {
        return untraced + (profile.curvesMoved > 0
                              ? " (after " + std::to_string(profile.curvesMoved) +
                                  " curves were taken out of a patch's way)"
                              : std::string());
      }
    }
    const int refinements = grow && failures == 0 && !grownBefore[g] ? MaxClosingRefinements : 0;
    const Id takenOutBefore = profile.patchesTakenOut;
    const std::string error = buildPatch(model,
      psi,
      skeleton,
      region,
      g,
      grow,
      refinements,
      result.patchesCut,
      result.patchesSpanned,
      profile,
      takenOut);
    grownBefore[g] = grownBefore[g] || grow;
    if (!error.empty())
    {
      const std::string takenOutNote = profile.patchesTakenOut > 0
                                         ? " (after " + std::to_string(profile.patchesTakenOut) +
                                             " patches were taken out of a later patch's way)"
                                         : std::string();
      firstFailure =
        firstFailure.empty() ? describeCell(psi, c) + ", " + error + takenOutNote : firstFailure;
      failed[g] = 1;
      failedGrowthsLeft -= grow ? 1 : 0;
      if (++failures > MaxAlternatives)
      {
        return firstFailure;
      }
      continue;
    }
    // A patch taken out of g's way (spanWithoutAPatch) is missing again: patchesBuilt counts
    // the patches the model has, so the progress below never runs backwards or past its share.
    result.patchesBuilt += 1 - (profile.patchesTakenOut - takenOutBefore);
    {
      const Id rebuiltBefore = result.patchesRebuiltForAnchors;
      const std::string blocked =
        keepAnchorsOutside(model, psi, skeleton, region, g, result.patchesRebuiltForAnchors);
      if (!blocked.empty())
      {
        return blocked;
      }
      takenOut.pinned[g] = takenOut.pinned[g] || result.patchesRebuiltForAnchors != rebuiltBefore;
    }
    profile.largestTets = std::max(profile.largestTets, model.mesh.numberOfTets());
    if (profile.curvesMoved + profile.patchesTakenOut != movedBefore)
    {
      // Points of the curves and patches taken out are free now: collapses refused before may
      // pass, so the next coarsening tries every edge (CoarseningRecord).
      result.coarsened = CoarseningRecord{};
      movedBefore = profile.curvesMoved + profile.patchesTakenOut;
    }
    if (coarsenAbove != InvalidId && model.mesh.numberOfTets() > coarsenAbove)
    {
      const double done = 0.9 * result.patchesBuilt / std::max<Id>(missing, 1);
      const ProgressCallback keepAbortable = [&](double) { return !progress || progress(done); };
      const std::string error = coarsenBetweenPatches(
        model, psi, skeleton, region, settings, profile, result.coarsened, keepAbortable);
      if (error == "aborted")
      {
        return error;
      }
      if (!error.empty())
      {
        return describeCell(psi, c) + ", after " + describeTemplateFace(psi, g) + ": " + error;
      }
      coarsenAbove = static_cast<Id>(settings.growth * model.mesh.numberOfTets());
    }
    profile.largestKeptTets = std::max(profile.largestKeptTets, model.mesh.numberOfTets());
    if (settings.maxTets > 0 && model.mesh.numberOfTets() > settings.maxTets)
    {
      result.stoppedAtTetBound = true;
      return describeCell(psi, c) + ", after " + describeTemplateFace(psi, g) +
             ": the refinement around the skeleton reached " +
             std::to_string(model.mesh.numberOfTets()) + " tets, over the bound of " +
             std::to_string(settings.maxTets) + " asked for";
    }
    const Id floor = settings.growth > 0 ? MinTetBound : MinTetBoundUncoarsened;
    if (model.mesh.numberOfTets() > std::max(MaxTetGrowth * startTets, floor))
    {
      result.stoppedAtTetBound = true;
      return describeCell(psi, c) + ", after " + describeTemplateFace(psi, g) +
             ": the refinement around the skeleton reached " +
             std::to_string(model.mesh.numberOfTets()) + " tets, over " +
             std::to_string(MaxTetGrowth) + " times the " + std::to_string(startTets) +
             " it started with (and over " + std::to_string(floor) +
             "); add anchors where the curves crowd, or start from a finer mesh";
    }
    std::fill(failed.begin(), failed.end(), 0);
    firstFailure.clear();
    failures = 0;
    if (progress && !progress(0.9 * result.patchesBuilt / std::max<Id>(missing, 1)))
    {
      return "aborted";
    }
  }
}

/// Paper section 3.3: an anchor whose tets all lie in one C-poly that it is not a corner of
/// would be enclosed by that C-poly.
std::string findBlockedAnchor(const ModelComplex& model, const TemplateComplex& psi)
{
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    const Id anchor = model.anchorOfPoint[v];
    const std::vector<Id>& tets = model.mesh.vertexTets(v);
    if (anchor == InvalidId || tets.empty())
    {
      continue;
    }
    const Id c = model.tetDomain[tets.front()];
    const bool inside = c != InvalidId &&
      std::all_of(tets.begin(), tets.end(), [&](Id t) { return model.tetDomain[t] == c; });
    const std::vector<Id>& corners = psi.cellAnchors[c < 0 ? 0 : c];
    if (inside && !std::binary_search(corners.begin(), corners.end(), anchor))
    {
      return describeCell(psi, c) + " encloses anchor " + std::to_string(anchor) +
             ", which is not its corner (blocking, paper section 3.3: the check when a patch "
             "closes a cell, "
             "keepAnchorsOutside, missed it)";
    }
  }
  return {};
}
} // namespace

std::string describeTemplateFace(const TemplateComplex& psi, Id f)
{
  const Triangle& a = psi.faces[f];
  return "face " + std::to_string(f) + " (anchors " + std::to_string(a[0]) + "," + std::to_string(a[1]) + "," +
         std::to_string(a[2]) + ")";
}

namespace
{
/// One construction (VolumeDecomposition.h, steps 1-4) with the curves traced in `order`.
VolumeDecompositionResult decomposeInOrder(ModelComplex& model,
  const TemplateComplex& psi,
  CurveOrder order,
  const ConstructionSettings& settings,
  const ProgressCallback& progress)
{
  VolumeDecompositionResult result;
  result.curveOrder = order;
  Skeleton skeleton;
  Stopwatch stopwatch;
  makeSkeletonFull(model); // room for the curves next to the boundary patches
  if (order == CurveOrder::AllFirst)
  {
    const auto curveProgress = [&](double x) { return !progress || progress(0.5 * x); };
    const CurveTracingResult curves = traceMissingInteriorCurves(model, psi, curveProgress);
    result.curvesTraced = curves.curvesTraced;
    result.newPoints = static_cast<Id>(curves.newPoints.size());
    result.curveSeconds = stopwatch.seconds();
    result.error = curves.error;
    if (result.error.empty())
    {
      makeSkeletonFull(model); // room for the patches next to the curves
    }
  }
  result.error = result.error.empty() ? buildSkeleton(model, psi, skeleton) : result.error; // the mesh was refined
  result.error = result.error.empty() ? collectCurvePaths(model, psi, skeleton) : result.error;
  if (result.error.empty())
  {
    const auto patchProgress = [&](double x) {
      return !progress || progress(order == CurveOrder::AllFirst ? 0.5 + 0.5 * x : x);
    };
    result.profile.tetsAtStart = model.mesh.numberOfTets();
    result.error = buildInteriorPatches(model, psi, skeleton, patchProgress, settings, result);
  }
  result.patchSeconds = stopwatch.seconds() - result.curveSeconds;
  if (!result.error.empty())
  {
    return result;
  }
  stopwatch.restart();
  result.error = labelCPolys(model, psi);
  result.error = result.error.empty() ? findBlockedAnchor(model, psi) : result.error;
  result.labelSeconds = stopwatch.seconds();
  return result;
}
} // namespace

VolumeDecompositionResult decomposeVolume(ModelComplex& model,
  const TemplateComplex& psi,
  const ProgressCallback& progress,
  const VolumeDecompositionOptions& options)
{
  const Id inputPoints = model.mesh.numberOfPoints();
  VolumeDecompositionResult result;
  Skeleton skeleton;
  result.error = buildSkeleton(model, psi, skeleton);
  result.error = result.error.empty() ? checkBoundaryDecomposed(psi, skeleton) : result.error;
  result.error = result.error.empty() ? collectCurvePaths(model, psi, skeleton) : result.error;
  if (!result.error.empty())
  {
    return result;
  }
  // The paper's order first; where it fails, the other order on the model as it came (a copy:
  // the failed construction refined the mesh and added curves and patches), then the paper's
  // order once more with the other coarsening schedule (VolumeDecompositionOptions::retryGrowth).
  // When every curve is traced already (the CurveTracer filter ran), the two orders are the same
  // construction.
  bool curvesMissing = false;
  for (Id e = 0; e < static_cast<Id>(psi.edges.size()); ++e)
  {
    curvesMissing = curvesMissing || skeleton.curvePaths[e].empty();
  }
  struct Attempt
  {
    CurveOrder order;
    double growth;
    const char* name;
    int patchesToTakeOut = 0;
    bool repeatsTheFirst = false; ///< the first attempt's order and schedule, taking patches out
  };
  const double growth = options.coarsen ? options.coarsenGrowth : 0;
  std::vector<Attempt> attempts{
    { CurveOrder::WithTheirCells, growth, "with the curves traced cell by cell" }
  };
  if (curvesMissing)
  {
    attempts.push_back({ CurveOrder::AllFirst, growth, "with all curves traced first" });
  }
  if (options.coarsen && growth > 0 && options.retryGrowth > 0 && options.retryGrowth != growth)
  {
    attempts.push_back({ CurveOrder::WithTheirCells,
      options.retryGrowth,
      "cell by cell with the other coarsening schedule" });
  }
  // Last: the paper's order again, now taking patches out of later spans' way (spanWithoutAPatch).
  // Only where everything else failed: in every attempt it changed 4 of the first 30 random-set
  // models (benchmark, 2026-12-24; the hand's 20 and homer's seeds 1-5), passing the hand's seed
  // 6 base, which failed, but giving the seed 9 copy 2.0M tets instead of 0.62M and the seed 1
  // copy 0.70M instead of 0.52M (their first attempts passed with it, where they had failed).
  using TakeOut = VolumeDecompositionOptions::PatchTakeOut;
  if (options.patchTakeOut == TakeOut::EveryAttempt)
  {
    for (Attempt& attempt : attempts)
    {
      attempt.patchesToTakeOut = MaxPatchesTakenOut;
    }
  }
  else if (options.patchTakeOut == TakeOut::LastAttempt)
  {
    attempts.push_back({ CurveOrder::WithTheirCells,
      growth,
      "cell by cell, taking patches out of later patches' way",
      MaxPatchesTakenOut,
      true });
  }
  ModelComplex input = attempts.size() > 1 ? model : ModelComplex{};
  double start = 0;        // where the current attempt's progress begins
  double lastReported = 0; // an attempt goes on from where the one before stopped
  std::string errors;      // of the failed attempts, in order
  double failedSeconds = 0;
  std::string skippedAtBound; // the attempts not made after a first one that hit the tet bound
  for (std::size_t k = 0; k < attempts.size(); ++k)
  {
    ModelComplex attempt;
    if (k == 0)
    {
      attempt = std::move(model);
    }
    else
    {
      attempt = input;
    }
    const ProgressCallback attemptProgress = [&](double x)
    {
      lastReported = start + (1.0 - start) * x;
      return !progress || progress(lastReported);
    };
    ConstructionSettings between;
    between.growth = attempts[k].growth;
    between.firstRemovablePoint = inputPoints;
    between.betweenPatchSmoothingRounds = options.betweenPatchSmoothingRounds;
    between.maxTets = options.maxTets;
    between.patchesToTakeOut = attempts[k].patchesToTakeOut;
    result = decomposeInOrder(attempt, psi, attempts[k].order, between, attemptProgress);
    if (k == 0 && result.profile.patchTakeOutChances == 0 && !result.error.empty())
    {
      // No span of the first attempt had a patch to take out of its way: the last attempt would
      // repeat it step by step.
      attempts.erase(
        std::remove_if(
          attempts.begin() + 1, attempts.end(), [](const Attempt& a) { return a.repeatsTheFirst; }),
        attempts.end());
    }
    if (k == 0 && result.stoppedAtTetBound)
    {
      // The other schedule coarsens less often, so it would only be denser where the paper's
      // order already ran into the tet bound: on homer's seed 8 (benchmark) it did, after
      // minutes, and no random set passed that way (the one the third attempt saved, the hand's
      // seed 9 copy, had failed at a growth). The last attempt repeats the first one's schedule
      // and order, so it would run into the bound too.
      for (std::size_t a = 1; a < attempts.size();)
      {
        const bool denser = attempts[a].growth > attempts[0].growth;
        const bool repeat = attempts[a].repeatsTheFirst;
        if (denser || repeat)
        {
          skippedAtBound += std::string(skippedAtBound.empty() ? "" : " and ") +
                            (denser ? "the other coarsening schedule" : "taking patches out");
          attempts.erase(attempts.begin() + static_cast<std::ptrdiff_t>(a));
        }
        else
        {
          ++a;
        }
      }
    }
    const bool last = k + 1 == attempts.size();
    if (result.error.empty() || result.error == "aborted" || last)
    {
      model = std::move(attempt);
    }
    if (result.error.empty() || result.error == "aborted")
    {
      result.failedOrderSeconds = failedSeconds;
      result.failedOrderError = errors;
      result.coarsenGrowthUsed = attempts[k].growth;
      break;
    }
    errors += (errors.empty() ? "" : "; ") + std::string(attempts[k].name) + ": " + result.error;
    result.failedOrderSeconds = failedSeconds; // the attempts before this one, when it is the last
    failedSeconds += result.curveSeconds + result.patchSeconds + result.labelSeconds;
    start = lastReported;
    if (last)
    {
      result.error = attempts.size() == 1 && skippedAtBound.empty() ? result.error : errors;
      if (!skippedAtBound.empty())
      {
        const bool both = skippedAtBound.find(" and ") != std::string::npos;
        result.error += "; " + skippedAtBound + (both ? " were" : " was") +
                        " not tried: the first attempt ran into the tet bound";
      }
    }
  }
  input = ModelComplex(); // no more attempts: freed before the coarsening, the stage's peak
  result.tetsBeforeCoarsening = model.mesh.numberOfTets();
  if (result.error.empty() && options.coarsen)
  {
    Stopwatch stopwatch;
    FreeVertexCoarseningOptions coarsening;
    coarsening.firstRemovablePoint = inputPoints;
    coarsening.smoothingRounds = options.finalSmoothingRounds;
    coarsening.previous = std::move(result.coarsened);
    // The construction's progress is where it stopped (its last step); the coarsening only
    // keeps the stage abortable, its passes are too uneven to advance a fraction by.
    const ProgressCallback keepAbortable = [&](double)
    { return !progress || progress(lastReported); };
    const FreeVertexCoarseningResult coarsened =
      coarsenFreeVertices(model, coarsening, keepAbortable);
    result.error = coarsened.error;
    result.coarseningCollapses = coarsened.collapses;
    result.coarsenSeconds = stopwatch.seconds();
  }
  if (result.error.empty() && progress)
  {
    progress(1.0);
  }
  return result;
}
} // namespace crossvol
