// SPDX-License-Identifier: AGPL-3.0-or-later
#include "FreeVertexCoarsening.h"

#include "ExactPredicates.h"
#include "MeshQuality.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace crossvol
{
namespace
{
std::uint64_t edgeKey(Id a, Id b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

struct TriangleHash
{
  std::size_t operator()(const Triangle& t) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (Id v : t)
    {
      h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

/// A patch collapse's faces (indices into CollapsibleMesh::Faces) and its new edges and faces.
struct PatchChange
{
  std::vector<Id> dying, moving;
  std::vector<Triangle> newKeys;       ///< the moving faces with b for a, sorted ids
  std::vector<std::uint64_t> newEdges; ///< edges b-x of the new faces, sorted
};

enum class Refusal
{
  None,
  Inverted,
  Shape
};

/// The mesh as flat arrays that collapses edit in place; rebuilt into a TetMesh at the end.
class CollapsibleMesh
{
public:
  CollapsibleMesh(const ModelComplex& model,
    Id firstRemovablePoint,
    bool patchPoints,
    const CoarseningRecord& previous)
    : Points(model.mesh.points())
    , Tets(model.mesh.tets())
    , Alive(Tets.size(), 1)
    , VertexTets(Points.size())
    , OnSkeleton(Points.size(), 0)
    , Removed(Points.size(), 0)
    , StampB(Points.size(), 0)
    , StampShared(Points.size(), 0)
    , FirstRemovable(firstRemovablePoint)
    , OnCurveOrAnchor(Points.size(), 0)
    , OnBoundary(Points.size(), 0)
    , VertexFaces(Points.size())
    , Faces(model.patchFaces)
    , FaceAlive(Faces.size(), 1)
    , LastChange(Points.size(), -1)
    , StarWorst(Points.size(), std::numeric_limits<double>::quiet_NaN())
    , Seen(Points.size(), InvalidId)
    , PatchPoints(patchPoints)
  {
    for (Id t = 0; t < static_cast<Id>(Tets.size()); ++t)
    {
      for (Id v : Tets[t])
      {
        VertexTets[v].push_back(t);
      }
    }
    // A record that does not fit this model (more points, patch faces or curve edges than it
    // has) is not its own: then every edge is tried.
    const bool fits = previous.points <= static_cast<Id>(Points.size()) &&
                      previous.patchFaces <= static_cast<Id>(model.patchFaces.size()) &&
                      previous.curveEdges <= static_cast<Id>(model.curveEdges.size());
    if (previous.points > 0 && fits)
    {
      // What changed since the previous coarsening, at the ends of an edge (CoarseningRecord).
      NewStar.assign(Points.size(), 0);
      const auto mark = [&](Id v)
      {
        if (v >= 0 && v < static_cast<Id>(Points.size()))
        {
          NewStar[v] = 1;
        }
      };
      for (const Tet& tet : Tets)
      {
        if (std::any_of(tet.begin(), tet.end(), [&](Id v) { return v >= previous.points; }))
        {
          std::for_each(tet.begin(), tet.end(), mark);
        }
      }
      for (std::size_t f = std::max<Id>(previous.patchFaces, 0); f < model.patchFaces.size(); ++f)
      {
        const Triangle& t = model.patchFaces[f].vertices;
        std::for_each(t.begin(), t.end(), mark);
      }
      for (std::size_t e = std::max<Id>(previous.curveEdges, 0); e < model.curveEdges.size(); ++e)
      {
        const EdgeVertices& ends = model.curveEdges[e].vertices;
        std::for_each(ends.begin(), ends.end(), mark);
      }
      std::for_each(previous.unsettledPoints.begin(), previous.unsettledPoints.end(), mark);
      PreviousMaximumLength = previous.maximumEdgeLength;
    }
    for (const LabeledEdge& e : model.curveEdges)
    {
      CurveEdges.insert(edgeKey(e.vertices[0], e.vertices[1]));
      for (Id v : e.vertices)
      {
        OnSkeleton[v] = OnCurveOrAnchor[v] = 1;
      }
    }
    for (Id f = 0; f < static_cast<Id>(Faces.size()); ++f)
    {
      addFace(f);
    }
    for (Id v = 0;
         v < static_cast<Id>(Points.size()) && v < static_cast<Id>(model.anchorOfPoint.size());
         ++v)
    {
      if (model.anchorOfPoint[v] != InvalidId)
      {
        OnSkeleton[v] = OnCurveOrAnchor[v] = 1;
      }
    }
    for (Id v : model.mesh.boundaryVertices())
    {
      OnBoundary[v] = 1;
    }
  }

  struct RefusalCounts
  {
    Id inverted = 0, shape = 0, skeleton = 0, link = 0, patch = 0;
  } Refused;

  Id patchCollapses = 0;
  Id relocations = 0; ///< collapses that moved b too (relocateForCollapse)
  bool Relocate = true;
  int CurrentPass = 0;

  /// What may be collapsed at v (see the header).
  enum class Kind
  {
    Kept,
    Free,         ///< on no curve, patch or anchor: onto any neighbour
    PatchInterior ///< inside one interior patch: onto a neighbour along a patch edge
  };
  Kind kind(Id v) const
  {
    if (v < FirstRemovable || Removed[v])
    {
      return Kind::Kept;
    }
    if (!OnSkeleton[v])
    {
      // Off the skeleton is interior when every boundary face is a patch face (a decomposed
      // model); a surface point off it (a model that is not) stays.
      return OnBoundary[v] ? Kind::Kept : Kind::Free;
    }
    if (!PatchPoints || OnCurveOrAnchor[v] || OnBoundary[v] || VertexFaces[v].empty())
    {
      return Kind::Kept;
    }
    for (Id f : VertexFaces[v])
    {
      if (Faces[f].domain != Faces[VertexFaces[v][0]].domain)
      {
        return Kind::Kept; // on two patches: a curve point in all but name; keep it
      }
    }
    return Kind::PatchInterior;
  }

  /// The edges shorter than maxLength that some collapse could take (a free end and any other
  /// end, or a patch-interior end and a patch edge), shortest first, as (smaller, larger) ids.
  /// From the second pass on, only edges at a point whose star changed in the pass before: a
  /// refused collapse can only pass once a's or b's star has changed. (The hand: 19 -> 6 s,
  /// about the same collapses.)
  std::vector<std::pair<double, EdgeVertices>> candidates(double maxLength, int pass)
  {
    std::vector<std::pair<double, EdgeVertices>> edges;
    std::fill(Seen.begin(), Seen.end(), InvalidId);
    const auto consider = [&](Id v, Id w)
    {
      // Each neighbour once per point (a star lists it once per tet around the edge).
      if (Seen[w] == v)
      {
        return;
      }
      Seen[w] = v;
      if (pass > 0 && LastChange[v] < pass - 1 && LastChange[w] < pass - 1)
      {
        return;
      }
      const double length = distance(Points[v], Points[w]);
      if (length < maxLength)
      {
        edges.push_back({ length, { std::min(v, w), std::max(v, w) } });
      }
    };
    for (Id v = FirstRemovable; v < static_cast<Id>(Points.size()); ++v)
    {
      const Kind k = kind(v);
      if (k == Kind::Free)
      {
        for (Id t : VertexTets[v])
        {
          for (Id w : Tets[t])
          {
            if (w != v)
            {
              consider(v, w);
            }
          }
        }
      }
      else if (k == Kind::PatchInterior)
      {
        for (Id f : VertexFaces[v])
        {
          for (Id w : Faces[f].vertices)
          {
            if (w != v)
            {
              consider(v, w);
            }
          }
        }
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
  }

  /// Whether the previous coarsening tried the edge a-b last against the stars and skeleton it
  /// has now, and refused it (CoarseningRecord): then it would be refused again. Only in the first
  /// pass (later ones retry only changed stars anyway); LastChange covers this pass's collapses.
  bool settledBefore(Id a, Id b, double length) const
  {
    return !NewStar.empty() && CurrentPass == 0 && length < PreviousMaximumLength && !NewStar[a] &&
           !NewStar[b] && LastChange[a] < 0 && LastChange[b] < 0;
  }

  double edgeLength(Id a, Id b) const { return distance(Points[a], Points[b]); }

  /// Collapses a onto b when every rule of the header holds; returns whether it did.
  bool tryCollapse(Id a, Id b)
  {
    const Kind k = kind(a);
    if (k == Kind::Kept || Removed[b])
    {
      return false;
    }
    PatchChange patch;
    if (k == Kind::PatchInterior)
    {
      if (!insidePatchEdge(a, b))
      {
        return false; // not a move this point can make (the candidate came from b's side)
      }
      if (!planPatchCollapse(a, b, patch))
      {
        ++Refused.patch;
        return false;
      }
    }
    std::vector<Id> shared, changed;
    for (Id t : VertexTets[a])
    {
      (contains(Tets[t], b) ? shared : changed).push_back(t);
    }
    // Cheapest first: the geometry refuses most candidates. With every changed tet positive, b
    // sees all of a's link faces from inside, so the new tets tile a's star and the link
    // condition cannot fail; it stays as the combinatorial guarantee (measured: it refuses
    // nothing the geometry passes on the cube and the refined grid of the tests).
    if (shared.empty())
    {
      return false;
    }
    const Refusal geometry = geometryAllows(a, b, changed);
    const Vec3 bWasAt = Points[b];
    // Where b may move, its places are tried first (the skeleton and link rules do not depend
    // on positions, but they cost more than the few places: measured on the hand's
    // decomposition). A refusal counts for the first rule in the header's order that refuses.
    const bool moved = geometry != Refusal::None && Relocate && kind(b) == k &&
                       relocateForCollapse(a, b, k, changed);
    Id* const refusal = (geometry == Refusal::Inverted && !moved)    ? &Refused.inverted
                        : (geometry == Refusal::Shape && !moved)     ? &Refused.shape
                        : !skeletonStaysFull(a, b, changed, patch)   ? &Refused.skeleton
                        : !linkConditionHolds(a, b, shared, changed) ? &Refused.link
                                                                     : nullptr;
    if (refusal)
    {
      Points[b] = bWasAt; // (where it was not moved, the same place)
      ++*refusal;
      return false;
    }
    if (moved)
    {
      ++relocations;
      markStarChanged(b);
    }
    markStarChanged(a);
    for (Id t : shared)
    {
      Alive[t] = 0;
      for (Id v : Tets[t])
      {
        if (v != a)
        {
          std::vector<Id>& star = VertexTets[v];
          star.erase(std::remove(star.begin(), star.end(), t), star.end());
        }
      }
    }
    for (Id t : changed)
    {
      std::replace(Tets[t].begin(), Tets[t].end(), a, b);
      VertexTets[b].push_back(t);
    }
    VertexTets[a].clear();
    if (k == Kind::PatchInterior)
    {
      applyPatchCollapse(a, b, patch);
      ++patchCollapses;
    }
    Removed[a] = 1;
    return true;
  }

  /// Moves each free or patch-interior removable point towards the centroid of its neighbours
  /// (those of its star for a free point, of its patch faces for a patch point) by the first of
  /// the steps 1, 1/2, 1/4 that keeps every tet of its star positive and makes the star's worst
  /// shape better. Returns how many points moved.
  Id smoothRemovablePoints()
  {
    Id moved = 0;
    for (Id v = FirstRemovable; v < static_cast<Id>(Points.size()); ++v)
    {
      const Kind k = kind(v);
      Vec3 centroid;
      if (k == Kind::Kept || !centroidOfNeighbours(v, v, k, centroid))
      {
        continue;
      }
      const double worstBefore = starWorst(v);
      const Vec3 start = Points[v];
      bool better = false;
      for (double step = 1.0; step > 0.2 && !better; step *= 0.5)
      {
        Points[v] = start + step * (centroid - start);
        better = starAllows(v, InvalidId, {}, std::nextafter(worstBefore, 2.0));
      }
      if (!better)
      {
        Points[v] = start;
        continue;
      }
      ++moved;
      markStarChanged(v);
    }
    return moved;
  }

  /// The coarsened model: the first FirstRemovable points keep their ids, the others that remain
  /// are renumbered in order.
  /// `unsettled` gets the kept points (new ids) whose star pass `unsettledPass` changed (none
  /// for -1).
  std::string write(const ModelComplex& model,
    ModelComplex& out,
    int unsettledPass,
    std::vector<Id>& unsettled)
  {
    // The adjacency is not needed any more: freed before the new mesh derives its own (peak
    // memory, with the model's old mesh freed by the caller).
    std::vector<std::vector<Id>>().swap(VertexTets);
    std::vector<std::vector<Id>>().swap(VertexFaces);
    decltype(FaceIndex)().swap(FaceIndex);
    decltype(PatchEdgeUses)().swap(PatchEdgeUses);
    std::vector<Id> newId(Points.size(), InvalidId);
    std::vector<Vec3> points;
    for (Id v = 0; v < static_cast<Id>(Points.size()); ++v)
    {
      if (!Removed[v])
      {
        if (unsettledPass >= 0 && LastChange[v] == unsettledPass)
        {
          unsettled.push_back(static_cast<Id>(points.size()));
        }
        newId[v] = static_cast<Id>(points.size());
        points.push_back(Points[v]);
      }
    }
    std::vector<Tet> tets;
    out.tetDomain.clear();
    for (Id t = 0; t < static_cast<Id>(Tets.size()); ++t)
    {
      if (Alive[t])
      {
        tets.push_back(
          { newId[Tets[t][0]], newId[Tets[t][1]], newId[Tets[t][2]], newId[Tets[t][3]] });
        if (!model.tetDomain.empty()) // sized like the tets when not empty (checked on entry)
        {
          out.tetDomain.push_back(model.tetDomain[t]);
        }
      }
    }
    out.anchorOfPoint.assign(points.size(), InvalidId);
    for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
    {
      if (model.anchorOfPoint[v] != InvalidId)
      {
        out.anchorOfPoint[newId[v]] = model.anchorOfPoint[v];
      }
    }
    out.curveEdges = model.curveEdges;
    for (LabeledEdge& e : out.curveEdges)
    {
      e.vertices = { newId[e.vertices[0]], newId[e.vertices[1]] };
    }
    out.patchFaces.clear();
    for (Id f = 0; f < static_cast<Id>(Faces.size()); ++f)
    {
      if (FaceAlive[f])
      {
        const Triangle& v = Faces[f].vertices; // in its order: orientation as it came
        out.patchFaces.push_back({ { newId[v[0]], newId[v[1]], newId[v[2]] }, Faces[f].domain });
      }
    }
    return out.mesh.build(std::move(points), std::move(tets));
  }

private:
  static bool contains(const Tet& t, Id v)
  {
    return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
  }
  /// The three vertices of tet t other than its vertex v, in the tet's order.
  static Triangle othersOf(const Tet& t, Id v)
  {
    Triangle others{};
    int n = 0;
    for (Id w : t)
    {
      if (w != v)
      {
        others[n++] = w;
      }
    }
    return others;
  }

  /// Lk(a) n Lk(b) = Lk(ab). a is interior (free and patch-interior points are), so the cone over
  /// the boundary that the condition needs at boundary vertices never meets Lk(a) and can be left
  /// out.
  bool linkConditionHolds(Id a, Id b, const std::vector<Id>& shared, const std::vector<Id>& changed)
  {
    ++Stamp;
    for (Id t : VertexTets[b])
    {
      for (Id v : Tets[t])
      {
        StampB[v] = Stamp;
      }
    }
    for (Id t : shared)
    {
      for (Id v : Tets[t])
      {
        StampShared[v] = Stamp;
      }
    }
    // Vertices: a neighbour of both ends must lie in the ring around ab.
    for (Id t : changed)
    {
      for (Id v : Tets[t])
      {
        if (v != a && StampB[v] == Stamp && StampShared[v] != Stamp)
        {
          return false;
        }
      }
    }
    // Edges: an edge xy in both links must be in Lk(ab) (a tet abxy). Triangles: a triangle in
    // both links (tets axyz and bxyz) would make two copies of one tet.
    std::vector<std::uint64_t> linkEdgesA, linkEdgesB, ringEdges;
    std::vector<Triangle> linkFacesA, linkFacesB;
    collectLink(a, b, linkEdgesA, linkFacesA);
    collectLink(b, a, linkEdgesB, linkFacesB);
    for (Id t : shared)
    {
      Id x = InvalidId, y = InvalidId;
      for (Id v : Tets[t])
      {
        if (v != a && v != b)
        {
          (x == InvalidId ? x : y) = v;
        }
      }
      ringEdges.push_back(edgeKey(x, y));
    }
    std::sort(ringEdges.begin(), ringEdges.end());
    std::vector<std::uint64_t> common;
    std::set_intersection(linkEdgesA.begin(),
      linkEdgesA.end(),
      linkEdgesB.begin(),
      linkEdgesB.end(),
      std::back_inserter(common));
    for (std::uint64_t e : common)
    {
      if (!std::binary_search(ringEdges.begin(), ringEdges.end(), e))
      {
        return false;
      }
    }
    std::vector<Triangle> commonFaces;
    std::set_intersection(linkFacesA.begin(),
      linkFacesA.end(),
      linkFacesB.begin(),
      linkFacesB.end(),
      std::back_inserter(commonFaces));
    return commonFaces.empty();
  }

  /// The edges and triangles of Lk(v) that avoid `other`, sorted.
  void collectLink(Id v,
    Id other,
    std::vector<std::uint64_t>& edges,
    std::vector<Triangle>& faces) const
  {
    for (Id t : VertexTets[v])
    {
      const Triangle opposite = othersOf(Tets[t], v);
      for (int i = 0; i < 3; ++i)
      {
        const Id x = opposite[i], y = opposite[(i + 1) % 3];
        if (x != other && y != other)
        {
          edges.push_back(edgeKey(x, y));
        }
      }
      if (!contains(Tets[t], other))
      {
        faces.push_back(sortedIds(opposite));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(faces.begin(), faces.end());
  }

  /// Every changed tet positive, and their worst shape no worse than the worst of a's star.
  Refusal geometryAllows(Id a, Id b, const std::vector<Id>& changed)
  {
    // Inversions first (most refusals, and they need no shapes), then the new tets' worst
    // shape against the star's, which is cached per point until its star changes.
    for (Id t : changed)
    {
      Tet k = Tets[t];
      std::replace(k.begin(), k.end(), a, b);
      if (orientation(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) <= 0)
      {
        return Refusal::Inverted;
      }
    }
    const double worst = starWorst(a);
    for (Id t : changed)
    {
      Tet k = Tets[t];
      std::replace(k.begin(), k.end(), a, b);
      if (shapeQuality(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) < worst)
      {
        return Refusal::Shape;
      }
    }
    return Refusal::None;
  }

  /// The worst shape of v's star, cached until the star changes.
  double starWorst(Id v)
  {
    if (std::isnan(StarWorst[v]))
    {
      double worst = std::numeric_limits<double>::max();
      for (Id t : VertexTets[v])
      {
        const Tet& k = Tets[t];
        worst =
          std::min(worst, shapeQuality(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]));
      }
      StarWorst[v] = worst;
    }
    return StarWorst[v];
  }

  /// Every tet of v's star but those with `skip` positive (exact orientation) and of shape at
  /// least `worst`, and so are the tets `changed` (of a's star) with v for a.
  bool starAllows(Id v,
    Id skip,
    const std::vector<Id>& changed,
    double worst,
    Id a = InvalidId) const
  {
    const auto fine = [&](const Tet& k)
    {
      return orientation(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) > 0 &&
             shapeQuality(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) >= worst;
    };
    for (Id t : changed)
    {
      Tet k = Tets[t];
      std::replace(k.begin(), k.end(), a, v);
      if (!fine(k))
      {
        return false;
      }
    }
    for (Id t : VertexTets[v])
    {
      if (!contains(Tets[t], skip) && !fine(Tets[t]))
      {
        return false;
      }
    }
    return true;
  }

  /// The centroid of the distinct neighbours of a and b other than themselves: all points of
  /// their stars (free points) or of their patch faces (patch points). False when there are none.
  bool centroidOfNeighbours(Id a, Id b, Kind k, Vec3& centroid)
  {
    centroid = { 0, 0, 0 };
    int count = 0;
    ++Stamp;
    const auto add = [&](Id w)
    {
      if (w != a && w != b && StampB[w] != Stamp)
      {
        StampB[w] = Stamp;
        centroid = centroid + Points[w];
        ++count;
      }
    };
    for (Id end : { a, b })
    {
      if (k == Kind::Free)
      {
        for (Id t : VertexTets[end])
        {
          std::for_each(Tets[t].begin(), Tets[t].end(), add);
        }
      }
      else
      {
        for (Id f : VertexFaces[end])
        {
          std::for_each(Faces[f].vertices.begin(), Faces[f].vertices.end(), add);
        }
      }
    }
    if (count == 0)
    {
      return false;
    }
    centroid = (1.0 / count) * centroid;
    return true;
  }

  /// Where moving a onto b is refused by the geometry and b is of a's kind: b moves too, to the
  /// first of a few places (the header) where a's changed tets with b for a and b's tets without
  /// a are all positive and no worse than the worse of the two stars' worst. Leaves b there and
  /// returns true, or restores b and returns false.
  bool relocateForCollapse(Id a, Id b, Kind k, const std::vector<Id>& changed)
  {
    const double worst = std::min(starWorst(a), starWorst(b));
    const Vec3 start = Points[b], towardsA = Points[a] - start;
    for (double t : { 0.5, 0.25, 0.75 })
    {
      Points[b] = start + t * towardsA;
      if (starAllows(b, a, changed, worst, a))
      {
        return true;
      }
    }
    Vec3 centroid;
    if (centroidOfNeighbours(a, b, k, centroid))
    {
      Points[b] = centroid;
      if (starAllows(b, a, changed, worst, a))
      {
        return true;
      }
    }
    Points[b] = start;
    return false;
  }

  /// v moved: every point of its star has a changed star (candidates(), the shape cache).
  void markStarChanged(Id v)
  {
    for (Id t : VertexTets[v])
    {
      for (Id w : Tets[t])
      {
        LastChange[w] = CurrentPass;
        StarWorst[w] = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }

  /// No new edge or face of skeleton vertices that the skeleton does not hold. Only edges and
  /// faces at b are new, and only when b is on the skeleton can they join skeleton vertices.
  bool skeletonStaysFull(Id a, Id b, const std::vector<Id>& changed, const PatchChange& patch) const
  {
    if (!OnSkeleton[b])
    {
      return true;
    }
    for (Id t : changed)
    {
      const Triangle others = othersOf(Tets[t], a);
      for (int i = 0; i < 3; ++i)
      {
        const Id x = others[i], y = others[(i + 1) % 3];
        if (OnSkeleton[x] && !isSkeletonEdge(edgeKey(b, x)) &&
            !std::binary_search(patch.newEdges.begin(), patch.newEdges.end(), edgeKey(b, x)))
        {
          return false;
        }
        const Triangle bxy = sortedIds(Triangle{ b, x, y });
        if (OnSkeleton[x] && OnSkeleton[y] && FaceIndex.count(bxy) == 0 &&
            std::find(patch.newKeys.begin(), patch.newKeys.end(), bxy) == patch.newKeys.end())
        {
          return false;
        }
      }
    }
    return true;
  }

  std::vector<Vec3> Points;
  std::vector<Tet> Tets;
  std::vector<char> Alive;
  std::vector<std::vector<Id>> VertexTets;
  std::vector<char> OnSkeleton;
  std::vector<char> Removed;
  std::vector<int> StampB, StampShared;
  int Stamp = 0;
  Id FirstRemovable;
  bool isSkeletonEdge(std::uint64_t e) const
  {
    if (CurveEdges.count(e) != 0)
    {
      return true;
    }
    const auto uses = PatchEdgeUses.find(e);
    return uses != PatchEdgeUses.end() && uses->second > 0;
  }

  void addFace(Id f)
  {
    const Triangle& v = Faces[f].vertices;
    FaceIndex[sortedIds(v)] = f;
    for (int i = 0; i < 3; ++i)
    {
      OnSkeleton[v[i]] = 1;
      VertexFaces[v[i]].push_back(f);
      ++PatchEdgeUses[edgeKey(v[i], v[(i + 1) % 3])];
    }
  }

  void removeFace(Id f)
  {
    const Triangle& v = Faces[f].vertices;
    FaceIndex.erase(sortedIds(v));
    for (int i = 0; i < 3; ++i)
    {
      std::vector<Id>& around = VertexFaces[v[i]];
      around.erase(std::remove(around.begin(), around.end(), f), around.end());
      --PatchEdgeUses[edgeKey(v[i], v[(i + 1) % 3])];
    }
  }

  /// Moving a patch-interior a onto b: the two patch faces at ab go, the others get b for a.
  /// The patch stays a disk when ab is a patch edge, no new face is a patch face already and no
  /// new edge is a patch or curve edge already (the surface's link condition); returns whether
  /// all of that holds, with the faces and the new edges and faces in `change`.
  /// Whether ab is an edge inside a's patch: exactly two of a's patch faces contain b.
  bool insidePatchEdge(Id a, Id b) const
  {
    const auto hasB = [&](Id f)
    {
      const Triangle& v = Faces[f].vertices;
      return v[0] == b || v[1] == b || v[2] == b;
    };
    return std::count_if(VertexFaces[a].begin(), VertexFaces[a].end(), hasB) == 2;
  }

  /// Requires insidePatchEdge(a, b).
  bool planPatchCollapse(Id a, Id b, PatchChange& change) const
  {
    const auto hasB = [&](Id f)
    {
      const Triangle& v = Faces[f].vertices;
      return v[0] == b || v[1] == b || v[2] == b;
    };
    for (Id f : VertexFaces[a])
    {
      if (hasB(f))
      {
        change.dying.push_back(f);
        continue;
      }
      change.moving.push_back(f);
      Triangle moved = Faces[f].vertices;
      std::replace(moved.begin(), moved.end(), a, b);
      change.newKeys.push_back(sortedIds(moved));
      if (FaceIndex.count(change.newKeys.back()) != 0)
      {
        return false;
      }
    }
    for (const Triangle& key : change.newKeys)
    {
      for (Id x : key)
      {
        if (x != b)
        {
          change.newEdges.push_back(edgeKey(b, x));
        }
      }
    }
    std::sort(change.newEdges.begin(), change.newEdges.end());
    change.newEdges.erase(
      std::unique(change.newEdges.begin(), change.newEdges.end()), change.newEdges.end());
    std::vector<std::uint64_t> kept; // edges b-x that stay from the two dying faces
    for (Id f : change.dying)
    {
      for (Id x : Faces[f].vertices)
      {
        if (x != a && x != b)
        {
          kept.push_back(edgeKey(b, x));
        }
      }
    }
    for (std::uint64_t e : change.newEdges)
    {
      if (std::find(kept.begin(), kept.end(), e) == kept.end() && isSkeletonEdge(e))
      {
        return false;
      }
    }
    return true;
  }

  void applyPatchCollapse(Id a, Id b, const PatchChange& change)
  {
    for (Id f : change.dying)
    {
      removeFace(f);
      FaceAlive[f] = 0;
    }
    for (Id f : change.moving)
    {
      removeFace(f);
      std::replace(Faces[f].vertices.begin(), Faces[f].vertices.end(), a, b);
      addFace(f);
    }
  }

  std::unordered_set<std::uint64_t> CurveEdges;
  std::vector<char> OnCurveOrAnchor, OnBoundary;
  std::vector<std::vector<Id>> VertexFaces; ///< per point: its patch faces (indices into Faces)
  std::vector<LabeledFace> Faces;           ///< the model's patch faces, edited in place
  std::vector<char> FaceAlive;
  std::unordered_map<Triangle, Id, TriangleHash> FaceIndex;
  std::unordered_map<std::uint64_t, int> PatchEdgeUses;
  std::vector<int> LastChange;   ///< per point: the last pass that changed its star (-1: none)
  std::vector<double> StarWorst; ///< per point: the worst shape of its star, NaN until measured
  std::vector<Id> Seen; ///< per point: the last point whose candidates listed it (candidates())
  /// Per point: something changed at it since the previous coarsening (CoarseningRecord); empty
  /// when there was none.
  std::vector<char> NewStar;
  double PreviousMaximumLength = 0;
  bool PatchPoints;
};

/// Median length of the edges between points below firstRemovable (all edges when there are none).
double medianInputEdgeLength(const TetMesh& mesh, Id firstRemovable)
{
  std::vector<double> lengths;
  for (int pass = 0; pass < 2 && lengths.empty(); ++pass)
  {
    for (Id e = 0; e < mesh.numberOfEdges(); ++e)
    {
      const EdgeVertices& ab = mesh.edgeVertices(e);
      if (pass == 1 || (ab[0] < firstRemovable && ab[1] < firstRemovable))
      {
        lengths.push_back(distance(mesh.point(ab[0]), mesh.point(ab[1])));
      }
    }
  }
  if (lengths.empty())
  {
    return 0;
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}
} // namespace

FreeVertexCoarseningResult coarsenFreeVertices(ModelComplex& model,
  const FreeVertexCoarseningOptions& options,
  const ProgressCallback& progress)
{
  FreeVertexCoarseningResult result;
  result.tetsBefore = result.tetsAfter = model.mesh.numberOfTets();
  if (!model.tetDomain.empty() &&
      static_cast<Id>(model.tetDomain.size()) != model.mesh.numberOfTets())
  {
    result.error =
      "coarsening needs one C-poly id per tet, or none (a model still under construction)";
    return result;
  }
  result.maximumEdgeLength =
    options.edgeLengthFactor * medianInputEdgeLength(model.mesh, options.firstRemovablePoint);
  CollapsibleMesh mesh(
    model, std::max<Id>(0, options.firstRemovablePoint), options.patchPoints, options.previous);
  // The mesh holds copies of the points and tets: the model's adjacency (the largest part of the
  // peak memory) is freed now and derived again for the result, even when nothing collapsed.
  model.mesh = TetMesh();
  mesh.Relocate = options.relocate;
  Id lastCollapsed = 0;
  int smoothings = 0;
  Id roundsFirstPass = -1; // collapses of the first pass since the last smoothing
  for (int pass = 0; pass < options.maxPasses; ++pass)
  {
    if (progress && !progress(static_cast<double>(pass) / options.maxPasses))
    {
      result.error = "aborted"; // the model is written as far as it got (it is valid)
      break;
    }
    Id collapsed = 0;
    mesh.CurrentPass = pass;
    for (const auto& candidate : mesh.candidates(result.maximumEdgeLength, pass))
    {
      const EdgeVertices& ends = candidate.second;
      if (mesh.settledBefore(ends[0], ends[1], candidate.first))
      {
        continue;
      }
      // A collapse that moved b as well may have lengthened the edge since it was listed.
      if (mesh.edgeLength(ends[0], ends[1]) >= result.maximumEdgeLength)
      {
        continue;
      }
      // A collapse elsewhere may have removed either end or joined them through another edge.
      if (mesh.tryCollapse(ends[0], ends[1]) || mesh.tryCollapse(ends[1], ends[0]))
      {
        ++collapsed;
      }
    }
    result.passes = pass + 1;
    result.collapses += collapsed;
    lastCollapsed = collapsed;
    roundsFirstPass = roundsFirstPass < 0 ? collapsed : roundsFirstPass;
    // A round of passes has done what it can once a pass collapses under a twentieth of its
    // first pass (the passes after that collapsed a few each: the hand, FreeVertexCoarsening.h);
    // then the points are smoothed, while rounds are left and a pass can follow (so that the
    // record below sees the smoothing's changes).
    const bool roundDone = collapsed == 0 || collapsed * 20 < roundsFirstPass;
    if (roundDone && smoothings < options.smoothingRounds && pass + 1 < options.maxPasses)
    {
      ++smoothings;
      roundsFirstPass = -1;
      const Id moved = mesh.smoothRemovablePoints();
      result.smoothedPoints += moved;
      if (moved > 0 || collapsed > 0)
      {
        continue;
      }
    }
    if (collapsed == 0)
    {
      break;
    }
  }
  result.refusedInverted = mesh.Refused.inverted;
  result.refusedShape = mesh.Refused.shape;
  result.refusedSkeleton = mesh.Refused.skeleton;
  result.refusedLink = mesh.Refused.link;
  result.refusedPatch = mesh.Refused.patch;
  result.patchCollapses = mesh.patchCollapses;
  result.relocations = mesh.relocations;
  ModelComplex coarse;
  const bool stoppedAtTheBound = result.passes == options.maxPasses && lastCollapsed > 0;
  const std::string error = mesh.write(
    model, coarse, stoppedAtTheBound ? result.passes - 1 : -1, result.record.unsettledPoints);
  if (!error.empty())
  {
    model = ModelComplex(); // half rebuilt: nothing to hand on
    result.error = "coarsening broke the mesh (a bug): " + error;
    return result;
  }
  model = std::move(coarse);
  result.tetsAfter = model.mesh.numberOfTets();
  // No record where no pass ran or one was aborted: its edges were not all tried.
  const bool tried = result.passes > 0 && result.error.empty();
  result.record.points = tried ? model.mesh.numberOfPoints() : 0;
  result.record.patchFaces = static_cast<Id>(model.patchFaces.size());
  result.record.curveEdges = static_cast<Id>(model.curveEdges.size());
  result.record.maximumEdgeLength = result.maximumEdgeLength;
  // (result.error may be "aborted": the model is then coarsened as far as the passes got.)
  return result;
}
} // namespace crossvol
